/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/optim.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "isd/interrupt.h"
#include "isd/progress.h"

/* Share of the budget (evaluations and time) spent by "global" on its
 * DIRECT-L phase; the rest goes to local polishing.  Half: DIRECT-L needs a
 * few hundred points to tell basins apart in a handful of variables, and a
 * derivative-free local method converges in tens to hundreds. */
#define GLOBAL_SHARE 0.5
/* "auto" runs its local starts (and its DIRECT-L phase) with these looser
 * tolerances: they only have to tell which basin they end in; the best
 * end is then finished at the user's tolerances. */
#define SCREEN_XTOL 1e-2
#define SCREEN_FTOL 1e-5
/* Run ends of "auto" agree when their objectives differ by at most
 * AGREE_REL |f| + AGREE_RANGE (spread of the values seen): ends in one
 * basin differ by their tolerances only, ends in two basins by far more. */
#define AGREE_REL   1e-4
#define AGREE_RANGE 1e-4
/* ... or when they lie within AGREE_DIST of each other (normalised units,
 * in every variable): a few screening steps. */
#define AGREE_DIST  0.05
/* The global phase of "auto" (only when its local runs disagree) stops
 * after AUTO_PATIENCE_PER_VAR evaluations a variable without a gain of at
 * least AUTO_GAIN (of the spread of the values seen) over the best point
 * so far: a better basin shows by such a gain, the refinement within one
 * is the local method's job.  It spends GLOBAL_SHARE of the budget at
 * most, as "global" does. */
#define AUTO_PATIENCE_PER_VAR 50
#define AUTO_GAIN             1e-3
/* Initial step (normalised units) of the run that finishes a screening
 * run's end at the user's tolerances: the end lies within about
 * SCREEN_XTOL of its minimum, and a first step below that keeps the
 * finish in the basin (with constraints, on the same side of them). */
#define FINISH_STEP 1e-3
/* Total violation up to which a screening run's end counts as feasible
 * when "auto" compares run ends. */
#define SCREEN_CTOL 1e-3
/* Initial step (normalised units) of the polish from the global best: a
 * tenth of a typical basin found by a few hundred DIRECT-L points, so that
 * the polish explores the basin without jumping out of it. */
#define POLISH_STEP       0.05
/* Value handed to NLopt for a non-finite objective before any finite one
 * was seen: worse than any plausible objective, yet far enough from
 * overflow that sums and differences inside NLopt stay finite. */
#define PENALTY_NONE_SEEN 1e100
#define MAX_STARTS        1000
/* Evaluations per multiplier update of AUGLAG with a global subsidiary:
 * budget / AUGLAG_SUBRUNS, so that the multipliers get several updates
 * within the budget instead of one. */
#define AUGLAG_SUBRUNS    8

enum method {
	M_AUTO,
	M_GLOBAL,
	M_DIRECT,
	M_CRS,
	M_MLSL,
	M_ISRES,
	M_COBYLA,
	M_BOBYQA,
	M_NELDERMEAD,
	M_SBPLX,
	M_SLSQP,
	M_COUNT
};

/* Indexed by enum method, in the order of isd_optim_method_names. */
static const struct method_info {
	const char *title; /* in messages */
	nlopt_algorithm alg;
	bool global;
	bool takes_constraints; /* NLopt accepts inequality constraints for it */
} methods[M_COUNT] = {
	[M_AUTO] = {"auto", NLOPT_GN_DIRECT_L, true, false},
	[M_GLOBAL] = {"global", NLOPT_GN_DIRECT_L, true, false},
	[M_DIRECT] = {"DIRECT-L", NLOPT_GN_DIRECT_L, true, false},
	[M_CRS] = {"CRS2", NLOPT_GN_CRS2_LM, true, false},
	[M_MLSL] = {"MLSL", NLOPT_G_MLSL_LDS, true, false},
	[M_ISRES] = {"ISRES", NLOPT_GN_ISRES, true, true},
	[M_COBYLA] = {"COBYLA", NLOPT_LN_COBYLA, false, true},
	[M_BOBYQA] = {"BOBYQA", NLOPT_LN_BOBYQA, false, false},
	[M_NELDERMEAD] = {"Nelder-Mead", NLOPT_LN_NELDERMEAD, false, false},
	[M_SBPLX] = {"Subplex", NLOPT_LN_SBPLX, false, false},
	[M_SLSQP] = {"SLSQP", NLOPT_LD_SLSQP, false, true},
};

const char *const isd_optim_method_names[] = {"auto",   "global", "direct",     "crs",
                                              "mlsl",   "isres",  "cobyla",     "bobyqa",
                                              "neldermead", "sbplx", "slsqp", NULL};

/* Evaluated points kept for the lookup of NLopt's answer at the end of a
 * run: COBYLA returns the best point of its current simplex (n + 1 points),
 * the other methods the best point seen, usually among the last few. */
#define RING 64

/* One evaluated point. */
struct point {
	double u[ISD_OPTIM_MAXVAR]; /* normalised coordinates (x follows by to_user()) */
	double g[ISD_OPTIM_MAXCON]; /* constraint values as returned */
	double f;                   /* sign * f, the minimised quantity */
	double fraw;                /* f as returned */
	double viol;                /* sum of positive g_j (inf if one is NaN or +inf) */
	bool fin;                   /* f is finite */
	bool feas;                  /* every g_j <= ctol */
};

/* What "auto" compares of a run's end. */
struct end {
	double u[ISD_OPTIM_MAXVAR];
	double f, viol;
	bool fin;
};

/* State shared by the NLopt callbacks of one isd_optim_solve() call, made
 * once per call: an evaluation allocates nothing. */
struct ctx {
	const struct isd_optim_problem *p;
	size_t n, m;
	double sign;                 /* +1 to minimise, -1 to maximise */
	double lo[ISD_OPTIM_MAXVAR]; /* bounds, SI */
	double hi[ISD_OPTIM_MAXVAR];
	double tlo[ISD_OPTIM_MAXVAR]; /* lower bound in the scale's variable (x or ln x) */
	double tw[ISD_OPTIM_MAXVAR];  /* width of the range in that variable */
	bool log[ISD_OPTIM_MAXVAR];
	double ctol;                     /* feasibility tolerance */
	double ctol_v[ISD_OPTIM_MAXCON]; /* the same, per constraint, for NLopt */

