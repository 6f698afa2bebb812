/* SPDX-License-Identifier: GPL-3.0-or-later
 * explore(): one layout's search on the quarter car, confirmed by a second
 * search with the other method. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "explore.h"
#include "explore_memo.h"
#include "isd/network.h"
#include "isd/optim.h"

struct eval_ud {
	const struct explore *e;
	const struct isd_layout *layout;
	struct isd_diag dg;
	struct explore_memo *memo; /* NULL: every point analysed afresh */
	/* the measures at the last point the objective saw: the optimiser
	 * asks for the constraints at the same point next, and one analysis
	 * gives both */
	struct isd_rms last;
	double last_x[ISD_LAYOUT_MAXELEM];
	bool have_last;
	const double *seeds; /* the seeded search's nseeds points (SI, nparams each) */
	size_t nseeds;
};

/* The quarter car's measures with the layout's values x (SI). */
static enum isd_status measures(struct eval_ud *u, const double *x, struct isd_rms *r)
{
	struct isd_net *net = NULL, *strut = NULL, *ks = NULL;
	isd_diag_clear(&u->dg);
	enum isd_status st = isd_layout_build(u->layout, x, &net, &u->dg);
	if (st == ISD_OK && u->e->ks > 0) {
		st = isd_net_spring(u->e->ks, &ks, &u->dg);
		struct isd_net *kids[2] = {ks, net};
		if (st == ISD_OK)
			st = isd_net_parallel(kids, 2, &strut, &u->dg);
	} else if (st == ISD_OK) {
		strut = isd_net_ref(net);
	}
	if (st == ISD_OK) {
		struct isd_quarter car = *u->e->car;
		car.strut = strut;
		st = isd_quarter_rms(&car, u->e->V, u->e->kappa, ISD_WEIGHT_NONE, r, &u->dg);
	}
	isd_net_unref(net);
	isd_net_unref(ks);
	isd_net_unref(strut);
	if (st == ISD_E_NUMERIC) {
		/* an unstable or degenerate design: infinitely bad, not an error;
		 * the analysis' own message says why */
		for (size_t i = 0; i < ISD_RMS_N; ++i) {
			r->J[i] = INFINITY;
			snprintf(r->reason[i], sizeof r->reason[i], "%.159s", u->dg.msg);
		}
		st = ISD_OK;
	}
	return st;
}

/* The reason of the first infinite one of J1, J3, J5, led by the measures it
 * applies to ("J1, J3: ..."); "" when all are finite. */
static void first_reason(const struct isd_rms *m, char *why, size_t n)
{
	static const char *const names[] = {"J1", "J3", "J5"};
	why[0] = '\0';
	int first = -1;
	size_t used = 0;
	for (int i = 0; i < 3; ++i) {
		if (!isinf(m->J[i]) || (first >= 0 && strcmp(m->reason[i], m->reason[first]) != 0))
			continue;
		if (first < 0)
			first = i;
		used += (size_t)snprintf(why + used, used < n ? n - used : 0, "%s%s", used ? ", " : "", names[i]);
	}
	if (first >= 0 && used < n)
		snprintf(why + used, n - used, ": %s", m->reason[first]);
}

/* The measures of a candidate at x, with the reason of an infinite one in
 * why (if not NULL).  Every J of a candidate comes from here, so none is
 * left unset (an unset J read as 0 would rank an undamped layout first). */
static void candidate_measures(struct eval_ud *u, struct candidate *cd, const double *x, char *why,
                               size_t nwhy)
{
	struct isd_rms m;
	if (measures(u, x, &m) != ISD_OK) {
		for (size_t i = 0; i < ISD_RMS_N; ++i)
			m.J[i] = INFINITY;
		snprintf(m.reason[0], sizeof m.reason[0], "%.159s", u->dg.msg);
	}
	memcpy(cd->J, m.J, sizeof cd->J);
	if (why)
		first_reason(&m, why, nwhy);
}

