/* SPDX-License-Identifier: GPL-3.0-or-later
 * explore(): a layout with one element removed, in canonical form, and
 * which of the layout's parameters each of its parameters stands for. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explore.h"
#include "explore_seeds.h"

struct tree {
	enum isd_net_kind kind;
	size_t nkids;
	struct tree *kid[ISD_LAYOUT_MAXELEM];
	unsigned mask; /* a leaf: the parameters of the layout it stands for */
	bool series;   /* a merged leaf: merged in series */
	char str[ISD_LAYOUT_MAXSTR];
};

struct pool {
	/* a tree for each node, and up to three groups for an opened bridge */
	struct tree t[ISD_LAYOUT_MAXNODES + 3];
	size_t used;
	bool ok;
};

static int by_str(const void *a, const void *b)
{
	return strcmp((*(struct tree *const *)a)->str, (*(struct tree *const *)b)->str);
}

static const char letter[] = {[ISD_NET_SPRING] = 'S', [ISD_NET_DAMPER] = 'D',
                              [ISD_NET_INERTER] = 'I'};

static bool is_leaf(const struct tree *t)
{
	return t->kind != ISD_NET_SERIES && t->kind != ISD_NET_PARALLEL && t->kind != ISD_NET_BRIDGE;
}

/* str = head(k0,k1,...) of the strings of kids[0 .. nk), cut to
 * ISD_LAYOUT_MAXSTR (which every layout's string fits). */
static void write_str(char *str, char head, struct tree *const *kids, size_t nk)
{
	const size_t cap = ISD_LAYOUT_MAXSTR;
	size_t used = (size_t)snprintf(str, cap, "%c(", head);
	for (size_t k = 0; k < nk && used < cap; ++k)
		used += (size_t)snprintf(str + used, cap - used, "%s%s", k ? "," : "", kids[k]->str);
	if (used < cap)
		snprintf(str + used, cap - used, ")");
}

/* The group `kind` (series or parallel) of the reduced trees kids[0 ..
 * nk) (NULL ones skipped) in canonical form: children of its own kind
 * spliced in, same-kind elements merged, the children sorted; a group of
 * one child is that child, NULL a group of none.  p->ok false when an
 * element merged twice (in series and then in parallel, say), which no
 * seed maps. */
static struct tree *group(struct pool *p, enum isd_net_kind kind, struct tree *const *kids,
                          size_t nk)
{
	struct tree *t = &p->t[p->used++];
	*t = (struct tree){.kind = kind};
	for (size_t k = 0; k < nk; ++k) {
		struct tree *c = kids[k];
		if (!c)
			continue;
		if (c->kind == t->kind) {
			/* associativity: S(a, S(b, c)) is S(a, b, c) */
			for (size_t q = 0; q < c->nkids; ++q)
				t->kid[t->nkids++] = c->kid[q];
		} else {
			t->kid[t->nkids++] = c;
		}
	}
	/* same-kind elements of one group merge into one */
	for (size_t a = 0; a < t->nkids; ++a) {
		for (size_t b = a + 1; b < t->nkids;) {
			struct tree *x = t->kid[a], *y = t->kid[b];
			if (!is_leaf(x) || x->kind != y->kind) {
				++b;
				continue;
			}
			bool merged_x = (x->mask & (x->mask - 1)) != 0;
			bool merged_y = (y->mask & (y->mask - 1)) != 0;
			if (merged_y || (merged_x && x->series != (t->kind == ISD_NET_SERIES)))
				p->ok = false;
			x->mask |= y->mask;
			x->series = t->kind == ISD_NET_SERIES;
			memmove(&t->kid[b], &t->kid[b + 1], (t->nkids - b - 1) * sizeof t->kid[0]);
			--t->nkids;
		}
	}
	if (t->nkids == 0)
		return NULL;
	if (t->nkids == 1)
		return t->kid[0];
	qsort(t->kid, t->nkids, sizeof t->kid[0], by_str);
	write_str(t->str, t->kind == ISD_NET_SERIES ? 'S' : 'P', t->kid, t->nkids);
	return t;
}

/* The bridge of the reduced branches br[0 .. 5) (none NULL), its
 * branches in the least of the symmetric orders by string, as
 * isd_layouts_bridges writes it.  Five elements of one kind are one
 * element, which isd_layouts_bridges leaves out and which shares its
 * value out neither as a series nor as a parallel group: no seed. */
static struct tree *bridge_tree(struct pool *p, struct tree *const *br)
{
	size_t same = 1;
	while (same < ISD_NET_BRIDGE_ARMS && is_leaf(br[same]) && br[same]->kind == br[0]->kind)
		++same;
	if (same == ISD_NET_BRIDGE_ARMS && is_leaf(br[0]))
		p->ok = false;
	struct tree *t = &p->t[p->used++];
	*t = (struct tree){.kind = ISD_NET_BRIDGE, .nkids = ISD_NET_BRIDGE_ARMS};
	for (size_t g = 0; g < ISD_LAYOUT_BRIDGE_SYMMETRIES; ++g) {
		struct tree *order[ISD_NET_BRIDGE_ARMS];
		char str[ISD_LAYOUT_MAXSTR];
		for (size_t k = 0; k < ISD_NET_BRIDGE_ARMS; ++k)
			order[k] = br[isd_layout_bridge_symmetry[g][k]];
		write_str(str, 'B', order, ISD_NET_BRIDGE_ARMS);
		if (g == 0 || strcmp(str, t->str) < 0) {
			memcpy(t->str, str, sizeof str);
			memcpy(t->kid, order, sizeof order);
		}
	}
	return t;
}

