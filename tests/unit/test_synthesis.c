/* Unit tests of isd_synthesize (synthesis.h): every layout of the
 * catalogue with random values is realised again with at most as many
 * elements and the same admittance; a non-positive-real Q is refused with
 * its band; closed-form realisations; the Foster fallback.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "isd/layouts.h"
#include "isd/network.h"
#include "isd/poly.h"
#include "isd/synthesis.h"
#include "rng.h"
#include "net_reference.h"
#include "tap.h"

static struct isd_diag dg;

TEST_RNG(0x1234abcd5678ef01ull)

/* Independent check of a result: |Q_net(jw) - Q(jw)| / |Q(jw)| on a log
 * grid wider than the library's, from the two admittances. */
static double rel_err(const struct isd_net *net, const struct isd_rat *Q)
{
	const struct isd_rat *A = isd_net_admittance(net);
	double worst = 0;
	for (int i = 0; i <= 1200; ++i) {
		double w = pow(10.0, -4 + 12.0 * i / 1200), ar, ai, qr, qi;
		isd_rat_eval(A, 0, w, &ar, &ai);
		isd_rat_eval(Q, 0, w, &qr, &qi);
		double e = hypot(ar - qr, ai - qi) / hypot(qr, qi);
		worst = e > worst || isnan(e) ? e : worst;
	}
	return worst;
}

/* Element values typical of a car strut: k in 1e3..1e5 N/m, c in 1e2..1e4
 * N*s/m, b in 10..1000 kg. */
static double random_value(enum isd_net_kind k)
{
	return k == ISD_NET_SPRING ? logu(1e3, 1e5) : k == ISD_NET_DAMPER ? logu(1e2, 1e4)
	                                                                  : logu(10, 1000);
}

/* The index of the layout named str in list[0..n), or n. */
static size_t find_layout(const struct isd_layout *list, size_t n, const char *str)
{
	size_t i = 0;
	while (i < n && strcmp(list[i].str, str))
		++i;
	return i;
}

/* Every stride-th layout of at most N elements (from the first), each with
 * `sets` draws of random values: the search must realise each Q again with
 * at most as many elements and the same admittance, and claim minimality
 * only on what it proved (the lower bound, or every smaller layout excluded
 * by structure or by the exact decision, none left undecided).  The exact
 * decision is checked against the truth and against the fit: the layout
 * that made Q is never excluded, and when its values are all pinned they
 * are the values it was built with; the search with the exact decision
 * never needs more elements than the fit alone, and the layout the fit
 * alone realises is never excluded. */
static void test_catalogue(size_t N, size_t stride, int sets)
{
	struct isd_layout *list;
	size_t n;
	if (!ok(isd_layouts_enumerate_max(N, N, N, N, &list, &n, &dg) == ISD_OK, "catalogue <= %zu", N))
		return;
	size_t bad = 0, dishonest = 0, fewer = 0, proved = 0, unproved = 0, tried = 0;
	size_t unsound = 0, pinned_own = 0, pinned_other = 0, proved_fit = 0, unproved_fit = 0;
	clock_t t0 = clock();
	for (int set = 0; set < sets; ++set)
		for (size_t i = 0; i < n; i += stride) {
			const struct isd_layout *l = &list[i];
			double v[ISD_LAYOUT_MAXELEM];
			for (size_t j = 0; j < l->nparams; ++j)
				v[j] = random_value(isd_layout_param_kind(l, j));
			struct isd_net *x;
			++tried;
			if (isd_layout_build(l, v, &x, &dg) != ISD_OK) {
				++bad;
				continue;
			}
			const struct isd_rat *Q = isd_net_admittance(x);
			struct isd_synth_result r, rf;
			enum isd_status st = isd_synthesize(Q, l->nparams, &r, &dg);
			double e = st == ISD_OK && r.net ? rel_err(r.net, Q) : INFINITY;
			if (st != ISD_OK || !r.net || r.method != ISD_SYNTH_LAYOUT ||
			    r.elements > l->nparams || !(e <= 1e-9)) {
				++bad;
				printf("# %s: st %d, method %s, %zu elements, err %g: %s\n", l->str, (int)st,
				       isd_synth_method_name(r.method), r.elements, e, dg.msg);
				printf("#   values");
				for (size_t j = 0; j < l->nparams; ++j)
					printf(" %.17g", v[j]);
				printf("\n");
			}
			/* the claim, against the counts it rests on */
			bool by_exhaustion = r.smaller == r.smaller_structure + r.smaller_exact &&
			                     r.undecided == 0 && r.undecided_layouts[0] == '\0' &&
			                     r.smaller_bridges == r.smaller_bridges_structure;
			if (r.net && r.minimal != (r.elements == r.lower_bound || by_exhaustion)) {
				++dishonest;
				printf("# %s: minimal %d with %zu undecided below %zu elements\n", l->str,
				       (int)r.minimal, r.undecided, r.elements);
			}
			/* the exact decision against the truth */
			enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
			double pv[ISD_LAYOUT_MAXELEM];
			const char *why = NULL;
			if (isd_synth_decide(l, Q, &vd, pv, &why, &dg) != ISD_OK)
				vd = ISD_SYNTH_UNDECIDED;
			bool same = true;
			for (size_t j = 0; vd == ISD_SYNTH_REALISED && j < l->nparams; ++j)
				same = same && fabs(pv[j] - v[j]) <= 1e-6 * v[j];
			/* other values are right only when they realise Q too: two
			 * alike branches swapped, or Q's poles shared out among the
			 * branches another way */
			struct isd_net *other = NULL;
			if (!same && isd_layout_build(l, pv, &other, &dg) == ISD_OK &&
			    rel_err(other, Q) <= 1e-9) {
				same = true;
				++pinned_other;
			}
			isd_net_unref(other);
			pinned_own += vd == ISD_SYNTH_REALISED;
			/* the search with the exact decision against the fit alone */
			enum isd_status stf = isd_synthesize_fit_only(Q, l->nparams, &rf, &dg);
			enum isd_synth_verdict vf = ISD_SYNTH_UNDECIDED;
			size_t at = stf == ISD_OK && rf.method == ISD_SYNTH_LAYOUT ? find_layout(list, n, rf.layout)
			                                                           : n;
			if (at < n && isd_synth_decide(&list[at], Q, &vf, pv, NULL, &dg) != ISD_OK)
				vf = ISD_SYNTH_UNDECIDED;
			if (vd == ISD_SYNTH_EXCLUDED || !same || vf == ISD_SYNTH_EXCLUDED ||
			    (stf == ISD_OK && rf.net && r.net && r.elements > rf.elements)) {
				++unsound;
				printf("# %s: own layout %s (%s), values %s; fit alone %s (%zu elements, "
				       "exact decision %d), with it %zu elements\n",
				       l->str, vd == ISD_SYNTH_EXCLUDED ? "excluded" : "not excluded",
				       why ? why : "-", same ? "same" : "differ", rf.layout, rf.elements,
				       (int)vf, r.elements);
			}
			proved_fit += rf.minimal;
			unproved_fit += rf.net && !rf.minimal;
			isd_synth_result_fini(&rf);
			fewer += r.elements < l->nparams;
			proved += r.minimal;
			unproved += r.net && !r.minimal;
			isd_synth_result_fini(&r);
			isd_net_unref(x);
		}
	double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
	is_int((long)bad, 0,
	       "layouts of <= %zu elements (%zu of %zu, every %zu-th, %d value sets) realised "
	       "again by the search, <= as many elements, error <= 1e-9 (%zu with fewer; %.1f s)",
	       N, tried, n * (size_t)sets, stride, sets, fewer, secs);
	is_int((long)dishonest, 0,
	       "minimal claimed exactly when proved (%zu proved, %zu with smaller layouts left "
	       "undecided; by the fit alone %zu and %zu)",
	       proved, unproved, proved_fit, unproved_fit);
	is_int((long)unsound, 0,
	       "the exact decision never excludes the layout that made Q (%zu of whose values "
	       "were all pinned, and equal or, %zu times, other values realising Q), nor the "
	       "fit's, nor costs an element",
	       pinned_own, pinned_other);
	ok(unproved <= unproved_fit, "not proved: %zu with the exact decision, %zu by the fit alone",
	   unproved, unproved_fit);
	isd_layouts_free(list);
}