	double xu[ISD_OPTIM_MAXVAR]; /* scratch: the point in SI */

	/* the last RING points; ring[head] is the last one, whose values NLopt
	 * may ask for again (objective and constraints come in two calls) */
	struct point ring[RING];
	int nring, head;
	double last_f;                   /* value handed to NLopt for ring[head] */
	double last_g[ISD_OPTIM_MAXCON]; /* constraint values handed to NLopt */

	/* the best point by better(): over all runs (progress line) and in the
	 * current run (the answer of a run that was stopped) */
	bool have_best, have_run_best;
	struct point best, run_best;
	/* the answer: the best of the points that ended each run */
	bool have_ans;
	struct point ans;
	nlopt_result ans_code; /* NLopt's result of the run that gave it */
	bool ans_loose;        /* it ended a run with screening tolerances */
	/* the point that ended the last run (offer()) */
	bool have_end;
	struct point end;
	/* the ends of the local runs of "auto" */
	struct end ends[MAX_STARTS + 1];
	int nends;

	/* range of the finite values seen, for the penalty of non-finite ones */
	bool seen_finite;
	double fmin_seen, fmax_seen;
	double gmax_abs; /* largest finite |g_j| seen */

	long nevals, maxeval;
	/* a run under patience (0: none) stops after that many evaluations
	 * without a gain over the best point (see AUTO_PATIENCE_PER_VAR) */
	long patience, last_gain;
	bool impatient; /* the last run was stopped for want of a gain */
	enum isd_status err; /* a callback's failure */
	bool interrupted, capped, halt;
	nlopt_opt running; /* the outermost NLopt object running */
	struct isd_progress prog;
	double maxtime; /* s, 0: none */
	unsigned long seed;
	/* finite differences of SLSQP at fd_u: gradients of f and of each g_j */
	bool have_fd;
	double fd_u[ISD_OPTIM_MAXVAR];
	double fd_f, fd_g[ISD_OPTIM_MAXCON];
	double fd_gf[ISD_OPTIM_MAXVAR];
	double fd_gg[ISD_OPTIM_MAXCON][ISD_OPTIM_MAXVAR];
	/* SLSQP's last run, and the run that gave the answer, gave up
	 * (NLOPT_FAILURE, see run_nlopt()) */
	bool gave_up, ans_gave_up;
};

/* Stop NLopt at the next check and make every later evaluation a no-op. */
static void halt(struct ctx *c)
{
	c->halt = true;
	if (c->running)
		nlopt_force_stop(c->running);
}

/* Value that NLopt sees for a non-finite objective: above the worst finite
 * value seen by at least the spread of the values seen (and by at least the
 * worst value's magnitude), so it ranks behind every real design without
 * dwarfing the finite values in NLopt's models. */
static double penalty(const struct ctx *c)
{
	if (!c->seen_finite)
		return PENALTY_NONE_SEEN;
	double worst = c->fmax_seen;
	double pen = worst + fmax(worst - c->fmin_seen, fabs(worst));
	if (!isfinite(pen))
		return DBL_MAX;
	return pen > worst ? pen : worst + 1.0;
}

/* Map a point of the normalised box to SI; the ends map exactly to the
 * bounds.  Deterministic, so the reported x is the x the user saw. */
static void to_user(const struct ctx *c, const double *u, double *x)
{
	for (size_t i = 0; i < c->n; ++i) {
		double t = c->tlo[i] + u[i] * c->tw[i];
		double xi = c->log[i] ? exp(t) : t;
		if (u[i] <= 0.0 || xi < c->lo[i])
			xi = c->lo[i];
		else if (u[i] >= 1.0 || xi > c->hi[i])
			xi = c->hi[i];
		x[i] = xi;
	}
}

/* The inverse of to_user(), clamped to the box (for the start x0). */
static void to_unit(const struct ctx *c, const double *x, double *u)
{
	for (size_t i = 0; i < c->n; ++i) {
		double t = c->log[i] ? log(x[i]) : x[i];
		double ui = (t - c->tlo[i]) / c->tw[i];
		u[i] = ui < 0.0 ? 0.0 : ui > 1.0 ? 1.0 : ui;
	}
}

/* Whether point a ranks before point b: a finite objective first, then
 * feasibility, then the objective (feasible points) or the total violation
 * (infeasible ones).  Ties keep the earlier point. */
static bool better(const struct point *a, const struct point *b)
{
	if (a->fin != b->fin)
		return a->fin;
	if (a->feas != b->feas)
		return a->feas;
	if (!a->feas && a->viol != b->viol)
		return a->viol < b->viol;
	return a->fin && a->f < b->f;
}

/* Evaluate f (and g) at normalised point u: the one place that calls the
 * user.  Returns the value for NLopt (minimisation sense, penalised when
 * not finite) and leaves the constraint values for NLopt in c->last_g.
 * After a callback error, Ctrl-C or the evaluation cap, no more calls are
 * made and NLopt is told to stop. */
