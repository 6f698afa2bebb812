/* Unit tests: a layout's sub-layouts (src/lang/explore_seeds.c), the
 * seeds of the seeded search: worked by hand on a few layouts, and over
 * every layout of the (2,2,2) budget checked against the enumeration
 * (isd_layouts_enumerate, separate code), which lists every sub-layout
 * in canonical form; the bridge layouts' sub-layouts likewise, and
 * checked as networks: the bridge with the element open or rigid has the
 * sub-layout's admittance.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explore_seeds.h"
#include "net_reference.h"
#include "tap.h"

static const struct isd_layout *find(const struct isd_layout *v, size_t n, const char *str)
{
	for (size_t i = 0; i < n; ++i)
		if (strcmp(v[i].str, str) == 0)
			return &v[i];
	return NULL;
}

struct sub {
	char str[ISD_LAYOUT_MAXSTR];
	unsigned mask[ISD_LAYOUT_MAXELEM];
	bool series[ISD_LAYOUT_MAXELEM];
	size_t n;
	int bound;
};

static bool sub_of(const struct isd_layout *l, size_t removed, struct sub *s)
{
	return isd_explore_sub_layout(l, removed, s->str, sizeof s->str, s->mask, s->series, &s->n,
	                              &s->bound);
}

/* Cases worked by hand. */
static void by_hand(const struct isd_layout *v, size_t n)
{
	struct sub s;
	const struct isd_layout *l = find(v, n, "S(D,P(I,S(D,P(I,S))))");
	ok(l && sub_of(l, 0, &s), "S(D,P(I,S(D,P(I,S)))) without its first damper");
	is_str(s.str, "P(I,S(D,P(I,S)))", "the damper in series made rigid leaves the rest");
	is_int(s.bound, 1, "rigid: the upper bound");
	ok(s.n == 4 && s.mask[0] == 1u << 1 && s.mask[1] == 1u << 2 && s.mask[2] == 1u << 3 &&
	       s.mask[3] == 1u << 4,
	   "each of its values is one of the layout's, in order");

	l = find(v, n, "P(S,S(D,S))");
	ok(l && sub_of(l, 1, &s), "P(S,S(D,S)) without its damper");
	is_str(s.str, "S", "the two springs left in parallel merge into one");
	ok(s.n == 1 && s.mask[0] == (1u << 0 | 1u << 2) && !s.series[0],
	   "the merged spring stands for both, in parallel");

	l = find(v, n, "S(P(D,I),S)");
	ok(l && sub_of(l, 1, &s), "S(P(D,I),S) without its inerter");
	is_str(s.str, "S(D,S)", "the open inerter leaves the damper in series with the spring");
	is_int(s.bound, -1, "open: the lower bound");
	ok(s.n == 2 && s.mask[0] == 1u << 0 && s.mask[1] == 1u << 2, "values mapped");

	l = find(v, n, "S(D,P(I,S(D,S)))");
	ok(l && sub_of(l, 1, &s), "S(D,P(I,S(D,S))) without its inerter");
	is_str(s.str, "S(D,S)", "the series groups join and the two dampers merge");
	ok(s.n == 2 && s.mask[0] == (1u << 0 | 1u << 2) && s.series[0] && s.mask[1] == 1u << 3,
	   "the merged damper stands for both, in series");

	l = find(v, n, "D");
	ok(l && !sub_of(l, 0, &s), "a lone element has no sub-layout");
}

/* Every sub-layout of every layout of the budget is listed by the
 * enumeration, with as many values, each of one kind standing for
 * layout values of that kind, together all but the removed one. */