/* Random values for layout `str` of list, its network in *x (NULL when the
 * layout is not in the list). */
static const struct isd_layout *random_net(const struct isd_layout *list, size_t n, const char *str,
                                           double *v, struct isd_net **x)
{
	size_t at = find_layout(list, n, str);
	*x = NULL;
	if (at == n)
		return NULL;
	for (size_t j = 0; j < list[at].nparams; ++j)
		v[j] = random_value(isd_layout_param_kind(&list[at], j));
	if (isd_layout_build(&list[at], v, x, &dg) != ISD_OK)
		*x = NULL;
	return *x ? &list[at] : NULL;
}

/* Each rule of the exact decision, on ten random value sets: a layout it
 * realises (the layout that made Q: every value pinned, equal to the
 * values it was built with, and the network rebuilt from them has Q's
 * admittance) and a candidate it excludes with that witness (the
 * candidate's root passes the structural tests: same orders at 0 and
 * infinity, a damper, enough reactive elements).  The exclusions by hand:
 *  - P(D,S(D,I)) against P(D,S(D,S)): the damper is pinned at Q(inf) =
 *    c1 + c2 (its sibling vanishes at infinity) and leaves
 *    -c2^2/(c2 + b s), not positive real;
 *  - P(D,S(D,I)) against P(D,S(I,S)): the lossless branch S(I,S) has a
 *    pole at j sqrt(k/b), and Q = c1 + c2 b s/(c2 + b s) has none there;
 *  - P(D,I,S(D,I)) against P(D,S(I,P(I,S))): c = Q(0) = c1 pinned (the
 *    sibling vanishes at 0), the remainder b s + c2 b2 s/(c2 + b2 s) is not
 *    lossless, as the damper-free branch must be;
 *  - P(D,S(D,I,S)) against P(D,S(P(D,I),S)): the damper is pinned at
 *    Q(inf) = c1, and the rest, 1/(1/c2 + 1/(b s) + s/k), vanishes at 0
 *    like s, where the branch S(P(D,I),S) tends to a constant: the orders
 *    differ (at 0, or at infinity in the branch's impedance when the
 *    rounding of Q(0) - c1 is taken as a nonzero constant);
 *  - S(D,I) against P(D,I): Q = c b s/(c + b s) has a constant at
 *    infinity where c + b s has a pole: the orders differ;
 *  - P(S,S(D,P(D,S))) against P(D,S) (of too low a degree for the search,
 *    which never asks: the rule alone): the spring is the residue at 0,
 *    the damper the remainder's value at 0, and the lag that is left is not
 *    zero;
 *  - P(S(D,I),S(D,S)) against P(D,S(D,P(I,S))): the latter's admittance is
 *    c1 + c2 at 0 and at infinity, Q's is c2 at 0 and c1 at infinity; or,
 *    first, the rule below: Im Q(jw) = 0 at w^2 = c1^2 k (c2^2 - b k) /
 *    (c2^2 b (c1^2 - b k)) alone, for some values at no w > 0, and where
 *    there is such a w the rest is not positive real;
 *  - P(D,S(D,I)) against P(D,S(D,P(I,S))): the branch S(D,P(I,S)) vanishes
 *    at j sqrt(k/b) (its resonator's impedance has a pole there), so there
 *    Q must be the damper's value, real, but Im Q(jw) =
 *    c2^2 b w / (c2^2 + b^2 w^2) > 0 at every w > 0;
 *  - P(D,S(P(D,I),P(D,S(I,S)))) against P(D,S(D,P(D,I),P(I,S))): likewise
 *    the damper is Re Q(j x0) at a root x0 of Im Q(jx), and Re Q(jw) - that
 *    crosses zero at x0, so the rest is not positive real (a root where it
 *    is could be left; ten of ten value sets have none);
 *  - P(D,S(D,I,S)) against P(S(D,I),S(D,S)): Q(inf) and Q(0) (both c1)
 *    pin the two dampers, and the rest, c1 (b k - c1^2) s / ((c1 + b s)
 *    (c1 s + k)) against Q - c1 = b2 c2 k2 s / (b2 c2 s^2 + b2 k2 s +
 *    c2 k2), is five equations in b and k with no positive solution for
 *    generic values. */
/* Whether witness `why` is one of the '|'-separated phrases of `any`. */
static bool witness_is(const char *why, const char *any)
{
	for (const char *p = any;;) {
		const char *bar = strchr(p, '|');
		size_t len = bar ? (size_t)(bar - p) : strlen(p);
		for (const char *w = why; *w; ++w)
			if (strncmp(w, p, len) == 0)
				return true;
		if (!bar)
			return false;
		p = bar + 1;
	}
}

/* The Q of layout `made` at ten random value sets against layout
 * `candidate`: excluded with one of the witnesses `wit` on at least `need`,
 * never realised, never excluded with another witness. */