static double evaluate(struct ctx *c, const double *u)
{
	size_t n = c->n, m = c->m;
	if (c->nring > 0 && memcmp(u, c->ring[c->head].u, n * sizeof *u) == 0)
		return c->last_f;
	if (c->halt)
		return penalty(c);
	if (c->nevals >= c->maxeval) {
		c->capped = true;
		halt(c);
		return penalty(c);
	}
	if (isd_interrupt_pending()) {
		c->interrupted = true;
		halt(c);
		return penalty(c);
	}
	int slot = c->nring > 0 ? (c->head + 1) % RING : 0;
	struct point *pt = &c->ring[slot];
	to_user(c, u, c->xu);
	double v = NAN;
	enum isd_status st = c->p->f(c->xu, &v, c->p->ud);
	if (st == ISD_OK && m > 0)
		st = c->p->g(c->xu, pt->g, c->p->ud);
	if (st == ISD_E_INTERRUPT) {
		/* Ctrl-C reached the objective or a constraint while it ran: the
		 * search was interrupted, nothing failed; this point is dropped */
		c->interrupted = true;
		halt(c);
		return penalty(c);
	}
	if (st != ISD_OK) {
		c->err = st;
		halt(c);
		return penalty(c);
	}
	++c->nevals;
	c->head = slot;
	if (c->nring < RING)
		++c->nring;

	double gpen = fmax(1.0, 2.0 * c->gmax_abs);
	pt->viol = 0.0;
	pt->feas = true;
	for (size_t j = 0; j < m; ++j) {
		double gj = pt->g[j];
		if (isnan(gj) || gj == INFINITY) {
			c->last_g[j] = gpen;
			pt->viol = INFINITY;
			pt->feas = false;
			continue;
		}
		if (gj == -INFINITY) {
			c->last_g[j] = -gpen;
			continue;
		}
		c->last_g[j] = gj;
		if (fabs(gj) > c->gmax_abs)
			c->gmax_abs = fabs(gj);
		if (gj > c->ctol)
			pt->feas = false;
		if (gj > 0.0)
			pt->viol += gj;
	}
	memcpy(pt->u, u, n * sizeof *u);
	pt->fraw = v;
	pt->f = c->sign * v;
	pt->fin = isfinite(pt->f);
	c->last_f = pt->fin ? pt->f : penalty(c);
	if (pt->fin) {
		if (!c->seen_finite || pt->f < c->fmin_seen)
			c->fmin_seen = pt->f;
		if (!c->seen_finite || pt->f > c->fmax_seen)
			c->fmax_seen = pt->f;
		c->seen_finite = true;
	}
	if (!c->have_best || better(pt, &c->best)) {
		if (!c->have_best || pt->fin > c->best.fin || pt->feas > c->best.feas ||
		    c->best.f - pt->f > AUTO_GAIN * (c->fmax_seen - c->fmin_seen))
			c->last_gain = c->nevals;
		c->best = *pt;
		c->have_best = true;
	}
	if (!c->have_run_best || better(pt, &c->run_best)) {
		c->run_best = *pt;
		c->have_run_best = true;
	}

	isd_progress_tick(&c->prog, c->nevals, c->best.fin ? c->best.fraw : NAN);
	if (isd_interrupt_pending()) {
		c->interrupted = true;
		halt(c);
	} else if (c->patience > 0 && c->nevals - c->last_gain >= c->patience && c->running) {
		c->impatient = true;
		nlopt_force_stop(c->running);
	}
	return c->last_f;
}

/* The evaluated point at normalised u among the last RING, or NULL. */
static const struct point *find_point(const struct ctx *c, const double *u)
{
	for (int k = 0; k < c->nring; ++k) {
		const struct point *pt = &c->ring[(c->head - k + RING) % RING];
		if (memcmp(pt->u, u, c->n * sizeof *u) == 0)
			return pt;
	}
	return NULL;
}

/* End of a run: offer its answer.  A run that ended by itself answers with
 * the point NLopt returned (with constraints this is NLopt's own choice,
 * e.g. COBYLA's, which balances f against the violation better than a
 * plain ranking of points within the tolerance would); a stopped run with
 * its best point.  `confirms`: the run started from the answer so far, and
 * its result stands for that answer when it found nothing better. */
static void offer(struct ctx *c, const double *u, nlopt_result r, bool confirms, bool loose)
{
	const struct point *cand = c->halt ? NULL : find_point(c, u);
	if (!cand && c->have_run_best)
		cand = &c->run_best;
	c->have_end = cand != NULL;
	if (cand)
		c->end = *cand;
	/* a run that finishes a loose answer at the user's tolerances
	 * replaces it unless it lost finiteness or feasibility: the loose
	 * point may only look better by sitting within ctol outside a
	 * constraint, or by the noise of its tolerances */
	bool refines = confirms && c->have_ans && c->ans_loose && cand &&
	               cand->fin >= c->ans.fin && cand->feas >= c->ans.feas;
	if (cand && (!c->have_ans || refines || better(cand, &c->ans))) {
		c->ans = *cand;
		c->have_ans = true;
		c->ans_code = r;
		c->ans_gave_up = c->gave_up;
		c->ans_loose = loose && !refines;
	} else if (confirms && c->have_ans) {
		c->ans_code = r;
		c->ans_gave_up = c->gave_up;
		c->ans_loose = false;
	}
}

/* Forward differences (backward on the upper bound) of the value NLopt
 * sees and of the constraint values at u, for SLSQP; each costs n
 * evaluations, shared by the objective's and the constraints' gradients
 * at the same point. */
/* About the square root of the relative precision of an H2 norm: the
 * truncation error of the difference and its rounding error balance. */
#define FD_STEP 1e-7
static void differences(struct ctx *c, const double *u)
{
	size_t n = c->n, m = c->m;
	if (c->have_fd && memcmp(u, c->fd_u, n * sizeof *u) == 0)
		return;
	double f0 = evaluate(c, u);
	double g0[ISD_OPTIM_MAXCON];
	memcpy(g0, c->last_g, m * sizeof *g0);
	double v[ISD_OPTIM_MAXVAR];
	memcpy(v, u, n * sizeof *v);
	for (size_t i = 0; i < n; ++i) {
		double h = u[i] + FD_STEP <= 1.0 ? FD_STEP : -FD_STEP;
		v[i] = u[i] + h;
		double f = evaluate(c, v);
		c->fd_gf[i] = (f - f0) / h;
		for (size_t j = 0; j < m; ++j)
			c->fd_gg[j][i] = (c->last_g[j] - g0[j]) / h;
		v[i] = u[i];
	}
	memcpy(c->fd_u, u, n * sizeof *u);
	c->fd_f = f0;
	memcpy(c->fd_g, g0, m * sizeof *g0);
	c->have_fd = true;
}

