/* Unit tests: series–parallel layout enumeration (src/core/layouts.c).
 *
 * The reference is a brute force written independently of the enumerator:
 * every binary series/parallel tree over every labelled multiset of
 * elements within a budget (every split of the counts, both orders, both
 * connections) is written as text, parsed back, canonicalised here by
 * flattening same-kind nodes and sorting children by strcmp, and dropped
 * when a node has two element children of the same kind.  The distinct
 * strings left must be exactly the enumerator's.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "isd/layouts.h"
#include "tap.h"

static struct isd_diag dg;

#define RAWMAX ISD_LAYOUT_MAXSTR /* raw binary text: 5 n - 4 chars for n elements */
#define CANMAX ISD_LAYOUT_MAXSTR

/* ---- the test's own trees and canonical form ---------------------------- */

struct tnode {
	char kind; /* 'S' spring, 'D' damper, 'I' inerter, 's' series, 'p' parallel */
	int nk;
	struct tnode *k[ISD_LAYOUT_MAXNODES];
};

struct tpool {
	struct tnode v[2 * ISD_LAYOUT_MAXNODES];
	int n;
};

/* Parse raw text ("S(P(S,D),I)": S( is series, P( parallel) at *p. */
static struct tnode *parse(const char **p, struct tpool *pool)
{
	struct tnode *t = &pool->v[pool->n++];
	char c = *(*p)++;
	t->nk = 0;
	if (**p != '(') {
		t->kind = c;
		return t;
	}
	t->kind = c == 'S' ? 's' : 'p';
	++*p;
	for (;;) {
		t->k[t->nk++] = parse(p, pool);
		if (*(*p)++ == ')')
			return t;
	}
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(a, b);
}

static void gather(const struct tnode *t, char op, const struct tnode **out, int *n)
{
	for (int i = 0; i < t->nk; ++i) {
		if (t->k[i]->kind == op)
			gather(t->k[i], op, out, n);
		else
			out[(*n)++] = t->k[i];
	}
}

/* Canonical string of t into buf (CANMAX bytes); *red set when some node
 * has two element children of the same kind after flattening. */
static void canon(const struct tnode *t, char *buf, bool *red)
{
	if (t->nk == 0) {
		buf[0] = t->kind;
		buf[1] = '\0';
		return;
	}
	const struct tnode *kids[ISD_LAYOUT_MAXNODES];
	int n = 0, cnt[128] = {0};
	gather(t, t->kind, kids, &n);
	char (*ks)[CANMAX] = malloc((size_t)n * sizeof *ks);
	for (int i = 0; i < n; ++i) {
		if (kids[i]->nk == 0 && ++cnt[(unsigned char)kids[i]->kind] > 1)
			*red = true;
		canon(kids[i], ks[i], red);
	}
	qsort(ks, (size_t)n, sizeof *ks, cmp_str);
	strcpy(buf, t->kind == 's' ? "S(" : "P(");
	for (int i = 0; i < n; ++i) {
		if (i)
			strcat(buf, ",");
		strcat(buf, ks[i]);
	}
	strcat(buf, ")");
	free(ks);
}

/* ---- brute force over a box of budgets ---------------------------------- */

struct strvec {
	char (*v)[RAWMAX];
	size_t n;
};

struct brute {
	int S, D, B;
	struct strvec *raw; /* every binary tree with exact counts (s, d, b) */
	struct strvec *can; /* its distinct irreducible canonical strings */
};

static size_t cidx(const struct brute *br, int s, int d, int b)
{
	return ((size_t)s * (size_t)(br->D + 1) + (size_t)d) * (size_t)(br->B + 1) + (size_t)b;
}

