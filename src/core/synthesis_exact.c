/* SPDX-License-Identifier: GPL-3.0-or-later
 * The exact decision of a candidate layout (synthesis_exact.h).
 *
 * A series–parallel layout is a sum: parallel(A1..Ak) adds admittances,
 * series(A1..Ak) adds impedances.  Every branch is positive real, so at
 * s = 0 and at s = infinity no leading terms cancel, and a pole on the
 * imaginary axis of one branch is a pole of the sum (its residue is
 * positive in every branch that has it).  Hence, in the sum's own domain
 * (admittance for parallel, impedance for series):
 *  - a single element whose siblings cannot share its behaviour is pinned
 *    by the target: a term v/s (a spring's admittance, an inerter's
 *    impedance) whose siblings have no pole at 0 is the residue at 0; a
 *    term v s whose siblings have no pole at infinity is lim T/s; a
 *    constant v (a damper) whose siblings all vanish at 0 (at infinity) is
 *    T(0) (T(infinity)).  Subtracting it leaves the exact remainder for the
 *    other branches, one element fewer; a node with one branch left is
 *    decided on the remainder in the branch's own domain;
 *  - the remainder must be positive real, lossless when no damper is left,
 *    of the orders at 0 and infinity the branches fix, with an imaginary-
 *    axis pole when a lossless branch vanishes at 0 and at infinity (its
 *    reactance function then has one), and zero when no branch is left;
 *    a pinned value must be positive.
 * A violated condition is an exclusion, provided its witness is clear:
 * every coefficient carries a bound on the magnitudes of the terms that
 * made it (the rounding of the subtractions is a small multiple of 1e-16
 * of that bound), and a quantity counts as nonzero or negative only beyond
 * EX_MARGIN of its bound.  A quantity within the margin is taken as the
 * structure requires it (if it is not, the layout is excluded anyway);
 * a value within the margin of zero leaves the layout undecided.  When no
 * element can be pinned at a node of two or more branches, the layout is
 * undecided: the numerical fit goes on from there. */
#include "synthesis_exact.h"

#include <complex.h>
#include <math.h>
#include <string.h>

/* A quantity is clearly nonzero beyond this fraction of the magnitudes it
 * was computed from: ten orders above the rounding of the few operations
 * on the small polynomials here, and three above the search's tolerance,
 * so a Q within that tolerance of a layout's admittance is not excluded
 * for the difference. */
#define EX_MARGIN 1e-6
/* Witness points: EX_PER_DECADE per decade of x = s / w0 over 10^-EX_SPAN
 * .. 10^EX_SPAN. */
enum { EX_PER_DECADE = 12, EX_SPAN = 4 };
enum { XD = 2 * ISD_LAYOUT_MAXELEM + 2 };

/* A polynomial with, for each coefficient, a bound m[i] >= 0 on the
 * magnitude of the terms that were added to make it. */
struct xpoly {
	int deg;
	double c[XD + 1], m[XD + 1];
};
struct xrat {
	struct xpoly n, d;
};

enum dom { ADM, IMP };
enum form { POLE0, CONST, POLEINF };

struct ctx {
	const struct isd_layout *l;
	size_t pidx[ISD_LAYOUT_MAXNODES]; /* node -> parameter index (elements) */
	double v[ISD_LAYOUT_MAXELEM];     /* pinned element values, scaled */
	const char *why;
};

static bool clear(const struct xpoly *p, int i)
{
	return i >= 0 && i <= p->deg && fabs(p->c[i]) > EX_MARGIN * p->m[i];
}

static void xtrim(struct xpoly *p)
{
	while (p->deg > 0 && p->c[p->deg] == 0.0)
		--p->deg;
}

/* Admittance order of the subtree at node j at 0 (at0) or infinity: -1
 * spring, 0 damper, 1 inerter; parallel takes the lowest at 0 and the
 * highest at infinity, series the opposite. */
static int order_adm(const struct isd_layout *l, size_t j, bool at0)
{
	const struct isd_layout_node *nd = &l->node[j];
	switch (nd->kind) {
	case ISD_NET_SPRING: return -1;
	case ISD_NET_DAMPER: return 0;
	case ISD_NET_INERTER: return 1;
	default: break;
	}
	bool take_min = (nd->kind == ISD_NET_PARALLEL) == at0;
	int o = take_min ? 2 : -2;
	for (size_t i = 0; i < nd->nkids; ++i) {
		int k = order_adm(l, nd->kid[i], at0);
		o = take_min ? (k < o ? k : o) : (k > o ? k : o);
	}
	return o;
}
static int order_in(const struct isd_layout *l, size_t j, bool at0, enum dom dm)
{
	int o = order_adm(l, j, at0);
	return dm == ADM ? o : -o;
}

