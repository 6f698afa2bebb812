/* SPDX-License-Identifier: GPL-3.0-or-later
 * Rewriting a layout into other layouts of its family: see
 * family_rewrite.h. */
#include "family_rewrite.h"

#include <stdlib.h>
#include <string.h>

#include "isd/layouts.h"

/* A layout string's tree.  Kinds: 'S', 'D', 'I' for the elements, 's' a
 * series node, 'p' a parallel node, 'b' a bridge (five branches). */
#define MAXNODES 96
#define MAXKIDS  24

struct node {
	char kind;
	unsigned char n;
	unsigned char kid[MAXKIDS];
};

struct tree {
	struct node v[MAXNODES];
	size_t n;
};

static bool is_element(char c)
{
	return c == 'S' || c == 'D' || c == 'I';
}

static int parse_node(const char **p, struct tree *t)
{
	const char c = **p;
	if (t->n == MAXNODES || !c)
		return -1;
	const int at = (int)t->n++;
	struct node *v = &t->v[at];
	v->n = 0;
	if ((*p)[1] != '(') {
		if (!is_element(c))
			return -1;
		v->kind = c;
		++*p;
		return at;
	}
	if (c != 'S' && c != 'P' && c != 'B')
		return -1;
	v->kind = c == 'S' ? 's' : c == 'P' ? 'p' : 'b';
	*p += 2;
	for (;;) {
		const int k = parse_node(p, t);
		if (k < 0 || t->v[at].n == MAXKIDS)
			return -1;
		t->v[at].kid[t->v[at].n++] = (unsigned char)k;
		if (**p == ')')
			break;
		if (**p != ',')
			return -1;
		++*p;
	}
	++*p;
	const struct node *w = &t->v[at];
	if (w->kind == 'b' ? w->n != ISD_NET_BRIDGE_ARMS : w->n < 1)
		return -1;
	return at;
}

static bool parse(const char *s, struct tree *t)
{
	t->n = 0;
	return parse_node(&s, t) == 0 && !*s;
}

/* A string under construction in a fixed buffer. */
struct buf {
	char *s;
	size_t len, cap;
	bool ok;
};

static void put(struct buf *b, const char *s)
{
	const size_t n = strlen(s);
	if (!b->ok || b->len + n >= b->cap) {
		b->ok = false;
		return;
	}
	memcpy(b->s + b->len, s, n + 1);
	b->len += n;
}

