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
 * element can be pinned at a node of two or more branches, the partition
 * of the node's poles among its branches (split_sum(), below) decides each
 * branch on its own; what that leaves undecided goes to the second tool
 * (eliminate(), below), what that leaves (or three to six free values) to
 * the third, boxes of values (synthesis_box.h), and what they leave to the
 * numerical fit.  A bridge is decided through its series–parallel forms
 * (bridge_wye.h) where it has one, else by the boxes alone. */
#include "synthesis_exact.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridge_wye.h"
#include "synthesis_box.h"

/* synthesis_exact.h gives the reason for this margin. */
#define EX_MARGIN ISD_EXACT_MARGIN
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
	long boxes; /* the boxes' budget (isd_box_decide) */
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
static int axis_pin(struct ctx *cx, const size_t *kids, const struct xrat *t, enum dom dm);
static bool axis_pole(const struct isd_layout *l, size_t j, enum dom dm);
static int split_sum(struct ctx *cx, const size_t *kids, size_t nk, const struct xrat *t,
                     enum dom dm);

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
		/* a branch with a pole pair on the imaginary axis (axis_pole: a
		 * lossless one vanishing at 0 and infinity, or a sum holding one),
		 * which no other branch can cancel */
		for (size_t i = 0; i < nk; ++i)
			if (axis_pole(cx->l, kids[i], dm) && no_axis_root(&t.d)) {
				cx->why = has_damper(cx->l, kids[i])
				                  ? "a branch has a pole on the imaginary axis that Q lacks"
				                  : "a lossless branch has a pole on the imaginary axis that Q lacks";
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
			if (nk == 2) {
				int r2 = axis_pin(cx, kids, &t, dm);
				if (r2 != ISD_SYNTH_UNDECIDED)
					return r2;
			}
			cx->why = NULL;
			return split_sum(cx, kids, nk, &t, dm);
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

/* For a sum whose branches none can be pinned alone: the partition of its
 * poles.  The McMillan degree of a sum is at most the
 * sum of its branches' degrees, and a branch's degree is at most its
 * count of springs and inerters (each adds at most one pole, at infinity
 * for an inerter's admittance); the degree of a sum falls short of the
 * sum of the degrees when two branches share a pole (a pole of order m in
 * one and m' in another is of order at most max(m, m') in the sum).  So
 * when T's degree equals the count of reactive elements left in the
 * branches, every branch has exactly its count of poles and no two share
 * one: T's poles at 0 and at infinity belong to the branch of that order
 * there, and each of its other poles (a real pole, or a complex pair,
 * which a branch of real values holds together) to exactly one branch,
 * with T's residue there.  For each partition the branches are then known
 * but for a constant each: 0 for a branch vanishing at infinity, minus
 * its partial fractions' value at 0 for one vanishing at 0, and the rest
 * of T's value at infinity for at most one other; each branch is decided
 * on its own.  Q is excluded when every partition is; realised when one
 * is.  The poles are the companion matrix's eigenvalues polished by
 * Newton's method in long double; the bounds of the branches'
 * coefficients are the magnitudes of their terms, raised by the relative
 * error the poles' conditioning allows (their separation from each other
 * and from 0), and poles that cannot be told apart leave T undecided. */
enum { MAXPOLE = XD };

struct pole_unit {
	double complex p; /* the pole (Im > 0 for a pair) */
	double complex r; /* T's residue there */
	double rm;        /* bound on the residue's terms */
	int w;            /* 1 real, 2 a complex pair */
};

static int reactive_count(const struct isd_layout *l, size_t j)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0)
		return nd->kind != ISD_NET_DAMPER;
	int c = 0;
	for (size_t i = 0; i < nd->nkids; ++i)
		c += reactive_count(l, nd->kid[i]);
	return c;
}

/* p(z) and sum |p_i| |z|^i, in long double. */
static long double complex xeval_c(const struct xpoly *p, long double complex z, long double *mag)
{
	long double complex acc = 0;
	long double mg = 0, az = cabsl(z);
	for (int i = p->deg; i >= 0; --i) {
		acc = acc * z + p->c[i];
		mg = mg * az + fabsl((long double)p->c[i]);
	}
	*mag = mg;
	return acc;
}
static long double complex xderiv_c(const struct xpoly *p, long double complex z)
{
	long double complex acc = 0;
	for (int i = p->deg; i >= 1; --i)
		acc = acc * z + (long double)i * p->c[i];
	return acc;
}

/* The roots re[k] + j im[k] (k < n) of p (from isd_poly_roots, p or p
 * without its factor s^z) polished by Newton's method in long double,
 * a real root kept real, each with its error: the rounding of p's
 * coefficients (1e-16 of their bounds) over |p'|, plus the last step;
 * false when p' vanishes at one. */
static bool polished(const struct xpoly *p, int n, const double *re, const double *im,
                     long double complex *root, double *err)
{
	for (int k = 0; k < n; ++k) {
		long double complex x = re[k] + I * (long double)im[k];
		long double step = 0, mag;
		for (int it = 0; it < 8; ++it) {
			long double complex dv = xderiv_c(p, x);
			if (dv == 0)
				return false;
			long double complex dx = xeval_c(p, x, &mag) / dv;
			if (im[k] == 0.0)
				dx = creall(dx); /* a real root stays real */
			x -= dx;
			step = cabsl(dx);
		}
		long double dv = cabsl(xderiv_c(p, x)), bound = 0, ax = cabsl(x), pw = 1;
		if (!(dv > 0))
			return false;
		for (int i = 0; i <= p->deg; ++i, pw *= ax)
			bound += (long double)p->m[i] * pw;
		err[k] = (double)(4e-16L * bound / dv + step);
		root[k] = x;
	}
	return true;
}

/* Structural poles and zeros on the imaginary axis away from 0 and
 * infinity (at every positive value).  A subtree's function in domain dm
 * has such a pole when it is damper-free and vanishes at 0 and at
 * infinity (a reactance function with zeros at both ends has a finite
 * pole pair between them), or when it is a sum in dm (parallel for the
 * admittance, series for the impedance) with a branch that has one (a
 * pole on the axis keeps its positive residue in a sum).  It has such a
 * zero when it is a sum in the other domain with a branch that has a pole
 * there: its function in dm is the reciprocal of that sum. */
static bool axis_pole(const struct isd_layout *l, size_t j, enum dom dm);
static bool axis_zero(const struct isd_layout *l, size_t j, enum dom dm)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0 || (nd->kind == ISD_NET_PARALLEL) == (dm == ADM))
		return false;
	for (size_t i = 0; i < nd->nkids; ++i)
		if (axis_pole(l, nd->kid[i], dm == ADM ? IMP : ADM))
			return true;
	return false;
}
static bool axis_pole(const struct isd_layout *l, size_t j, enum dom dm)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0)
		return false;
	if (!has_damper(l, j) && order_in(l, j, true, dm) >= 1 && order_in(l, j, false, dm) <= -1)
		return true;
	if ((nd->kind == ISD_NET_PARALLEL) != (dm == ADM))
		return false;
	for (size_t i = 0; i < nd->nkids; ++i)
		if (axis_pole(l, nd->kid[i], dm))
			return true;
	return false;
}