static bool has_damper(const struct isd_layout *l, size_t j)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0)
		return nd->kind == ISD_NET_DAMPER;
	for (size_t i = 0; i < nd->nkids; ++i)
		if (has_damper(l, nd->kid[i]))
			return true;
	return false;
}

static bool is_element(const struct isd_layout *l, size_t j)
{
	return l->node[j].nkids == 0;
}

static enum form form_of(enum isd_net_kind k, enum dom dm)
{
	if (k == ISD_NET_DAMPER)
		return CONST;
	return (k == ISD_NET_SPRING) == (dm == ADM) ? POLE0 : POLEINF;
}

static void xinvert(struct xrat *t)
{
	struct xpoly tmp = t->n;
	t->n = t->d;
	t->d = tmp;
}

/* p(j x) and the bound sum m_i x^i. */
static double complex xeval(const struct xpoly *p, double x, double *mag)
{
	double complex acc = 0, pw = 1;
	double mg = 0, xp = 1;
	for (int i = 0; i <= p->deg; ++i) {
		acc += p->c[i] * pw;
		mg += p->m[i] * xp;
		pw *= I * x;
		xp *= x;
	}
	*mag = mg;
	return acc;
}

/* Witnesses on the imaginary axis: Re T(jx) clearly negative (T not
 * positive real), or clearly nonzero where T must be lossless. */
static bool axis_witness(const struct xrat *t, bool lossless, struct ctx *cx)
{
	int n = 2 * EX_SPAN * EX_PER_DECADE;
	for (int k = 0; k <= n; ++k) {
		double x = pow(10.0, -EX_SPAN + (double)k / EX_PER_DECADE), mn, md;
		double complex a = xeval(&t->n, x, &mn), b = xeval(&t->d, x, &md);
		double re = creal(a * conj(b)), bound = EX_MARGIN * mn * md;
		if (re < -bound) {
			cx->why = "a remainder is not positive real";
			return true;
		}
		if (lossless && fabs(re) > bound) {
			cx->why = "the remainder for damper-free branches is not lossless";
			return true;
		}
	}
	return false;
}

/* Determinant of the n x n matrix a (row-major, overwritten), partial
 * pivoting. */
static double det_small(double *a, int n)
{
	double det = 1;
	for (int c = 0; c < n; ++c) {
		int p = c;
		for (int i = c + 1; i < n; ++i)
			if (fabs(a[i * n + c]) > fabs(a[p * n + c]))
				p = i;
		if (a[p * n + c] == 0.0)
			return 0.0;
		if (p != c) {
			for (int k = 0; k < n; ++k) {
				double tmp = a[c * n + k];
				a[c * n + k] = a[p * n + k];
				a[p * n + k] = tmp;
			}
			det = -det;
		}
		det *= a[c * n + c];
		for (int i = c + 1; i < n; ++i) {
			double f = a[i * n + c] / a[c * n + c];
			for (int k = c; k < n; ++k)
				a[i * n + k] -= f * a[c * n + k];
		}
	}
	return det;
}

/* Whether d(jx) is certainly nonzero for every real x: the even and odd
 * parts of d(jx), E(y) and O(y) in y = x^2, have no common root, because
 * their resultant (the Sylvester determinant with each row scaled to unit
 * bound, so |det| <= 1) is clearly nonzero.  False when that cannot be
 * shown (d even or odd, a leading coefficient within the margin, a small
 * resultant). */
static bool no_axis_root(const struct xpoly *d)
{
	struct xpoly e = {0}, o = {0};
	e.deg = d->deg / 2;
	o.deg = d->deg >= 1 ? (d->deg - 1) / 2 : 0;
	for (int i = 0; i <= d->deg; ++i) {
		struct xpoly *p = (i & 1) ? &o : &e;
		double sg = ((i / 2) & 1) ? -1 : 1;
		p->c[i / 2] = sg * d->c[i];
		p->m[i / 2] = d->m[i];
	}
	xtrim(&e);
	xtrim(&o);
	bool ezero = e.deg == 0 && e.c[0] == 0.0, ozero = o.deg == 0 && o.c[0] == 0.0;
	if (ezero || ozero || !clear(&e, e.deg) || !clear(&o, o.deg))
		return false;
	int p = e.deg, q = o.deg, n = p + q;
	if (n == 0)
		return true; /* two nonzero constants */
	double a[XD * XD] = {0};
	for (int r = 0; r < n; ++r) {
		const struct xpoly *src = r < q ? &e : &o;
		int shift = r < q ? r : r - q, dg = src->deg;
		double nrm = 0;
		for (int i = 0; i <= dg; ++i)
			nrm += src->m[i] * src->m[i];
		nrm = sqrt(nrm);
		if (!(nrm > 0))
			return false;
		for (int i = 0; i <= dg; ++i)
			a[r * n + shift + (dg - i)] = src->c[i] / nrm;
	}
	return fabs(det_small(a, n)) > EX_MARGIN;
}