bool isd_explore_bounded(const struct candidate *cd)
{
	return isfinite(cd->J[0]) && isfinite(cd->J[1]) && isfinite(cd->J[2]);
}

/* The measures J at x for a search: remembered when a search of this layout
 * has asked for x before, else analysed (and remembered).  Only J: the
 * reasons of infinite ones are asked for afresh at the end. */
static enum isd_status search_measures(struct eval_ud *u, const double *x, struct isd_rms *r)
{
	if (u->memo && isd_explore_memo_find(u->memo, x, r->J))
		return ISD_OK;
	enum isd_status st = measures(u, x, r);
	if (st == ISD_OK && u->memo)
		isd_explore_memo_put(u->memo, x, r->J);
	return st;
}

static enum isd_status objective_fn(const double *x, double *val, void *ud)
{
	struct eval_ud *u = ud;
	enum isd_status st = search_measures(u, x, &u->last);
	u->have_last = st == ISD_OK;
	memcpy(u->last_x, x, isd_layout_nparams(u->layout) * sizeof *x);
	*val = u->last.J[u->e->objective];
	return st;
}

static enum isd_status constraints_fn(const double *x, double *g, void *ud)
{
	struct eval_ud *u = ud;
	struct isd_rms r;
	const struct isd_rms *m = &u->last;
	enum isd_status st = ISD_OK;
	if (!u->have_last ||
	    memcmp(x, u->last_x, isd_layout_nparams(u->layout) * sizeof *x) != 0) {
		st = search_measures(u, x, &r);
		m = &r;
	}
	for (size_t j = 0; j < u->e->nlimits; ++j)
		g[j] = m->J[u->e->limit_of[j]] / u->e->limit[j] - 1;
	return st;
}

/* Bounds by element kind, log scale: wide enough for any passenger car,
 * and low enough that an element can all but vanish (so that a layout
 * contains the smaller ones it extends). */
void isd_explore_bounds(enum isd_net_kind k, double *lo, double *hi)
{
	*lo = k == ISD_NET_SPRING ? 10 : k == ISD_NET_DAMPER ? 1 : 0.01;
	*hi = k == ISD_NET_SPRING ? 1e6 : k == ISD_NET_DAMPER ? 1e5 : 1e3;
}

static void bounds(enum isd_net_kind k, struct isd_optim_var *v)
{
	double lo, hi;
	isd_explore_bounds(k, &lo, &hi);
	*v = (struct isd_optim_var){k == ISD_NET_SPRING ? "k" : k == ISD_NET_DAMPER ? "c" : "b", lo,
	                            hi, ISD_OPTIM_SCALE_LOG};
}

const char *isd_explore_second_method(const struct explore *e)
{
	return strcmp(e->method, "auto") == 0 ? "global" : "auto";
}

/* One search of a layout by `method`, from x0 (SI) or, for NULL, the
 * middle of its ranges, with maxeval evaluations; ISD_OK or the
 * optimiser's status. */
static enum isd_status solve_layout(struct explore *e, struct eval_ud *u, const char *method,
                                    const double *x0, long maxeval, struct isd_optim_result *r)
{
	struct isd_optim_var var[ISD_LAYOUT_MAXELEM];
	size_t np = isd_layout_nparams(u->layout);
	for (size_t i = 0; i < np; ++i)
		bounds(isd_layout_param_kind(u->layout, i), &var[i]);
	struct isd_optim_problem p = {np, var, x0, objective_fn, e->nlimits,
	                              e->nlimits ? constraints_fn : NULL, u, false};
	struct isd_optim_options o;
	isd_optim_options_init(&o);
	o.method = method;
	o.maxeval = maxeval;
	o.progress = false;
	return isd_optim_solve(&p, &o, r, &u->dg);
}

/* One search of a layout by `method` (its evaluations: maxeval) from the
 * middle of its ranges. */