/* NLopt's view of the objective and of the constraints: derivative-free
 * methods pass no gradient; SLSQP gets finite differences. */
static double nl_objective(unsigned n, const double *u, double *grad, void *data)
{
	struct ctx *c = data;
	if (grad) {
		differences(c, u);
		memcpy(grad, c->fd_gf, n * sizeof *grad);
		return c->fd_f;
	}
	if (c->have_fd && memcmp(u, c->fd_u, n * sizeof *u) == 0)
		return c->fd_f;
	return evaluate(data, u);
}

static void nl_constraints(unsigned m, double *res, unsigned n, const double *u, double *grad,
                           void *data)
{
	struct ctx *c = data;
	if (grad || (c->have_fd && memcmp(u, c->fd_u, n * sizeof *u) == 0)) {
		differences(c, u);
		memcpy(res, c->fd_g, m * sizeof *res);
		if (grad)
			for (unsigned j = 0; j < m; ++j)
				memcpy(grad + (size_t)j * n, c->fd_gg[j], n * sizeof *grad);
		return;
	}
	evaluate(c, u);
	memcpy(res, c->last_g, m * sizeof *res);
}

/* NLopt's result in words, for the record the user sees. */
static const char *result_words(nlopt_result r)
{
	switch (r) {
	case NLOPT_SUCCESS: return "converged";
	case NLOPT_STOPVAL_REACHED: return "reached the target value";
	case NLOPT_FTOL_REACHED: return "converged: objective change below ftol";
	case NLOPT_XTOL_REACHED: return "converged: step below xtol";
	case NLOPT_MAXEVAL_REACHED: return "stopped: evaluation budget (maxeval) used up";
	case NLOPT_MAXTIME_REACHED: return "stopped: time limit (maxtime) reached";
	case NLOPT_FAILURE: return "failed";
	case NLOPT_INVALID_ARGS: return "failed: invalid arguments";
	case NLOPT_OUT_OF_MEMORY: return "failed: out of memory";
	case NLOPT_ROUNDOFF_LIMITED: return "stopped: rounding errors limited progress";
	case NLOPT_FORCED_STOP: return "stopped";
	default: break;
	}
	return "unknown NLopt result";
}

/* One NLopt run, as planned by isd_optim_solve(). */
struct run {
	enum method m;
	long budget;   /* evaluations at most */
	double step;   /* initial step of a local method (normalised), 0: NLopt's default */
	bool ftol;     /* stop on ftol_rel (not in a DIRECT-L phase) */
	double time;   /* s for this run, 0: none */
	bool confirms; /* starts from the answer so far (see offer()) */
	bool screen;   /* tolerances at least SCREEN_XTOL and SCREEN_FTOL */
};

/* Settings common to every NLopt object of a run: the unit box and the
 * tolerances. */
static nlopt_result configure(nlopt_opt o, const struct isd_optim_options *opt,
                              const struct run *rn)
{
	nlopt_result r;
	double xtol = rn->screen ? fmax(opt->xtol, SCREEN_XTOL) : opt->xtol;
	double ftol = rn->screen ? fmax(opt->ftol_rel, SCREEN_FTOL) : opt->ftol_rel;
	if ((r = nlopt_set_lower_bounds1(o, 0.0)) < 0 || (r = nlopt_set_upper_bounds1(o, 1.0)) < 0)
		return r;
	if ((r = nlopt_set_xtol_abs1(o, xtol)) < 0)
		return r;
	if (rn->ftol && (r = nlopt_set_ftol_rel(o, ftol)) < 0)
		return r;
	if (rn->step > 0 && (r = nlopt_set_initial_step1(o, rn->step)) < 0)
		return r;
	return NLOPT_SUCCESS;
}

/* The diagnostic for an NLopt object that could not be created (NULL
 * handle: out of memory) or rejected its set-up (result r). */
static enum isd_status setup_error(nlopt_opt bad, nlopt_result r, const char *title,
                                   struct isd_diag *dg)
{
	if (!bad)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory creating the %s optimiser", title);
	const char *why = nlopt_get_errmsg(bad);
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "cannot set up %s: %s", title,
	                  why ? why : result_words(r));
}

/* Run one NLopt optimisation from normalised point u (updated to NLopt's
 * answer) and offer its answer (offer()).  A method that cannot take
 * constraints runs under NLOPT_AUGLAG when there are some; MLSL gets
 * BOBYQA as local optimiser.  The NLopt objects live only here.  Returns
 * ISD_OK whatever NLopt's verdict short of a failure (a stop is read from
 * c), ISD_E_NOMEM when NLopt cannot create its objects, ISD_E_SOLVER when
 * it rejects the set-up or fails. */