static void every_layout(const struct isd_layout *v, size_t n)
{
	size_t subs = 0, bad = 0, missing = 0, refused = 0;
	for (size_t i = 0; i < n; ++i) {
		for (size_t r = 0; r < v[i].nparams; ++r) {
			struct sub s;
			if (!sub_of(&v[i], r, &s)) {
				refused += v[i].nparams > 1;
				continue;
			}
			++subs;
			const struct isd_layout *k = find(v, n, s.str);
			if (!k) {
				if (++missing <= 3)
					printf("# %s without %zu: %s is not listed\n", v[i].str, r, s.str);
				continue;
			}
			unsigned all = 0;
			bool good = s.n == k->nparams && (s.bound == 1 || s.bound == -1);
			for (size_t j = 0; j < s.n && good; ++j) {
				good = s.mask[j] != 0 && (all & s.mask[j]) == 0;
				all |= s.mask[j];
				for (size_t p = 0; p < v[i].nparams; ++p)
					if (s.mask[j] >> p & 1)
						good &= isd_layout_param_kind(&v[i], p) ==
						        isd_layout_param_kind(k, j);
			}
			good &= all == (((1u << v[i].nparams) - 1) & ~(1u << r));
			if (!good && ++bad <= 3)
				printf("# %s without %zu: %s, values mapped wrongly\n", v[i].str, r, s.str);
		}
	}
	ok(subs > 3000, "%zu sub-layouts (%zu refused: elements merged twice)",
	   subs, refused);
	is_int((long)missing, 0, "every sub-layout is a listed layout");
	is_int((long)bad, 0, "every sub-layout's values stand for the layout's");
}

/* Bridge cases worked by hand: B(a,b,c,d,e) without a branch is the
 * network of the other four (a: 1-p, b: 1-q, c: p-2, d: q-2, e: p-q). */
static void bridges_by_hand(const struct isd_layout *v, size_t n)
{
	struct sub s;
	const struct isd_layout *l = find(v, n, "B(D,I,I,I,S)");
	ok(l && sub_of(l, 4, &s), "B(D,I,I,I,S) without its arm");
	is_str(s.str, "P(I,S(D,I))",
	       "no arm: the paths a-c and b-d side by side (b-d's inerters merge)");
	is_int(s.bound, -1, "opened: the lower bound");
	ok(sub_of(l, 3, &s), "B(D,I,I,I,S) without d");
	is_str(s.str, "S(I,P(D,S(I,S)))", "no d: c in series with a beside e and b in series");
	ok(s.n == 4 && s.mask[0] == 1u << 2 && s.mask[1] == 1u << 0 && s.mask[2] == 1u << 1 &&
	       s.mask[3] == 1u << 4,
	   "each of its values is one of the bridge's");
	ok(sub_of(l, 1, &s), "B(D,I,I,I,S) without b");
	is_str(s.str, "S(D,P(I,S(I,S)))", "no b: a in series with c beside e and d in series");
	l = find(v, n, "P(B(D,D,D,S,I),S)");
	ok(l && sub_of(l, 5, &s), "P(B(D,D,D,S,I),S) without its spring");
	is_str(s.str, "B(D,D,D,S,I)", "the bridge alone");
	l = find(v, n, "B(D,D,D,D,P(D,I))");
	ok(l && sub_of(l, 4, &s), "B(D,D,D,D,P(D,I)) without the arm's damper");
	is_str(s.str, "B(D,D,D,D,I)", "a bridge of single elements");
	ok(s.n == 5 && s.mask[4] == 1u << 5, "the arm's inerter is the layout's last value");
}

/* Q of layout l at values x (NULL when it cannot be built). */
static struct isd_net *built(const struct isd_layout *l, const double *x)
{
	struct isd_net *net = NULL;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	return isd_layout_build(l, x, &net, &dg) == ISD_OK ? net : NULL;
}

/* Evaluated from the trees (net_reference.h): the polynomials of a
 * network with an element 1e12 times from the others lose digits. */
static double rel_diff_at(const struct isd_net *a, const struct isd_net *b, double w)
{
	double complex x = eval_tree(a, I * w), y = eval_tree(b, I * w);
	return cabs(x - y) / cabs(y);
}

