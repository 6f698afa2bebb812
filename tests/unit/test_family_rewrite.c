/* Unit tests: rewriting a layout into layouts of its family
 * (src/lang/family_rewrite.c), which families() uses before it compares
 * any admittances.
 *  - The canonical form is the enumerator's on every listed layout, and
 *    merges, flattens and orders as worked out by hand.
 *  - The ladder lemma's value map, worked out by hand in family_rewrite.h,
 *    checked on networks: S(x, P(x, Y)) and P(x, S(x, Y)) give one
 *    admittance for every kind x and several Y, both ways; a wrong map
 *    does not.
 *  - The rewrites of hand cases, by the lemma and by substitution.
 *  - Over the 551 layouts of at most five elements, and the 413 of at most
 *    one spring, two dampers and three inerters (six elements), no
 *    rewrite reaches a listed layout of another shape, nor one that the
 *    exact decision excludes at a random draw (a witness that the rewrite
 *    is wrong); ISD_REWRITE_SIX=1: all 2,753 of at most six elements
 *    (19,896 rewrites, none excluded, 12,649 of them realised exactly).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explore_family.h"
#include "family_rewrite.h"
#include "isd/network.h"
#include "isd/synthesis.h"
#include "rng.h"
#include "tap.h"

TEST_RNG(0x6a3f29c1b0d4e857ull)

static const struct isd_layout *find(const struct isd_layout *list, size_t n, const char *s)
{
	for (size_t i = 0; i < n; ++i)
		if (strcmp(list[i].str, s) == 0)
			return &list[i];
	return NULL;
}

static void test_canonical(const struct isd_layout *list, size_t n)
{
	size_t differ = 0;
	for (size_t i = 0; i < n; ++i) {
		char c[ISD_REWRITE_MAXSTR];
		if (!isd_layout_canonical(list[i].str, c, sizeof c) ||
		    strcmp(c, list[i].str) != 0) {
			if (differ++ < 3)
				printf("# %s -> %s\n", list[i].str, c);
		}
	}
	ok(n == 3947 && differ == 0,
	   "the canonical form of each of the %zu listed layouts is itself (%zu differ)", n,
	   differ);
	static const char *const cases[][2] = {
	        {"S(D,S(D,P(D,I)),S)", "S(D,P(D,I),S)"}, /* flattened, the dampers merged */
	        {"P(S,S)", "S"},                         /* two springs in parallel */
	        {"S(P(S,S),I)", "S(I,S)"},               /* merged, then sorted */
	        {"S(D,P(I,I))", "S(D,I)"},
	        {"P(S(D,I),P(S,D))", "P(D,S,S(D,I))"},
	        {"S(D)", "D"},                         /* a node of one child */
	        {"B(I,S,D,S,S)", "B(D,S,I,S,S)"},      /* the least of the four orders */
	        {"B(S,S,S,S,S)", "S"},                 /* five like branches */
	        {"B(D,P(S,S),D,D,D)", "B(D,D,D,S,D)"}, /* a branch merged, then the least order */
	};
	for (size_t k = 0; k < sizeof cases / sizeof *cases; ++k) {
		char c[ISD_REWRITE_MAXSTR] = "";
		bool good = isd_layout_canonical(cases[k][0], c, sizeof c);
		ok(good && strcmp(c, cases[k][1]) == 0, "%s -> %s", cases[k][0], c);
	}
	static const char *const bad[] = {"",        "X",      "S(",  "S(D,",
	                                  "S(D,S)x", "B(D,S)", "P()", "S(D,,S)"};
	for (size_t k = 0; k < sizeof bad / sizeof *bad; ++k) {
		char c[ISD_REWRITE_MAXSTR];
		ok(!isd_layout_canonical(bad[k], c, sizeof c), "'%s' is refused", bad[k]);
	}
	char small[4];
	ok(!isd_layout_canonical("S(D,I)", small, sizeof small),
	   "a string longer than the room is refused");
}

typedef enum isd_status (*element_fn)(double, struct isd_net **, struct isd_diag *);

/* c1 x in parallel with (c2 x in series with y) when series is false,
 * c1 x in series with (c2 x in parallel with y) when it is true. */
