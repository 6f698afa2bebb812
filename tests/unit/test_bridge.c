/* Unit tests: the bridge network (isd_net_bridge, src/core/network.c) and
 * the bridge layouts (isd_layouts_bridges, src/core/layouts_bridge.c).
 * The reference for Q(s) is the nodal analysis solved numerically: the
 * branch admittances evaluated from the tree at s, the 2 x 2 nodal
 * equations of the inner nodes solved by Gaussian elimination with
 * pivoting, the terminal current summed from the two branches at
 * terminal 1 (no use of the closed form of network.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "isd/layouts.h"
#include "isd/network.h"
#include "net_reference.h"
#include "rng.h"
#include "tap.h"

static struct isd_diag dg;

/* Over 81 frequencies from 0.1 to 1000 rad/s. */
static double max_rel(const struct isd_rat *a, const struct isd_rat *b)
{
	return max_rel_over(a, b, 80);
}

TEST_RNG(0x2545f4914f6cdd1dull)

static struct isd_net *element(int kind, double v)
{
	struct isd_net *n = NULL;
	enum isd_status st = kind == 0 ? isd_net_spring(v, &n, &dg)
	                     : kind == 1 ? isd_net_damper(v, &n, &dg)
	                                 : isd_net_inerter(v, &n, &dg);
	return st ? NULL : n;
}

/* A random network of 1 to 3 elements, values 0.2 .. 5 times a scale
 * per kind (springs 1e4 N/m, dampers 1e3 N*s/m, inerters 1e2 kg). */
static struct isd_net *random_net(void)
{
	static const double scale[] = {1e4, 1e3, 1e2};
	int n = 1 + (int)(unif() * 3);
	struct isd_net *acc = NULL;
	for (int i = 0; i < n; ++i) {
		int k = (int)(unif() * 3);
		struct isd_net *e = element(k, scale[k] * exp(3.2 * unif() - 1.6));
		if (!acc) {
			acc = e;
			continue;
		}
		struct isd_net *two[2] = {acc, e}, *j = NULL;
		if ((unif() < 0.5 ? isd_net_series(two, 2, &j, &dg) : isd_net_parallel(two, 2, &j, &dg)))
			j = NULL;
		isd_net_unref(acc);
		isd_net_unref(e);
		acc = j;
	}
	return acc;
}

static struct isd_net *make_bridge(struct isd_net *const *k)
{
	struct isd_net *n = NULL;
	return isd_net_bridge(k, &n, &dg) ? NULL : n;
}

/* The same network with every value multiplied by t: its admittance is
 * t times the original. */
static struct isd_net *scaled(const struct isd_net *n, double t)
{
	enum isd_net_kind k = isd_net_kind(n);
	if (k <= ISD_NET_INERTER)
		return element((int)k, isd_net_value(n) * t);
	size_t nk = isd_net_nkids(n);
	struct isd_net *kids[8] = {0}, *out = NULL;
	for (size_t i = 0; i < nk; ++i)
		kids[i] = scaled(isd_net_kid(n, i), t);
	enum isd_status st = k == ISD_NET_BRIDGE   ? isd_net_bridge(kids, &out, &dg)
	                     : k == ISD_NET_SERIES ? isd_net_series(kids, nk, &out, &dg)
	                                           : isd_net_parallel(kids, nk, &out, &dg);
	for (size_t i = 0; i < nk; ++i)
		isd_net_unref(kids[i]);
	return st ? NULL : out;
}

static struct isd_net *pair(bool par, struct isd_net *x, struct isd_net *y)
{
	struct isd_net *k[2] = {x, y}, *n = NULL;
	if (par ? isd_net_parallel(k, 2, &n, &dg) : isd_net_series(k, 2, &n, &dg))
		return NULL;
	return n;
}

static void unref_all(struct isd_net **v, size_t n)
{
	for (size_t i = 0; i < n; ++i)
		isd_net_unref(v[i]);
}

/* How many digits evaluating p at s = jw may lose: sum |c_i| w^i over
 * |p(jw)|, the condition of the evaluation (>= 1). */
static double eval_condition(const struct isd_poly *p, double w)
{
	double terms = 0, wp = 1, re, im;
	for (int i = 0; i <= p->deg; ++i, wp *= w)
		terms += fabs(p->c[i]) * wp;
	isd_poly_eval(p, 0.0, w, &re, &im);
	return terms / hypot(re, im);
}

/* Q of the bridge against the nodal solution (in extended precision) at
 * s = jw from 0.1 to 1000 rad/s for random branches, nested bridges
 * included; the four symmetric orders; the denominator monic.  Q is a
 * ratio of polynomials, so near a zero of either on the axis digits go to
 * the evaluation, bridge or not (in 18,000 bridges the relative error
 * met 1e-11 and the evaluation's condition 8e4): the check is on the
 * error in units of the rounding the polynomials' coefficients account
 * for, eps (cond(num) + cond(den)), at most 40 in those bridges.  A wrong
 * coefficient, or a spurious cancellation of a common factor, is far
 * beyond it. */