/* Lowest clearly nonzero coefficient (-1 when none) and the count of exact
 * zeros at the bottom. */
static int low_clear(const struct xpoly *p)
{
	for (int i = 0; i <= p->deg; ++i)
		if (clear(p, i))
			return i;
	return -1;
}
static int low_exact(const struct xpoly *p)
{
	int i = 0;
	while (i < p->deg && p->c[i] == 0.0)
		++i;
	return i;
}
static int top_clear(const struct xpoly *p)
{
	for (int i = p->deg; i >= 0; --i)
		if (clear(p, i))
			return i;
	return -1;
}

static void snap_below(struct xpoly *p, int k)
{
	for (int i = 0; i < k; ++i)
		p->c[i] = 0.0;
}
static void snap_above(struct xpoly *p, int k)
{
	for (int i = k + 1; i <= p->deg; ++i)
		p->c[i] = 0.0;
	p->deg = k;
}
static void shift_down(struct xpoly *p, int k)
{
	if (k > p->deg) { /* p was divisible by s^k only as zero */
		p->deg = 0;
		p->c[0] = 0.0;
		return;
	}
	for (int i = 0; i + k <= p->deg; ++i) {
		p->c[i] = p->c[i + k];
		p->m[i] = p->m[i + k];
	}
	p->deg -= k;
}

enum verdict_ { V_OK = -1 };

/* Give T the order `req` at 0 (at0) or at infinity: the true order lies
 * between what the exact zeros and the clear coefficients allow; outside
 * it is an exclusion, inside the coefficients within the margin are set to
 * the required zeros (when one of n and d is certain), else undecided.
 * At 0 the common powers of s are then cancelled. */
static int fix_order(struct xrat *t, int req, bool at0, struct ctx *cx)
{
	struct xpoly *n = &t->n, *d = &t->d;
	int cn = at0 ? low_clear(n) : top_clear(n), cd = at0 ? low_clear(d) : top_clear(d);
	if (cn < 0 || cd < 0)
		return ISD_SYNTH_UNDECIDED; /* within rounding of zero */
	int en = at0 ? low_exact(n) : n->deg, ed = at0 ? low_exact(d) : d->deg;
	/* at 0 the order is (first nonzero of n) - (first nonzero of d), each
	 * between its exact zeros and its first clear coefficient; at infinity
	 * (degree of n) - (degree of d), each between its top clear coefficient
	 * and its exact degree */
	int lo = at0 ? en - cd : cn - ed, hi = at0 ? cn - ed : en - cd;
	if (req < lo || req > hi) {
		cx->why = at0 ? "the order at 0 differs" : "the order at infinity differs";
		return ISD_SYNTH_EXCLUDED;
	}
	if (at0) {
		if (cd == ed && req + cd >= en && req + cd <= cn)
			snap_below(n, req + cd);
		else if (cn == en && cn - req >= ed && cn - req <= cd)
			snap_below(d, cn - req);
		else
			return ISD_SYNTH_UNDECIDED;
		int zn = low_exact(n), zd = low_exact(d), z = zn < zd ? zn : zd;
		shift_down(n, z);
		shift_down(d, z);
	} else {
		if (cd == ed && req + cd <= en && req + cd >= cn)
			snap_above(n, req + cd);
		else if (cn == en && cn - req <= ed && cn - req >= cd)
			snap_above(d, cn - req);
		else
			return ISD_SYNTH_UNDECIDED;
	}
	return V_OK;
}

/* The scaled value v pinned at coefficient a of n over coefficient b of d,
 * with its bound; false (and *verdict) when it is not clearly positive. */