static enum isd_status run_nlopt(struct ctx *c, const struct isd_optim_options *opt,
                                 const struct run *rn, double *u, struct isd_diag *dg)
{
	const struct method_info *mi = &methods[rn->m];
	unsigned n = (unsigned)c->n;
	bool auglag = c->m > 0 && !mi->takes_constraints;
	nlopt_opt local = NULL, sub = NULL, outer = NULL, top = NULL;
	enum isd_status st = ISD_OK;
	nlopt_result r = NLOPT_SUCCESS;
	double fopt = 0.0;

	long budget = rn->budget < c->maxeval - c->nevals ? rn->budget : c->maxeval - c->nevals;
	if (budget < 1)
		return ISD_OK;
	/* local: MLSL's local optimiser; sub: the method; outer: AUGLAG */
	struct run lr = *rn;
	lr.step = 0;
	lr.ftol = true;
	if (rn->m == M_MLSL) {
		if (!(local = nlopt_create(NLOPT_LN_BOBYQA, n)) ||
		    (r = configure(local, opt, &lr)) < 0) {
			st = setup_error(local, r, "BOBYQA", dg);
			goto out;
		}
	}
	if (!(sub = nlopt_create(mi->alg, n)) || (r = configure(sub, opt, rn)) < 0 ||
	    (local && (r = nlopt_set_local_optimizer(sub, local)) < 0)) {
		st = setup_error(sub, r, mi->title, dg);
		goto out;
	}
	top = sub;
	if (auglag) {
		/* a global subsidiary would otherwise spend the whole budget on
		 * the first multiplier estimate */
		long cap = budget / AUGLAG_SUBRUNS;
		if (mi->global && (r = nlopt_set_maxeval(sub, (int)(cap > 0 ? cap : 1))) < 0) {
			st = setup_error(sub, r, mi->title, dg);
			goto out;
		}
		if (!(outer = nlopt_create(NLOPT_AUGLAG, n)) ||
		    (r = configure(outer, opt, &lr)) < 0 ||
		    (r = nlopt_set_local_optimizer(outer, sub)) < 0) {
			st = setup_error(outer, r, "the augmented Lagrangian", dg);
			goto out;
		}
		top = outer;
	}
	if ((r = nlopt_set_min_objective(top, nl_objective, c)) < 0 ||
	    (c->m > 0 && (r = nlopt_add_inequality_mconstraint(top, (unsigned)c->m, nl_constraints,
	                                                       c, c->ctol_v)) < 0) ||
	    (r = nlopt_set_maxeval(top, (int)budget)) < 0 ||
	    (rn->time > 0 && (r = nlopt_set_maxtime(top, rn->time)) < 0)) {
		st = setup_error(top, r, mi->title, dg);
		goto out;
	}

	nlopt_srand(c->seed);
	c->have_run_best = false;
	c->have_fd = false;
	c->running = top;
	r = nlopt_optimize(top, u, &fopt);
	c->running = NULL;
	if (r == NLOPT_FORCED_STOP && c->capped && !c->err && !c->interrupted)
		r = NLOPT_MAXEVAL_REACHED;
	/* SLSQP gives up with a plain failure when its quadratic subproblem
	 * does not settle (inconsistent linearised constraints, a gradient
	 * spoiled by rounding): its best point stands, as after a stop */
	bool soft = rn->m == M_SLSQP && r == NLOPT_FAILURE;
	c->gave_up = soft;
	offer(c, u, r, rn->confirms, rn->screen);
	if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED && !soft) {
		const char *why = nlopt_get_errmsg(top);
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "%s%s %s%s%s", mi->title,
		                auglag ? " (augmented Lagrangian)" : "", result_words(r),
		                why ? ": " : "", why ? why : "");
	}
out:
	nlopt_destroy(outer);
	nlopt_destroy(sub);
	nlopt_destroy(local);
	return st;
}

/* Point k (k >= 1) of the Halton sequence in [0, 1]^n: coordinate i is the
 * radical inverse of k in the i-th prime base.  Deterministic and evenly
 * spread, for the extra local starts. */
static void halton(unsigned long k, size_t n, double *u)
{
	static const unsigned primes[ISD_OPTIM_MAXVAR] = {
	        2,  3,  5,  7,  11, 13, 17, 19, 23, 29,  31,  37,  41,  43,  47,  53,
	        59, 61, 67, 71, 73, 79, 83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
	for (size_t i = 0; i < n; ++i) {
		double f = 1.0, r = 0.0;
		for (unsigned long j = k; j > 0; j /= primes[i]) {
			f /= primes[i];
			r += f * (double)(j % primes[i]);
		}
		u[i] = r;
	}
}

static enum method find_method(const char *name)
{
	if (!name)
		return M_AUTO;
	for (int i = 0; i < M_COUNT; ++i)
		if (strcasecmp(name, isd_optim_method_names[i]) == 0)
			return (enum method)i;
	return M_COUNT;
}

/* The name of variable i for messages: 'b' or "variable 2". */
static const char *var_name(const struct isd_optim_problem *p, size_t i, char *buf, size_t nbuf)
{
	if (p->var[i].name && p->var[i].name[0])
		snprintf(buf, nbuf, "'%s'", p->var[i].name);
	else
		snprintf(buf, nbuf, "variable %zu", i + 1);
	return buf;
}

/* Check the problem and options in the user's terms.  ISD_E_ARG. */
static enum isd_status check(const struct isd_optim_problem *p, const struct isd_optim_options *o,
                             enum method *m, struct isd_diag *dg)
{
	char nm[80];
	if (!p || !p->f || (p->n > 0 && !p->var))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "no objective or no variables given");
	if (p->n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "nothing to optimise: no variables");
	if (p->n > ISD_OPTIM_MAXVAR)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "too many variables: %zu (at most %d)", p->n, ISD_OPTIM_MAXVAR);
	if (p->m > ISD_OPTIM_MAXCON)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "too many constraints: %zu (at most %d)", p->m, ISD_OPTIM_MAXCON);
	if (p->m > 0 && !p->g)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "%zu constraints but no function for them", p->m);
	for (size_t i = 0; i < p->n; ++i) {
		const struct isd_optim_var *v = &p->var[i];
		if (!isfinite(v->lo) || !isfinite(v->hi))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "bounds of %s must be finite (got [%g, %g])",
			                  var_name(p, i, nm, sizeof nm), v->lo, v->hi);
		if (!(v->lo < v->hi))
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "lower bound of %s (%g) must be below its upper bound (%g)",
			        var_name(p, i, nm, sizeof nm), v->lo, v->hi);
		if (!isfinite(v->hi - v->lo))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "range of %s is too wide",
			                  var_name(p, i, nm, sizeof nm));
		if (v->scale != ISD_OPTIM_SCALE_AUTO && v->scale != ISD_OPTIM_SCALE_LIN &&
		    v->scale != ISD_OPTIM_SCALE_LOG)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "bad scale for %s",
			                  var_name(p, i, nm, sizeof nm));
		if (v->scale == ISD_OPTIM_SCALE_LOG && v->lo <= 0)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "log scale for %s needs a positive lower bound (got %g)",
			                  var_name(p, i, nm, sizeof nm), v->lo);
		if (p->x0 && !(p->x0[i] >= v->lo && p->x0[i] <= v->hi))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "start of %s (%g) is outside its bounds [%g, %g]",
			                  var_name(p, i, nm, sizeof nm), p->x0[i], v->lo, v->hi);
	}
	*m = find_method(o->method);
	if (*m == M_COUNT)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "unknown method '%s' (known: auto, global, direct, crs, mlsl, isres, "
		        "cobyla, bobyqa, neldermead, sbplx, slsqp)",
		        o->method);
	if (o->maxeval < 1 || o->maxeval > INT_MAX)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "maxeval must be between 1 and %d (got %ld)", INT_MAX,
		                  o->maxeval);
	if (!(o->xtol >= 0 && o->xtol < 1))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "xtol must be at least 0 and below 1 (got %g)", o->xtol);
	if (!(o->ftol_rel >= 0 && o->ftol_rel < 1))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "ftol must be at least 0 and below 1 (got %g)", o->ftol_rel);
	if (!(o->maxtime >= 0 && isfinite(o->maxtime)))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "maxtime must be a finite time of at least 0 s (got %g)",
		                  o->maxtime);
	if (!(o->ctol >= 0 && isfinite(o->ctol)))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "constraint tolerance must be finite and at least 0 (got %g)",
		                  o->ctol);
	if (!(o->initial_step >= 0 && o->initial_step < 1))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "initial step must be at least 0 and below 1 (got %g)",
		                  o->initial_step);
	if (o->starts < -1 || o->starts > MAX_STARTS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "starts must be between 0 and %d (got %d)", MAX_STARTS,
		                  o->starts);
	return ISD_OK;
}