static void brute_init(struct brute *br, int S, int D, int B)
{
	br->S = S, br->D = D, br->B = B;
	size_t nc = cidx(br, S, D, B) + 1;
	br->raw = calloc(nc, sizeof *br->raw);
	br->can = calloc(nc, sizeof *br->can);
	for (int n = 1; n <= S + D + B; ++n)
		for (int s = 0; s <= S; ++s)
			for (int d = 0; d <= D; ++d)
				for (int b = 0; b <= B; ++b) {
					if (s + d + b != n)
						continue;
					struct strvec *r = &br->raw[cidx(br, s, d, b)];
					if (n == 1) {
						r->v = malloc(sizeof *r->v);
						strcpy(r->v[0], s ? "S" : d ? "D" : "I");
						r->n = 1;
						continue;
					}
					/* count, then fill: every split c = c1 + c2 */
					size_t total = 0;
					for (int pass = 0; pass < 2; ++pass) {
						if (pass == 1)
							r->v = malloc(total * sizeof *r->v);
						for (int s1 = 0; s1 <= s; ++s1)
							for (int d1 = 0; d1 <= d; ++d1)
								for (int b1 = 0; b1 <= b; ++b1) {
									int n1 = s1 + d1 + b1;
									if (n1 == 0 || n1 == n)
										continue;
									const struct strvec *x = &br->raw[cidx(br, s1, d1, b1)];
									const struct strvec *y =
										&br->raw[cidx(br, s - s1, d - d1, b - b1)];
									if (pass == 0) {
										total += 2 * x->n * y->n;
										continue;
									}
									for (size_t i = 0; i < x->n; ++i)
										for (size_t j = 0; j < y->n; ++j)
											for (int op = 0; op < 2; ++op)
												snprintf(r->v[r->n++], RAWMAX, "%c(%s,%s)",
												         op ? 'P' : 'S', x->v[i], y->v[j]);
								}
					}
				}
	for (size_t c = 0; c < nc; ++c) {
		const struct strvec *r = &br->raw[c];
		struct strvec *k = &br->can[c];
		k->v = malloc((r->n ? r->n : 1) * sizeof *k->v);
		for (size_t i = 0; i < r->n; ++i) {
			struct tpool pool = {.n = 0};
			const char *p = r->v[i];
			bool red = false;
			char buf[CANMAX];
			canon(parse(&p, &pool), buf, &red);
			if (!red)
				snprintf(k->v[k->n++], RAWMAX, "%s", buf);
		}
		qsort(k->v, k->n, sizeof *k->v, cmp_str);
		size_t m = 0;
		for (size_t i = 0; i < k->n; ++i)
			if (m == 0 || strcmp(k->v[m - 1], k->v[i]))
				memmove(k->v[m++], k->v[i], RAWMAX);
		k->n = m;
	}
}

static void brute_fini(struct brute *br)
{
	size_t nc = cidx(br, br->S, br->D, br->B) + 1;
	for (size_t c = 0; c < nc; ++c) {
		free(br->raw[c].v);
		free(br->can[c].v);
	}
	free(br->raw);
	free(br->can);
}

/* Compare the enumerator's layouts for budget (s, d, b) to the brute force:
 * the same number and the same sorted list of canonical strings. */
static void check_budget(const struct brute *br, int S, int D, int B)
{
	struct isd_layout *l = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate((size_t)S, (size_t)D, (size_t)B, &l, &n, &dg)) {
		ok(0, "enumerate (%d,%d,%d): %s", S, D, B, dg.msg);
		return;
	}
	size_t want = 0;
	for (int s = 0; s <= S; ++s)
		for (int d = 0; d <= D; ++d)
			for (int b = 0; b <= B; ++b)
				want += br->can[cidx(br, s, d, b)].n;
	is_int((long)n, (long)want, "(%d,%d,%d): count matches brute force", S, D, B);
	char (*got)[RAWMAX] = malloc((n ? n : 1) * sizeof *got);
	char (*exp)[RAWMAX] = malloc((want ? want : 1) * sizeof *exp);
	for (size_t i = 0; i < n; ++i)
		snprintf(got[i], RAWMAX, "%s", l[i].str);
	size_t m = 0;
	for (int s = 0; s <= S; ++s)
		for (int d = 0; d <= D; ++d)
			for (int b = 0; b <= B; ++b) {
				const struct strvec *k = &br->can[cidx(br, s, d, b)];
				for (size_t i = 0; i < k->n; ++i)
					memcpy(exp[m++], k->v[i], RAWMAX);
			}
	qsort(got, n, sizeof *got, cmp_str);
	qsort(exp, m, sizeof *exp, cmp_str);
	bool same = n == m;
	for (size_t i = 0; same && i < n; ++i)
		same = strcmp(got[i], exp[i]) == 0;
	ok(same, "(%d,%d,%d): same canonical strings as brute force", S, D, B);
	free(got);
	free(exp);
	isd_layouts_free(l);
}