/* g(jx) conj(d(jx)) split by parity: the real part's coefficients of x^2q
 * (re) and the imaginary part's of x^(2q+1) (im), as polynomials in
 * u = x^2, with bounds. */
static void axis_parts(const struct xrat *t, struct xpoly *re, struct xpoly *im)
{
	memset(re, 0, sizeof *re);
	memset(im, 0, sizeof *im);
	int top = t->n.deg + t->d.deg;
	re->deg = top / 2;
	im->deg = top >= 1 ? (top - 1) / 2 : 0;
	for (int i = 0; i <= t->n.deg; ++i)
		for (int k = 0; k <= t->d.deg; ++k) {
			int m = i + k;
			/* j^i (-j)^k = (-1)^k j^m */
			double sg = ((k & 1) ? -1.0 : 1.0) * ((m & 2) ? -1.0 : 1.0);
			struct xpoly *p = (m & 1) ? im : re;
			p->c[m / 2] += sg * t->n.c[i] * t->d.c[k];
			p->m[m / 2] += t->n.m[i] * t->d.m[k];
		}
	xtrim(re);
	xtrim(im);
}

/* The positive real roots of g (u[], with relative errors uerr[]); false
 * when they cannot be told for certain: a leading or constant coefficient
 * within the margin, roots not found, or two roots (a root and its
 * conjugate, a root and 0) too close to be told apart. */
static bool positive_roots(const struct xpoly *g, double *u, double *uerr, int *nu)
{
	*nu = 0;
	if (!clear(g, g->deg) || !clear(g, 0))
		return false;
	if (g->deg == 0)
		return true;
	struct isd_poly q;
	memset(&q, 0, sizeof q);
	if (g->deg > ISD_POLY_MAXDEG)
		return false;
	q.deg = g->deg;
	for (int i = 0; i <= g->deg; ++i)
		q.c[i] = g->c[i];
	double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG], err[ISD_POLY_MAXDEG];
	long double complex root[ISD_POLY_MAXDEG];
	struct isd_diag dg = {0};
	if (isd_poly_roots(&q, re, im, &dg) != ISD_OK) {
		isd_diag_clear(&dg);
		return false;
	}
	if (!polished(g, g->deg, re, im, root, err))
		return false;
	for (int k = 0; k < g->deg; ++k) {
		double sep = (double)cabsl(root[k]);
		for (int j = 0; j < g->deg; ++j)
			if (j != k)
				sep = fmin(sep, (double)cabsl(root[k] - root[j]));
		if (!(sep > 1e6 * err[k]))
			return false;
		if (im[k] == 0.0 && creall(root[k]) > 0) {
			u[*nu] = (double)creall(root[k]);
			uerr[*nu] = err[k] / u[*nu];
			++*nu;
		}
	}
	return true;
}

/* F(j x0) at x0 = sqrt(u), a root of relative error uerr, with a bound on
 * the error of either part (*bound): the magnitudes of the terms of F's
 * numerator and denominator there, and the root's error times F's slope
 * along the axis; false when F(j x0) is not finite. */
static bool at_root(const struct xrat *f, double u, double uerr, double complex *F, double *x0,
                    double *bound)
{
	double x = sqrt(u), mn, md, m2, h = 1e-6 * x;
	double complex d = xeval(&f->d, x, &md);
	*F = xeval(&f->n, x, &mn) / d;
	double complex Fp = xeval(&f->n, x + h, &m2) / xeval(&f->d, x + h, &m2),
	               Fm = xeval(&f->n, x - h, &m2) / xeval(&f->d, x - h, &m2);
	*x0 = x;
	*bound = (mn + cabs(*F) * md) / cabs(d) + cabs(Fp - Fm) / (2 * h) * 0.5 * uerr * x;
	return isfinite(creal(*F)) && isfinite(cimag(*F)) && isfinite(*bound);
}

/* A sum of two branches, an element e (kids[ie]) and a branch whose
 * function vanishes somewhere on the imaginary axis (axis_zero): at that
 * x0 > 0, T(j x0) is the element's own value there, so x0 is a positive
 * root of Im T(jx) = 0 for a damper (T(j x0) = v) and of Re T(jx) = 0
 * for a spring or an inerter (T(j x0) = v / (j x0) or v j x0).  Each
 * such root pins v; the remainder T - e, with its zeros at +-j x0, is
 * decided for the other branch.  Excluded when every root is (none at all
 * included: then no x0 exists); realised when one is.  Before the
 * decision, the remainder's real part is examined on both sides of x0,
 * where a T of another family turns negative. */
static int axis_pin(struct ctx *cx, const size_t *kids, const struct xrat *t, enum dom dm)
{
	size_t ie = is_element(cx->l, kids[0]) ? 0 : 1, e = kids[ie], other = kids[1 - ie];
	if (!is_element(cx->l, e) || !axis_zero(cx->l, other, dm))
		return ISD_SYNTH_UNDECIDED;
	enum form f = form_of(cx->l->node[e].kind, dm);
	if (f == POLE0 && t->d.c[0] != 0.0)
		return ISD_SYNTH_UNDECIDED; /* the other branch's pole at 0 is not exact */
	struct xpoly re, im;
	axis_parts(t, &re, &im);
	double u[ISD_POLY_MAXDEG], uerr[ISD_POLY_MAXDEG];
	int nu;
	if (!positive_roots(f == CONST ? &im : &re, u, uerr, &nu))
		return ISD_SYNTH_UNDECIDED;
	if (nu == 0) {
		cx->why = "no frequency where the branch beside an element vanishes";
		return ISD_SYNTH_EXCLUDED;
	}
	int verdict = ISD_SYNTH_EXCLUDED;
	for (int r = 0; r < nu && verdict != ISD_SYNTH_REALISED; ++r) {
		double x0, tm;
		double complex T;
		if (!at_root(t, u[r], uerr[r], &T, &x0, &tm)) {
			verdict = ISD_SYNTH_UNDECIDED;
			continue;
		}
		double v = f == CONST ? creal(T) : f == POLE0 ? -x0 * cimag(T) : cimag(T) / x0;
		double scale = f == CONST ? 1.0 : f == POLE0 ? x0 : 1.0 / x0;
		double vm = scale * tm + fabs(v) * uerr[r];
		if (!(v > EX_MARGIN * vm)) {
			if (v < -EX_MARGIN * vm) {
				cx->why = "a pinned value is negative";
				continue;
			}
			verdict = ISD_SYNTH_UNDECIDED;
			continue;
		}
		struct xrat rem = *t;
		sub_shifted(&rem, v, vm, f == CONST ? 0 : f == POLE0 ? -1 : 1);
		bool negative = false;
		for (int k = -4; k <= 4 && !negative; ++k) {
			if (k == 0)
				continue;
			double x = x0 * (1.0 + copysign(pow(10.0, -abs(k)), k)), a, b;
			double complex nv = xeval(&rem.n, x, &a), dv = xeval(&rem.d, x, &b);
			negative = creal(nv * conj(dv)) < -EX_MARGIN * a * b;
		}
		if (negative) {
			cx->why = "a remainder is not positive real";
			continue;
		}
		cx->v[cx->pidx[e]] = dm == ADM ? v : 1 / v;
		size_t rest[1] = {other};
		int got = decide_sum(cx, rest, 1, rem, dm);
		if (got == ISD_SYNTH_REALISED || got == ISD_SYNTH_UNDECIDED)
			verdict = got;
	}
	return verdict;
}