void isd_optim_options_init(struct isd_optim_options *o)
{
	*o = (struct isd_optim_options){
	        .method = NULL,
	        .maxeval = ISD_OPTIM_MAXEVAL,
	        .xtol = ISD_OPTIM_XTOL,
	        .ftol_rel = ISD_OPTIM_FTOL,
	        .maxtime = 0.0,
	        .starts = -1,
	        .ctol = ISD_OPTIM_CTOL,
	        .seed = ISD_OPTIM_SEED,
	        .progress = true,
	        .label = NULL,
	        .initial_step = 0.0,
	};
}

/* Time left for a run of the given share of maxtime; 0 means no limit, a
 * negative value that the time is up. */
static double time_for(const struct ctx *c, double share)
{
	if (c->maxtime <= 0)
		return 0.0;
	double left = c->maxtime - isd_progress_elapsed(&c->prog);
	if (left <= 0)
		return -1.0;
	double t = share * c->maxtime;
	return t < left ? t : left;
}

/* Local runs from u0 and from `starts` Halton points, the budget left
 * shared evenly among the runs still to go.  `polish`: u0 is the answer of
 * a global phase, to be confirmed or improved. */
static enum isd_status local_runs(struct ctx *c, const struct isd_optim_options *o, enum method lm,
                                  const double *u0, double step0, int starts, bool polish,
                                  struct isd_diag *dg)
{
	for (int k = 0; k <= starts && !c->halt; ++k) {
		double u[ISD_OPTIM_MAXVAR];
		if (k == 0)
			memcpy(u, u0, c->n * sizeof *u);
		else
			halton((unsigned long)k + 1, c->n, u);
		long left = c->maxeval - c->nevals;
		if (left < 1)
			break;
		double t = time_for(c, 1.0);
		if (t < 0)
			break;
		long budget = left / (starts + 1 - k);
		struct run rn = {lm,
		                 budget > 0 ? budget : left,
		                 k == 0 ? step0 : 0.0,
		                 true,
		                 t,
		                 k == 0 && polish,
		                 false};
		enum isd_status st = run_nlopt(c, o, &rn, u, dg);
		if (st)
			return st;
	}
	return ISD_OK;
}

/* better() with a screening run's view of feasibility: a total violation
 * up to SCREEN_CTOL counts as feasible (a screening run of COBYLA stops
 * before it meets the constraints to ctol). */
static bool better_loose(const struct point *a, const struct point *b)
{
	if (a->fin != b->fin)
		return a->fin;
	bool fa = a->viol <= SCREEN_CTOL, fb = b->viol <= SCREEN_CTOL;
	if (fa != fb)
		return fa;
	if (!fa && a->viol != b->viol)
		return a->viol < b->viol;
	return a->fin && a->f < b->f;
}

static struct end end_of(const struct point *pt)
{
	struct end e = {.f = pt->f, .viol = pt->viol, .fin = pt->fin};
	memcpy(e.u, pt->u, sizeof e.u);
	return e;
}

/* Whether two run ends lie in one basin as far as "auto" can tell: both
 * finite (or both not), both feasible to the screening tolerance (or both
 * not), and next to each other or with objectives within the agreement
 * tolerance. */
static bool agree(const struct ctx *c, const struct end *a, const struct end *b)
{
	if (a->fin != b->fin)
		return false;
	if (!a->fin)
		return true;
	if ((a->viol <= SCREEN_CTOL) != (b->viol <= SCREEN_CTOL))
		return false;
	double dist = 0.0;
	for (size_t i = 0; i < c->n; ++i)
		dist = fmax(dist, fabs(a->u[i] - b->u[i]));
	if (dist <= AGREE_DIST)
		return true;
	double tol = AGREE_REL * fmax(fabs(a->f), fabs(b->f)) +
	             AGREE_RANGE * (c->fmax_seen - c->fmin_seen);
	return fabs(a->f - b->f) <= tol;
}

/* "auto": local first.  Local runs (BOBYQA, or COBYLA with constraints)
 * from the start and from `starts` Halton points, at screening
 * tolerances.  Where their ends agree (one basin, or basins of one depth)
 * the best end is the answer once polished; where they disagree,
 * where no finite objective or no feasible point was found, the problem
 * has basins the starts may have missed, and a DIRECT-L phase samples the
 * box until it gains nothing (AUTO_PATIENCE_PER_VAR).  The best end, by
 * better_loose(), is then polished at the user's tolerances. */