static void excluded_with(const struct isd_layout *list, size_t n, const char *made,
                          const char *candidate, const char *wit, int need)
{
	size_t at = find_layout(list, n, candidate), excluded = 0, wrongly = 0;
	const char *why = NULL, *other = NULL;
	for (int set = 0; set < 10; ++set) {
		double v[ISD_LAYOUT_MAXELEM], pv[ISD_LAYOUT_MAXELEM];
		struct isd_net *x;
		enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
		if (!random_net(list, n, made, v, &x) || at == n ||
		    isd_synth_decide(&list[at], isd_net_admittance(x), &vd, pv, &why, &dg) != ISD_OK)
			vd = ISD_SYNTH_UNDECIDED;
		if (vd == ISD_SYNTH_EXCLUDED && why && witness_is(why, wit))
			++excluded;
		else if (vd == ISD_SYNTH_EXCLUDED)
			other = why;
		wrongly += vd == ISD_SYNTH_REALISED;
		isd_net_unref(x);
	}
	ok((int)excluded >= need && wrongly == 0 && !other,
	   "Q of %s, candidate %s: excluded (%s) on %zu of 10 value sets (at least %d), "
	   "realised on %zu%s%s",
	   made, candidate, wit, excluded, need, wrongly, other ? "; excluded otherwise: " : "",
	   other ? other : "");
}

static void test_exact_rules(void)
{
	uint64_t saved = rng_state; /* the later tests' values stay as they were */
	/* need: of the ten value sets, how many must be decided (elimination
	 * may leave a set undecided, where its roots cannot be trusted; it must
	 * never decide wrongly) */
	static const struct {
		const char *made, *candidate, *why;
		int need;
	} ex[] = {
		{"P(D,S(D,I))", "P(D,S(D,S))", "not positive real", 10},
		{"P(D,S(D,I))", "P(D,S(I,S))", "pole on the imaginary axis", 10},
		{"P(D,I,S(D,I))", "P(D,S(I,P(I,S)))", "not lossless", 10},
		{"P(D,S(D,I,S))", "P(D,S(P(D,I),S))", "order at", 10},
		{"S(D,I)", "P(D,I)", "order at", 10},
		{"P(S,S(D,P(D,S)))", "P(D,S)", "remainder is left", 10},
		{"P(S(D,I),S(D,S))", "P(D,S(D,P(I,S)))",
		 "same leading coefficient|no frequency where the branch beside|not positive real", 10},
		{"P(D,S(D,I))", "P(D,S(D,P(I,S)))", "no frequency where the branch beside", 10},
		{"P(D,S(P(D,I),P(D,S(I,S))))", "P(D,S(D,P(D,I),P(I,S)))",
		 "remainder is not positive real|no frequency where the branch beside", 10},
		{"P(D,S(D,I,S))", "P(S(D,I),S(D,S))", "no partition of Q's poles", 10},
	};
	/* three branches, two with constants that the poles leave free, one of
	 * them with a resonator in series: that one vanishes on the imaginary
	 * axis, at a root of the imaginary part of its pole terms, which pins
	 * its constant; a Q of another family fails there or later (decided
	 * last, so that the rows above keep their values) */
	static const struct {
		const char *made, *candidate, *why;
		int need;
	} two_free = {"P(D,S(D,P(S,S(I,P(D,S)))))", "P(D,S(D,P(I,S)),S(D,S))",
	              "order at infinity|no frequency where a branch that must|not positive "
	              "real|no partition of Q's poles",
	              8}; /* the rest are left undecided (roots too close to tell, or the boxes) */
	static const struct {
		const char *layout;
		int need;
	} real[] = {
		{"P(S,S(D,I))", 10},      /* residue at 0 (spring), then the series: damper, inerter */
		{"P(I,S(D,S))", 10},      /* lim Q/s (inerter), then damper and spring in impedance */
		{"P(D,S(D,I))", 10},      /* damper at Q(0) */
		{"P(D,S(D,S))", 10},      /* damper at Q(infinity) */
		{"P(D,S(I,S))", 10},      /* with a lossless branch */
		{"P(D,S(I,P(I,S)))", 10}, /* a lossless remainder */
		{"P(I,S(D,P(D,S)))", 10}, /* nested: values pinned three levels down */
		{"S(I,P(D,S(I,P(D,S))))", 10},
		{"P(S(D,I),S(D,S))", 8},  /* no element to extract: Q's poles shared */
		{"S(P(D,I),P(D,S))", 8},  /* out among the branches */
		/* a damper beside a branch with a resonator in series: pinned at a
		 * root of Im Q(jw), where the branch vanishes */
		{"P(D,S(D,P(I,S)))", 10},
		{"S(D,P(D,S(I,S)))", 9}, /* the same in impedance */
		{"P(D,S(D,P(D,I),P(I,S)))", 8},
		/* three branches, two with a constant the poles leave free: the one
		 * with a resonator in series vanishes at a root of the imaginary
		 * part of its pole terms, which pins its constant */
		{"P(D,S(D,P(I,S)),S(D,S))", 6},
		{"S(D,P(D,S(I,S)),P(D,S))", 6},
	};
	struct isd_layout *list;
	size_t n;
	if (isd_layouts_enumerate_max(6, 6, 6, 6, &list, &n, &dg) != ISD_OK)
		return;
	for (size_t c = 0; c < sizeof ex / sizeof ex[0]; ++c)
		excluded_with(list, n, ex[c].made, ex[c].candidate, ex[c].why, ex[c].need);
	for (size_t c = 0; c < sizeof real / sizeof real[0]; ++c) {
		size_t good = 0, wrongly = 0;
		for (int set = 0; set < 10; ++set) {
			double v[ISD_LAYOUT_MAXELEM], pv[ISD_LAYOUT_MAXELEM];
			struct isd_net *x, *y = NULL;
			enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
			const struct isd_layout *l = random_net(list, n, real[c].layout, v, &x);
			if (!l || isd_synth_decide(l, isd_net_admittance(x), &vd, pv, NULL, &dg) != ISD_OK)
				vd = ISD_SYNTH_UNDECIDED;
			bool same = vd == ISD_SYNTH_REALISED;
			for (size_t j = 0; same && j < l->nparams; ++j)
				same = fabs(pv[j] - v[j]) <= 1e-8 * v[j];
			if (same && isd_layout_build(l, pv, &y, &dg) == ISD_OK &&
			    rel_err(y, isd_net_admittance(x)) <= 1e-9)
				++good;
			else if (vd != ISD_SYNTH_UNDECIDED)
				++wrongly; /* excluded, or realised with other values */
			isd_net_unref(y);
			isd_net_unref(x);
		}
		ok((int)good >= real[c].need && wrongly == 0,
		   "%s: every value pinned, equal to the values it was built with, on %zu of 10 value "
		   "sets (at least %d), wrongly on %zu",
		   real[c].layout, good, real[c].need, wrongly);
	}
	excluded_with(list, n, two_free.made, two_free.candidate, two_free.why, two_free.need);
	isd_layouts_free(list);
	rng_state = saved;
}