static struct isd_net *ladder(element_fn x, double c1, double c2, struct isd_net *y, bool series)
{
	struct isd_diag dg = {0};
	struct isd_net *a = NULL, *b = NULL, *inner = NULL, *out = NULL;
	if (x(c1, &a, &dg) == ISD_OK && x(c2, &b, &dg) == ISD_OK) {
		struct isd_net *k1[2] = {b, y};
		if ((series ? isd_net_parallel(k1, 2, &inner, &dg)
		            : isd_net_series(k1, 2, &inner, &dg)) == ISD_OK) {
			struct isd_net *k2[2] = {a, inner};
			if ((series ? isd_net_series(k2, 2, &out, &dg)
			            : isd_net_parallel(k2, 2, &out, &dg)) != ISD_OK)
				out = NULL;
		}
	}
	isd_net_unref(a);
	isd_net_unref(b);
	isd_net_unref(inner);
	return out;
}

static struct isd_net *build(const struct isd_layout *l, const double *v, double scale)
{
	double x[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < l->nparams; ++i)
		x[i] = v[i] * scale;
	struct isd_diag dg = {0};
	struct isd_net *net = NULL;
	return isd_layout_build(l, x, &net, &dg) == ISD_OK ? net : NULL;
}

static void test_lemma(const struct isd_layout *list, size_t n)
{
	static const char *const ys[] = {"D", "I", "P(I,S)", "S(I,P(D,S))", "P(D,S(I,S))"};
	static const element_fn kinds[] = {isd_net_spring, isd_net_damper, isd_net_inerter};
	double worst = 0, wrong = INFINITY;
	size_t cases = 0;
	for (size_t yi = 0; yi <= sizeof ys / sizeof *ys; ++yi) {
		/* the last Y: the first five-element bridge */
		const struct isd_layout *y =
		        yi < sizeof ys / sizeof *ys ? find(list, n, ys[yi]) : NULL;
		for (size_t i = 0; !y && i < n; ++i)
			if (list[i].nparams == 5 && isd_layout_has_bridge(&list[i]))
				y = &list[i];
		for (size_t kx = 0; kx < 3; ++kx)
			for (int draw = 0; draw < 4; ++draw) {
				double v[ISD_LAYOUT_MAXELEM];
				for (size_t i = 0; i < y->nparams; ++i)
					v[i] = logu(0.1, 10);
				const double c1 = logu(0.1, 10), c2 = logu(0.1, 10);
				/* P(c1, S(c2, Y)) -> S(c3, P(c4, mu Y)) */
				const double c3 = c1 + c2, c4 = c1 * (c1 + c2) / c2,
				             mu = pow((c1 + c2) / c2, 2);
				/* and back: S(c3, P(c4, Y)) -> P(c3 c4/(c3 + c4), S(c3 - that, Y/mu)) */
				const double d3 = logu(0.1, 10), d4 = logu(0.1, 10),
				             d1 = d3 * d4 / (d3 + d4), d2 = d3 - d1,
				             nu = pow((d1 + d2) / d2, 2);
				struct isd_net *y1 = build(y, v, 1), *ymu = build(y, v, mu),
				               *ynu = build(y, v, 1 / nu);
				struct isd_net *p = ladder(kinds[kx], c1, c2, y1, false),
				               *s = ladder(kinds[kx], c3, c4, ymu, true),
				               *s_wrong = ladder(kinds[kx], c3, c4, y1, true),
				               *s2 = ladder(kinds[kx], d3, d4, y1, true),
				               *p2 = ladder(kinds[kx], d1, d2, ynu, false);
				if (p && s && s_wrong && s2 && p2) {
					worst = fmax(worst,
					             isd_synth_rel_error(s, isd_net_admittance(p)));
					worst = fmax(worst, isd_synth_rel_error(
					                            p2, isd_net_admittance(s2)));
					wrong = fmin(wrong,
					             isd_synth_rel_error(s_wrong,
					                                 isd_net_admittance(p)));
					++cases;
				}
				isd_net_unref(y1);
				isd_net_unref(ymu);
				isd_net_unref(ynu);
				isd_net_unref(p);
				isd_net_unref(s);
				isd_net_unref(s_wrong);
				isd_net_unref(s2);
				isd_net_unref(p2);
			}
	}
	/* 1e-12: the map is exact, the networks' polynomials are of degree at
	 * most 7 with coefficients of comparable size, so rounding only */
	ok(cases == 72 && worst <= 1e-12,
	   "ladder lemma: S(x, P(x, Y)) and P(x, S(x, Y)) equal under the map, both ways, in %zu "
	   "cases "
	   "(worst %.1e relative, limit 1e-12)",
	   cases, worst);
	ok(wrong > 1e-3, "without the scaling of Y they differ (at least %.2g relative)", wrong);
}