#define ULPS_MAX 100.0
static void test_nodal(void)
{
	double worst = 0, worst_ulps = 0, worst_sym = 0;
	size_t built = 0, monic = 0, trials = 300;
	static const unsigned char sym[4][5] = {
		{0, 1, 2, 3, 4}, {2, 3, 0, 1, 4}, {1, 0, 3, 2, 4}, {3, 2, 1, 0, 4}};
	for (size_t t = 0; t < trials; ++t) {
		struct isd_net *k[5];
		for (int i = 0; i < 5; ++i)
			k[i] = random_net();
		if (t % 10 == 0) { /* a bridge as a branch */
			struct isd_net *inner[5];
			for (int i = 0; i < 5; ++i)
				inner[i] = random_net();
			isd_net_unref(k[t / 10 % 5]);
			k[t / 10 % 5] = make_bridge(inner);
			unref_all(inner, 5);
		}
		struct isd_net *br = make_bridge(k);
		if (br) {
			++built;
			const struct isd_rat *Q = isd_net_admittance(br);
			monic += isd_poly_lead(&Q->den) == 1.0;
			for (int i = 0; i <= 80; ++i) {
				double w = pow(10.0, -1.0 + 4.0 * i / 80.0);
				double complex want = eval_tree(br, I * w), got = eval_rat(Q, I * w);
				double e = cabs(got - want) / cabs(want),
				       u = e / (DBL_EPSILON * (eval_condition(&Q->num, w) +
				                               eval_condition(&Q->den, w)));
				worst = e > worst ? e : worst;
				worst_ulps = u > worst_ulps ? u : worst_ulps;
			}
			for (int g = 1; g < 4; ++g) {
				struct isd_net *p[5];
				for (int i = 0; i < 5; ++i)
					p[i] = k[sym[g][i]];
				struct isd_net *o = make_bridge(p);
				double e = o ? max_rel(isd_net_admittance(o), Q) : INFINITY;
				worst_sym = e > worst_sym ? e : worst_sym;
				isd_net_unref(o);
			}
		}
		isd_net_unref(br);
		unref_all(k, 5);
	}
	is_int((long)built, (long)trials, "every random bridge built");
	is_int((long)monic, (long)trials, "denominators monic");
	ok(worst_ulps <= ULPS_MAX,
	   "Q(jw) = the nodal solution within %g eps (cond(num) + cond(den)) (worst %.3g; "
	   "relative error %.3g)",
	   ULPS_MAX, worst_ulps, worst);
	ok(worst_sym <= 1e-12, "the four symmetric orders give one Q (worst %.3g)", worst_sym);
}

/* a d = b c: nothing flows in the arm, and the bridge is
 * parallel(series(a, c), series(b, d)) with the common factor cancelled
 * (the same degree). */
static void test_balanced(void)
{
	double worst = 0, worst_nodal = 0;
	size_t same_degree = 0, trials = 100;
	for (size_t t = 0; t < trials; ++t) {
		/* a/b = c/d: c, d scaled copies of a, b, or b, d of a, c */
		struct isd_net *a = random_net(), *b, *c, *d, *e = random_net(), *x0 = random_net();
		double r = exp(2 * unif() - 1);
		if (t % 2) {
			c = scaled(a, r);
			b = x0;
			d = scaled(b, r);
		} else {
			c = x0;
			b = scaled(a, r);
			d = scaled(c, r);
		}
		struct isd_net *k[5] = {a, b, c, d, e};
		struct isd_net *br = make_bridge(k);
		struct isd_net *s1 = pair(false, a, c), *s2 = pair(false, b, d);
		struct isd_net *sp = s1 && s2 ? pair(true, s1, s2) : NULL;
		if (br && sp) {
			const struct isd_rat *x = isd_net_admittance(br), *y = isd_net_admittance(sp);
			double m = max_rel(x, y);
			worst = m > worst ? m : worst;
			same_degree += x->num.deg == y->num.deg && x->den.deg == y->den.deg;
		} else {
			worst = INFINITY;
		}
		struct isd_net *all[] = {a, b, c, d, e, br, s1, s2, sp};
		unref_all(all, 9);
	}
	ok(worst <= 1e-11, "a balanced bridge is the bridge without its arm (worst %.3g)", worst);
	is_int((long)same_degree, (long)trials, "the arm's factor cancelled: the same degrees");
	/* balanced by elements: k1 b2 = k2 b1, a damper arm; against the
	 * nodal solution and the two resonators side by side */
	struct isd_net *k[5] = {element(0, 2e4), element(0, 5e4), element(2, 40), element(2, 100),
	                        element(1, 800)};
	struct isd_net *br = make_bridge(k), *s1 = pair(false, k[0], k[2]), *s2 = pair(false, k[1], k[3]);
	struct isd_net *sp = s1 && s2 ? pair(true, s1, s2) : NULL;
	for (int i = 0; br && i <= 40; ++i) {
		double complex sv = I * pow(10.0, -1.0 + 4.0 * i / 40.0);
		double complex ref = eval_tree(br, sv);
		double en = cabs(eval_rat(isd_net_admittance(br), sv) - ref) / cabs(ref);
		worst_nodal = en > worst_nodal ? en : worst_nodal;
	}
	ok(br && sp && worst_nodal <= 1e-12 &&
	   max_rel(isd_net_admittance(br), isd_net_admittance(sp)) <= 1e-13 &&
	   isd_net_admittance(br)->den.deg == 2,
	   "k1 b2 = k2 b1: two resonators of one frequency, degree 2 (nodal worst %.3g)", worst_nodal);
	struct isd_net *all[] = {k[0], k[1], k[2], k[3], k[4], br, s1, s2, sp};
	unref_all(all, 9);
}