/* examples/best_strut.isd: the degree-3 bound's admittance (printed with
 * digits(17); at six digits it is not positive real, Re Q(jw) touching 0
 * near 4.7 rad/s) has 5-element realisations, and the five
 * 4-element layouts that pass the structural tests were undecided by the
 * fit alone; each is excluded exactly, so the 5 elements are minimal by
 * exhaustion.  Two witnesses by hand: Q(inf) = 2413.15 pins the damper of
 * P(D,S(P(I,S),S)) (its sibling vanishes at infinity), and
 * Re Q(jw) - 2413.15 < 0 at w = 10 rad/s, so the rest is not positive
 * real; S(P(D,S),P(I,S)) has the resonator P(I,S) in series, whose
 * impedance pole on the imaginary axis needs a zero of Q there, and Q's
 * numerator at s = jw has its real part zero at w^2 = 6.10251e6/75130.7
 * and its imaginary part at w^2 = 606792/2413.15: never both. */
static void test_best_strut(void)
{
	struct isd_rat q = {{3, {6102509.5007413765, 606792.23380410089, 75130.713931939797,
	                         2413.151926187656}},
	                    {3, {0, 101.70849167902294, 9.9187370332998146, 1}}};
	static const char *const four[] = {"P(D,S(P(I,S),S))", "P(D,S,S(I,S))", "P(S,S(D,P(I,S)))",
	                                   "P(S,S(I,P(D,S)))", "S(P(D,S),P(I,S))"};
	struct isd_synth_result r;
	enum isd_status st = isd_synthesize(&q, 5, &r, &dg);
	double err = st == ISD_OK && r.net ? rel_err(r.net, &q) : INFINITY;
	if (st != ISD_OK)
		printf("# %s\n", dg.msg);
	ok(st == ISD_OK && r.method == ISD_SYNTH_LAYOUT && r.elements == 5 && r.minimal &&
	   !r.by_bound && r.smaller == 119 && r.smaller_exact == 5 &&
	   r.smaller_structure == 114 && r.undecided == 0 && err <= 1e-9,
	   "best_strut's degree-3 optimum: %s, %zu elements, minimal by exhaustion (%zu layouts "
	   "below: %zu by structure, %zu exactly, %zu undecided)",
	   r.layout, r.elements, r.smaller, r.smaller_structure, r.smaller_exact, r.undecided);
	isd_synth_result_fini(&r);
	struct isd_layout *list;
	size_t n;
	if (isd_layouts_enumerate_max(4, 4, 4, 4, &list, &n, &dg) != ISD_OK)
		return;
	for (size_t c = 0; c < sizeof four / sizeof four[0]; ++c) {
		size_t at = find_layout(list, n, four[c]);
		enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
		double v[ISD_LAYOUT_MAXELEM];
		const char *why = NULL;
		st = at < n ? isd_synth_decide(&list[at], &q, &vd, v, &why, &dg) : ISD_E_ARG;
		ok(st == ISD_OK && vd == ISD_SYNTH_EXCLUDED,
		   "best_strut: %s excluded exactly (%s)", four[c], why ? why : "-");
	}
	isd_layouts_free(list);
	double re, im;
	isd_rat_eval(&q, 0, 10, &re, &im);
	double e0 = 6.10251e6 / 75130.7, o0 = 606792 / 2413.15;
	ok(re - 2413.15 < -0.1 * 2413.15 && fabs(e0 - o0) > 0.5 * o0,
	   "by hand: Re Q(10j) - Q(inf) = %g, the numerator's parts vanish at w^2 = %g and %g",
	   re - 2413.15, e0, o0);
}

/* Realisations the search with 12 independent random starts missed (it fell
 * back to Bott-Duffin): five-element layouts with car-scale values. */
static void test_former_misses(void)
{
	static const struct {
		const char *layout;
		double v[5];
	} cases[] = {
		{"P(S(D,I),S(D,I,S))", {1871.2514116251834, 614.04262962074404, 4485.0436489101503,
		                        36.967492081720941, 3252.2530185985588}},
		{"P(S(D,S),S(P(D,I),S))", {7145.2135973618142, 5996.9593057229567, 1740.7171578770644,
		                           10.094639849105501, 10777.249595375362}},
		{"P(S(D,P(I,S)),S(D,S))", {658.72467099231562, 330.66711019538036, 13401.582923960064,
		                           786.16886158220996, 8689.1700636849946}},
		{"P(S,S(P(D,I),P(D,S)))", {1324.0867803466747, 401.05893420692576, 24.438921987398633,
		                           5802.7824638122383, 1796.2561587919793}},
	};
	struct isd_layout *list;
	size_t n;
	if (isd_layouts_enumerate_max(5, 5, 5, 5, &list, &n, &dg) != ISD_OK)
		return;
	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
		const struct isd_layout *l = NULL;
		for (size_t i = 0; i < n && !l; ++i)
			if (!strcmp(list[i].str, cases[c].layout))
				l = &list[i];
		struct isd_net *x = NULL;
		if (!ok(l && isd_layout_build(l, cases[c].v, &x, &dg) == ISD_OK, "%s built",
		        cases[c].layout))
			continue;
		const struct isd_rat *Q = isd_net_admittance(x);
		struct isd_synth_result r;
		enum isd_status st = isd_synthesize(Q, 5, &r, &dg);
		ok(st == ISD_OK && r.method == ISD_SYNTH_LAYOUT && r.elements <= 5 &&
		   rel_err(r.net, Q) <= 1e-9,
		   "%s: realised by the search (%s, %zu elements)", cases[c].layout,
		   isd_synth_method_name(r.method), r.elements);
		isd_synth_result_fini(&r);
		isd_net_unref(x);
	}
	isd_layouts_free(list);
}

/* Re Q(jw) < 0: Q = (s^2 + 0.1 s + 1)/(s^2 + 0.1 s + 4) has
 * E(x) = x^2 - 4.99 x + 4 (x = w^2), negative between its roots. */
static void test_not_pr(void)
{
	struct isd_rat q = {{2, {1, 0.1, 1}}, {2, {4, 0.1, 1}}};
	struct isd_synth_result r;
	isd_diag_clear(&dg);
	enum isd_status st = isd_synthesize(&q, 4, &r, &dg);
	ok(st == ISD_E_ARG && !r.net, "not positive real: refused");
	double b = 4.99, d = sqrt(b * b - 16);
	char band[96];
	snprintf(band, sizeof band, "for w in (%.6g, %.6g) rad/s", sqrt((b - d) / 2), sqrt((b + d) / 2));
	ok(strstr(dg.msg, "not positive real") && strstr(dg.msg, band), "the message names the band %s: %s",
	   band, dg.msg);
}