/* Every sub-layout of every bridge layout is listed, and is the network
 * itself with that element removed: the bridge built with the element at
 * 1e-12 (open) or 1e12 (rigid) times its kind's scale, against the
 * sub-layout built from the same values (merged elements combined as
 * admittance coefficients: summed in parallel, harmonically in series),
 * within 1e-7 at 1 to 100 rad/s (the removed element's own share is
 * about 1e-12, more near a resonance: 6e-9 at worst). */
static void bridges_opened(const struct isd_layout *v, size_t n)
{
	static const double scale[] = {[ISD_NET_SPRING] = 1e4, [ISD_NET_DAMPER] = 1e3,
	                               [ISD_NET_INERTER] = 1e2};
	uint64_t rng = 0x9e3779b97f4a7c15ull;
	size_t subs = 0, refused = 0, missing = 0, far = 0;
	double worst = 0;
	for (size_t i = 0; i < n; ++i) {
		if (!strchr(v[i].str, 'B'))
			continue;
		for (size_t r = 0; r < v[i].nparams; ++r) {
			struct sub s;
			if (!sub_of(&v[i], r, &s)) { /* elements merged twice over */
				++refused;
				continue;
			}
			const struct isd_layout *k = find(v, n, s.str);
			if (!k || k->nparams != s.n) {
				if (++missing <= 3)
					printf("# %s without %zu: %s is not listed\n", v[i].str, r, s.str);
				continue;
			}
			++subs;
			double x[ISD_LAYOUT_MAXELEM], y[ISD_LAYOUT_MAXELEM];
			for (size_t p = 0; p < v[i].nparams; ++p) {
				rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
				double u = (double)(rng >> 11) / 9007199254740992.0;
				x[p] = scale[isd_layout_param_kind(&v[i], p)] * exp(3.0 * u - 1.5);
			}
			x[r] = scale[isd_layout_param_kind(&v[i], r)] * (s.bound > 0 ? 1e12 : 1e-12);
			for (size_t j = 0; j < s.n; ++j) {
				double sum = 0;
				for (size_t p = 0; p < v[i].nparams; ++p)
					if (s.mask[j] >> p & 1)
						sum += s.series[j] ? 1 / x[p] : x[p];
				y[j] = s.series[j] ? 1 / sum : sum;
			}
			struct isd_net *a = built(&v[i], x), *b = built(k, y);
			double e = a && b ? 0 : INFINITY;
			for (double w = 1; a && b && w <= 100; w *= sqrt(10.0)) {
				double d = rel_diff_at(a, b, w);
				e = d > e ? d : e;
			}
			far += !(e <= 1e-7);
			worst = e > worst ? e : worst;
			if (!(e <= 1e-7) && far <= 3)
				printf("# %s without %zu (%s): %.3g\n", v[i].str, r, s.str, e);
			isd_net_unref(a);
			isd_net_unref(b);
		}
	}
	ok(subs > 6000 && refused < subs / 10,
	   "%zu sub-layouts of bridge layouts (%zu refused: elements merged twice, or a bridge of one kind)",
	   subs, refused);
	is_int((long)missing, 0, "each is a listed layout of as many values");
	is_int((long)far, 0, "each is the bridge with that element removed (worst %.3g)", worst);
}

int main(void)
{
	struct isd_layout *v = NULL;
	size_t n = 0;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	if (!ok(isd_layouts_enumerate(2, 2, 2, &v, &n, &dg) == ISD_OK, "the (2,2,2) layouts"))
		return done_testing();
	by_hand(v, n);
	every_layout(v, n);
	isd_layouts_free(v);
	if (!ok(isd_layouts_with_bridges(6, 6, 6, 6, &v, &n, &dg) == ISD_OK,
	        "the layouts of at most six elements, bridges among them"))
		return done_testing();
	bridges_by_hand(v, n);
	bridges_opened(v, n);
	isd_layouts_free(v);
	return done_testing();
}