/* A members table for the hand cases. */
static const char *const family_table[][2] = {
        {"P(D,S(D,I))", "S(D,P(D,I))"},
        {"S(P(D,S(D,S)),S)", "P(S(D,S),S(D,S))"},
};

static size_t table_members(const char *part, const char **out, size_t max, void *ud)
{
	(void)ud;
	size_t n = 0;
	for (size_t k = 0; k < sizeof family_table / sizeof *family_table && n < max; ++k)
		for (int side = 0; side < 2; ++side)
			if (strcmp(part, family_table[k][side]) == 0)
				out[n++] = family_table[k][!side];
	return n;
}

struct seen {
	char form[32][ISD_REWRITE_MAXSTR];
	size_t n;
};

static bool collect(const char *form, void *ud)
{
	struct seen *s = ud;
	if (s->n < 32)
		snprintf(s->form[s->n++], ISD_REWRITE_MAXSTR, "%s", form);
	return false;
}

static bool saw(const struct seen *s, const char *form)
{
	for (size_t k = 0; k < s->n; ++k)
		if (strcmp(s->form[k], form) == 0)
			return true;
	return false;
}

static void test_rewrites_by_hand(void)
{
	static const char *const cases[][2] = {
	        /* the lemma, each way, and inside a larger network */
	        {"P(D,S(D,I))", "S(D,P(D,I))"},
	        {"S(D,P(D,I))", "P(D,S(D,I))"},
	        {"S(D,P(D,S(I,P(D,S))))", "P(D,S(D,I,P(D,S)))"},
	        {"P(I,S(I,P(D,S)))", "S(I,P(D,I,S))"},
	        {"P(S,S(D,P(S,I)))", "S(P(S,I),P(D,S))"}, /* no: the lemma needs one kind */
	        /* substitution of a subtree, with a merge */
	        {"S(D,P(D,S(D,I)),S)", "S(D,P(D,I),S)"},
	        /* substitution of two children of a series node */
	        {"S(I,P(D,S(D,S)),S)", "S(I,P(S(D,S),S(D,S)))"},
	};
	for (size_t k = 0; k < sizeof cases / sizeof *cases; ++k) {
		struct seen s = {.n = 0};
		isd_layout_rewrites(cases[k][0], table_members, collect, &s);
		if (k == 4)
			ok(!saw(&s, cases[k][1]) && s.n == 0, "%s: no rewrite (%zu)", cases[k][0],
			   s.n);
		else
			ok(saw(&s, cases[k][1]), "%s -> %s (of %zu rewrites)", cases[k][0],
			   cases[k][1], s.n);
	}
}

/* The normalised shape of a layout's admittance at values v (degrees and
 * zero coefficients), as families() groups them. */
static bool same_shape(const struct isd_rat *a, const struct isd_rat *b)
{
	if (a->num.deg != b->num.deg || a->den.deg != b->den.deg)
		return false;
	for (int pass = 0; pass < 2; ++pass) {
		const struct isd_poly *p = pass ? &a->den : &a->num, *q = pass ? &b->den : &b->num;
		double bp = 0, bq = 0;
		for (int i = 0; i <= p->deg; ++i) {
			bp = fmax(bp, fabs(p->c[i]));
			bq = fmax(bq, fabs(q->c[i]));
		}
		for (int i = 0; i <= p->deg; ++i)
			if ((fabs(p->c[i]) <= 1e-12 * bp) != (fabs(q->c[i]) <= 1e-12 * bq))
				return false;
	}
	return true;
}

struct sound {
	const struct isd_layout *list, *self;
	size_t n;
	const size_t *family;
	size_t pairs, other_shape, excluded, realised;
};

static size_t catalogue_members(const char *part, const char **out, size_t max, void *ud)
{
	const struct sound *s = ud;
	const struct isd_layout *p = find(s->list, s->n, part);
	if (!p || s->family[p - s->list] == SIZE_MAX)
		return 0;
	size_t m = 0;
	for (size_t i = 0; i < s->n && m < max; ++i)
		if (&s->list[i] != p && s->family[i] == s->family[p - s->list])
			out[m++] = s->list[i].str;
	return m;
}

/* A listed rewrite B of layout A: of A's shape, and not excluded from
 * realising Q_A at a random draw. */