/* The nonzero poles of T (the roots of d without its factor s^z) as units;
 * false when they cannot be found or told apart; *rel the relative error
 * of the partial fractions they give. */
static bool pole_units(const struct xrat *t, int z, struct pole_unit *u, int *nu, double *rel)
{
	struct isd_poly q;
	memset(&q, 0, sizeof q);
	int deg = t->d.deg - z;
	*nu = 0;
	*rel = 1e-16;
	if (deg == 0)
		return true;
	if (deg > ISD_POLY_MAXDEG)
		return false;
	q.deg = deg;
	for (int i = 0; i <= deg; ++i)
		q.c[i] = t->d.c[i + z];
	double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG];
	struct isd_diag dg = {0};
	if (isd_poly_roots(&q, re, im, &dg) != ISD_OK) {
		isd_diag_clear(&dg);
		return false;
	}
	long double complex root[ISD_POLY_MAXDEG];
	double err[ISD_POLY_MAXDEG];
	if (!polished(&t->d, deg, re, im, root, err))
		return false;
	double sum = 0;
	for (int k = 0; k < deg; ++k) {
		double sep = (double)cabsl(root[k]);
		for (int j = 0; j < deg; ++j)
			if (j != k)
				sep = fmin(sep, (double)cabsl(root[k] - root[j]));
		if (!(sep > 1e6 * err[k]))
			return false; /* a multiple root, or nearly */
		sum += err[k] / sep;
	}
	*rel = 1e-16 + sum;
	if (!(*rel < 1e-10))
		return false;
	for (int k = 0; k < deg; ++k) {
		if (im[k] < 0)
			continue; /* the partner of a pair */
		long double complex x = root[k], dv = xderiv_c(&t->d, x);
		long double mag;
		long double complex r = xeval_c(&t->n, x, &mag) / dv;
		long double bound = 0, ax = cabsl(x), pw = 1;
		for (int i = 0; i <= t->n.deg; ++i, pw *= ax)
			bound += (long double)t->n.m[i] * pw;
		u[*nu] = (struct pole_unit){(double complex)x, (double complex)r,
		                            (double)(bound / cabsl(dv)), im[k] > 0 ? 2 : 1};
		++*nu;
	}
	return true;
}

/* out = out * (s - a) over complex coefficients, out of degree *deg. */
static void cmul_lin(double complex *c, int *deg, double complex a)
{
	c[*deg + 1] = 0;
	for (int i = *deg + 1; i >= 1; --i)
		c[i] = c[i - 1] - a * c[i];
	c[0] = -a * c[0];
	++*deg;
}

struct branch_plan {
	int need;      /* finite nonzero poles the branch takes */
	bool pole0;    /* holds T's pole at 0 */
	bool poleinf;  /* holds T's pole at infinity */
	int constant;  /* 0: zero at infinity; 1: pinned by its zero at 0; 2: free */
};

/* The branch's function from its units sel[0..ns): the pole terms, the
 * constant c and T's poles at 0 (r0) and infinity (b) where it holds them,
 * each with the bound of its own terms (the *m).  The bound of a
 * coefficient adds, for each term, the bound of the term's factor from T
 * and the error of the polynomial of poles it multiplies (infl times its
 * magnitude: the poles' relative error over 1e-16). */
static void branch_function(const struct pole_unit *u, const int *sel, int ns, bool pole0, double r0,
                            double r0m, bool poleinf, double b, double bm, double c, double cm,
                            double infl, struct xrat *y)
{
	memset(y, 0, sizeof *y);
	/* g_k: s^pole0 times the factors of every unit but k (and the
	 * partner of k's pair); k = ns gives the denominator */
	double complex g[MAXPOLE + 1][XD + 2], gm[MAXPOLE + 1][XD + 2];
	int dg[MAXPOLE + 1];
	for (int k = 0; k <= ns; ++k) {
		memset(g[k], 0, sizeof g[k]);
		memset(gm[k], 0, sizeof gm[k]);
		g[k][0] = gm[k][0] = 1;
		int d1 = 0, d2 = 0;
		if (pole0) {
			cmul_lin(g[k], &d1, 0);
			cmul_lin(gm[k], &d2, 0);
		}
		for (int j = 0; j < ns; ++j) {
			const struct pole_unit *o = &u[sel[j]];
			if (j != k) {
				cmul_lin(g[k], &d1, o->p);
				cmul_lin(gm[k], &d2, -cabs(o->p));
			}
			if (o->w == 2) {
				cmul_lin(g[k], &d1, conj(o->p));
				cmul_lin(gm[k], &d2, -cabs(o->p));
			}
		}
		dg[k] = d1;
	}
	const int dd = dg[ns];
	y->d.deg = dd;
	for (int i = 0; i <= dd; ++i) {
		y->d.c[i] = creal(g[ns][i]);
		y->d.m[i] = infl * creal(gm[ns][i]);
	}
	/* the numerator: (b s + c) D + r0 D / s + sum w Re(r g_k) */
	double nc[XD + 2] = {0}, nm[XD + 2] = {0};
	for (int i = 0; i <= dd; ++i) {
		double D = y->d.c[i], Dm = creal(gm[ns][i]);
		nc[i] += c * D;
		nm[i] += (cm + infl * fabs(c)) * Dm;
		if (poleinf) {
			nc[i + 1] += b * D;
			nm[i + 1] += (bm + infl * fabs(b)) * Dm;
		}
		if (pole0 && i >= 1) {
			nc[i - 1] += r0 * D;
			nm[i - 1] += (r0m + infl * fabs(r0)) * Dm;
		}
	}
	for (int k = 0; k < ns; ++k) {
		const struct pole_unit *q = &u[sel[k]];
		for (int i = 0; i <= dg[k]; ++i) {
			nc[i] += q->w * creal(q->r * g[k][i]);
			nm[i] += q->w * (q->rm + infl * cabs(q->r)) * creal(gm[k][i]);
		}
	}
	y->n.deg = dd + (poleinf ? 1 : 0);
	for (int i = 0; i <= y->n.deg; ++i) {
		y->n.c[i] = nc[i];
		y->n.m[i] = nm[i];
	}
}

static bool sum_matches(struct ctx *cx, const size_t *kids, size_t nk, const struct xrat *t,
                        enum dom dm);

struct split {
	struct ctx *cx;
	const struct xrat *t;
	const size_t *kids;
	size_t nk;
	enum dom dm;
	struct branch_plan plan[ISD_LAYOUT_MAXELEM];
	struct pole_unit u[MAXPOLE];
	int nu;
	int owner[MAXPOLE];
	double r0, r0m, b, bm, c, cm, infl;
	bool any_undecided, realised;
	int tried;       /* partitions decided */
	const char *why; /* the witness of the last one excluded */
	double v[ISD_LAYOUT_MAXELEM];
};