/* e -> 0: parallel(series(a, c), series(b, d)); e -> infinity:
 * series(parallel(a, b), parallel(c, d)).  A damper arm 1e-11 and 1e11
 * times the branches' scale moves Q by about that fraction (more near a
 * branch's resonance, where its admittance is small or large). */
static void test_limits(void)
{
	double worst0 = 0, worstinf = 0;
	for (size_t t = 0; t < 100; ++t) {
		struct isd_net *k[5];
		for (int i = 0; i < 4; ++i)
			k[i] = random_net();
		struct isd_net *s1 = pair(false, k[0], k[2]), *s2 = pair(false, k[1], k[3]);
		struct isd_net *p1 = pair(true, k[0], k[1]), *p2 = pair(true, k[2], k[3]);
		struct isd_net *open = pair(true, s1, s2), *shorted = pair(false, p1, p2);
		k[4] = element(1, 1e-8);
		struct isd_net *b0 = make_bridge(k);
		isd_net_unref(k[4]);
		k[4] = element(1, 1e14);
		struct isd_net *binf = make_bridge(k);
		double e0 = b0 && open ? max_rel(isd_net_admittance(b0), isd_net_admittance(open)) : INFINITY;
		double einf = binf && shorted ? max_rel(isd_net_admittance(binf), isd_net_admittance(shorted))
		                              : INFINITY;
		worst0 = e0 > worst0 ? e0 : worst0;
		worstinf = einf > worstinf ? einf : worstinf;
		struct isd_net *all[] = {k[0], k[1], k[2], k[3], k[4], s1, s2, p1, p2, open, shorted, b0, binf};
		unref_all(all, 13);
	}
	ok(worst0 <= 1e-8, "arm e -> 0: parallel(series(a, c), series(b, d)) (worst %.3g)", worst0);
	ok(worstinf <= 1e-8, "arm e -> inf: series(parallel(a, b), parallel(c, d)) (worst %.3g)",
	   worstinf);
}

/* Static stiffness = lim s Q(s) as s -> 0 (s Q at s = 1e-9 rad/s), the
 * counts, the text, and the errors. */
static void test_queries(void)
{
	double worst = 0;
	for (size_t t = 0; t < 200; ++t) {
		struct isd_net *k[5];
		for (int i = 0; i < 5; ++i)
			k[i] = random_net();
		struct isd_net *br = make_bridge(k);
		double ks = br ? isd_net_static_stiffness(br) : NAN;
		double complex sq = br ? 1e-10 * eval_tree(br, 1e-10) : NAN;
		double e = fabs(ks - creal(sq)) / fmax(1e3, fabs(creal(sq)));
		worst = e > worst ? e : worst;
		isd_net_unref(br);
		unref_all(k, 5);
	}
	ok(worst <= 1e-9, "static stiffness = lim s Q(s) (worst %.3g)", worst);
	/* no spring path through p (a, c, e dampers): the springs b, d in series */
	struct isd_net *k[5] = {element(1, 100), element(0, 3000), element(2, 5), element(0, 6000),
	                        element(1, 50)};
	struct isd_net *br = make_bridge(k);
	ok(br && fabs(isd_net_static_stiffness(br) - 2000) < 1e-9, "springs b, d alone: 2000 N/m, got %g",
	   br ? isd_net_static_stiffness(br) : NAN);
	struct isd_net_counts c;
	if (br) {
		isd_net_count(br, &c);
		ok(c.springs == 2 && c.dampers == 2 && c.inerters == 1 && c.elements == 5 && c.depth == 2,
		   "counts 2 springs, 2 dampers, 1 inerter, depth 2");
		char buf[256];
		isd_net_snprint(buf, sizeof buf, br, 6);
		is_str(buf,
		       "bridge(damper(100 N*s/m), spring(3000 N/m), inerter(5 kg), spring(6000 N/m), "
		       "damper(50 N*s/m))",
		       "printed as bridge(a, b, c, d, e)");
		ok(isd_net_nkids(br) == 5 && isd_net_kid(br, 4) == k[4] &&
		   !strcmp(isd_net_kind_name(isd_net_kind(br)), "bridge"),
		   "five branches in order, kind \"bridge\"");
		const struct isd_net *v[8];
		ok(isd_net_elements(br, v, 8) == 5 && v[2] == k[2], "elements a..e left to right");
	}
	struct isd_net *missing[5] = {k[0], k[1], NULL, k[3], k[4]}, *n = (struct isd_net *)&dg;
	isd_diag_clear(&dg);
	is_int(isd_net_bridge(missing, &n, &dg), ISD_E_ARG, "a missing branch refused");
	ok(n == NULL && strstr(dg.msg, "branch c"), "naming it: %s", dg.msg);
	isd_net_unref(br);
	unref_all(k, 5);
}