static struct isd_net *elem(enum isd_net_kind k, double x)
{
	struct isd_net *n = NULL;
	enum isd_status st = k == ISD_NET_SPRING ? isd_net_spring(x, &n, &dg)
	                     : k == ISD_NET_DAMPER ? isd_net_damper(x, &n, &dg) : isd_net_inerter(x, &n, &dg);
	return st == ISD_OK ? n : NULL;
}
static struct isd_net *pair(bool ser, struct isd_net *a, struct isd_net *b)
{
	struct isd_net *k[2] = {a, b}, *n = NULL;
	if ((ser ? isd_net_series(k, 2, &n, &dg) : isd_net_parallel(k, 2, &n, &dg)) != ISD_OK)
		n = NULL;
	isd_net_unref(a);
	isd_net_unref(b);
	return n;
}

/* The fallback: Q beyond max_elements but of a Foster form. */
static void check_fallback(const char *what, struct isd_net *x, size_t nmax,
                           enum isd_synth_method want, size_t elements)
{
	const struct isd_rat *Q = isd_net_admittance(x);
	struct isd_synth_result r;
	isd_diag_clear(&dg);
	enum isd_status st = isd_synthesize(Q, nmax, &r, &dg);
	bool foster = r.method == ISD_SYNTH_FOSTER_PARALLEL || r.method == ISD_SYNTH_FOSTER_SERIES;
	ok(st == ISD_OK && r.net && (r.method == want || (want == ISD_SYNTH_NONE && foster)) &&
	   r.elements == elements &&
	   rel_err(r.net, Q) <= 1e-9,
	   "%s, max_elements %zu: %s with %zu elements (want %zu), error %g", what, nmax,
	   isd_synth_method_name(r.method), r.elements, elements, r.net ? rel_err(r.net, Q) : INFINITY);
	bool pr = false;
	ok(r.net && isd_net_positive_real(r.net, &pr, NULL, 0, &dg) == ISD_OK && pr,
	   "%s: the network is positive real", what);
	isd_synth_result_fini(&r);
	isd_net_unref(x);
}

static void test_fallback(void)
{
	/* lossless, degree 6: three spring-inerter branches in parallel */
	struct isd_net *b1 = pair(true, elem(ISD_NET_SPRING, 2e4), elem(ISD_NET_INERTER, 30));
	struct isd_net *b2 = pair(true, elem(ISD_NET_SPRING, 5e3), elem(ISD_NET_INERTER, 300));
	struct isd_net *b3 = pair(true, elem(ISD_NET_SPRING, 8e4), elem(ISD_NET_INERTER, 10));
	struct isd_net *k3[3] = {b1, b2, b3}, *x;
	if (ok(isd_net_parallel(k3, 3, &x, &dg) == ISD_OK, "three resonators"))
		check_fallback("lossless, degree 6", x, 3, ISD_SYNTH_FOSTER_PARALLEL, 6);
	isd_net_unref(b1);
	isd_net_unref(b2);
	isd_net_unref(b3);
	/* springs and dampers: a damper in series with two spring || damper */
	struct isd_net *p1 = pair(false, elem(ISD_NET_SPRING, 2e4), elem(ISD_NET_DAMPER, 300));
	struct isd_net *p2 = pair(false, elem(ISD_NET_SPRING, 7e3), elem(ISD_NET_DAMPER, 4000));
	struct isd_net *s3[3] = {elem(ISD_NET_DAMPER, 1500), p1, p2};
	if (ok(isd_net_series(s3, 3, &x, &dg) == ISD_OK, "spring-damper ladder"))
		check_fallback("springs and dampers", x, 2, ISD_SYNTH_NONE /* either form */, 5);
	for (int i = 0; i < 3; ++i)
		isd_net_unref(s3[i]);
	/* dampers and inerters: inerter || two damper-inerter branches */
	struct isd_net *q1 = pair(true, elem(ISD_NET_DAMPER, 800), elem(ISD_NET_INERTER, 40));
	struct isd_net *q2 = pair(true, elem(ISD_NET_DAMPER, 3000), elem(ISD_NET_INERTER, 500));
	struct isd_net *p3[3] = {elem(ISD_NET_INERTER, 20), q1, q2};
	if (ok(isd_net_parallel(p3, 3, &x, &dg) == ISD_OK, "damper-inerter network"))
		check_fallback("dampers and inerters", x, 2, ISD_SYNTH_FOSTER_PARALLEL, 5);
	for (int i = 0; i < 3; ++i)
		isd_net_unref(p3[i]);
}

/* The certificate when the search is starved: with one start per
 * candidate the fit misses the five-element realisation of a Q of
 * P(I,S(P(D,I),P(I,S))) (two branches with a pole at infinity, so the
 * partition of the poles does not apply and the exact decision leaves it
 * undecided), and the result must then say that minimality is not
 * proved and name the layouts left undecided, not claim exhaustion; a
 * layout whose smaller rivals are all excluded by structure stays proved
 * minimal on any budget. */