/* Decide each branch on its function from its units sel[i] and constant
 * ci[i] (bound cim[i]). */
static int decide_branches(struct split *sp, int sel[][MAXPOLE], const int *ns, const double *ci,
                           const double *cim)
{
	int verdict = ISD_SYNTH_REALISED;
	for (size_t i = 0; i < sp->nk; ++i) {
		struct xrat y;
		branch_function(sp->u, sel[i], ns[i], sp->plan[i].pole0, sp->r0, sp->r0m,
		                sp->plan[i].poleinf, sp->b, sp->bm, ci[i], cim[i], sp->infl, &y);
		int r = decide_node(sp->cx, sp->kids[i], y, sp->dm);
		if (r == ISD_SYNTH_EXCLUDED)
			return r;
		if (r != ISD_SYNTH_REALISED)
			verdict = ISD_SYNTH_UNDECIDED;
	}
	return verdict;
}

/* Two branches with a free constant, f and g, where f vanishes somewhere
 * on the imaginary axis (axis_zero): f's function is its pole terms F plus
 * its constant a, and a + F(j x0) = 0 at that x0 > 0, so x0 is a positive
 * root of Im F(jx) = 0 and a = -Re F(j x0); g takes what is left of T's
 * value at infinity.  Each root is decided in turn (as axis_pin). */
static int two_free(struct split *sp, int sel[][MAXPOLE], const int *ns, double *ci, double *cim,
                    size_t f, size_t g, double rest, double restm)
{
	struct xrat y;
	branch_function(sp->u, sel[f], ns[f], sp->plan[f].pole0, sp->r0, sp->r0m,
	                sp->plan[f].poleinf, sp->b, sp->bm, 0.0, 0.0, sp->infl, &y);
	struct xpoly re, im;
	axis_parts(&y, &re, &im);
	double u[ISD_POLY_MAXDEG], uerr[ISD_POLY_MAXDEG];
	int nu;
	if (!positive_roots(&im, u, uerr, &nu))
		return ISD_SYNTH_UNDECIDED;
	if (nu == 0) {
		sp->cx->why = "no frequency where a branch that must vanish there can";
		return ISD_SYNTH_EXCLUDED;
	}
	int verdict = ISD_SYNTH_EXCLUDED;
	for (int r = 0; r < nu && verdict != ISD_SYNTH_REALISED; ++r) {
		double x0, fm;
		double complex F;
		if (!at_root(&y, u[r], uerr[r], &F, &x0, &fm)) {
			verdict = ISD_SYNTH_UNDECIDED;
			continue;
		}
		double a = -creal(F), am = fm + fabs(a) * uerr[r];
		ci[f] = a;
		cim[f] = am;
		ci[g] = rest - a;
		cim[g] = restm + am + fabs(a);
		int got = decide_branches(sp, sel, ns, ci, cim);
		if (got != ISD_SYNTH_EXCLUDED)
			verdict = got;
	}
	return verdict;
}

/* Decide the branches for the partition in sp->owner. */
static int decide_partition(struct split *sp)
{
	int sel[ISD_LAYOUT_MAXELEM][MAXPOLE], ns[ISD_LAYOUT_MAXELEM] = {0};
	double ci[ISD_LAYOUT_MAXELEM] = {0}, cim[ISD_LAYOUT_MAXELEM] = {0};
	for (int k = 0; k < sp->nu; ++k)
		sel[sp->owner[k]][ns[sp->owner[k]]++] = k;
	/* the constants: pinned ones first, the free one takes the rest */
	double sum = 0, summ = sp->cm;
	size_t free_branch = sp->nk, second = sp->nk;
	for (size_t i = 0; i < sp->nk; ++i) {
		if (sp->plan[i].constant == 1) { /* minus the pole terms at 0 */
			for (int k = 0; k < ns[i]; ++k) {
				const struct pole_unit *q = &sp->u[sel[i][k]];
				ci[i] += q->w * creal(q->r / q->p);
				cim[i] += q->w * (q->rm + sp->infl * cabs(q->r)) / cabs(q->p);
			}
		} else if (sp->plan[i].constant == 2) {
			if (second < sp->nk)
				return ISD_SYNTH_UNDECIDED; /* three free constants */
			if (free_branch < sp->nk)
				second = i;
			else
				free_branch = i;
			continue;
		}
		sum += ci[i];
		summ += cim[i] + fabs(ci[i]);
	}
	if (second < sp->nk) { /* two free constants: one may be pinned */
		const struct isd_layout *l = sp->cx->l;
		if (axis_zero(l, sp->kids[free_branch], sp->dm))
			return two_free(sp, sel, ns, ci, cim, free_branch, second, sp->c - sum,
			                summ + fabs(sp->c));
		if (axis_zero(l, sp->kids[second], sp->dm))
			return two_free(sp, sel, ns, ci, cim, second, free_branch, sp->c - sum,
			                summ + fabs(sp->c));
		return ISD_SYNTH_UNDECIDED;
	}
	if (free_branch < sp->nk) {
		ci[free_branch] = sp->c - sum;
		cim[free_branch] = summ + fabs(sp->c);
	} else if (fabs(sp->c - sum) > EX_MARGIN * (summ + fabs(sp->c))) {
		sp->cx->why = "the branches' values at infinity do not add up to Q's";
		return ISD_SYNTH_EXCLUDED;
	}
	return decide_branches(sp, sel, ns, ci, cim);
}

/* Every partition of the units k.. over the branches' remaining needs. */
static void partitions(struct split *sp, int k, int *left)
{
	if (sp->realised)
		return;
	if (k == sp->nu) {
		sp->cx->why = NULL;
		int r = decide_partition(sp);
		++sp->tried;
		/* the rounding the margins allow can pass a wrong partition on
		 * poorly conditioned poles: one whose branches do not add up to T
		 * is no verdict, and the others are tried */
		if (r == ISD_SYNTH_REALISED && !sum_matches(sp->cx, sp->kids, sp->nk, sp->t, sp->dm))
			r = ISD_SYNTH_UNDECIDED;
		if (r == ISD_SYNTH_REALISED) {
			sp->realised = true;
			memcpy(sp->v, sp->cx->v, sizeof sp->v);
		} else if (r == ISD_SYNTH_UNDECIDED) {
			sp->any_undecided = true;
		} else {
			sp->why = sp->cx->why;
		}
		return;
	}
	for (size_t i = 0; i < sp->nk && !sp->realised; ++i) {
		if (left[i] < sp->u[k].w)
			continue;
		left[i] -= sp->u[k].w;
		sp->owner[k] = (int)i;
		partitions(sp, k + 1, left);
		left[i] += sp->u[k].w;
	}
}

