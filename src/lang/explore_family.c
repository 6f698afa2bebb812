/* SPDX-License-Identifier: GPL-3.0-or-later
 * Families of layouts: see explore_family.h. */
#include "explore_family.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "explore.h"
#include "isd/interrupt.h"
#include "isd/network.h"
#include "isd/optim.h"
#include "isd/poly.h"
#include "isd/synthesis.h"
#include "family_rewrite.h"

/* Random draws each way: two, so that a family contained in the other
 * (a draw of the smaller one always fits the larger) is told apart unless
 * both draws of the larger one fall inside the smaller. */
#define FAMILY_DRAWS 2
/* A fit is worth verifying when the sum of squared log differences of
 * its coefficients ends at most this (1e-6 relative) after the
 * Levenberg-Marquardt polish, which takes a match to rounding level.  It
 * only gates the check: the verdict is synthesize's grid check, and a fit
 * above it is no verdict at all (with five elements the fits of different
 * families end as close to zero as those of one). */
#define FAMILY_FIT_TOL 1e-12
/* A coefficient is identically zero when at most this fraction of the
 * largest at random values (the series-parallel coefficients are sums of
 * positive products: a zero is exactly zero, a nonzero far above this). */
#define FAMILY_ZERO_REL 1e-12
/* Draws more each way that a pair still unsettled after the second
 * decision is decided at, exactly (an exclusion settles it). */
#define FAMILY_EXTRA_DRAWS 64
/* A draw whose poles and zeros come within this fraction of their size
 * of each other is drawn again (well_separated()), up to FAMILY_REDRAWS
 * attempts. */
#define FAMILY_DRAW_SEP    1e-3
#define FAMILY_REDRAWS     8
/* Further starts of the polish when the first fit fails. */
#define FAMILY_STARTS 24
/* Evaluations of one fit. */
#define FAMILY_MAXEVAL 4000
/* The fitted values may leave explore's ranges by this factor each way: a
 * family is about all positive values, the ranges only place the draws. */
#define FAMILY_WIDEN 1e6

struct shape {
	int dn, dd;
	uint64_t zn, zd; /* bit i: coefficient of s^i identically zero */
};

/* The normalised admittance of a layout at values x: ISD_OK, or the
 * status of building it. */
static enum isd_status normalised(const struct isd_layout *l, const double *x, struct isd_rat *q,
                                  struct isd_diag *dg)
{
	struct isd_net *net = NULL;
	enum isd_status st = isd_layout_build(l, x, &net, dg);
	if (st != ISD_OK)
		return st;
	*q = *isd_net_admittance(net);
	isd_net_unref(net);
	double lead = q->den.c[q->den.deg];
	for (int i = 0; i <= q->num.deg; ++i)
		q->num.c[i] /= lead;
	for (int i = 0; i <= q->den.deg; ++i)
		q->den.c[i] /= lead;
	return ISD_OK;
}

static uint64_t zeros(const struct isd_poly *p)
{
	double big = 0;
	for (int i = 0; i <= p->deg; ++i)
		big = fmax(big, fabs(p->c[i]));
	uint64_t z = 0;
	for (int i = 0; i <= p->deg; ++i)
		if (fabs(p->c[i]) <= FAMILY_ZERO_REL * big)
			z |= (uint64_t)1 << i;
	return z;
}

static struct shape shape_of(const struct isd_rat *q)
{
	return (struct shape){q->num.deg, q->den.deg, zeros(&q->num), zeros(&q->den)};
}

static bool same_shape(const struct shape *a, const struct shape *b)
{
	return a->dn == b->dn && a->dd == b->dd && a->zn == b->zn && a->zd == b->zd;
}

/* splitmix64: a fixed sequence, so that the families are the same on
 * every run. */