static enum isd_status search(struct explore *e, struct eval_ud *u, const char *method,
                              struct isd_optim_result *r)
{
	return solve_layout(e, u, method, NULL, e->maxeval, r);
}

/* Whether result a is better than b: finite first, then feasible, then
 * the lesser objective. */
static bool better_result(const struct isd_optim_result *a, const struct isd_optim_result *b)
{
	if (a->finite != b->finite)
		return a->finite;
	if (a->feasible != b->feasible)
		return a->feasible;
	return a->finite && a->f < b->f;
}

/* Whether two searches found the same optimum: both finite (or neither),
 * both feasible (or neither), objectives within EXPLORE_CONFIRM_REL. */
static bool confirmed(const struct isd_optim_result *a, const struct isd_optim_result *b)
{
	if (a->finite != b->finite || (a->finite && a->feasible != b->feasible))
		return false;
	return !a->finite || fabs(a->f - b->f) <= EXPLORE_CONFIRM_REL * fmax(fabs(a->f), fabs(b->f));
}

/* Record a failure (the first one wins) and stop every thread. */
static void fail(struct explore *e, enum isd_status st, const struct isd_diag *dg)
{
	pthread_mutex_lock(&e->lock);
	if (e->err == ISD_OK) {
		e->err = st;
		e->dg = *dg;
	}
	pthread_mutex_unlock(&e->lock);
	atomic_store(&e->stop, true);
}

/* The seeded search (e->seeded, explore's default; explore_sched.c solves
 * a layout's sub-layouts before it, on every thread and rank).  Many
 * optima of a layout are a smaller layout's optimum with one element on
 * the bound that removes it (rigid in a series group, open in a parallel
 * one), where the objective is flat in log scale and COBYLA crawls; the
 * caller hands those points in as seeds (explore_seeds.h), and each is
 * polished by SLSQP, which moves along the limit or onto the bound in a
 * few steps.  The interior optima a seed misses are found by a short
 * COBYLA run from the middle of the ranges (the spread start), polished by
 * SLSQP in turn; a layout without a seed polishes the middle itself as
 * well.  The optimum is confirmed when the best two ends agree within
 * EXPLORE_CONFIRM_REL; when they do not, a "global" search (maxeval
 * evaluations) from the middle adds its end, and the best two decide.  Each run takes at most
 * isd_explore_run_evals(e) evaluations: 300 of the default maxeval 2000
 * for the screen and for each polish (at minimize's tolerances: looser
 * ones, 1e-6 in x and 1e-9 in f, save a tenth of the time and lose two
 * layouts by 0.9 %). */
long isd_explore_run_evals(const struct explore *e)
{
	long n = e->maxeval * 3 / 20;
	return n < 10 ? 10 : n;
}

/* One run of `method` from x0 (SI), its end in *r; an end that was
 * nowhere finite loses to any other (ISD_OK with r->finite false). */
static enum isd_status run_from(struct explore *e, struct eval_ud *u, const char *method,
                                const double *x0, long maxeval, struct isd_optim_result *r)
{
	enum isd_status st = solve_layout(e, u, method, x0, maxeval, r);
	if (st == ISD_E_NUMERIC) {
		r->finite = false;
		r->feasible = false;
		st = ISD_OK;
	}
	return st;
}

/* Keep the best two ends, best first. */
static void keep_end(struct isd_optim_result *best, size_t *nbest,
                     const struct isd_optim_result *r)
{
	if (*nbest < 2)
		best[(*nbest)++] = *r;
	else if (better_result(r, &best[1]))
		best[1] = *r;
	else
		return;
	if (*nbest == 2 && better_result(&best[1], &best[0])) {
		struct isd_optim_result t = best[0];
		best[0] = best[1];
		best[1] = t;
	}
}

/* The best end in *r, the second best in *r2 (not finite when there was
 * one end only); their evaluations in *evals. */