static int split_sum(struct ctx *cx, const size_t *kids, size_t nk, const struct xrat *t,
                     enum dom dm)
{
	if (nk > ISD_LAYOUT_MAXELEM)
		return ISD_SYNTH_UNDECIDED;
	struct split sp;
	memset(&sp, 0, sizeof sp);
	sp.cx = cx;
	sp.t = t;
	sp.kids = kids;
	sp.nk = nk;
	sp.dm = dm;
	/* T's degree is certain (its top coefficients clear, its powers of s
	 * exact after fix_order), and n and d have no common factor: Q has
	 * none, and subtracting a branch's term or inverting makes none */
	if (!clear(&t->n, t->n.deg) || !clear(&t->d, t->d.deg))
		return ISD_SYNTH_UNDECIDED;
	int z = low_exact(&t->d);
	if (z > 1 || t->n.deg > t->d.deg + 1)
		return ISD_SYNTH_UNDECIDED; /* not positive real: left to the others */
	int deg = t->n.deg > t->d.deg ? t->n.deg : t->d.deg, count = 0, n0 = 0, ninf = 0, needs = 0;
	bool has_inf = t->n.deg == t->d.deg + 1;
	int left[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < nk; ++i) {
		struct branch_plan *pl = &sp.plan[i];
		int rc = reactive_count(cx->l, kids[i]);
		int o0 = order_in(cx->l, kids[i], true, dm), oinf = order_in(cx->l, kids[i], false, dm);
		count += rc;
		pl->pole0 = o0 == -1;
		pl->poleinf = oinf == 1;
		n0 += pl->pole0;
		ninf += pl->poleinf;
		pl->need = rc - pl->pole0 - pl->poleinf;
		pl->constant = oinf < 0 ? 0 : o0 > 0 ? 1 : 2;
		left[i] = pl->need;
		needs += pl->need;
		if (pl->need < 0)
			return ISD_SYNTH_UNDECIDED;
	}
	if (deg != count || n0 != z || ninf != (int)has_inf || needs != t->d.deg - z)
		return ISD_SYNTH_UNDECIDED; /* not tight: branches may share poles */
	if (!pole_units(t, z, sp.u, &sp.nu, &sp.infl))
		return ISD_SYNTH_UNDECIDED;
	sp.infl = fmax(1.0, sp.infl / 1e-16);
	/* the polynomial part b s + c and the residue at 0 */
	const struct xpoly *n = &t->n, *d = &t->d;
	double dl = d->c[d->deg];
	if (has_inf) {
		sp.b = n->c[n->deg] / dl;
		sp.bm = (n->m[n->deg] + fabs(sp.b) * d->m[d->deg]) / fabs(dl);
		sp.c = (n->c[n->deg - 1] - sp.b * d->c[d->deg - 1]) / dl;
		sp.cm = (n->m[n->deg - 1] + (sp.bm + fabs(sp.b)) * d->m[d->deg - 1] +
		         fabs(sp.c) * d->m[d->deg]) / fabs(dl);
	} else if (n->deg == d->deg) {
		sp.c = n->c[n->deg] / dl;
		sp.cm = (n->m[n->deg] + fabs(sp.c) * d->m[d->deg]) / fabs(dl);
	}
	if (z == 1) {
		/* residue at 0: n(0) / d'(0) */
		sp.r0 = n->c[0] / d->c[1];
		sp.r0m = (n->m[0] + fabs(sp.r0) * d->m[1]) / fabs(d->c[1]);
	}
	partitions(&sp, 0, left);
	if (sp.realised) {
		memcpy(cx->v, sp.v, sizeof sp.v);
		return ISD_SYNTH_REALISED;
	}
	if (sp.any_undecided) {
		cx->why = NULL;
		return ISD_SYNTH_UNDECIDED;
	}
	/* one partition: its own witness; several: each had one */
	cx->why = sp.tried == 1 && sp.why ? sp.why
	                                  : "no partition of Q's poles among the branches is realised";
	return ISD_SYNTH_EXCLUDED;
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

/* The second tool, for a layout the extraction leaves undecided: the
 * leading coefficients of Q at 0 and at infinity pin the values of the
 * elements that alone carry a node's extreme order there (followed down
 * the tree, inverting at each change of domain); when at most two values
 * are left free, the coefficient equations N_L(x) D_Q - D_L(x) N_Q = 0 of
 * the layout's uncancelled admittance N_L/D_L (multilinear in the values)
 * are solved by elimination: for two unknowns x, y each equation is
 * P(x) + R(x) y, and any common solution of two of them has
 * P_i R_j - P_j R_i = 0, a quadratic in x (likewise in y), so the
 * candidates are at most two positive roots of each; every candidate is
 * checked on every equation. */

/* A polynomial in s whose coefficients are multilinear in at most two
 * unknowns: c[i][mask], mask bit u for unknown u; bounds alike. */
struct mpoly {
	int deg;
	double c[XD + 1][4], m[XD + 1][4];
};

static void mp_zero(struct mpoly *p)
{
	memset(p, 0, sizeof *p);
}

/* out = a b (the unknowns of a and b are disjoint); false on overflow. */
static bool mp_mul(const struct mpoly *a, const struct mpoly *b, struct mpoly *out)
{
	struct mpoly r;
	mp_zero(&r);
	if (a->deg + b->deg > XD)
		return false;
	r.deg = a->deg + b->deg;
	for (int i = 0; i <= a->deg; ++i)
		for (int j = 0; j <= b->deg; ++j)
			for (int ma = 0; ma < 4; ++ma)
				for (int mb = 0; mb < 4; ++mb) {
					if ((ma & mb) || (a->c[i][ma] == 0.0 && a->m[i][ma] == 0.0) ||
					    (b->c[j][mb] == 0.0 && b->m[j][mb] == 0.0))
						continue;
					r.c[i + j][ma | mb] += a->c[i][ma] * b->c[j][mb];
					r.m[i + j][ma | mb] += a->m[i][ma] * b->m[j][mb];
				}
	*out = r;
	return true;
}
static void mp_add(struct mpoly *a, const struct mpoly *b)
{
	for (int i = a->deg + 1; i <= b->deg; ++i)
		for (int k = 0; k < 4; ++k)
			a->c[i][k] = a->m[i][k] = 0.0;
	if (b->deg > a->deg)
		a->deg = b->deg;
	for (int i = 0; i <= b->deg; ++i)
		for (int k = 0; k < 4; ++k) {
			a->c[i][k] += b->c[i][k];
			a->m[i][k] += b->m[i][k];
		}
}

struct lim {
	struct ctx *cx;
	bool known[ISD_LAYOUT_MAXELEM];
	double vm[ISD_LAYOUT_MAXELEM]; /* bounds of the pinned values */
	int unknown[ISD_LAYOUT_MAXELEM]; /* parameter -> unknown index, or -1 */
	bool excluded;
};

/* Pin down from node j, whose function in domain dm has order o at the
 * end (at0) with leading coefficient L (bound Lm). */
static void limit_pin(struct lim *lm, size_t j, enum dom dm, bool at0, int o, double L, double Lm)
{
	const struct isd_layout *l = lm->cx->l;
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0) {
		size_t p = lm->cx->pidx[j];
		enum form f = form_of(nd->kind, dm);
		int fo = f == POLE0 ? -1 : f == CONST ? 0 : 1;
		if (fo != o)
			return; /* not this element's term: no information */
		if (L < -EX_MARGIN * Lm) {
			lm->excluded = true;
			lm->cx->why = "a leading coefficient is negative";
			return;
		}
		if (!(L > EX_MARGIN * Lm))
			return;
		double v = dm == ADM ? L : 1 / L, vm = dm == ADM ? Lm : Lm / (L * L);
		if (lm->known[p] && fabs(v - lm->cx->v[p]) > EX_MARGIN * (vm + lm->vm[p])) {
			lm->excluded = true;
			lm->cx->why = "the values at 0 and at infinity pin one element differently";
			return;
		}
		lm->known[p] = true;
		lm->cx->v[p] = v;
		lm->vm[p] = vm;
		return;
	}
	enum dom own = nd->kind == ISD_NET_PARALLEL ? ADM : IMP;
	if (own != dm) {
		o = -o;
		Lm = Lm / (L * L);
		L = 1 / L;
	}
	size_t hit = nd->nkids, count = 0;
	for (size_t i = 0; i < nd->nkids; ++i)
		if (order_in(l, nd->kid[i], at0, own) == o) {
			hit = i;
			++count;
		}
	if (count == 1)
		limit_pin(lm, nd->kid[hit], own, at0, o, L, Lm);
}