static uint64_t next_random(uint64_t *s)
{
	uint64_t z = (*s += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

/* Values of layout l at draw `draw` (attempt `attempt`, below):
 * log-uniform within a decade of the middle of explore's ranges, seeded by
 * the layout's form.  Within a decade: the values of another layout that
 * give the same admittance go as ratios of these (a spring of
 * k1 k2^2 / (k1 + k2)^2, say), and stay well inside the fit's ranges. */
static void draw_values(const struct isd_layout *l, unsigned draw, unsigned attempt, double *x)
{
	uint64_t s = 1469598103934665603u + draw + ((uint64_t)attempt << 32);
	for (const char *p = l->str; *p; ++p)
		s = (s ^ (unsigned char)*p) * 1099511628211u;
	for (size_t i = 0; i < isd_layout_nparams(l); ++i) {
		double lo, hi;
		isd_explore_bounds(isd_layout_param_kind(l, i), &lo, &hi);
		double u = (double)(next_random(&s) >> 11) * 0x1p-53;
		x[i] = sqrt(lo * hi) * pow(10.0, 2 * u - 1);
	}
}

/* Whether the nonzero poles and zeros of q are apart from each other by
 * more than FAMILY_DRAW_SEP of their size.  A draw where two nearly meet
 * (a pole almost cancelled by a zero, a nearly double pole) lies next to
 * admittances of lower degree, the edge of the family: there residues and
 * values are within rounding of zero, the exact decision is left
 * undecided and the fits end on the edge, so the draw tells nothing. */
static bool well_separated(const struct isd_rat *q)
{
	double re[2 * ISD_POLY_MAXDEG + 2], im[2 * ISD_POLY_MAXDEG + 2];
	int n = 0;
	const struct isd_poly *p[2] = {&q->num, &q->den};
	for (int k = 0; k < 2; ++k) {
		struct isd_poly r = {0}; /* without its roots at s = 0, which are exact */
		int z = 0;
		while (z < p[k]->deg && p[k]->c[z] == 0.0)
			++z;
		r.deg = p[k]->deg - z;
		for (int i = 0; i <= r.deg; ++i)
			r.c[i] = p[k]->c[i + z];
		if (r.deg < 1)
			continue;
		struct isd_diag dg = {0};
		if (isd_poly_roots(&r, re + n, im + n, &dg) != ISD_OK) {
			isd_diag_clear(&dg);
			return false;
		}
		n += r.deg;
	}
	for (int i = 0; i < n; ++i)
		for (int j = i + 1; j < n; ++j) {
			double a = hypot(re[i], im[i]), b = hypot(re[j], im[j]);
			if (hypot(re[i] - re[j], im[i] - im[j]) <=
			    FAMILY_DRAW_SEP * (a > b ? a : b))
				return false;
		}
	return true;
}

struct fit {
	const struct isd_layout *l;
	const struct isd_rat *target;
	struct isd_diag dg;
};

/* Sum of squared log differences between the layout's coefficients at x
 * and the target's (of one shape: both nonzero at the same places); a
 * large value where the shape differs (a cancellation at these values). */
static enum isd_status misfit(const double *x, double *val, void *ud)
{
	struct fit *f = ud;
	struct isd_rat q;
	if (normalised(f->l, x, &q, &f->dg) != ISD_OK || q.num.deg != f->target->num.deg ||
	    q.den.deg != f->target->den.deg) {
		*val = 1e6;
		return ISD_OK;
	}
	double sum = 0;
	const struct isd_poly *have[2] = {&q.num, &q.den}, *want[2] = {&f->target->num, &f->target->den};
	for (int k = 0; k < 2; ++k)
		for (int i = 0; i <= want[k]->deg; ++i) {
			double a = have[k]->c[i], b = want[k]->c[i];
			if (b == 0 || (a == 0 && fabs(b) <= FAMILY_ZERO_REL))
				continue;
			double d = a > 0 && b > 0 ? log(a / b) : 30;
			sum += d * d;
		}
	*val = sum;
	return ISD_OK;
}

/* The residuals of the fit at log-values u (r[0..*m)): the log ratios
 * of the layout's nonzero coefficients to the target's.  False where the
 * shape differs (a cancellation at these values) or a coefficient is not
 * positive. */
static bool residuals(struct fit *f, const double *u, size_t n, double *r, size_t *m)
{
	double x[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < n; ++i)
		x[i] = exp(u[i]);
	struct isd_rat q;
	if (normalised(f->l, x, &q, &f->dg) != ISD_OK || q.num.deg != f->target->num.deg ||
	    q.den.deg != f->target->den.deg)
		return false;
	const struct isd_poly *have[2] = {&q.num, &q.den}, *want[2] = {&f->target->num, &f->target->den};
	*m = 0;
	for (int k = 0; k < 2; ++k)
		for (int i = 0; i <= want[k]->deg; ++i) {
			double a = have[k]->c[i], b = want[k]->c[i];
			if (b == 0 || (k == 1 && i == want[k]->deg)) /* zero, or the monic 1 */
				continue;
			if (!(a > 0 && b > 0))
				return false;
			r[(*m)++] = log(a / b);
		}
	return true;
}

static double sumsq(const double *r, size_t m)
{
	double s = 0;
	for (size_t i = 0; i < m; ++i)
		s += r[i] * r[i];
	return s;
}

/* Solve the n x n system A d = b (A symmetric positive definite after the
 * damping) by Gaussian elimination with partial pivoting; false if
 * singular. */
static bool solve_small(double A[ISD_LAYOUT_MAXELEM][ISD_LAYOUT_MAXELEM], double *b, size_t n)
{
	for (size_t k = 0; k < n; ++k) {
		size_t p = k;
		for (size_t i = k + 1; i < n; ++i)
			if (fabs(A[i][k]) > fabs(A[p][k]))
				p = i;
		if (!(fabs(A[p][k]) > 0))
			return false;
		for (size_t j = 0; j < n; ++j) {
			double t = A[k][j];
			A[k][j] = A[p][j];
			A[p][j] = t;
		}
		double t = b[k];
		b[k] = b[p];
		b[p] = t;
		for (size_t i = k + 1; i < n; ++i) {
			double f = A[i][k] / A[k][k];
			for (size_t j = k; j < n; ++j)
				A[i][j] -= f * A[k][j];
			b[i] -= f * b[k];
		}
	}
	for (size_t k = n; k-- > 0;) {
		for (size_t j = k + 1; j < n; ++j)
			b[k] -= A[k][j] * b[j];
		b[k] /= A[k][k];
	}
	return true;
}

/* Levenberg-Marquardt on the log-values from x (SI, updated): a zero
 * residual, which a match has, is reached at a quadratic rate even where
 * the values are redundant (more values than coefficients: the damping
 * picks one of the equal fits), where a derivative-free search crawls
 * along the valley.  The final sum of squares. */
static double polish(struct fit *f, size_t n, double *x)
{
	enum { MAXR = 2 * (ISD_POLY_MAXDEG + 1), ITERS = 300 };
	double u[ISD_LAYOUT_MAXELEM], r[MAXR], rt[MAXR], J[MAXR][ISD_LAYOUT_MAXELEM];
	size_t m = 0, mt = 0;
	for (size_t i = 0; i < n; ++i)
		u[i] = log(x[i]);
	if (!residuals(f, u, n, r, &m))
		return INFINITY;
	double s = sumsq(r, m), lambda = 1e-3;
	for (int it = 0; it < ITERS && s > 1e-28; ++it) {
		for (size_t j = 0; j < n; ++j) { /* central differences in log-values */
			double h = 1e-5, keep = u[j], rm[MAXR];
			u[j] = keep + h;
			bool okj = residuals(f, u, n, rt, &mt) && mt == m;
			u[j] = keep - h;
			okj = okj && residuals(f, u, n, rm, &mt) && mt == m;
			u[j] = keep;
			if (!okj)
				return s;
			for (size_t i = 0; i < m; ++i)
				J[i][j] = (rt[i] - rm[i]) / (2 * h);
		}
		double A[ISD_LAYOUT_MAXELEM][ISD_LAYOUT_MAXELEM], g[ISD_LAYOUT_MAXELEM];
		bool better = false;
		for (int tries = 0; tries < 20 && !better; ++tries) {
			for (size_t a = 0; a < n; ++a) {
				g[a] = 0;
				for (size_t i = 0; i < m; ++i)
					g[a] -= J[i][a] * r[i];
				for (size_t b = 0; b < n; ++b) {
					A[a][b] = 0;
					for (size_t i = 0; i < m; ++i)
						A[a][b] += J[i][a] * J[i][b];
				}
				A[a][a] += lambda * (1 + A[a][a]);
			}
			double ut[ISD_LAYOUT_MAXELEM];
			if (solve_small(A, g, n)) {
				for (size_t a = 0; a < n; ++a)
					ut[a] = u[a] + g[a];
				double st;
				if (residuals(f, ut, n, rt, &mt) && mt == m && (st = sumsq(rt, m)) < s) {
					memcpy(u, ut, n * sizeof *u);
					memcpy(r, rt, m * sizeof *r);
					s = st;
					better = true;
					lambda = fmax(lambda / 10, 1e-12);
					continue;
				}
			}
			lambda *= 10;
		}
		if (!better)
			break;
	}
	for (size_t i = 0; i < n; ++i)
		x[i] = exp(u[i]);
	return s;
}

/* Whether the network of layout a at values x has admittance Q within
 * synthesize's tolerance on its dense grid (isd_synth_rel_error): the
 * check that makes a fitted or pinned realisation a verified one. */
static enum isd_status verified(const struct isd_layout *a, const double *x, const struct isd_rat *Q,
                                bool *yes, struct isd_diag *dg)
{
	struct isd_net *net = NULL;
	enum isd_status st = isd_layout_build(a, x, &net, dg);
	if (st != ISD_OK)
		return st;
	double err = isd_synth_rel_error(net, Q);
	isd_net_unref(net);
	*yes = err <= ISD_SYNTH_RTOL;
	return ISD_OK;
}

/* The fit of a's values to the target (minimize's "auto", then the
 * polish): *yes when it ends at a realisation that passes verified().
 * A fit that does not is no verdict: where the residues of different
 * families overlap, a failed fit proves nothing. */
static enum isd_status fitted(const struct isd_layout *a, const struct isd_rat *target, bool *yes,
                              struct isd_diag *dg)
{
	*yes = false;
	struct isd_optim_var var[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < isd_layout_nparams(a); ++i) {
		double lo, hi;
		isd_explore_bounds(isd_layout_param_kind(a, i), &lo, &hi);
		var[i] = (struct isd_optim_var){"x", lo / FAMILY_WIDEN, hi * FAMILY_WIDEN,
		                                ISD_OPTIM_SCALE_LOG};
	}
	struct fit f = {a, target, {0}};
	struct isd_optim_problem p = {isd_layout_nparams(a), var, NULL, misfit, 0, NULL, &f, false};
	struct isd_optim_options o;
	isd_optim_options_init(&o);
	o.method = "auto";
	o.maxeval = FAMILY_MAXEVAL;
	o.xtol = 1e-12; /* a match is an exact zero: converge onto it */
	o.ftol_rel = 0;
	o.progress = false;
	struct isd_optim_result r;
	enum isd_status st = isd_optim_solve(&p, &o, &r, dg);
	if (st != ISD_OK)
		return st;
	if (r.finite && polish(&f, isd_layout_nparams(a), r.x) <= FAMILY_FIT_TOL &&
	    ((st = verified(a, r.x, target, yes, dg)) != ISD_OK || *yes))
		return st;
	/* Where the values are redundant the realisations lie along a valley
	 * that may reach far out (one value large against another): polish
	 * from further fixed starts over the widened ranges. */
	uint64_t seed = 0x5eed;
	for (unsigned k = 0; k < FAMILY_STARTS && st == ISD_OK && !*yes; ++k) {
		double x[ISD_LAYOUT_MAXELEM];
		for (size_t i = 0; i < isd_layout_nparams(a); ++i) {
			double u = (double)(next_random(&seed) >> 11) * 0x1p-53;
			double lo = log(var[i].lo * FAMILY_WIDEN / 1e3), hi = log(var[i].hi / FAMILY_WIDEN * 1e3);
			x[i] = exp(lo + u * (hi - lo));
		}
		if (polish(&f, isd_layout_nparams(a), x) <= FAMILY_FIT_TOL)
			st = verified(a, x, target, yes, dg);
	}
	return st;
}

/* The exact decision (isd_synth_decide) of "layout a realises the
 * admittance of b at b's draw d", *v; the target in *target.  A pinned
 * realisation counts only once verified, as synthesize verifies it. */
static enum isd_status draw_target(const struct isd_layout *b, unsigned d, struct isd_rat *target,
                                   struct isd_diag *dg)
{
	double xb[ISD_LAYOUT_MAXELEM];
	enum isd_status st = ISD_OK;
	for (unsigned attempt = 0; attempt < FAMILY_REDRAWS && st == ISD_OK; ++attempt) {
		draw_values(b, d, attempt, xb);
		if ((st = normalised(b, xb, target, dg)) == ISD_OK && well_separated(target))
			break; /* else the next attempt; the last is taken as it is */
	}
	return st;
}

static enum isd_status decide(const struct isd_layout *a, const struct isd_layout *b, unsigned d,
                              struct isd_rat *target, enum isd_synth_verdict *v, struct isd_diag *dg)
{
	double xa[ISD_LAYOUT_MAXELEM];
	enum isd_status st = draw_target(b, d, target, dg);
	if (st == ISD_OK)
		st = isd_synth_decide(a, target, v, xa, NULL, dg);
	bool yes = false;
	if (st == ISD_OK && *v == ISD_SYNTH_REALISED && (st = verified(a, xa, target, &yes, dg)) == ISD_OK &&
	    !yes)
		*v = ISD_SYNTH_UNDECIDED;
	return st;
}

enum isd_status isd_layout_realises_draw(const struct isd_layout *a, const struct isd_layout *b,
                                         unsigned draw, bool *yes, struct isd_diag *dg)
{
	struct isd_rat target;
	enum isd_synth_verdict v;
	*yes = false;
	enum isd_status st = decide(a, b, draw, &target, &v, dg);
	if (st != ISD_OK || v == ISD_SYNTH_EXCLUDED)
		return st;
	if (v == ISD_SYNTH_REALISED) {
		*yes = true;
		return ISD_OK;
	}
	return fitted(a, &target, yes, dg);
}

enum isd_status isd_layout_excluded_from_draw(const struct isd_layout *a, const struct isd_layout *b,
                                              unsigned draw, long boxes, bool *yes,
                                              struct isd_diag *dg)
{
	double xa[ISD_LAYOUT_MAXELEM];
	struct isd_rat target;
	enum isd_synth_verdict v = ISD_SYNTH_UNDECIDED;
	enum isd_status st = draw_target(b, draw, &target, dg);
	if (st == ISD_OK)
		st = isd_synth_decide_boxes(a, &target, boxes, &v, xa, NULL, dg);
	*yes = st == ISD_OK && v == ISD_SYNTH_EXCLUDED;
	return st;
}

enum pair { PAIR_SAME, PAIR_APART, PAIR_UNSETTLED };

/* Layouts a and b (of one shape) compared at FAMILY_DRAWS draws each way:
 * apart when the exact decision excludes one draw (a witness), one family
 * when every draw is realised (pinned or fitted, verified), else
 * unsettled.  The exact decisions come first: an exclusion makes the fits
 * needless. */
static enum isd_status compare(const struct isd_layout *a, const struct isd_layout *b, enum pair *out,
                               struct isd_diag *dg)
{
	enum { N = 2 * FAMILY_DRAWS };
	struct isd_rat target[N];
	enum isd_synth_verdict v[N];
	const struct isd_layout *who[N], *whose[N];
	enum isd_status st = ISD_OK;
	for (unsigned k = 0; k < N && st == ISD_OK; ++k) {
		who[k] = k < FAMILY_DRAWS ? a : b;
		whose[k] = k < FAMILY_DRAWS ? b : a;
		st = decide(who[k], whose[k], k % FAMILY_DRAWS, &target[k], &v[k], dg);
		if (st == ISD_OK && v[k] == ISD_SYNTH_EXCLUDED) {
			*out = PAIR_APART;
			return ISD_OK;
		}
	}
	*out = PAIR_SAME;
	for (unsigned k = 0; k < N && st == ISD_OK; ++k) {
		if (v[k] == ISD_SYNTH_REALISED)
			continue;
		bool yes = false;
		st = fitted(who[k], &target[k], &yes, dg);
		if (st == ISD_OK && !yes) {
			*out = PAIR_UNSETTLED;
			break;
		}
	}
	/* Left unsettled: the draws the exact decision left open are decided
	 * again with ten times the boxes, one exclusion putting the pair apart
	 * (only here, where nothing else would settle it, as it costs). */
	for (unsigned k = 0; k < N && st == ISD_OK && *out == PAIR_UNSETTLED; ++k) {
		if (v[k] != ISD_SYNTH_UNDECIDED)
			continue;
		double x[ISD_LAYOUT_MAXELEM];
		enum isd_synth_verdict again;
		st = isd_synth_decide_boxes(who[k], &target[k], ISD_SYNTH_RETRY_BOXES, &again, x, NULL,
		                            dg);
		if (st == ISD_OK && again == ISD_SYNTH_EXCLUDED)
			*out = PAIR_APART;
	}
	/* Still open: further draws each way, decided exactly, one exclusion
	 * putting the pair apart (the boxes close on some admittances of a
	 * family and not on others, far from where the families meet). */
	for (unsigned d = FAMILY_DRAWS; d < FAMILY_DRAWS + FAMILY_EXTRA_DRAWS && st == ISD_OK &&
	                                *out == PAIR_UNSETTLED && !isd_interrupt_pending();
	     ++d)
		for (unsigned side = 0; side < 2 && st == ISD_OK && *out == PAIR_UNSETTLED; ++side) {
			bool excluded = false; /* only an exclusion counts here: no realisation to verify */
			st = isd_layout_excluded_from_draw(side ? b : a, side ? a : b, d, ISD_SYNTH_BOXES,
			                                   &excluded, dg);
			if (st == ISD_OK && excluded)
				*out = PAIR_APART;
		}
	return st;
}

/* Layouts of different shapes are never compared (they are different
 * families), so each shape's layouts are grouped on their own, and the
 * groups can run on different threads with one result.  A group takes
 * its layouts by element count, one count (level) at a time over all
 * groups, so that the families of every smaller layout are known when a
 * layout is rewritten (family_rewrite.h). */
struct group {
	size_t m;        /* layouts of this shape */
	size_t *idx;     /* their indices, by element count, then increasing */
	size_t *family;  /* family[k]: of idx[k], numbered within the group */
	/* of each family: false when a class of rewrites reached it and
	 * another family, and (in isd_family_work_result) when a pair is left
	 * open with a family it is not known apart from */
	bool *settled;
	size_t *first;   /* each family's first member (k) */
	/* Layouts that rewrites connect are one family exactly: classes by
	 * union-find (uf[k], the root the least position), each with its
	 * family (cls_family[root], SIZE_MAX before it has one). */
	size_t *uf, *cls_family;
	size_t *frozen; /* family[k] as at the start of the level, for other groups to read */
	/* apart[f * m + g]: the first members of families f and g were told
	 * apart by a witness, so a layout of one is apart from the other. */
	bool *apart;
	/* open[f * m + g]: a layout of family f was left unsettled against the
	 * first member of family g */
	bool *open;
	size_t nfam, done; /* families so far; layouts taken so far */
	size_t *number;    /* each family's number over all layouts */
};

struct isd_family_work {
	const struct isd_layout *const *layouts;
	size_t n;
	int *degree;
	size_t *group_of; /* layout i's group */
	size_t *pos_of;   /* layout i's position in its group */
	size_t ngroups;
	struct group *groups; /* largest first, so that threads end together */
	size_t level;         /* the element count the groups take now */
	size_t *slot, nslot;  /* the layouts by string: index + 1, 0 for none */
};

void isd_family_work_free(struct isd_family_work *w)
{
	if (!w)
		return;
	for (size_t g = 0; g < w->ngroups; ++g) {
		free(w->groups[g].idx);
		free(w->groups[g].family);
		free(w->groups[g].settled);
		free(w->groups[g].first);
		free(w->groups[g].uf);
		free(w->groups[g].cls_family);
		free(w->groups[g].frozen);
		free(w->groups[g].apart);
		free(w->groups[g].open);
		free(w->groups[g].number);
	}
	free(w->groups);
	free(w->degree);
	free(w->group_of);
	free(w->pos_of);
	free(w->slot);
	free(w);
}

static size_t hash_string(const char *s)
{
	uint64_t h = 1469598103934665603u;
	for (; *s; ++s)
		h = (h ^ (unsigned char)*s) * 1099511628211u;
	return (size_t)h;
}

/* The index of the (first) layout with string s, or n. */
static size_t lookup(const struct isd_family_work *w, const char *s)
{
	for (size_t h = hash_string(s);; ++h) {
		const size_t j = w->slot[h & (w->nslot - 1)];
		if (!j)
			return w->n;
		if (strcmp(w->layouts[j - 1]->str, s) == 0)
			return j - 1;
	}
}

static int by_size(const void *a, const void *b)
{
	const struct group *x = a, *y = b;
	if (x->m != y->m)
		return x->m > y->m ? -1 : 1;
	return x->idx[0] < y->idx[0] ? -1 : x->idx[0] > y->idx[0]; /* a fixed order */
}

/* A group's layouts by element count, then by index (qsort_r is not C17,
 * and the counts are small: insertion). */
static void by_elements(const struct isd_layout *const *layouts, size_t *idx, size_t m)
{
	for (size_t k = 1; k < m; ++k) {
		const size_t x = idx[k], e = layouts[x]->nparams;
		size_t j = k;
		for (; j > 0 && (layouts[idx[j - 1]]->nparams > e ||
		                 (layouts[idx[j - 1]]->nparams == e && idx[j - 1] > x)); --j)
			idx[j] = idx[j - 1];
		idx[j] = x;
	}
}

enum isd_status isd_family_work_new(const struct isd_layout *const *layouts, size_t n,
                                    struct isd_family_work **out, struct isd_diag *dg)
{
	*out = NULL;
	const size_t n1 = n ? n : 1;
	struct isd_family_work *w = calloc(1, sizeof *w);
	struct shape *shape = malloc(n1 * sizeof *shape);
	size_t *first = NULL, *count = NULL; /* each group's first layout, its size */
	enum isd_status st = ISD_OK;
	size_t nslot = 2;
	while (nslot < 2 * n)
		nslot *= 2;
	if (!w || !shape ||
	    !(w->degree = malloc(n1 * sizeof *w->degree)) ||
	    !(w->group_of = malloc(n1 * sizeof *w->group_of)) ||
	    !(w->pos_of = malloc(n1 * sizeof *w->pos_of)) ||
	    !(w->slot = calloc(nslot, sizeof *w->slot)) || !(first = malloc(n1 * sizeof *first)) ||
	    !(count = calloc(n1, sizeof *count))) {
		st = isd_error_nomem(dg, ISD_LOC_NONE);
		goto done;
	}
	w->layouts = layouts;
	w->n = n;
	w->nslot = nslot;
	for (size_t i = 0; i < n; ++i)
		if (lookup(w, layouts[i]->str) == n) { /* a repeated layout: its first */
			size_t h = hash_string(layouts[i]->str);
			while (w->slot[h & (nslot - 1)])
				++h;
			w->slot[h & (nslot - 1)] = i + 1;
		}
	/* shapes, and the groups in order of their first layout */
	size_t ng = 0;
	for (size_t i = 0; i < n; ++i) {
		double x[ISD_LAYOUT_MAXELEM];
		struct isd_rat q;
		draw_values(layouts[i], 0, 0, x);
		if ((st = normalised(layouts[i], x, &q, dg)) != ISD_OK)
			goto done;
		shape[i] = shape_of(&q);
		w->degree[i] = q.num.deg > q.den.deg ? q.num.deg : q.den.deg;
		size_t g = 0;
		while (g < ng && !same_shape(&shape[i], &shape[first[g]]))
			++g;
		if (g == ng)
			first[ng++] = i;
		w->group_of[i] = g;
		++count[g];
	}
	if (!(w->groups = calloc(ng ? ng : 1, sizeof *w->groups))) {
		st = isd_error_nomem(dg, ISD_LOC_NONE);
		goto done;
	}
	w->ngroups = ng;
	for (size_t g = 0; g < ng; ++g) {
		struct group *gr = &w->groups[g];
		const size_t m = count[g];
		if (!(gr->idx = malloc(m * sizeof *gr->idx)) ||
		    !(gr->family = malloc(m * sizeof *gr->family)) ||
		    !(gr->settled = malloc(m * sizeof *gr->settled)) ||
		    !(gr->first = malloc(m * sizeof *gr->first)) ||
		    !(gr->uf = malloc(m * sizeof *gr->uf)) ||
		    !(gr->cls_family = malloc(m * sizeof *gr->cls_family)) ||
		    !(gr->frozen = malloc(m * sizeof *gr->frozen)) ||
		    !(gr->apart = calloc(m * m, sizeof *gr->apart)) ||
		    !(gr->open = calloc(m * m, sizeof *gr->open)) ||
		    !(gr->number = malloc(m * sizeof *gr->number))) {
			st = isd_error_nomem(dg, ISD_LOC_NONE);
			goto done;
		}
	}
	for (size_t i = 0; i < n; ++i) {
		struct group *gr = &w->groups[w->group_of[i]];
		gr->idx[gr->m++] = i;
	}
	qsort(w->groups, ng, sizeof *w->groups, by_size);
	for (size_t g = 0; g < ng; ++g) {
		struct group *gr = &w->groups[g];
		by_elements(layouts, gr->idx, gr->m);
		for (size_t k = 0; k < gr->m; ++k) {
			w->group_of[gr->idx[k]] = g;
			w->pos_of[gr->idx[k]] = k;
			gr->uf[k] = k;
			gr->cls_family[k] = SIZE_MAX;
		}
	}
done:
	free(shape);
	free(first);
	free(count);
	if (st != ISD_OK)
		isd_family_work_free(w);
	else
		*out = w;
	return st;
}

size_t isd_family_work_groups(const struct isd_family_work *w) { return w->ngroups; }

size_t isd_family_work_levels(const struct isd_family_work *w)
{
	size_t most = 0;
	for (size_t i = 0; i < w->n; ++i)
		most = w->layouts[i]->nparams > most ? w->layouts[i]->nparams : most;
	return most;
}

void isd_family_work_level(struct isd_family_work *w, size_t level)
{
	w->level = level;
	for (size_t g = 0; g < w->ngroups; ++g) {
		struct group *gr = &w->groups[g];
		memcpy(gr->frozen, gr->family, gr->done * sizeof *gr->frozen);
	}
}

/* The rewrites of layout idx[k] of group g (family_rewrite.h). */
struct rewrite {
	struct isd_family_work *w;
	size_t g, k;
};

/* The members of a part's family: the layouts of fewer elements than the
 * level, as they were at its start (no thread writes those copies now). */
static size_t family_members(const char *part, const char **out, size_t max, void *ud)
{
	const struct rewrite *r = ud;
	const struct isd_family_work *w = r->w;
	const size_t j = lookup(w, part);
	if (j == w->n || w->layouts[j]->nparams >= w->level)
		return 0;
	const struct group *gr = &w->groups[w->group_of[j]];
	const size_t f = gr->frozen[w->pos_of[j]];
	size_t n = 0;
	for (size_t k = 0; k < gr->m && n < max; ++k) {
		const struct isd_layout *l = w->layouts[gr->idx[k]];
		if (l->nparams >= w->level)
			break; /* by element count */
		if (k != w->pos_of[j] && gr->frozen[k] == f)
			out[n++] = l->str;
	}
	return n;
}

static size_t find(struct group *gr, size_t k)
{
	while (gr->uf[k] != k)
		k = gr->uf[k] = gr->uf[gr->uf[k]];
	return k;
}

/* One class of positions a and b.  A class that reaches two families
 * found by comparisons says they are one, which the comparisons did not
 * find: both are reported unsettled rather than merged (over the layouts
 * of at most six elements no class does). */
static void unite(struct group *gr, size_t a, size_t b)
{
	size_t ra = find(gr, a), rb = find(gr, b);
	if (ra == rb)
		return;
	if (rb < ra) {
		const size_t t = ra;
		ra = rb;
		rb = t;
	}
	const size_t fa = gr->cls_family[ra], fb = gr->cls_family[rb];
	if (fa != SIZE_MAX && fb != SIZE_MAX && fa != fb)
		gr->settled[fa] = gr->settled[fb] = false;
	gr->uf[rb] = ra;
	gr->cls_family[ra] = fa != SIZE_MAX ? fa : fb;
}

static bool unite_rewritten(const char *form, void *ud)
{
	struct rewrite *r = ud;
	const struct isd_family_work *w = r->w;
	const size_t j = lookup(w, form);
	/* a layout of the family is of its shape, so of this group; one of
	 * more elements is taken at its level, and unites then */
	if (j != w->n && w->group_of[j] == r->g && w->layouts[j]->nparams <= w->level)
		unite(&w->groups[r->g], r->k, w->pos_of[j]);
	return false;
}

/* Position j is exactly of its family's first member's family: in the
 * first member's class. */
static bool exact(struct group *gr, size_t j) { return find(gr, j) == find(gr, gr->first[gr->family[j]]); }

/* The families of one shape's layouts of the current level.  First the
 * classes: each layout of the level with every layout of at most as many
 * elements that a rewrite takes it to.  A layout whose class has a family
 * joins it.  Else it is compared with the first member of every family so
 * far; it joins the first family it is one with (and must be one with
 * every member), else it starts one; either way its class with it. */
enum isd_status isd_family_work_group(struct isd_family_work *w, size_t g, struct isd_diag *dg)
{
	struct group *gr = &w->groups[g];
	const struct isd_layout *const *layouts = w->layouts;
	const size_t m = gr->m, *idx = gr->idx;
	size_t *family = gr->family, *first = gr->first;
	bool *fam_settled = gr->settled, *apart = gr->apart;
	size_t end = gr->done;
	while (end < m && layouts[idx[end]]->nparams == w->level)
		++end;
	for (size_t k = gr->done; k < end; ++k) {
		struct rewrite r = {w, g, k};
		isd_layout_rewrites(layouts[idx[k]]->str, family_members, unite_rewritten, &r);
	}
	size_t *open = malloc((m ? m : 1) * sizeof *open); /* families unsettled against layout i */
	enum isd_status st = ISD_OK;
	if (!open)
		return isd_error_nomem(dg, ISD_LOC_NONE);
	for (; gr->done < end && st == ISD_OK; ++gr->done) {
		const size_t i = gr->done, nfam = gr->nfam, root = find(gr, i);
		const struct isd_layout *li = layouts[idx[i]];
		if (gr->cls_family[root] != SIZE_MAX) {
			family[i] = gr->cls_family[root];
			continue;
		}
		family[i] = nfam;
		size_t nopen = 0;
		bool *apart_i = apart + nfam * m; /* the row of a new family */
		for (size_t f = 0; f < nfam && st == ISD_OK; ++f) {
			if (isd_interrupt_pending()) { /* before each comparison: a layout may take many */
				st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "families(): interrupted");
				break;
			}
			enum pair pr;
			if ((st = compare(li, layouts[idx[first[f]]], &pr, dg)) != ISD_OK)
				break;
			/* One family with the first member: then with every member,
			 * or the pair stays open (a family is each member realising
			 * every other's draws, which the first alone does not show).
			 * Apart from a member exactly of the first's family is apart
			 * from the family: the draws of the first fell inside. */
			for (size_t j = first[f] + 1; pr == PAIR_SAME && j < i && st == ISD_OK; ++j)
				if (family[j] == f && (st = compare(li, layouts[idx[j]], &pr, dg)) == ISD_OK &&
				    pr == PAIR_APART && !exact(gr, j))
					pr = PAIR_UNSETTLED;
			if (st != ISD_OK)
				break;
			if (pr == PAIR_SAME) {
				family[i] = f;
				break;
			}
			if (pr == PAIR_APART)
				apart_i[f] = true;
			else
				open[nopen++] = f;
		}
		if (st != ISD_OK)
			break;
		if (family[i] == nfam) {
			first[nfam] = i;
			fam_settled[gr->nfam++] = true;
		} else {
			memset(apart_i, 0, nfam * sizeof *apart_i); /* no new family: not a row */
		}
		gr->cls_family[root] = family[i];
		/* An unsettled pair leaves both families open, unless they are
		 * known apart (isd_family_work_result) */
		for (size_t k = 0; k < nopen; ++k)
			gr->open[family[i] * m + open[k]] = true;
	}
	free(open);
	/* an interrupt may have cut a comparison short, which left it open */
	if (st == ISD_OK && isd_interrupt_pending())
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "families(): interrupted");
	return st;
}