static bool pinned(const struct xrat *t, int a, int b, double *v, double *vm, int *verdict,
                   struct ctx *cx)
{
	*v = t->n.c[a] / t->d.c[b];
	*vm = (t->n.m[a] + fabs(*v) * t->d.m[b]) / fabs(t->d.c[b]);
	if (*v > EX_MARGIN * *vm)
		return true;
	if (*v < -EX_MARGIN * *vm) {
		cx->why = "a pinned value is negative";
		*verdict = ISD_SYNTH_EXCLUDED;
	} else {
		*verdict = ISD_SYNTH_UNDECIDED;
	}
	return false;
}

/* n -= v s^k d (coefficient i of n takes v d[i - k]), with bounds. */
static void sub_shifted(struct xrat *t, double v, double vm, int k)
{
	struct xpoly *n = &t->n;
	const struct xpoly *d = &t->d;
	int top = d->deg + k > n->deg ? d->deg + k : n->deg;
	for (int i = n->deg + 1; i <= top; ++i)
		n->c[i] = n->m[i] = 0.0;
	n->deg = top;
	for (int i = 0; i <= d->deg; ++i) {
		int j = i + k;
		if (j < 0)
			continue;
		n->c[j] -= v * d->c[i];
		n->m[j] += (fabs(v) + vm) * d->m[i];
	}
}

static int decide_node(struct ctx *cx, size_t j, struct xrat t, enum dom dm);

/* The order of the branches kids[0..nk) but `skip` in domain dm: lowest at
 * 0, highest at infinity (3 and -3 when there are none). */
static void branch_orders(struct ctx *cx, const size_t *kids, size_t nk, size_t skip, enum dom dm,
                          int *o0, int *oinf)
{
	*o0 = 3;
	*oinf = -3;
	for (size_t i = 0; i < nk; ++i) {
		if (i == skip)
			continue;
		int a = order_in(cx->l, kids[i], true, dm), b = order_in(cx->l, kids[i], false, dm);
		*o0 = a < *o0 ? a : *o0;
		*oinf = b > *oinf ? b : *oinf;
	}
}

/* Decide the sum of the branches kids[0..nk) (in domain dm) against T. */
static int decide_sum(struct ctx *cx, size_t *kids, size_t nk, struct xrat t, enum dom dm)
{
	for (;;) {
		xtrim(&t.n);
		xtrim(&t.d);
		if (nk == 0) {
			for (int i = 0; i <= t.n.deg; ++i)
				if (clear(&t.n, i)) {
					cx->why = "a remainder is left when every element is pinned";
					return ISD_SYNTH_EXCLUDED;
				}
			return ISD_SYNTH_REALISED;
		}
		bool lossless = true;
		for (size_t i = 0; i < nk; ++i)
			lossless = lossless && !has_damper(cx->l, kids[i]);
		if (axis_witness(&t, lossless, cx))
			return ISD_SYNTH_EXCLUDED;
		int o0, oinf, r;
		branch_orders(cx, kids, nk, nk, dm, &o0, &oinf);
		if ((r = fix_order(&t, o0, true, cx)) != V_OK || (r = fix_order(&t, oinf, false, cx)) != V_OK)
			return r;
		/* a lossless branch vanishing at 0 and infinity has a pole pair on
		 * the imaginary axis, which no other branch can cancel */
		for (size_t i = 0; i < nk; ++i)
			if (!has_damper(cx->l, kids[i]) && order_in(cx->l, kids[i], true, dm) == 1 &&
			    order_in(cx->l, kids[i], false, dm) == -1 && no_axis_root(&t.d)) {
				cx->why = "a lossless branch has a pole on the imaginary axis that Q lacks";
				return ISD_SYNTH_EXCLUDED;
			}
		/* pin an element: poles first (they lower the degree), then
		 * constants */
		size_t pick = nk;
		enum form how = CONST;
		bool at0 = true;
		for (int pass = 0; pass < 2 && pick == nk; ++pass)
			for (size_t i = 0; i < nk && pick == nk; ++i) {
				if (!is_element(cx->l, kids[i]))
					continue;
				enum form f = form_of(cx->l->node[kids[i]].kind, dm);
				int s0, sinf;
				branch_orders(cx, kids, nk, i, dm, &s0, &sinf);
				if (pass == 0 && f == POLE0 && s0 >= 0)
					pick = i, how = f;
				else if (pass == 0 && f == POLEINF && sinf <= 0)
					pick = i, how = f;
				else if (pass == 1 && f == CONST && (s0 >= 1 || sinf <= -1))
					pick = i, how = f, at0 = s0 >= 1;
			}
		if (pick == nk) {
			if (nk == 1)
				return decide_node(cx, kids[0], t, dm);
			cx->why = NULL;
			return ISD_SYNTH_UNDECIDED;
		}
		double v, vm;
		int verdict = ISD_SYNTH_UNDECIDED;
		/* after fix_order: at 0 one of n[0], d[0] is nonzero, and the
		 * degrees match the orders at infinity */
		if (how == POLE0) { /* T = n / d, d[0] = 0: v = n[0] / d[1] */
			if (!pinned(&t, 0, 1, &v, &vm, &verdict, cx))
				return verdict;
			sub_shifted(&t, v, vm, -1);
			t.n.c[0] = 0.0; /* n[0] - v d[1], zero by the choice of v */
			shift_down(&t.n, 1);
			shift_down(&t.d, 1);
		} else if (how == POLEINF) { /* deg n = deg d + 1: v = lead n / lead d */
			if (!pinned(&t, t.n.deg, t.d.deg, &v, &vm, &verdict, cx))
				return verdict;
			int top = t.n.deg;
			sub_shifted(&t, v, vm, 1);
			t.n.c[top] = 0.0;
		} else if (at0) { /* T(0) = n[0] / d[0] */
			if (!pinned(&t, 0, 0, &v, &vm, &verdict, cx))
				return verdict;
			sub_shifted(&t, v, vm, 0);
			t.n.c[0] = 0.0;
		} else { /* T(infinity), deg n = deg d */
			if (!pinned(&t, t.n.deg, t.d.deg, &v, &vm, &verdict, cx))
				return verdict;
			int top = t.n.deg;
			sub_shifted(&t, v, vm, 0);
			t.n.c[top] = 0.0;
		}
		size_t e = kids[pick];
		cx->v[cx->pidx[e]] = dm == ADM ? v : 1 / v;
		kids[pick] = kids[--nk];
	}
}