/* The uncancelled admittance N/D of the subtree at j, multilinear in the
 * unknowns; false on overflow. */
static bool mp_admittance(const struct lim *lm, size_t j, struct mpoly *N, struct mpoly *D)
{
	const struct isd_layout *l = lm->cx->l;
	const struct isd_layout_node *nd = &l->node[j];
	mp_zero(N);
	mp_zero(D);
	if (nd->nkids == 0) {
		size_t p = lm->cx->pidx[j];
		isd_exact_leaf(nd->kind, lm->unknown[p], lm->cx->v[p], lm->vm[p], &N->c[0][0],
		               &N->m[0][0], &N->deg, &D->c[0][0], &D->m[0][0], &D->deg, 4);
		return true;
	}
	bool par = nd->kind == ISD_NET_PARALLEL;
	for (size_t i = 0; i < nd->nkids; ++i) {
		struct mpoly n, d, t1, t2;
		if (!mp_admittance(lm, nd->kid[i], &n, &d))
			return false;
		if (i == 0) {
			*N = n;
			*D = d;
			continue;
		}
		/* parallel: N/D + n/d = (N d + n D) / (D d); series: the
		 * impedances D/N + d/n = (D n + d N) / (N n) */
		if (!mp_mul(N, &d, &t1) || !mp_mul(&n, D, &t2))
			return false;
		mp_add(&t1, &t2);
		if (par) {
			if (!mp_mul(D, &d, D))
				return false;
			*N = t1;
		} else {
			if (!mp_mul(N, &n, N))
				return false;
			*D = t1;
		}
	}
	return true;
}

/* Whether the branches kids[0..nk), at the values pinned in cx, sum to T
 * (in domain dm) within EX_MARGIN relative at the witness points: the
 * check of a partition the margins let through (the caller verifies the
 * whole network on its grid in any case). */
static bool sum_matches(struct ctx *cx, const size_t *kids, size_t nk, const struct xrat *t,
                        enum dom dm)
{
	struct lim lm;
	memset(&lm, 0, sizeof lm);
	lm.cx = cx;
	for (size_t p = 0; p < ISD_LAYOUT_MAXELEM; ++p)
		lm.unknown[p] = -1;
	struct xpoly bn[ISD_LAYOUT_MAXELEM], bd[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < nk; ++i) {
		struct mpoly N, D;
		if (!mp_admittance(&lm, kids[i], &N, &D))
			return false;
		struct xpoly *num = dm == ADM ? &bn[i] : &bd[i], *den = dm == ADM ? &bd[i] : &bn[i];
		memset(num, 0, sizeof *num);
		memset(den, 0, sizeof *den);
		num->deg = N.deg;
		den->deg = D.deg;
		for (int k = 0; k <= N.deg; ++k)
			num->c[k] = N.c[k][0];
		for (int k = 0; k <= D.deg; ++k)
			den->c[k] = D.c[k][0];
	}
	for (int k = -EX_SPAN; k <= EX_SPAN; ++k) {
		double x = pow(10.0, k), mag;
		double complex want = xeval(&t->n, x, &mag) / xeval(&t->d, x, &mag), have = 0;
		for (size_t i = 0; i < nk; ++i)
			have += xeval(&bn[i], x, &mag) / xeval(&bd[i], x, &mag);
		if (!(cabs(have - want) <= EX_MARGIN * cabs(want)))
			return false;
	}
	return true;
}

/* An equation a + b x + c y + d x y (index by mask) and its bound. */
struct eqn {
	double c[4], m[4];
};

static double eq_at(const struct eqn *e, double x, double y, double *bound)
{
	*bound = e->m[0] + e->m[1] * fabs(x) + e->m[2] * fabs(y) + e->m[3] * fabs(x * y);
	return e->c[0] + e->c[1] * x + e->c[2] * y + e->c[3] * x * y;
}

/* The positive roots of r0 + r1 z + r2 z^2 (bounds m): *nr of them in z;
 * false when they cannot be told apart from rounding (a coefficient, the
 * discriminant or a root within the margin). */
static bool quad_roots(const double *r, const double *m, double *z, int *nr)
{
	*nr = 0;
	bool c2 = fabs(r[2]) > EX_MARGIN * m[2], c1 = fabs(r[1]) > EX_MARGIN * m[1];
	if (!c2) {
		if (r[2] != 0.0 || !c1)
			return false;
		double root = -r[0] / r[1], rm = (m[0] + fabs(root) * m[1]) / fabs(r[1]);
		if (fabs(root) <= EX_MARGIN * rm)
			return false;
		if (root > 0)
			z[(*nr)++] = root;
		return true;
	}
	double disc = r[1] * r[1] - 4 * r[0] * r[2], dm = m[1] * m[1] + 4 * m[0] * m[2];
	if (fabs(disc) <= EX_MARGIN * dm)
		return false; /* a double root, or nearly */
	if (disc < 0)
		return true; /* no real root */
	double sq = sqrt(disc), q = -0.5 * (r[1] + (r[1] >= 0 ? sq : -sq));
	double roots[2] = {q / r[2], r[0] / q};
	for (int k = 0; k < 2; ++k) {
		double rm = (m[0] + fabs(roots[k]) * m[1] + roots[k] * roots[k] * m[2]) /
		            (fabs(r[1]) + 2 * fabs(r[2] * roots[k]) + 1e-300);
		if (!isfinite(roots[k]) || fabs(roots[k]) <= EX_MARGIN * rm)
			return false;
		if (roots[k] > 0)
			z[(*nr)++] = roots[k];
	}
	return true;
}

/* The quadratic in x (elim = y) or y (elim = x) that two equations give
 * when the other unknown is eliminated: P_i R_j - P_j R_i with E = P + R w. */