static void test_undecided(void)
{
	struct isd_net *x = pair(
	    false, elem(ISD_NET_INERTER, 15.822683004848725),
	    pair(true,
	         pair(false, elem(ISD_NET_DAMPER, 1152.4337700673555),
	              elem(ISD_NET_INERTER, 327.03005282237723)),
	         pair(false, elem(ISD_NET_INERTER, 40.606008362861921),
	              elem(ISD_NET_SPRING, 96484.36043617969))));
	if (!ok(x != NULL, "P(I,S(P(D,I),P(I,S))) built"))
		return;
	const struct isd_rat *Q = isd_net_admittance(x);
	struct isd_synth_result r;
	enum isd_status st = isd_synthesize_starts(Q, 5, 1, &r, &dg);
	ok(st == ISD_OK && !r.minimal && r.undecided > 0 && r.undecided_layouts[0] != '\0' &&
	   !(r.method == ISD_SYNTH_LAYOUT && r.elements == 5 && r.undecided == 0),
	   "one start per candidate: %s with %zu elements, minimal %d, %zu layouts undecided "
	   "(%.60s...)",
	   isd_synth_method_name(r.method), r.elements, (int)r.minimal, r.undecided,
	   r.undecided_layouts);
	isd_synth_result_fini(&r);
	/* the full budget finds five elements; the 4-element candidates, which
	 * the fit alone left undecided, are excluded exactly: minimal by
	 * exhaustion */
	st = isd_synthesize(Q, 5, &r, &dg);
	ok(st == ISD_OK && r.method == ISD_SYNTH_LAYOUT && r.elements == 5 && r.minimal &&
	   r.undecided == 0 && r.smaller_exact == r.smaller_candidates && r.smaller_exact > 0 &&
	   r.undecided_layouts[0] == '\0',
	   "full budget: %zu elements, minimal %d, %zu smaller candidates all excluded exactly "
	   "(%zu undecided)",
	   r.elements, (int)r.minimal, r.smaller_exact, r.undecided);
	isd_synth_result_fini(&r);
	st = isd_synthesize_fit_only(Q, 5, &r, &dg);
	ok(st == ISD_OK && r.method == ISD_SYNTH_LAYOUT && r.elements == 5 && !r.minimal &&
	   r.undecided == r.smaller_candidates && r.undecided > 0 && strstr(r.undecided_layouts, "("),
	   "the fit alone: %zu elements, minimal %d, %zu smaller layouts undecided", r.elements,
	   (int)r.minimal, r.undecided);
	isd_synth_result_fini(&r);
	isd_net_unref(x);
	struct isd_net *br = pair(true, elem(ISD_NET_SPRING, 3e4), elem(ISD_NET_DAMPER, 900));
	x = pair(false, elem(ISD_NET_DAMPER, 500), br);
	st = isd_synthesize_starts(isd_net_admittance(x), 4, 1, &r, &dg);
	ok(st == ISD_OK && r.elements == 3 && r.minimal && r.undecided == 0,
	   "one start: damper || (spring -- damper) still minimal by exhaustion (%zu elements)",
	   r.elements);
	isd_synth_result_fini(&r);
	isd_net_unref(x);
	isd_diag_clear(&dg);
	x = elem(ISD_NET_DAMPER, 100);
	st = isd_synthesize_starts(isd_net_admittance(x), 2, 0, &r, &dg);
	ok(st == ISD_E_ARG && strstr(dg.msg, "start budget must be at least 1, got 0"),
	   "a start budget of 0 is refused: %s", dg.msg);
	isd_net_unref(x);
}

/* A biquadratic minimum function: Q = (s^2 + s + 1)/(s^2 + s + 4) has
 * Re Q(jw) = (w^2 - 2)^2/|4 - w^2 + jw|^2, zero at w = sqrt(2) and positive
 * at 0 and infinity, so it is not regular.  Jiang & Smith (IEEE TAC 56(6),
 * 2011) show that a series-parallel network with two reactive elements
 * realises a biquadratic iff it is regular, and no Foster form applies
 * (complex poles): no series-parallel layout of at most five elements
 * passes.  A five-element bridge does: dampers 1/2 from terminal 1 to p and
 * from q to terminal 2, inerters 1/2 kg from 1 to q and from p to 2, and a
 * 1 N/m spring in the arm.  The bridge is checked here by its own nodal
 * equations, not by the library's bridge formula. */

/* Whether net is a bridge of single elements whose nodal admittance equals
 * (s^2 + s + 1)/(s^2 + s + 4) to 1e-12 at frequencies around its zero of
 * Re Q. */
static bool is_bridge_of_minimum_biquadratic(const struct isd_net *net)
{
	if (!net || isd_net_kind(net) != ISD_NET_BRIDGE || isd_net_nkids(net) != ISD_NET_BRIDGE_ARMS)
		return false;
	for (size_t i = 0; i < ISD_NET_BRIDGE_ARMS; ++i)
		if (isd_net_nkids(isd_net_kid(net, i)) != 0)
			return false;
	for (double w = 0.1; w <= 10.0; w *= 1.1) {
		double complex s = I * w, q = (s * s + s + 1) / (s * s + s + 4);
		if (cabs(eval_tree(net, s) - q) > 1e-12 * cabs(q))
			return false;
	}
	return true;
}

static void test_minimum_biquadratic(void)
{
	struct isd_rat q = {{2, {1, 1, 1}}, {2, {4, 1, 1}}};
	struct isd_synth_result r;
	isd_diag_clear(&dg);
	enum isd_status st = isd_synthesize(&q, 5, &r, &dg);
	ok(st == ISD_OK && r.method == ISD_SYNTH_LAYOUT && r.layouts == 551 && r.elements == 5 &&
	   r.searched_to == 4 && r.candidates > 0 && r.minimal && r.layout[0] == 'B' &&
	   is_bridge_of_minimum_biquadratic(r.net),
	   "minimum biquadratic: no series-parallel network of <= 5 elements (%zu layouts, %zu "
	   "solved), then a five-element bridge (%s, %s), checked by its node equations",
	   r.layouts, r.candidates, isd_synth_method_name(r.method), r.layout);
	isd_synth_result_fini(&r);
	/* degree 1 and lossy, so at least 2 elements; damper || (spring --
	 * damper) needs 3 (no 2-element layout has a constant at both 0 and
	 * infinity with a pole in between), found by exhaustion */
	struct isd_net *br = pair(true, elem(ISD_NET_SPRING, 3e4), elem(ISD_NET_DAMPER, 900));
	struct isd_net *x = pair(false, elem(ISD_NET_DAMPER, 500), br);
	const struct isd_rat *Q = isd_net_admittance(x);
	st = isd_synthesize(Q, 4, &r, &dg);
	ok(st == ISD_OK && r.net && r.elements == 3 && r.minimal && !r.by_bound &&
	   r.lower_bound == 2 && r.searched_to == 2 && !strcmp(r.layout, "P(D,S(D,S))") &&
	   rel_err(r.net, Q) <= 1e-9,
	   "damper || (spring -- damper): %s, %zu elements, minimal by exhaustion", r.layout,
	   r.elements);
	isd_synth_result_fini(&r);
	isd_net_unref(x);
}

/* The constructive fallback on every layout of the catalogue: with
 * max_elements = 1 the search finds only single elements, so Foster or
 * Bott-Duffin must realise every other Q, exactly and passively. */