static int by_string(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static bool canon(const struct tree *t, int v, char *out, size_t cap);

/* A series or parallel node: its children's canonical strings, those of
 * a child of its own kind spliced in, like elements merged, sorted. */
static bool canon_group(const struct tree *t, const struct node *v, char *out, size_t cap)
{
	const char open[3] = {v->kind == 's' ? 'S' : 'P', '(', 0};
	char text[2 * ISD_REWRITE_MAXSTR];
	const char *item[2 * MAXKIDS];
	size_t nitem = 0, used = 0;
	bool seen[128] = {false};
	for (size_t k = 0; k < v->n; ++k) {
		char c[ISD_REWRITE_MAXSTR];
		if (!canon(t, v->kid[k], c, sizeof c))
			return false;
		const bool splice = strncmp(c, open, 2) == 0;
		char *s = splice ? c + 2 : c;
		if (splice)
			s[strlen(s) - 1] = 0; /* the closing parenthesis */
		/* the items of s at its top level */
		for (char *q = s;;) {
			char *e = q;
			for (int depth = 0; *e && (depth || *e != ','); ++e)
				depth += *e == '(' ? 1 : *e == ')' ? -1 : 0;
			const char end = *e;
			*e = 0;
			const size_t n = (size_t)(e - q) + 1;
			if (!(q[1] == 0 && seen[(unsigned char)q[0]])) { /* a like element merges */
				if (nitem == 2 * MAXKIDS || used + n > sizeof text)
					return false;
				seen[(unsigned char)q[0]] |= q[1] == 0;
				memcpy(text + used, q, n);
				item[nitem++] = text + used;
				used += n;
			}
			if (!end)
				break;
			q = e + 1;
		}
	}
	struct buf b = {out, 0, cap, cap > 0};
	if (nitem == 1) {
		put(&b, item[0]);
		return b.ok;
	}
	qsort(item, nitem, sizeof *item, by_string);
	put(&b, open);
	for (size_t k = 0; k < nitem; ++k) {
		put(&b, item[k]);
		put(&b, k + 1 < nitem ? "," : ")");
	}
	return b.ok;
}

static bool canon(const struct tree *t, int v, char *out, size_t cap)
{
	const struct node *w = &t->v[v];
	if (is_element(w->kind)) {
		if (cap < 2)
			return false;
		out[0] = w->kind;
		out[1] = 0;
		return true;
	}
	if (w->kind != 'b')
		return canon_group(t, w, out, cap);
	char br[ISD_NET_BRIDGE_ARMS][ISD_REWRITE_MAXSTR];
	bool like = true;
	for (size_t k = 0; k < ISD_NET_BRIDGE_ARMS; ++k) {
		if (!canon(t, w->kid[k], br[k], sizeof br[k]))
			return false;
		like = like && br[k][1] == 0 && br[k][0] == br[0][0];
	}
	struct buf b = {out, 0, cap, cap > 0};
	if (like) { /* five like elements are one */
		put(&b, br[0]);
		return b.ok;
	}
	/* the least of the symmetric orders */
	for (size_t g = 0; g < ISD_LAYOUT_BRIDGE_SYMMETRIES; ++g) {
		char cand[ISD_REWRITE_MAXSTR];
		struct buf c = {cand, 0, sizeof cand, true};
		put(&c, "B(");
		for (size_t k = 0; k < ISD_NET_BRIDGE_ARMS; ++k) {
			put(&c, br[isd_layout_bridge_symmetry[g][k]]);
			put(&c, k + 1 < ISD_NET_BRIDGE_ARMS ? "," : ")");
		}
		if (!c.ok)
			return false;
		if (g == 0 || strcmp(cand, out) < 0) {
			b.len = 0;
			put(&b, cand);
			if (!b.ok)
				return false;
		}
	}
	return true;
}

bool isd_layout_canonical(const char *in, char *out, size_t cap)
{
	struct tree t;
	return parse(in, &t) && canon(&t, 0, out, cap);
}

/* The string of subtree v with the children `mask` of node `at` replaced
 * by `repl` (all of them: the node itself); at < 0 for no replacement. */
static void render(const struct tree *t, int v, int at, unsigned mask, const char *repl,
                   struct buf *b)
{
	const struct node *w = &t->v[v];
	const unsigned full = (1u << w->n) - 1;
	if (v == at && mask == full) {
		put(b, repl);
		return;
	}
	if (is_element(w->kind)) {
		const char s[2] = {w->kind, 0};
		put(b, s);
		return;
	}
	put(b, w->kind == 's' ? "S(" : w->kind == 'p' ? "P(" : "B(");
	bool first = true;
	if (v == at) {
		put(b, repl);
		first = false;
	}
	for (size_t k = 0; k < w->n; ++k) {
		if (v == at && (mask >> k & 1))
			continue;
		if (!first)
			put(b, ",");
		first = false;
		render(t, w->kid[k], at, mask, repl, b);
	}
	put(b, ")");
}

/* The canonical string of node v's children `mask` as one node of v's
 * kind (the node itself when mask is all of them). */
static bool part_string(const struct tree *t, int v, unsigned mask, char *out, size_t cap)
{
	const struct node *w = &t->v[v];
	char s[ISD_REWRITE_MAXSTR];
	struct buf b = {s, 0, sizeof s, true};
	if (mask == (1u << w->n) - 1) {
		render(t, v, -1, 0, NULL, &b);
	} else {
		put(&b, w->kind == 's' ? "S(" : "P(");
		bool first = true;
		for (size_t k = 0; k < w->n; ++k)
			if (mask >> k & 1) {
				if (!first)
					put(&b, ",");
				first = false;
				render(t, w->kid[k], -1, 0, NULL, &b);
			}
		put(&b, ")");
	}
	return b.ok && isd_layout_canonical(s, out, cap);
}

/* The layout with node at's children `mask` replaced by repl, in
 * canonical form, to visit. */
static bool visit_replaced(const struct tree *t, int at, unsigned mask, const char *repl,
                           isd_rewrite_visit visit, void *ud)
{
	char s[2 * ISD_REWRITE_MAXSTR], c[ISD_REWRITE_MAXSTR];
	struct buf b = {s, 0, sizeof s, true};
	render(t, 0, at, mask, repl, &b);
	return b.ok && isd_layout_canonical(s, c, sizeof c) && visit(c, ud);
}

/* Substitution of node at's children `mask` by the other members of
 * their family. */
static bool substitute(const struct tree *t, int at, unsigned mask, isd_rewrite_members members,
                       isd_rewrite_visit visit, void *ud)
{
	char part[ISD_REWRITE_MAXSTR];
	if (!part_string(t, at, mask, part, sizeof part))
		return false;
	const char *other[64];
	const size_t n = members(part, other, sizeof other / sizeof *other, ud);
	for (size_t k = 0; k < n; ++k)
		if (visit_replaced(t, at, mask, other[k], visit, ud))
			return true;
	return false;
}

/* The ladder lemma at node at: an element x among its children and a
 * child c of the other kind (series against parallel) that holds an
 * element of x's kind; S(x, P(x, Y)) becomes P(x, S(x, Y)) and the other
 * way, Y being c's other children. */
static bool ladder(const struct tree *t, int at, isd_rewrite_visit visit, void *ud)
{
	const struct node *w = &t->v[at];
	const char inner = w->kind == 's' ? 'p' : 's';
	for (size_t i = 0; i < w->n; ++i) {
		const char x = t->v[w->kid[i]].kind;
		if (!is_element(x))
			continue;
		for (size_t j = 0; j < w->n; ++j) {
			const struct node *c = &t->v[w->kid[j]];
			if (c->kind != inner)
				continue;
			size_t xi = c->n;
			for (size_t k = 0; k < c->n; ++k)
				if (t->v[c->kid[k]].kind == x)
					xi = k;
			if (xi == c->n)
				continue;
			/* repl = <c's kind>(x, <w's kind>(x, Y)) with Y c's other children */
			char repl[ISD_REWRITE_MAXSTR];
			const char xs[2] = {x, 0};
			struct buf b = {repl, 0, sizeof repl, true};
			put(&b, inner == 's' ? "S(" : "P(");
			put(&b, xs);
			put(&b, w->kind == 's' ? ",S(" : ",P(");
			put(&b, xs);
			put(&b, inner == 's' ? ",S(" : ",P(");
			bool first = true;
			for (size_t k = 0; k < c->n; ++k) {
				if (k == xi)
					continue;
				if (!first)
					put(&b, ",");
				first = false;
				render(t, c->kid[k], -1, 0, NULL, &b);
			}
			put(&b, ")))");
			const unsigned mask = 1u << i | 1u << j;
			if (b.ok && visit_replaced(t, at, mask, repl, visit, ud))
				return true;
		}
	}
	return false;
}

bool isd_layout_rewrites(const char *form, isd_rewrite_members members, isd_rewrite_visit visit,
                         void *ud)
{
	struct tree t;
	if (!parse(form, &t))
		return false;
	for (size_t v = 0; v < t.n; ++v) {
		const struct node *w = &t.v[v];
		if (is_element(w->kind))
			continue;
		const unsigned full = (1u << w->n) - 1;
		if (v > 0 && substitute(&t, (int)v, full, members, visit, ud))
			return true;
		if (w->kind == 'b' || w->n > 16)
			continue;
		for (unsigned mask = 3; mask < full; ++mask)
			if (__builtin_popcount(mask) >= 2 &&
			    substitute(&t, (int)v, mask, members, visit, ud))
				return true;
		if (ladder(&t, (int)v, visit, ud))
			return true;
	}
	return false;
}