/* ---- properties of every layout ----------------------------------------- */

static struct tnode *from_layout(const struct isd_layout *l, size_t j, struct tpool *pool)
{
	const struct isd_layout_node *nd = &l->node[j];
	struct tnode *t = &pool->v[pool->n++];
	static const char kc[] = {[ISD_NET_SPRING] = 'S', [ISD_NET_DAMPER] = 'D',
	                          [ISD_NET_INERTER] = 'I', [ISD_NET_SERIES] = 's',
	                          [ISD_NET_PARALLEL] = 'p'};
	t->kind = kc[nd->kind];
	t->nk = nd->nkids;
	for (int i = 0; i < t->nk; ++i)
		t->k[i] = from_layout(l, nd->kid[i], pool);
	return t;
}

/* Admittance straight from the layout tree, values in preorder. */
static double complex eval_layout(const struct isd_layout *l, size_t j, const double *v, size_t *vi,
                                  double complex s)
{
	const struct isd_layout_node *nd = &l->node[j];
	switch (nd->kind) {
	case ISD_NET_SPRING: return v[(*vi)++] / s;
	case ISD_NET_DAMPER: return v[(*vi)++];
	case ISD_NET_INERTER: return v[(*vi)++] * s;
	case ISD_NET_PARALLEL: {
		double complex q = 0;
		for (size_t i = 0; i < nd->nkids; ++i)
			q += eval_layout(l, nd->kid[i], v, vi, s);
		return q;
	}
	case ISD_NET_SERIES: {
		double complex z = 0;
		for (size_t i = 0; i < nd->nkids; ++i)
			z += 1 / eval_layout(l, nd->kid[i], v, vi, s);
		return 1 / z;
	}
	}
	return NAN;
}