static enum isd_status seeded_search(struct explore *e, struct eval_ud *u,
                                     struct isd_optim_result *r, struct isd_optim_result *r2,
                                     long *evals)
{
	size_t np = isd_layout_nparams(u->layout);
	struct isd_optim_result best[2], t;
	size_t nbest = 0;
	*evals = 0;
	enum isd_status st = run_from(e, u, "cobyla", NULL, isd_explore_run_evals(e), &t);
	for (size_t k = 0; k <= u->nseeds && st == ISD_OK; ++k) {
		double x0[ISD_LAYOUT_MAXELEM];
		if (k == 0) {
			/* the screen's end (the middle when it found nothing finite) */
			*evals += t.nevals;
			if (!t.finite)
				continue;
			memcpy(x0, t.x, np * sizeof *x0);
		} else {
			memcpy(x0, u->seeds + (k - 1) * np, np * sizeof *x0);
		}
		st = run_from(e, u, "slsqp", x0, isd_explore_run_evals(e), &t);
		if (st == ISD_OK) {
			*evals += t.nevals;
			keep_end(best, &nbest, &t);
		}
	}
	if (st == ISD_OK && nbest < 2) {
		/* no seed (a lone element, or sub-layouts not in the list): a
		 * second end to confirm the first, SLSQP straight from the middle */
		st = run_from(e, u, "slsqp", NULL, isd_explore_run_evals(e), &t);
		if (st == ISD_OK) {
			*evals += t.nevals;
			keep_end(best, &nbest, &t);
		}
	}
	if (st == ISD_OK && (nbest < 2 || !confirmed(&best[0], &best[1]))) {
		/* the ends disagree: an interior optimum no start led to (a
		 * sub-layout's seed points elsewhere) is the global search's to
		 * find, "global" with maxeval as the two searches have it */
		st = run_from(e, u, "global", NULL, e->maxeval, &t);
		if (st == ISD_OK) {
			*evals += t.nevals;
			keep_end(best, &nbest, &t);
		}
	}
	if (st != ISD_OK)
		return st;
	if (nbest == 0 || !best[0].finite)
		return ISD_E_NUMERIC;
	*r = best[0];
	*r2 = nbest > 1 ? best[1] : best[0];
	if (nbest < 2)
		r2->finite = false;
	return ISD_OK;
}

/* The two searches of one layout, through u (and its memo). */
static void solve(struct explore *e, struct candidate *cd, struct eval_ud *u)
{
	size_t np = isd_layout_nparams(cd->layout);
	struct isd_optim_result r, r2;
	/* Springs and inerters alone on a tyre without damping are lossless:
	 * every mode of the car is undamped whatever the values, no optimiser
	 * can find a finite measure, and the search would only take the roots
	 * of undamped polynomials its whole budget long. */
	bool lossless = cd->layout->dampers == 0 && e->car->ct == 0.0;
	long seeded_evals = 0;
	enum isd_status st = lossless    ? ISD_E_NUMERIC
	                     : e->seeded ? seeded_search(e, u, &r, &r2, &seeded_evals)
	                                 : search(e, u, e->method, &r);
	/* The confirmation: a second search by another method ("auto": local
	 * runs from the middle of the ranges and from spread starts, "global"
	 * when "auto" is the first) must end at the same optimum. */
	const char *second = isd_explore_second_method(e);
	if (st == ISD_OK && !e->seeded)
		st = search(e, u, second, &r2);
	if (st == ISD_E_NUMERIC) {
		/* Never finite (e.g. a layout without a damper): the measures at
		 * the geometric middle of the bounds are infinite and say why. */
		for (size_t i = 0; i < np; ++i) {
			struct isd_optim_var v;
			bounds(isd_layout_param_kind(cd->layout, i), &v);
			cd->x[i] = sqrt(v.lo * v.hi);
		}
		candidate_measures(u, cd, cd->x, NULL, 0);
		cd->f = INFINITY;
		cd->feasible = false;
		cd->done = true;
		return;
	}
	if (st == ISD_E_INTERRUPT) {
		/* Ctrl-C: this one stays unfinished; the finished ones are ranked */
		atomic_store(&e->stop, true);
		return;
	}
	if (st != ISD_OK) {
		fail(e, st, &u->dg);
		return;
	}
	cd->uncertain = !confirmed(&r, &r2);
	cd->evals = e->seeded ? seeded_evals : r.nevals + r2.nevals;
	const struct isd_optim_result *ends[2] = {&r, &r2};
	for (int k = 0; k < 2; ++k) {
		cd->search_f[k] = ends[k]->finite ? ends[k]->f : INFINITY;
		cd->search_feasible[k] = ends[k]->finite && ends[k]->feasible;
		cd->search_evals[k] = ends[k]->nevals;
	}
	if (better_result(&r2, &r))
		r = r2;
	memcpy(cd->x, r.x, np * sizeof *cd->x);
	candidate_measures(u, cd, r.x, NULL, 0);
	cd->f = r.finite ? r.f : INFINITY;
	cd->feasible = r.feasible && r.finite && isd_explore_bounded(cd);
	cd->lower = cd->upper = 0;
	for (size_t i = 0; i < np; ++i) {
		cd->lower |= (r.bound[i] < 0 ? 1u : 0u) << i;
		cd->upper |= (r.bound[i] > 0 ? 1u : 0u) << i;
	}
	cd->capped = r.maxeval_hit;
	cd->done = true;
}