/* A bridge (branches a: 1-p, b: 1-q, c: p-2, d: q-2, e: p-q) without
 * branch `gone`, an element removed by opening it: what is left is
 * series-parallel. */
static struct tree *bridge_opened(struct pool *p, struct tree *const *br, size_t gone)
{
	struct tree *const a = br[0], *const b = br[1], *const c = br[2], *const d = br[3],
	                   *const e = br[4];
	if (gone == 4) { /* no arm: the two paths side by side */
		struct tree *ac[2] = {a, c}, *bd[2] = {b, d};
		struct tree *two[2] = {group(p, ISD_NET_SERIES, ac, 2), group(p, ISD_NET_SERIES, bd, 2)};
		return group(p, ISD_NET_PARALLEL, two, 2);
	}
	/* no branch x at one terminal: the far side y of x's inner node
	 * reaches the other terminal through the arm and x's neighbour;
	 * a gone: S(b, P(d, S(e, c))), and the others by symmetry */
	static const unsigned char near[4] = {1, 0, 3, 2}, across[4] = {3, 2, 1, 0},
	                           far_side[4] = {2, 3, 0, 1};
	struct tree *arm[2] = {e, br[far_side[gone]]};
	struct tree *side[2] = {br[across[gone]], group(p, ISD_NET_SERIES, arm, 2)};
	struct tree *path[2] = {br[near[gone]], group(p, ISD_NET_PARALLEL, side, 2)};
	return group(p, ISD_NET_SERIES, path, 2);
}

/* Node j of l (preorder; *param: the next parameter index) without the
 * removed parameter, in canonical form (group() and bridge_tree()); a
 * bridge that loses a branch is opened there (bridge_opened()).  NULL
 * when nothing is left of it. */
static struct tree *reduce(struct pool *p, const struct isd_layout *l, size_t j, size_t *param,
                           size_t removed)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0) {
		size_t me = (*param)++;
		if (me == removed)
			return NULL;
		struct tree *t = &p->t[p->used++];
		*t = (struct tree){.kind = nd->kind, .mask = 1u << me};
		snprintf(t->str, sizeof t->str, "%c", letter[nd->kind]);
		return t;
	}
	struct tree *kids[ISD_LAYOUT_MAXELEM];
	size_t gone = nd->nkids;
	for (size_t k = 0; k < nd->nkids; ++k)
		if (!(kids[k] = reduce(p, l, nd->kid[k], param, removed)))
			gone = k;
	if (nd->kind != ISD_NET_BRIDGE)
		return group(p, nd->kind, kids, nd->nkids);
	if (nd->nkids != ISD_NET_BRIDGE_ARMS) {
		p->ok = false;
		return NULL;
	}
	return gone < ISD_NET_BRIDGE_ARMS ? bridge_opened(p, kids, gone) : bridge_tree(p, kids);
}

/* The parameters of a reduced tree, in preorder (the layout order). */
static void leaves(const struct tree *t, unsigned *mask, bool *series, size_t *n)
{
	if (is_leaf(t)) {
		mask[*n] = t->mask;
		series[(*n)++] = t->series;
		return;
	}
	for (size_t k = 0; k < t->nkids; ++k)
		leaves(t->kid[k], mask, series, n);
}

bool isd_explore_sub_layout(const struct isd_layout *l, size_t removed, char *str, size_t nstr,
                            unsigned *mask, bool *series, size_t *nsub, int *bound)
{
	if (l->nnodes < 2 || removed >= l->nparams)
		return false;
	/* the removed element's group decides how it is removed */
	*bound = 0;
	size_t parent[ISD_LAYOUT_MAXNODES] = {0};
	for (size_t j = 0; j < l->nnodes; ++j)
		for (size_t k = 0; k < l->node[j].nkids; ++k)
			parent[l->node[j].kid[k]] = j;
	for (size_t j = 0, param = 0; j < l->nnodes; ++j)
		if (l->node[j].nkids == 0 && param++ == removed)
			*bound = l->node[parent[j]].kind == ISD_NET_SERIES ? 1 : -1;
	struct pool p = {.ok = true};
	size_t param = 0;
	struct tree *t = reduce(&p, l, 0, &param, removed);
	if (!t || !p.ok)
		return false;
	snprintf(str, nstr, "%s", t->str);
	*nsub = 0;
	leaves(t, mask, series, nsub);
	return true;
}

size_t isd_explore_seeds(const struct isd_layout *l, isd_explore_find_fn *find, void *ud,
                         double *seeds)
{
	size_t np = isd_layout_nparams(l), ns = 0;
	for (size_t r = 0; r < np; ++r) {
		char str[ISD_LAYOUT_MAXSTR];
		unsigned mask[ISD_LAYOUT_MAXELEM];
		bool series[ISD_LAYOUT_MAXELEM];
		size_t nsub;
		int bound;
		if (!isd_explore_sub_layout(l, r, str, sizeof str, mask, series, &nsub, &bound))
			continue;
		const struct candidate *sub = find(str, ud);
		if (!sub || !sub->done || !isfinite(sub->f))
			continue;
		double *x = seeds + ns * np;
		double lo, hi;
		isd_explore_bounds(isd_layout_param_kind(l, r), &lo, &hi);
		x[r] = bound > 0 ? hi : lo;
		for (size_t j = 0; j < nsub; ++j) {
			int c = __builtin_popcount(mask[j]);
			for (size_t p = 0; p < np; ++p)
				if (mask[j] >> p & 1) {
					isd_explore_bounds(isd_layout_param_kind(l, p), &lo, &hi);
					double val = series[j] ? sub->x[j] * c : sub->x[j] / c;
					x[p] = fmin(hi, fmax(lo, val));
				}
		}
		++ns;
	}
	return ns;
}