static bool check_rewrite(const char *form, void *ud)
{
	struct sound *s = ud;
	const struct isd_layout *b = find(s->list, s->n, form);
	if (!b || b == s->self)
		return false;
	++s->pairs;
	double v[ISD_LAYOUT_MAXELEM], x[ISD_LAYOUT_MAXELEM];
	for (size_t i = 0; i < s->self->nparams; ++i)
		v[i] = logu(0.3, 3) * (isd_layout_param_kind(s->self, i) == ISD_NET_SPRING   ? 1e5
		                       : isd_layout_param_kind(s->self, i) == ISD_NET_DAMPER ? 3e3
		                                                                             : 300);
	double w[ISD_LAYOUT_MAXELEM]; /* random too: at equal values a common factor can cancel */
	for (size_t i = 0; i < b->nparams; ++i)
		w[i] = logu(0.3, 3) * (isd_layout_param_kind(b, i) == ISD_NET_SPRING   ? 1e5
		                       : isd_layout_param_kind(b, i) == ISD_NET_DAMPER ? 3e3
		                                                                       : 300);
	struct isd_net *na = build(s->self, v, 1), *nb = build(b, w, 1);
	struct isd_diag dg = {0};
	enum isd_synth_verdict verdict = ISD_SYNTH_UNDECIDED;
	if (na && nb) {
		if (!same_shape(isd_net_admittance(na), isd_net_admittance(nb))) {
			if (s->other_shape++ < 3)
				printf("# %s -> %s: another shape\n", s->self->str, form);
		} else if (isd_synth_decide(b, isd_net_admittance(na), &verdict, x, NULL, &dg) ==
		           ISD_OK) {
			if (verdict == ISD_SYNTH_EXCLUDED && s->excluded++ < 3)
				printf("# %s -> %s: excluded\n", s->self->str, form);
			s->realised += verdict == ISD_SYNTH_REALISED;
		}
	}
	isd_net_unref(na);
	isd_net_unref(nb);
	return false;
}

/* The rewrites of the layouts of at most `most` elements, with the
 * families of those of at most five (a part of a six-element layout has
 * at most five), against the exact decision. */
static void test_sound(size_t most, size_t S, size_t D, size_t B)
{
	struct isd_diag dg = {0};
	struct isd_layout *list = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate_max(S, D, B, most, &list, &n, &dg) != ISD_OK) {
		ok(0, "layouts: %s", dg.msg);
		return;
	}
	size_t n5 = 0; /* by element count */
	while (n5 < n && list[n5].nparams <= 5)
		++n5;
	const struct isd_layout **l = malloc(n * sizeof *l);
	size_t *fam = malloc(n * sizeof *fam);
	int *deg = malloc(n * sizeof *deg);
	bool *set = malloc(n);
	for (size_t i = 0; l && i < n; ++i)
		l[i] = &list[i];
	for (size_t i = n5; fam && i < n; ++i)
		fam[i] = SIZE_MAX; /* no family: never a part */
	if (l && fam && deg && set && isd_layout_families(l, n5, fam, deg, set, &dg) == ISD_OK) {
		struct sound s = {list, NULL, n, fam, 0, 0, 0, 0};
		for (size_t i = 0; i < n; ++i) {
			s.self = &list[i];
			isd_layout_rewrites(list[i].str, catalogue_members, check_rewrite, &s);
		}
		ok(s.pairs > 500,
		   "%zu rewrites of the %zu layouts reach listed layouts (%zu realised exactly)",
		   s.pairs, n, s.realised);
		is_int((long)s.other_shape, 0, "no rewrite reaches another shape");
		is_int((long)s.excluded, 0,
		       "no rewrite reaches a layout excluded by the exact decision");
	} else {
		ok(0, "families: %s", dg.msg);
	}
	free(l);
	free(fam);
	free(deg);
	free(set);
	isd_layouts_free(list);
}

int main(void)
{
	struct isd_diag dg = {0};
	struct isd_layout *list = NULL;
	size_t n = 0;
	if (isd_layouts_with_bridges(6, 6, 6, 6, &list, &n, &dg) != ISD_OK) {
		ok(0, "layouts: %s", dg.msg);
		return done_testing();
	}
	test_canonical(list, n);
	test_lemma(list, n);
	isd_layouts_free(list);
	test_rewrites_by_hand();
	test_sound(5, 5, 5, 5);
	if (getenv("ISD_REWRITE_SIX")) /* every layout of at most six: 25 s */
		test_sound(6, 6, 6, 6);
	else
		test_sound(6, 1, 2, 3);
	return done_testing();
}