static uint64_t rng = 0x9e3779b97f4a7c15u;
static double urand(void)
{
	rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

/* Every layout of budget (S, D, B): canonical string reproduced by the
 * test's canonicaliser from the node tree (so the tree is flattened, sorted
 * and irreducible), counts within the budget and consistent with the
 * parameter kinds, strings distinct, and the built network's admittance
 * equal to the direct evaluation of the tree.  Relative tolerance 1e-10:
 * values are O(1) (0.5 .. 2) and |s| ~ 1, so the normalised rational of
 * degree <= 8 loses only a few digits to cancellation and rounding. */
static void check_all(size_t S, size_t D, size_t B, bool build)
{
	struct isd_layout *l = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate(S, D, B, &l, &n, &dg)) {
		ok(0, "enumerate (%zu,%zu,%zu): %s", S, D, B, dg.msg);
		return;
	}
	size_t bad_canon = 0, bad_count = 0, bad_kind = 0, bad_build = 0, bad_q = 0, bad_order = 0;
	double worst = 0;
	for (size_t i = 0; i < n; ++i) {
		const struct isd_layout *x = &l[i];
		struct tpool pool = {.n = 0};
		bool red = false;
		char buf[CANMAX];
		canon(from_layout(x, 0, &pool), buf, &red);
		if (red || strcmp(buf, x->str) || (size_t)pool.n != x->nnodes)
			++bad_canon;
		if (x->springs > S || x->dampers > D || x->inerters > B ||
		    x->nparams != x->springs + x->dampers + x->inerters || x->nparams == 0 ||
		    isd_layout_nparams(x) != x->nparams)
			++bad_count;
		/* parameter kinds in the order their letters appear in the string */
		size_t pi = 0;
		for (const char *p = x->str; *p; ++p) {
			if ((*p != 'S' && *p != 'D' && *p != 'I') || p[1] == '(')
				continue;
			enum isd_net_kind want = *p == 'S' ? ISD_NET_SPRING
			                       : *p == 'D' ? ISD_NET_DAMPER : ISD_NET_INERTER;
			if (isd_layout_param_kind(x, pi++) != want)
				++bad_kind;
		}
		if (pi != x->nparams || isd_layout_param_kind(x, pi) != ISD_NET_SERIES)
			++bad_kind;
		if (i && (l[i - 1].nparams > x->nparams ||
		          (l[i - 1].nparams == x->nparams && strcmp(l[i - 1].str, x->str) >= 0)))
			++bad_order; /* also proves the strings distinct */
		if (!build)
			continue;
		double v[ISD_LAYOUT_MAXELEM];
		for (size_t k = 0; k < x->nparams; ++k)
			v[k] = 0.5 + 1.5 * urand();
		struct isd_net *net = NULL;
		if (isd_layout_build(x, v, &net, &dg)) {
			++bad_build;
			continue;
		}
		struct isd_net_counts nc;
		isd_net_count(net, &nc);
		if (nc.springs != x->springs || nc.dampers != x->dampers || nc.inerters != x->inerters)
			++bad_build;
		static const double complex pts[] = {0.37 * I, 1.3 * I, 2.9 * I, 0.6 + 0.8 * I};
		for (size_t k = 0; k < sizeof pts / sizeof pts[0]; ++k) {
			size_t vi = 0;
			double complex want = eval_layout(x, 0, v, &vi, pts[k]);
			double re, im;
			isd_rat_eval(isd_net_admittance(net), creal(pts[k]), cimag(pts[k]), &re, &im);
			double err = cabs(re + im * I - want) / cabs(want);
			if (!(err <= 1e-10))
				++bad_q;
			if (err > worst)
				worst = err;
		}
		isd_net_unref(net);
	}
	is_int((long)bad_canon, 0, "(%zu,%zu,%zu): %zu layouts, node trees canonical and irreducible",
	       S, D, B, n);
	is_int((long)bad_count, 0, "(%zu,%zu,%zu): element counts within budget", S, D, B);
	is_int((long)bad_kind, 0, "(%zu,%zu,%zu): parameter kinds in string order", S, D, B);
	is_int((long)bad_order, 0, "(%zu,%zu,%zu): sorted, canonical strings distinct", S, D, B);
	if (build) {
		is_int((long)bad_build, 0, "(%zu,%zu,%zu): every layout builds", S, D, B);
		is_int((long)bad_q, 0, "(%zu,%zu,%zu): admittance = tree evaluation (worst %.2g)", S, D, B,
		       worst);
	}
	isd_layouts_free(l);
}

/* The list for a tiny budget, compared to a hand-written one. */
static void check_list(size_t S, size_t D, size_t B, const char *const *want, size_t nwant)
{
	struct isd_layout *l = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate(S, D, B, &l, &n, &dg)) {
		ok(0, "enumerate (%zu,%zu,%zu): %s", S, D, B, dg.msg);
		return;
	}
	is_int((long)n, (long)nwant, "(%zu,%zu,%zu): hand count", S, D, B);
	for (size_t i = 0; i < n && i < nwant; ++i)
		is_str(l[i].str, want[i], "(%zu,%zu,%zu): layout %zu", S, D, B, i);
	isd_layouts_free(l);
}