static void test_fallback_catalogue(size_t N)
{
	struct isd_layout *list;
	size_t n;
	if (isd_layouts_enumerate_max(N, N, N, N, &list, &n, &dg) != ISD_OK)
		return;
	size_t bad = 0, missed = 0, undecided = 0, bd = 0, foster = 0, most = 0;
	for (size_t i = 0; i < n; ++i) {
		const struct isd_layout *l = &list[i];
		double v[ISD_LAYOUT_MAXELEM];
		for (size_t j = 0; j < l->nparams; ++j)
			v[j] = random_value(isd_layout_param_kind(l, j));
		struct isd_net *x;
		if (isd_layout_build(l, v, &x, &dg) != ISD_OK) {
			++bad;
			continue;
		}
		const struct isd_rat *Q = isd_net_admittance(x);
		struct isd_synth_result r;
		isd_diag_clear(&dg);
		enum isd_status st = isd_synthesize(Q, 1, &r, &dg);
		if (st != ISD_OK) {
			++bad;
			printf("# %s: st %d: %s\n", l->str, (int)st, dg.msg);
		} else if (!r.net) {
			++missed; /* said so in the result */
			printf("# %s: no realisation found; values", l->str);
			for (size_t j = 0; j < l->nparams; ++j)
				printf(" %.17g", v[j]);
			printf("\n");
		} else {
			bool pr = false;
			double e = rel_err(r.net, Q);
			isd_diag_clear(&dg);
			/* the exact test may refuse a large network whose polynomials
			 * it cannot resolve in double precision: undecided, not false */
			char why[200] = "";
			if (isd_net_positive_real(r.net, &pr, why, sizeof why, &dg) != ISD_OK) {
				++undecided;
			} else if (!pr) {
				/* a network of positive elements is positive real (Smith
				 * 2002); the test of its computed admittance can still say
				 * no when factors that cancel in theory (Bott-Duffin's
				 * balanced resonances) were not cancelled in rounding */
				++undecided;
				printf("# %s: %s, exact test says: %s\n", l->str,
				       isd_synth_method_name(r.method), why);
			}
			if (!(e <= 1e-9)) {
				++bad;
				printf("# %s: %s, error %g\n", l->str, isd_synth_method_name(r.method), e);
			}
		}
		bd += r.method == ISD_SYNTH_BOTT_DUFFIN;
		foster += r.method == ISD_SYNTH_FOSTER_PARALLEL || r.method == ISD_SYNTH_FOSTER_SERIES;
		if (r.method == ISD_SYNTH_BOTT_DUFFIN && r.elements > most)
			most = r.elements;
		isd_synth_result_fini(&r);
		isd_net_unref(x);
	}
	is_int((long)bad, 0,
	       "fallback on every layout of <= %zu elements (%zu): each network returned has "
	       "error <= 1e-9 and is not refused as non-positive-real (%zu Foster, %zu "
	       "Bott-Duffin with up to %zu elements; %zu undecided by the exact test)",
	       N, n, foster, bd, most, undecided);
	ok(missed <= 2, "Bott-Duffin in floating point misses %zu of %zu (at most 2)", missed, n);
	ok(undecided <= 3, "the exact positive-real test confirms all but %zu (at most 3)", undecided);
	ok(bd > 100 && foster > 100, "both constructions were exercised");
	isd_layouts_free(list);
}

/* A Q whose Bott-Duffin steps fail (a value not positive, a step that does
 * not lower the degree) at every scaling within a factor 4 of its own
 * frequency, and succeed a decade below it. */
static void test_bott_duffin_scaling(void)
{
	struct isd_net *k3[3] = {pair(false, elem(ISD_NET_INERTER, 13.221944969238322),
	                              pair(true, elem(ISD_NET_DAMPER, 4856.8850078729402),
	                                   elem(ISD_NET_SPRING, 36709.993102971421))),
	                         elem(ISD_NET_SPRING, 19295.374834620518), NULL};
	struct isd_net *sr = NULL;
	if (isd_net_series(k3, 2, &sr, &dg) != ISD_OK)
		sr = NULL;
	isd_net_unref(k3[0]);
	isd_net_unref(k3[1]);
	struct isd_net *x = pair(false, elem(ISD_NET_DAMPER, 400.0375882681314), sr);
	if (!ok(x != NULL, "P(D,S(P(I,S(D,S)),S)) built"))
		return;
	const struct isd_rat *Q = isd_net_admittance(x);
	struct isd_synth_result r;
	enum isd_status st = isd_synthesize(Q, 1, &r, &dg);
	ok(st == ISD_OK && r.method == ISD_SYNTH_BOTT_DUFFIN && rel_err(r.net, Q) <= 1e-9,
	   "Bott-Duffin at another scaling: %s, %zu elements, error %g",
	   isd_synth_method_name(r.method), r.elements, r.net ? rel_err(r.net, Q) : INFINITY);
	isd_synth_result_fini(&r);
	isd_net_unref(x);
}

/* Bott-Duffin on the minimum biquadratic: 6 reactive elements and 2
 * dampers (the count of Bott & Duffin's construction for a biquadratic
 * minimum function). */
static void test_bott_duffin_biquadratic(void)
{
	struct isd_rat q = {{2, {1, 1, 1}}, {2, {4, 1, 1}}};
	struct isd_synth_result r;
	isd_diag_clear(&dg);
	enum isd_status st = isd_synthesize(&q, 3, &r, &dg);
	struct isd_net_counts k = {0};
	if (r.net)
		isd_net_count(r.net, &k);
	bool pr = false;
	ok(st == ISD_OK && r.method == ISD_SYNTH_BOTT_DUFFIN && k.elements == 8 &&
	   k.springs + k.inerters == 6 && k.dampers == 2 && !r.minimal && rel_err(r.net, &q) <= 1e-9 &&
	   isd_net_positive_real(r.net, &pr, NULL, 0, &dg) == ISD_OK && pr,
	   "minimum biquadratic by Bott-Duffin: %zu elements (%zu springs, %zu inerters, %zu dampers)",
	   k.elements, k.springs, k.inerters, k.dampers);
	isd_synth_result_fini(&r);
}

/* The partition of Q's poles among the branches of a sum that no element
 * can be pinned in alone (synthesis_exact.c, split_sum): exclusions with
 * their witnesses, and realisations with every value pinned and equal to
 * the values Q was made with.  P(S(D,I),S(D,S)) has two branches of one
 * pole each: a Q of P(D,S(D,I,S)) with a complex pair cannot be shared out,
 * one with two real poles can, but neither way gives branches that realise
 * it.  P(S(D,I),S(D,I,S)) has a branch of one pole and one of two, so a Q of
 * one real pole and a complex pair is shared out one way only, and the
 * branches' values at infinity (both fixed: S(D,I,S) vanishes there,
 * S(D,I) vanishes at 0) must add up to Q's.  In P(D,S(D,I),S(D,S)) the
 * lone damper takes the rest of Q(infinity). */