static void eliminant(const struct eqn *a, const struct eqn *b, bool in_x, double *r, double *m)
{
	/* in x: P = c0 + c1 x, R = c2 + c3 x; in y: P = c0 + c2 y, R = c1 + c3 y */
	int p1 = in_x ? 1 : 2, r0 = in_x ? 2 : 1;
	double P[2][2] = {{a->c[0], a->c[p1]}, {b->c[0], b->c[p1]}};
	double R[2][2] = {{a->c[r0], a->c[3]}, {b->c[r0], b->c[3]}};
	double PM[2][2] = {{a->m[0], a->m[p1]}, {b->m[0], b->m[p1]}};
	double RM[2][2] = {{a->m[r0], a->m[3]}, {b->m[r0], b->m[3]}};
	for (int k = 0; k < 3; ++k)
		r[k] = m[k] = 0.0;
	for (int i = 0; i < 2; ++i)
		for (int j = 0; j < 2; ++j) {
			r[i + j] += P[0][i] * R[1][j] - P[1][i] * R[0][j];
			m[i + j] += PM[0][i] * RM[1][j] + PM[1][i] * RM[0][j];
		}
}

/* Candidates for one unknown from the first pair of equations whose
 * eliminant has roots that can be trusted (its degree certain, no double
 * root, none within the margin of 0): every solution of the system is
 * among them; false when no pair has. */
static bool candidates(const struct eqn *e, int ne, bool in_x, double *z, int *nz)
{
	for (int i = 0; i < ne; ++i)
		for (int j = i + 1; j < ne; ++j) {
			double r[3], m[3];
			eliminant(&e[i], &e[j], in_x, r, m);
			if (quad_roots(r, m, z, nz))
				return true;
		}
	return false;
}

/* The expression of the leading coefficient of the subtree at j at one
 * end (in its own domain): the sum of those of the branches of extreme
 * order, a branch of the other domain inverted, an element its value;
 * written into buf as text (false when it does not fit). */
static bool lead_expr(const struct isd_layout *l, const size_t *pidx, size_t j, bool at0,
                      char *buf, size_t n)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0)
		return (size_t)snprintf(buf, n, "v%zu", pidx[j]) < n;
	enum dom own = nd->kind == ISD_NET_PARALLEL ? ADM : IMP;
	int o = order_in(l, j, at0, own);
	size_t len = (size_t)snprintf(buf, n, "(");
	for (size_t i = 0; i < nd->nkids && len < n; ++i) {
		size_t k = nd->kid[i];
		if (order_in(l, k, at0, own) != o)
			continue;
		bool inv = l->node[k].nkids > 0;
		len += (size_t)snprintf(buf + len, n - len, "%s", inv ? "1/" : "+");
		if (len >= n || !lead_expr(l, pidx, k, at0, buf + len, n - len))
			return false;
		len += strlen(buf + len);
	}
	return len + 1 < n && (size_t)snprintf(buf + len, n - len, ")") < n - len;
}

/* The leading coefficient of T at one end when its order is certain. */
static bool lead_of(const struct xrat *t, bool at0, int *o, double *L, double *Lm)
{
	int cn = at0 ? low_clear(&t->n) : top_clear(&t->n), cd = at0 ? low_clear(&t->d) : top_clear(&t->d);
	if (cn < 0 || cd < 0 ||
	    (at0 ? low_exact(&t->n) != cn || low_exact(&t->d) != cd : t->n.deg != cn || t->d.deg != cd))
		return false;
	*o = cn - cd;
	*L = t->n.c[cn] / t->d.c[cd];
	*Lm = (t->n.m[cn] + fabs(*L) * t->d.m[cd]) / fabs(t->d.c[cd]);
	return true;
}

/* The same expression at both ends (as for P(D,S(D,P(I,S))): c1 + c2 at
 * 0 and at infinity) needs the same leading coefficient there: whether Q's
 * clearly differ. */
static bool same_lead_witness(struct ctx *cx, const struct xrat *t)
{
	char e0[256], einf[256];
	int o0, oinf;
	double L0, Lm0, Linf, Lminf;
	if (lead_expr(cx->l, cx->pidx, 0, true, e0, sizeof e0) &&
	    lead_expr(cx->l, cx->pidx, 0, false, einf, sizeof einf) && !strcmp(e0, einf) &&
	    lead_of(t, true, &o0, &L0, &Lm0) && lead_of(t, false, &oinf, &Linf, &Lminf) &&
	    o0 == oinf && fabs(L0 - Linf) > EX_MARGIN * (Lm0 + Lminf)) {
		cx->why = "the layout has the same leading coefficient at 0 and at infinity, and Q not";
		return true;
	}
	return false;
}

/* The coefficient equations E = N D_Q - D N_Q of the layout's admittance
 * N/D against T: e[0 .. *ne); false when they do not fit. */
static bool equations(const struct mpoly *N, const struct mpoly *D, const struct xrat *t,
                      struct eqn *e, int cap, int *ne)
{
	int top = N->deg + t->d.deg > D->deg + t->n.deg ? N->deg + t->d.deg : D->deg + t->n.deg;
	if (top + 1 > cap)
		return false;
	memset(e, 0, (size_t)(top + 1) * sizeof *e);
	for (int i = 0; i <= N->deg; ++i)
		for (int j = 0; j <= t->d.deg; ++j)
			for (int k = 0; k < 4; ++k) {
				e[i + j].c[k] += N->c[i][k] * t->d.c[j];
				e[i + j].m[k] += N->m[i][k] * t->d.m[j];
			}
	for (int i = 0; i <= D->deg; ++i)
		for (int j = 0; j <= t->n.deg; ++j)
			for (int k = 0; k < 4; ++k) {
				e[i + j].c[k] -= D->c[i][k] * t->n.c[j];
				e[i + j].m[k] += D->m[i][k] * t->n.m[j];
			}
	*ne = top + 1;
	return true;
}

/* The third tool (synthesis_box.h) on the nu values lm leaves free. */
static int boxes(struct ctx *cx, const struct lim *lm, const struct xrat *t, int nu)
{
	struct isd_box_values x = {
		.param = cx->pidx, .unknown = lm->unknown, .v = cx->v, .vm = lm->vm, .nu = nu};
	struct isd_box_poly n = {t->n.deg, t->n.c, t->n.m}, d = {t->d.deg, t->d.c, t->d.m};
	return (int)isd_box_decide(cx->l, &x, n, d, cx->boxes, &cx->why);
}