int main(void)
{
	/* Hand counts.  (1,0,0): S.  (2,0,0): S only, as S(S,S) and P(S,S)
	 * reduce to one spring.  (1,1,0): S, D, P(D,S), S(D,S) = 4.
	 * (2,1,0): those 4, plus with two springs and a damper: S(S,S,D) and
	 * P(S,S,D) reduce, S(D,P(S,S)) and P(D,S(S,S)) contain a reducible
	 * node, leaving P(S,S(D,S)) and S(P(D,S),S) = 6. */
	static const char *const l100[] = {"S"};
	static const char *const l200[] = {"S"};
	static const char *const l110[] = {"D", "S", "P(D,S)", "S(D,S)"};
	static const char *const l210[] = {"D", "S", "P(D,S)", "S(D,S)", "P(S,S(D,S))", "S(P(D,S),S)"};
	static const char *const l001[] = {"I"};
	check_list(1, 0, 0, l100, 1);
	check_list(2, 0, 0, l200, 1);
	check_list(8, 0, 0, l200, 1);
	check_list(0, 0, 5, l001, 1);
	check_list(1, 1, 0, l110, 4);
	check_list(2, 1, 0, l210, 6);
	/* (1,1,1): 3 elements; 3 pairs x {series, parallel} = 6; all three in
	 * one node, S(D,I,S) and P(D,I,S) = 2; one element in series (or in
	 * parallel) with the other two in parallel (series): 3 x 2 = 6.
	 * Total 17. */
	{
		struct isd_layout *l = NULL;
		size_t n = 0;
		if (isd_layouts_enumerate(1, 1, 1, &l, &n, &dg))
			n = 0;
		is_int((long)n, 17, "(1,1,1): hand count 17");
		isd_layouts_free(l);
	}

	/* Brute force for every budget up to (2,2,2) and up to (3,1,1). */
	struct brute br;
	brute_init(&br, 2, 2, 2);
	for (int s = 0; s <= 2; ++s)
		for (int d = 0; d <= 2; ++d)
			for (int b = 0; b <= 2; ++b)
				if (s + d + b > 0)
					check_budget(&br, s, d, b);
	brute_fini(&br);
	brute_init(&br, 3, 1, 1);
	for (int s = 0; s <= 3; ++s)
		for (int d = 0; d <= 1; ++d)
			for (int b = 0; b <= 1; ++b)
				if (s + d + b > 0)
					check_budget(&br, s, d, b);
	brute_fini(&br);

	/* Structure and admittance of every layout. */
	check_all(2, 1, 1, true);
	check_all(2, 2, 2, true);
	check_all(3, 1, 1, true);
	check_all(3, 2, 2, true);
	check_all(3, 3, 2, false);

	/* Errors. */
	struct isd_layout *l = (struct isd_layout *)&dg;
	size_t n = 7;
	isd_diag_clear(&dg);
	is_int(isd_layouts_enumerate(3, 3, 3, &l, &n, &dg), ISD_E_ARG, "budget of 9 elements refused");
	ok(l == NULL && n == 0, "no list on failure");
	isd_diag_clear(&dg);
	is_int(isd_layouts_enumerate(0, 0, 0, &l, &n, &dg), ISD_E_ARG, "empty budget refused");
	isd_diag_clear(&dg);
	is_int(isd_layouts_enumerate(SIZE_MAX, 1, 0, &l, &n, &dg), ISD_E_ARG, "huge budget refused");
	if (isd_layouts_enumerate(1, 1, 0, &l, &n, &dg) == ISD_OK && n == 4) {
		struct isd_net *net = (struct isd_net *)&dg;
		const double bad[2] = {1.0, 0.0};
		isd_diag_clear(&dg);
		is_int(isd_layout_build(&l[2], bad, &net, &dg), ISD_E_ARG, "zero value refused");
		ok(net == NULL, "no network on failure");
		struct isd_layout broken = l[2];
		broken.node[0].kid[1] = 1; /* both children the same node */
		isd_diag_clear(&dg);
		const double good[2] = {1.0, 2.0};
		is_int(isd_layout_build(&broken, good, &net, &dg), ISD_E_ARG, "malformed layout refused");
		isd_layouts_free(l);
	} else {
		ok(0, "enumerate (1,1,0)");
	}
	return done_testing();
}