void isd_family_work_result(struct isd_family_work *w, size_t *family, int *degree, bool *settled)
{
	/* families numbered in the order of their first members over all
	 * layouts */
	for (size_t g = 0; g < w->ngroups; ++g)
		for (size_t f = 0; f < w->groups[g].m; ++f)
			w->groups[g].number[f] = SIZE_MAX;
	/* a family is settled when no class of rewrites reached it and another
	 * family, and it has no open pair with another family it is not known
	 * apart from */
	for (size_t g = 0; g < w->ngroups; ++g) {
		struct group *gr = &w->groups[g];
		const size_t m = gr->m;
		for (size_t f = 0; f < gr->nfam; ++f)
			for (size_t h = 0; h < gr->nfam; ++h)
				if (h != f && (gr->open[f * m + h] || gr->open[h * m + f]) && !gr->apart[f * m + h] &&
				    !gr->apart[h * m + f])
					gr->settled[f] = false;
	}
	size_t next = 0;
	for (size_t i = 0; i < w->n; ++i) {
		struct group *gr = &w->groups[w->group_of[i]];
		const size_t f = gr->family[w->pos_of[i]];
		if (gr->number[f] == SIZE_MAX)
			gr->number[f] = next++;
		family[i] = gr->number[f];
		degree[i] = w->degree[i];
		settled[i] = gr->settled[f];
	}
}

enum isd_status isd_layout_families(const struct isd_layout *const *layouts, size_t n,
                                    size_t *family, int *degree, bool *settled,
                                    struct isd_diag *dg)
{
	struct isd_family_work *w = NULL;
	enum isd_status st = isd_family_work_new(layouts, n, &w, dg);
	const size_t levels = st == ISD_OK ? isd_family_work_levels(w) : 0;
	for (size_t level = 1; st == ISD_OK && level <= levels; ++level) {
		isd_family_work_level(w, level);
		for (size_t g = 0; st == ISD_OK && g < w->ngroups; ++g)
			st = isd_family_work_group(w, g, dg);
	}
	if (st == ISD_OK)
		isd_family_work_result(w, family, degree, settled);
	isd_family_work_free(w);
	return st;
}