static int eliminate(struct ctx *cx, const struct xrat *t)
{
	if (same_lead_witness(cx, t))
		return ISD_SYNTH_EXCLUDED;
	struct lim lm;
	memset(&lm, 0, sizeof lm);
	lm.cx = cx;
	const struct isd_layout *l = cx->l;
	for (int end = 0; end < 2 && !lm.excluded; ++end) {
		bool at0 = end == 0;
		int cn = at0 ? low_clear(&t->n) : top_clear(&t->n), cd = at0 ? low_clear(&t->d) : top_clear(&t->d);
		if (cn < 0 || cd < 0)
			continue;
		int o = cn - cd;
		/* the leading coefficient counts only when the order is certain */
		if ((at0 ? low_exact(&t->n) != cn || low_exact(&t->d) != cd
		         : t->n.deg != cn || t->d.deg != cd) ||
		    o != order_in(l, 0, at0, ADM))
			continue;
		double L = t->n.c[cn] / t->d.c[cd];
		double Lm = (t->n.m[cn] + fabs(L) * t->d.m[cd]) / fabs(t->d.c[cd]);
		limit_pin(&lm, 0, ADM, at0, o, L, Lm);
	}
	if (lm.excluded)
		return ISD_SYNTH_EXCLUDED;
	int nu = 0, which[2] = {0, 0};
	for (size_t p = 0; p < l->nparams; ++p) {
		lm.unknown[p] = -1;
		if (!lm.known[p]) {
			if (nu < 2)
				which[nu] = (int)p;
			lm.unknown[p] = nu++;
		}
	}
	if (nu > 2)
		return boxes(cx, &lm, t, nu);
	struct mpoly N, D;
	if (!mp_admittance(&lm, 0, &N, &D))
		return ISD_SYNTH_UNDECIDED;
	struct eqn e[2 * XD + 2];
	int ne;
	if (!equations(&N, &D, t, e, 2 * XD + 2, &ne))
		return ISD_SYNTH_UNDECIDED;
	double xs[2] = {0}, ys[2] = {0};
	int nx = 1, ny = 1;
	if (nu == 2 && (!candidates(e, ne, true, xs, &nx) || !candidates(e, ne, false, ys, &ny)))
		return boxes(cx, &lm, t, nu);
	if (nu == 1) { /* E = a + b x: x = -a/b from the first equation with b clear */
		int i = 0;
		while (i < ne && !(fabs(e[i].c[1]) > EX_MARGIN * e[i].m[1]))
			++i;
		if (i == ne)
			return boxes(cx, &lm, t, nu);
		xs[0] = -e[i].c[0] / e[i].c[1];
		double rm = (e[i].m[0] + fabs(xs[0]) * e[i].m[1]) / fabs(e[i].c[1]);
		if (fabs(xs[0]) <= EX_MARGIN * rm)
			return boxes(cx, &lm, t, nu);
		nx = xs[0] > 0; /* the only solution of that equation */
	}
	/* every candidate against every equation */
	int found = 0;
	double fx = 0, fy = 0;
	for (int a = 0; a < nx; ++a)
		for (int b = 0; b < ny; ++b) {
			bool fails = false;
			for (int i = 0; i < ne && !fails; ++i) {
				double bound, r = eq_at(&e[i], xs[a], ys[b], &bound);
				fails = fabs(r) > EX_MARGIN * bound;
			}
			if (!fails) {
				++found;
				fx = xs[a];
				fy = ys[b];
			}
		}
	if (found == 0) {
		cx->why = "no positive solution of the coefficient equations";
		return ISD_SYNTH_EXCLUDED;
	}
	if (found > 1)
		return ISD_SYNTH_UNDECIDED;
	/* an unknown stands for the element's admittance coefficient */
	if (nu >= 1)
		cx->v[which[0]] = fx;
	if (nu == 2)
		cx->v[which[1]] = fy;
	return ISD_SYNTH_REALISED;
}

static enum isd_synth_verdict decide_sp(const struct isd_layout *l, const struct isd_rat *Q,
                                        double w0, double q0, double *values, const char **why,
                                        long budget);

/* cx for layout l and t = q(x) = Q(w0 x) / q0; false when Q does not fit
 * or has no scale. */
static bool setup(struct ctx *cx, const struct isd_layout *l, const struct isd_rat *Q, double w0,
                  double q0, struct xrat *t)
{
	memset(cx, 0, sizeof *cx);
	cx->l = l;
	if (Q->num.deg > XD || Q->den.deg > XD || !(w0 > 0) || !(q0 > 0))
		return false;
	for (size_t j = 0, p = 0; j < l->nnodes; ++j)
		if (l->node[j].nkids == 0)
			cx->pidx[j] = p++;
	memset(t, 0, sizeof *t);
	t->n.deg = Q->num.deg;
	t->d.deg = Q->den.deg;
	double pw = 1;
	for (int i = 0; i <= XD; ++i, pw *= w0) {
		if (i <= t->n.deg)
			t->n.m[i] = fabs(t->n.c[i] = Q->num.c[i] * pw / q0);
		if (i <= t->d.deg)
			t->d.m[i] = fabs(t->d.c[i] = Q->den.c[i] * pw);
	}
	return true;
}

/* A bridge is decided through its series–parallel forms (bridge_wye.h),
 * which realise exactly what it realises: the first form decided decides
 * it, its values mapped back to the bridge's. */
static enum isd_synth_verdict decide_bridge(const struct isd_layout *l, const struct isd_rat *Q,
                                            double w0, double q0, double *values,
                                            const char **why, long budget)
{
	struct isd_wye forms[ISD_WYE_FORMS];
	size_t nf = isd_wye_forms(l, forms);
	for (size_t f = 0; f < nf; ++f) {
		double sp[ISD_LAYOUT_MAXELEM];
		enum isd_synth_verdict v = decide_sp(&forms[f].sp, Q, w0, q0, sp, why, budget);
		if (v == ISD_SYNTH_EXCLUDED)
			return v;
		if (v == ISD_SYNTH_REALISED) {
			isd_wye_from_sp(&forms[f], sp, values);
			return v;
		}
	}
	/* no form decides it: the boxes, every value free (the pins of
	 * eliminate() follow series-parallel orders, which a bridge node has
	 * not) */
	struct ctx cx;
	struct xrat t;
	if (!setup(&cx, l, Q, w0, q0, &t)) {
		if (why)
			*why = NULL;
		return ISD_SYNTH_UNDECIDED;
	}
	cx.boxes = budget;
	struct lim lm;
	memset(&lm, 0, sizeof lm);
	lm.cx = &cx;
	for (size_t p = 0; p < l->nparams; ++p)
		lm.unknown[p] = (int)p;
	int v = boxes(&cx, &lm, &t, (int)l->nparams);
	if (why)
		*why = cx.why;
	return (enum isd_synth_verdict)v;
}

enum isd_synth_verdict isd_synth_exact_boxes(const struct isd_layout *l, const struct isd_rat *Q,
                                             double w0, double q0, double *values,
                                             const char **why, long budget)
{
	return isd_layout_has_bridge(l) ? decide_bridge(l, Q, w0, q0, values, why, budget)
	                                : decide_sp(l, Q, w0, q0, values, why, budget);
}

enum isd_synth_verdict isd_synth_exact(const struct isd_layout *l, const struct isd_rat *Q,
                                       double w0, double q0, double *values, const char **why)
{
	return isd_synth_exact_boxes(l, Q, w0, q0, values, why, ISD_BOX_BUDGET);
}

static enum isd_synth_verdict decide_sp(const struct isd_layout *l, const struct isd_rat *Q,
                                        double w0, double q0, double *values, const char **why,
                                        long budget)
{
	struct ctx cx;
	struct xrat t;
	if (why)
		*why = NULL;
	if (!setup(&cx, l, Q, w0, q0, &t))
		return ISD_SYNTH_UNDECIDED;
	cx.boxes = budget;
	int v = decide_node(&cx, 0, t, ADM);
	if (v == ISD_SYNTH_UNDECIDED) {
		memset(cx.v, 0, sizeof cx.v);
		v = eliminate(&cx, &t);
	}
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