static struct isd_net *build(const struct isd_layout *l)
{
	double v[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < l->nparams; ++i)
		v[i] = exp(2 * unif() - 1);
	struct isd_net *n = NULL;
	return isd_layout_build(l, v, &n, &dg) ? NULL : n;
}

/* The bridge layouts.  Counts by Burnside's lemma over the group of four
 * symmetries (identity, swap terminals a<->c b<->d, mirror a<->b c<->d,
 * both): five single elements (3^5 + 3 * 3^3) / 4 = 81, less the three
 * of one kind throughout (one element each), 78; a pair in one branch
 * (5 places x 6 pairs x 3^4, and only the arm's place is fixed by the
 * others: 6 x 3^2 each) (2430 + 3 * 54) / 4 = 648; P(B, x) and S(B, x):
 * 78 x 3 each.  So 78 of five elements and 648 + 468 = 1116 of six. */
static void test_layouts(void)
{
	struct isd_layout *l = NULL;
	size_t n = 0;
	enum isd_status st5 = isd_layouts_bridges(5, 5, 5, 5, &l, &n, &dg);
	ok(st5 == ISD_OK && n == 78, "78 bridges of five (%zu)", n);
	isd_layouts_free(l);
	ok(isd_layouts_bridges(6, 6, 6, 4, &l, &n, &dg) == ISD_OK && n == 0 && !l, "none of four");
	if (isd_layouts_bridges(6, 6, 6, 6, &l, &n, &dg) != ISD_OK) {
		ok(0, "bridges of six: %s", dg.msg);
		return;
	}
	size_t six = 0, bad_order = 0, bad_build = 0, bad_kind = 0;
	for (size_t i = 0; i < n; ++i) {
		six += l[i].nparams == 6;
		if (i && (l[i - 1].nparams > l[i].nparams ||
		          (l[i - 1].nparams == l[i].nparams && strcmp(l[i - 1].str, l[i].str) >= 0)))
			++bad_order;
		struct isd_net *net = build(&l[i]);
		struct isd_net_counts c;
		if (!net) {
			++bad_build;
			continue;
		}
		isd_net_count(net, &c);
		if (c.springs != l[i].springs || c.dampers != l[i].dampers || c.inerters != l[i].inerters ||
		    c.elements != l[i].nparams)
			++bad_kind;
		isd_net_unref(net);
	}
	is_int((long)six, 1116, "1116 bridges of six");
	is_int((long)ISD_LAYOUT_BRIDGES_5 + ISD_LAYOUT_BRIDGES_6, (long)n, "the header's counts");
	is_int((long)bad_order, 0, "ordered by size and string, no repeats");
	is_int((long)bad_build, 0, "every one builds");
	is_int((long)bad_kind, 0, "its element counts");
	ok(n > 0 && !strcmp(l[0].str, "B(D,D,D,D,I)"), "first B(D,D,D,D,I): %s", n ? l[0].str : "");
	isd_layouts_free(l);
	/* a budget: at most one inerter, two dampers */
	if (isd_layouts_bridges(5, 2, 1, 6, &l, &n, &dg) == ISD_OK) {
		size_t over = 0;
		for (size_t i = 0; i < n; ++i)
			over += l[i].dampers > 2 || l[i].inerters > 1;
		ok(n > 0 && over == 0, "within the budget (%zu layouts)", n);
		isd_layouts_free(l);
	}
}

int main(void)
{
	isd_diag_clear(&dg);
	test_nodal();
	test_balanced();
	test_limits();
	test_queries();
	test_layouts();
	return done_testing();
}