static void test_partition_rules(void)
{
	static const struct {
		const char *made, *candidate, *why;
		int need;
	} ex[] = {
		{"P(D,S(D,I,S))", "P(S(D,I),S(D,S))", "no partition of Q's poles", 10},
		{"S(I,P(S,S(D,I)))", "P(S(D,I),S(D,I,S))", "values at infinity do not add up", 10},
		/* excluded when Q's poles are a complex pair, realised when real */
		{"P(D,S(D,P(I,S)))", "P(D,S(D,I),S(D,S))", "no partition of Q's poles", 4},
		/* the elimination's witness, where no sum is left to share out */
		{"S(D,P(S,S(D,I)))", "S(D,P(D,S))", "no positive solution", 7},
	};
	static const char *const real[] = {"P(D,S(D,I),S(D,S))", "S(D,P(D,I),P(D,S))",
	                                   "S(P(D,I),P(D,S(D,S)))"};
	/* the same values whatever ran before (ISD_SYNTH_CATALOGUE changes
	 * that), and the later tests' values as they were */
	uint64_t saved = rng_state;
	rng_state = 0x7a3c5e9b1d2f4680ull;
	struct isd_layout *list;
	size_t n;
	if (isd_layouts_enumerate_max(5, 5, 5, 5, &list, &n, &dg) != ISD_OK)
		return;
	for (size_t c = 0; c < sizeof ex / sizeof ex[0]; ++c) {
		size_t at = find_layout(list, n, ex[c].candidate);
		int excluded = 0, realised = 0, wrongly = 0;
		for (int set = 0; set < 10; ++set) {
			double v[ISD_LAYOUT_MAXELEM], pv[ISD_LAYOUT_MAXELEM];
			struct isd_net *x;
			const char *why = NULL;
			enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
			if (!random_net(list, n, ex[c].made, v, &x) || at == n ||
			    isd_synth_decide(&list[at], isd_net_admittance(x), &vd, pv, &why, &dg) != ISD_OK)
				vd = ISD_SYNTH_UNDECIDED;
			excluded += vd == ISD_SYNTH_EXCLUDED && why && strstr(why, ex[c].why);
			/* a realisation is right only when its values realise Q */
			struct isd_net *y = NULL;
			if (vd == ISD_SYNTH_REALISED &&
			    (isd_layout_build(&list[at], pv, &y, &dg) != ISD_OK ||
			     !(rel_err(y, isd_net_admittance(x)) <= 1e-9)))
				++wrongly;
			realised += vd == ISD_SYNTH_REALISED;
			isd_net_unref(y);
			isd_net_unref(x);
		}
		ok(excluded >= ex[c].need && wrongly == 0,
		   "Q of %s, candidate %s: excluded (%s) on %d of 10 value sets (at least %d), "
		   "realised on %d, wrongly on %d",
		   ex[c].made, ex[c].candidate, ex[c].why, excluded, ex[c].need, realised, wrongly);
	}
	for (size_t c = 0; c < sizeof real / sizeof real[0]; ++c) {
		int good = 0, equal = 0, wrongly = 0;
		for (int set = 0; set < 10; ++set) {
			double v[ISD_LAYOUT_MAXELEM], pv[ISD_LAYOUT_MAXELEM];
			struct isd_net *x;
			enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
			const struct isd_layout *l = random_net(list, n, real[c], v, &x);
			if (!l || isd_synth_decide(l, isd_net_admittance(x), &vd, pv, NULL, &dg) != ISD_OK)
				vd = ISD_SYNTH_UNDECIDED;
			bool same = vd == ISD_SYNTH_REALISED;
			for (size_t j = 0; same && j < l->nparams; ++j)
				same = fabs(pv[j] - v[j]) <= 1e-8 * v[j];
			/* another partition may realise Q too, with other values */
			struct isd_net *y = NULL;
			if (vd == ISD_SYNTH_REALISED && isd_layout_build(l, pv, &y, &dg) == ISD_OK &&
			    rel_err(y, isd_net_admittance(x)) <= 1e-9)
				++good;
			else if (vd != ISD_SYNTH_UNDECIDED)
				++wrongly; /* excluded, or values that do not realise Q */
			equal += same;
			isd_net_unref(y);
			isd_net_unref(x);
		}
		ok(good >= 8 && wrongly == 0,
		   "%s: every value pinned by the partition of Q's poles, realising Q, on %d of 10 "
		   "value sets (at least 8; equal to the values it was built with on %d), wrongly on %d",
		   real[c], good, equal, wrongly);
	}
	/* P(S(D,S),S(P(D,I),S)) with three real poles: on poorly conditioned
	 * ones the margins once let a wrong partition through (its branches,
	 * each "realised", did not add up to Q: 13 of 300 value sets), ahead
	 * of the right one; every realisation must realise Q */
	int realised = 0, wrong = 0;
	for (int set = 0; set < 150; ++set) {
		double v[ISD_LAYOUT_MAXELEM], pv[ISD_LAYOUT_MAXELEM];
		struct isd_net *x, *y = NULL;
		enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
		const struct isd_layout *l = random_net(list, n, "P(S(D,S),S(P(D,I),S))", v, &x);
		if (!l || isd_synth_decide(l, isd_net_admittance(x), &vd, pv, NULL, &dg) != ISD_OK)
			vd = ISD_SYNTH_UNDECIDED;
		realised += vd == ISD_SYNTH_REALISED;
		if (vd == ISD_SYNTH_EXCLUDED ||
		    (vd == ISD_SYNTH_REALISED && (isd_layout_build(l, pv, &y, &dg) != ISD_OK ||
		                                  !(rel_err(y, isd_net_admittance(x)) <= 1e-9))))
			++wrong;
		isd_net_unref(y);
		isd_net_unref(x);
	}
	ok(realised >= 140 && wrong == 0,
	   "P(S(D,S),S(P(D,I),S)) on its own Q: realised on %d of 150 value sets (at least 140), "
	   "excluded or realised with values that miss Q on %d",
	   realised, wrong);
	isd_layouts_free(list);
	rng_state = saved;
}

int main(void)
{
	/* ISD_SYNTH_CATALOGUE=N: every layout of at most N elements with
	 * ISD_SYNTH_SETS (default 3) value sets; by default every layout of at
	 * most 4 and (after the fallback's check, whose values follow those of
	 * the first) every 19th of at most 5, one value set each */
	const char *env = getenv("ISD_SYNTH_CATALOGUE"), *sets = getenv("ISD_SYNTH_SETS");
	test_catalogue(env ? (size_t)atoi(env) : 4, 1, env ? (sets ? atoi(sets) : 3) : 1);
	test_exact_rules();
	test_best_strut();
	test_former_misses();
	test_undecided();
	test_not_pr();
	test_fallback();
	test_minimum_biquadratic();
	test_bott_duffin_biquadratic();
	test_bott_duffin_scaling();
	test_fallback_catalogue(5);
	test_partition_rules();
	if (!env)
		test_catalogue(5, 19, 1);
	printf("1..%d\n", tap_n);
	return tap_failed != 0;
}