static enum isd_status drive_auto(struct ctx *c, const struct isd_optim_options *o,
                                  const double *u0, int starts, struct isd_optim_result *r,
                                  struct isd_diag *dg)
{
	enum method lm = c->m > 0 ? M_COBYLA : M_BOBYQA;
	const char *aug = c->m > 0 ? " (augmented Lagrangian)" : "";
	enum isd_status st = ISD_OK;
	long share = c->maxeval / (starts + 2);
	struct point pick; /* the end to finish, by better_loose() */
	bool have_pick = false;
	for (int k = 0; k <= starts && !c->halt && !st; ++k) {
		double u[ISD_OPTIM_MAXVAR];
		if (k == 0)
			memcpy(u, u0, c->n * sizeof *u);
		else
			halton((unsigned long)k + 1, c->n, u);
		double t = time_for(c, 1.0);
		if (t < 0)
			break;
		struct run rn = {lm, share > 0 ? share : 1, 0.0, true, t, false, true};
		st = run_nlopt(c, o, &rn, u, dg);
		if (st || !c->have_end)
			continue;
		c->ends[c->nends++] = end_of(&c->end);
		if (!have_pick || better_loose(&c->end, &pick)) {
			pick = c->end;
			have_pick = true;
		}
	}
	bool disagree = false;
	if (have_pick) {
		struct end best = end_of(&pick);
		for (int k = 0; k < c->nends; ++k)
			disagree = disagree || !agree(c, &c->ends[k], &best);
	}
	bool global = !st && !c->halt &&
	              (disagree || !c->seen_finite || (have_pick && pick.viol > SCREEN_CTOL));
	long nglobal = 0;
	bool sampled = false;
	if (global) {
		long left = c->maxeval - c->nevals;
		long gb = (long)(GLOBAL_SHARE * (double)c->maxeval);
		double u[ISD_OPTIM_MAXVAR] = {0};
		memcpy(u, u0, c->n * sizeof *u);
		struct run g = {M_DIRECT, gb > left ? left : gb, 0.0, false, time_for(c, 1.0),
		                false,    true};
		long before = c->nevals;
		c->patience = AUTO_PATIENCE_PER_VAR * (long)c->n;
		c->last_gain = c->nevals;
		if (g.budget >= 1 && g.time >= 0)
			st = run_nlopt(c, o, &g, u, dg);
		c->patience = 0;
		nglobal = c->nevals - before;
		/* the global run's answer is coarse: polished from afar */
		if (!st && c->have_end && (!have_pick || better_loose(&c->end, &pick))) {
			pick = c->end;
			have_pick = sampled = true;
		}
	}
	if (!st && !c->halt && have_pick) {
		double u[ISD_OPTIM_MAXVAR];
		memcpy(u, pick.u, c->n * sizeof *u);
		struct run fr = {lm,   c->maxeval - c->nevals, sampled ? POLISH_STEP : FINISH_STEP,
		                 true, time_for(c, 1.0),       true,
		                 false};
		if (fr.time >= 0)
			st = run_nlopt(c, o, &fr, u, dg);
	}
	int len = snprintf(r->method, sizeof r->method, "auto: %s from %d start%s", methods[lm].title,
	                   starts + 1, starts ? "s" : "");
	if (global && len > 0 && (size_t)len < sizeof r->method)
		snprintf(r->method + len, sizeof r->method - (size_t)len,
		         ", then DIRECT-L%s (%ld evaluations%s) and %s", aug, nglobal,
		         c->impatient ? ", stopped without gain" : "", methods[lm].title);
	return st;
}

/* Set up the context: bounds, scales, tolerances, progress line. */
static void ctx_init(struct ctx *c, const struct isd_optim_problem *p,
                     const struct isd_optim_options *o, struct isd_optim_result *r)
{
	memset(c, 0, sizeof *c);
	c->p = p;
	c->n = p->n;
	c->m = p->m;
	c->sign = p->maximize ? -1.0 : 1.0;
	c->ctol = o->ctol;
	c->maxeval = o->maxeval;
	c->maxtime = o->maxtime;
	c->seed = o->seed;
	for (size_t j = 0; j < c->m; ++j)
		c->ctol_v[j] = o->ctol;
	for (size_t i = 0; i < c->n; ++i) {
		const struct isd_optim_var *v = &p->var[i];
		c->lo[i] = v->lo;
		c->hi[i] = v->hi;
		c->log[i] = v->scale == ISD_OPTIM_SCALE_LOG ||
		            (v->scale == ISD_OPTIM_SCALE_AUTO && v->lo > 0 &&
		             v->hi / v->lo >= ISD_OPTIM_LOG_RATIO);
		c->tlo[i] = c->log[i] ? log(v->lo) : v->lo;
		c->tw[i] = c->log[i] ? log(v->hi) - log(v->lo) : v->hi - v->lo;
		r->scale[i] = c->log[i] ? ISD_OPTIM_SCALE_LOG : ISD_OPTIM_SCALE_LIN;
	}
	isd_progress_init(&c->prog,
	                  o->label      ? o->label
	                  : p->maximize ? "maximize"
	                                : "minimize",
	                  "evaluations", o->maxeval, o->progress);
}

/* The runs of method `meth`; r->method says what ran. */
static enum isd_status drive(struct ctx *c, const struct isd_optim_options *o, enum method meth,
                             struct isd_optim_result *r, struct isd_diag *dg)
{
	const struct isd_optim_problem *p = c->p;
	const char *aug = c->m > 0 ? " (augmented Lagrangian)" : "";
	double u0[ISD_OPTIM_MAXVAR], u[ISD_OPTIM_MAXVAR];
	if (p->x0)
		to_unit(c, p->x0, u0);
	else
		for (size_t i = 0; i < c->n; ++i)
			u0[i] = 0.5;
	memcpy(u, u0, sizeof u);
	int starts = o->starts;
	enum isd_status st = ISD_OK;