/* Decide the subtree at node j against T given in domain dm. */
static int decide_node(struct ctx *cx, size_t j, struct xrat t, enum dom dm)
{
	const struct isd_layout_node *nd = &cx->l->node[j];
	size_t kids[ISD_LAYOUT_MAXELEM];
	if (nd->nkids == 0) {
		kids[0] = j;
		return decide_sum(cx, kids, 1, t, dm);
	}
	enum dom own = nd->kind == ISD_NET_PARALLEL ? ADM : IMP;
	if (own != dm)
		xinvert(&t);
	for (size_t i = 0; i < nd->nkids; ++i)
		kids[i] = nd->kid[i];
	return decide_sum(cx, kids, nd->nkids, t, own);
}

enum isd_synth_verdict isd_synth_exact(const struct isd_layout *l, const struct isd_rat *Q,
                                       double w0, double q0, double *values, const char **why)
{
	struct ctx cx;
	memset(&cx, 0, sizeof cx);
	cx.l = l;
	if (why)
		*why = NULL;
	if (Q->num.deg > XD || Q->den.deg > XD || !(w0 > 0) || !(q0 > 0))
		return ISD_SYNTH_UNDECIDED;
	for (size_t j = 0, p = 0; j < l->nnodes; ++j)
		if (l->node[j].nkids == 0)
			cx.pidx[j] = p++;
	/* q(x) = Q(w0 x) / q0 */
	struct xrat t;
	memset(&t, 0, sizeof t);
	t.n.deg = Q->num.deg;
	t.d.deg = Q->den.deg;
	double pw = 1;
	for (int i = 0; i <= XD; ++i, pw *= w0) {
		if (i <= t.n.deg)
			t.n.m[i] = fabs(t.n.c[i] = Q->num.c[i] * pw / q0);
		if (i <= t.d.deg)
			t.d.m[i] = fabs(t.d.c[i] = Q->den.c[i] * pw);
	}
	int v = decide_node(&cx, 0, t, ADM);
	if (why)
		*why = cx.why;
	if (v != ISD_SYNTH_REALISED)
		return (enum isd_synth_verdict)v;
	for (size_t i = 0; i < l->nparams; ++i) {
		enum isd_net_kind k = isd_layout_param_kind(l, i);
		double scale = k == ISD_NET_SPRING ? q0 * w0 : k == ISD_NET_INERTER ? q0 / w0 : q0;
		values[i] = cx.v[i] * scale;
		if (!(values[i] > 0) || !isfinite(values[i]))
			return ISD_SYNTH_UNDECIDED;
	}
	return ISD_SYNTH_REALISED;
}