void isd_explore_solve(struct explore *e, struct candidate *cd)
{
	isd_explore_solve_from(e, cd, NULL, 0);
}

void isd_explore_solve_from(struct explore *e, struct candidate *cd, const double *seeds,
                            size_t nseeds)
{
	struct explore_memo memo;
	struct eval_ud u = {.e = e, .layout = cd->layout, .seeds = seeds, .nseeds = nseeds};
	if (!e->no_memo) {
		isd_explore_memo_init(&memo, isd_layout_nparams(cd->layout), 2 * e->maxeval);
		u.memo = &memo;
	}
	solve(e, cd, &u);
	cd->reused = u.memo ? u.memo->hits : 0;
	if (u.memo)
		isd_explore_memo_fini(&memo);
}

void isd_explore_why(const struct explore *e, const struct candidate *cd, char *buf, size_t n)
{
	snprintf(buf, n, "-");
	if (isd_explore_bounded(cd))
		return;
	struct eval_ud u = {.e = e, .layout = cd->layout};
	struct candidate tmp = *cd;
	candidate_measures(&u, &tmp, cd->x, buf, n);
}

void isd_explore_record_pack(const struct candidate *cd, double *r)
{
	memcpy(r, cd->x, sizeof cd->x);
	memcpy(r + ISD_LAYOUT_MAXELEM, cd->J, sizeof cd->J);
	r += ISD_LAYOUT_MAXELEM + ISD_RMS_N;
	r[0] = cd->f;
	r[1] = cd->feasible;
	r[2] = (double)cd->evals;
	r[3] = cd->done;
	r[4] = cd->lower;
	r[5] = cd->upper;
	r[6] = cd->capped;
	r[7] = cd->uncertain;
}

void isd_explore_record_unpack(const double *r, struct candidate *cd)
{
	memcpy(cd->x, r, sizeof cd->x);
	memcpy(cd->J, r + ISD_LAYOUT_MAXELEM, sizeof cd->J);
	r += ISD_LAYOUT_MAXELEM + ISD_RMS_N;
	cd->f = r[0];
	cd->feasible = r[1] != 0;
	cd->evals = (long)r[2];
	cd->done = r[3] != 0;
	cd->lower = (unsigned)r[4];
	cd->upper = (unsigned)r[5];
	cd->capped = r[6] != 0;
	cd->uncertain = r[7] != 0;
}