	if (meth == M_AUTO) {
		st = drive_auto(c, o, u0, starts < 0 ? ISD_OPTIM_STARTS_AUTO : starts, r, dg);
	} else if (meth == M_GLOBAL) {
		/* global phase: deterministic DIRECT-L on a share of the
		 * budget, without ftol (it would end the search on the first
		 * plateau), then polishing from its answer */
		long gb = (long)(GLOBAL_SHARE * (double)o->maxeval);
		struct run g = {M_DIRECT, gb > 0 ? gb : 1, 0.0,  false, time_for(c, GLOBAL_SHARE),
		                false,    false};
		enum method lm = c->m > 0 ? M_COBYLA : M_BOBYQA;
		if (starts < 0)
			starts = ISD_OPTIM_STARTS_AUTO;
		st = run_nlopt(c, o, &g, u, dg);
		long nglobal = c->nevals;
		if (!st && !c->halt)
			st = local_runs(c, o, lm, c->have_ans ? c->ans.u : u0, POLISH_STEP, starts,
			                c->have_ans, dg);
		snprintf(r->method, sizeof r->method,
		         "global: DIRECT-L%s (%ld evaluations), then %s from %d start%s", aug,
		         nglobal, methods[lm].title, starts + 1, starts ? "s" : "");
	} else if (methods[meth].global) {
		struct run g = {meth, o->maxeval, 0.0, true, time_for(c, 1.0), false, false};
		st = run_nlopt(c, o, &g, u, dg);
		snprintf(r->method, sizeof r->method, "%s%s%s", methods[meth].title,
		         methods[meth].takes_constraints ? "" : aug,
		         meth == M_MLSL ? " with BOBYQA" : "");
	} else {
		if (starts < 0)
			starts = 0;
		st = local_runs(c, o, meth, u0, o->initial_step, starts, false, dg);
		snprintf(r->method, sizeof r->method, "%s%s", methods[meth].title,
		         methods[meth].takes_constraints ? "" : aug);
		if (starts > 0) {
			size_t len = strlen(r->method);
			snprintf(r->method + len, sizeof r->method - len, " from %d starts",
			         starts + 1);
		}
	}
	return st;
}

/* Fill the record from the answer (or, if no run ended, the best point
 * seen) and say what happened in words. */
static void report(struct ctx *c, struct isd_optim_result *r)
{
	const struct point *pt = c->have_ans ? &c->ans : c->have_best ? &c->best : NULL;
	/* Ctrl-C: the best point so far, whichever run saw it */
	if (c->interrupted && c->have_best)
		pt = &c->best;
	/* never report a non-finite or infeasible answer when a finite or
	 * feasible point was seen (NLopt may end a run on such a point) */
	if (pt && c->have_best &&
	    (c->best.fin > pt->fin || (c->best.fin == pt->fin && c->best.feas > pt->feas)))
		pt = &c->best;
	r->n = c->n;
	r->m = c->m;
	r->nevals = c->nevals;
	r->interrupted = c->interrupted;
	if (pt) {
		to_user(c, pt->u, r->x);
		memcpy(r->g, pt->g, c->m * sizeof *r->g);
		r->f = pt->fraw;
		r->finite = pt->fin;
		r->feasible = pt->feas;
		for (size_t i = 0; i < c->n; ++i)
			r->bound[i] = pt->u[i] <= ISD_OPTIM_BOUND_TOL         ? -1
			              : pt->u[i] >= 1.0 - ISD_OPTIM_BOUND_TOL ? 1
			                                                      : 0;
	}
	r->maxeval_hit = c->nevals >= c->maxeval;
	r->nlopt_code = (int)c->ans_code;
	if (c->err)
		snprintf(r->result, sizeof r->result,
		         "stopped: the objective or a constraint failed");
	else if (c->interrupted)
		snprintf(r->result, sizeof r->result, "interrupted");
	else if (!pt)
		snprintf(r->result, sizeof r->result, "no point evaluated");
	else if (c->ans_code == NLOPT_FAILURE && c->ans_gave_up)
		snprintf(r->result, sizeof r->result,
		         "stopped: SLSQP's quadratic subproblem did not settle");
	else
		snprintf(r->result, sizeof r->result, "%s", result_words(c->ans_code));
	int len = snprintf(r->message, sizeof r->message, "%s: %s after %ld evaluations", r->method,
	                   r->result, c->nevals);
	if (pt && len > 0 && (size_t)len < sizeof r->message) {
		if (!pt->fin)
			snprintf(r->message + len, sizeof r->message - (size_t)len,
			         "; the objective was not finite at any point tried");
		else if (!pt->feas)
			snprintf(r->message + len, sizeof r->message - (size_t)len,
			         "; no feasible point found (total violation %g)", pt->viol);
	}
}

enum isd_status isd_optim_solve(const struct isd_optim_problem *p,
                                const struct isd_optim_options *o, struct isd_optim_result *r,
                                struct isd_diag *dg)
{
	struct isd_optim_options defaults;
	if (!o) {
		isd_optim_options_init(&defaults);
		o = &defaults;
	}
	memset(r, 0, sizeof *r);
	r->f = NAN;
	enum method meth = M_AUTO;
	enum isd_status st = check(p, o, &meth, dg);
	if (st)
		return st;
	struct ctx *c = malloc(sizeof *c);
	if (!c)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for the optimiser");
	ctx_init(c, p, o, r);
	if (isd_interrupt_pending()) {
		c->interrupted = c->halt = true;
		snprintf(r->method, sizeof r->method, "%s", methods[meth].title);
	} else {
		st = drive(c, o, meth, r, dg);
	}
	isd_progress_done(&c->prog);
	report(c, r);

	if (c->err)
		st = isd_errorf(dg, ISD_LOC_NONE, c->err,
		                "the objective or a constraint failed at evaluation %ld",
		                c->nevals + 1);
	else if (c->interrupted)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT,
		                "interrupted after %ld evaluations", c->nevals);
	else if (!st && c->have_best && !r->finite)
		st = isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		        "the objective was not finite (inf or NaN) at any of the %ld points "
		        "tried",
		        c->nevals);
	free(c);
	return st;
}
