/* SPDX-License-Identifier: GPL-3.0-or-later
 * The bridge layouts of five and six elements (isd_layouts_bridges,
 * include/isd/layouts.h): every combination of branches, written in the
 * least of the four orders the bridge's symmetries allow, duplicates
 * dropped after sorting; a bridge of five like elements, which is one
 * element, left out. */
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "isd/layouts.h"

const unsigned char isd_layout_bridge_symmetry[ISD_LAYOUT_BRIDGE_SYMMETRIES]
                                              [ISD_NET_BRIDGE_ARMS] = {
	{0, 1, 2, 3, 4}, {2, 3, 0, 1, 4}, {1, 0, 3, 2, 4}, {3, 2, 1, 0, 4}};

struct list {
	struct isd_layout *v;
	size_t n, cap;
	struct isd_diag *dg;
};

static int by_size_then_str(const void *a, const void *b)
{
	const struct isd_layout *x = a, *y = b;
	if (x->nparams != y->nparams)
		return x->nparams < y->nparams ? -1 : 1;
	return strcmp(x->str, y->str);
}

/* The node `kind` over the layouts kids[0 .. k), in the order given:
 * node 0 the root, each child's nodes after it in preorder.  The
 * string's letter is S, P or B. */
static void join(enum isd_net_kind kind, const struct isd_layout *const *kids, size_t k,
                 struct isd_layout *out)
{
	memset(out, 0, sizeof *out);
	out->node[0].kind = kind;
	out->node[0].nkids = (unsigned char)k;
	size_t off = 1, len = 2;
	out->str[0] = kind == ISD_NET_BRIDGE ? 'B' : kind == ISD_NET_SERIES ? 'S' : 'P';
	out->str[1] = '(';
	for (size_t j = 0; j < k; ++j) {
		const struct isd_layout *c = kids[j];
		out->node[0].kid[j] = (unsigned char)off;
		for (size_t i = 0; i < c->nnodes; ++i) {
			struct isd_layout_node nd = c->node[i];
			for (size_t m = 0; m < nd.nkids; ++m)
				nd.kid[m] = (unsigned char)(nd.kid[m] + off);
			out->node[off + i] = nd;
		}
		off += c->nnodes;
		out->springs += c->springs;
		out->dampers += c->dampers;
		out->inerters += c->inerters;
		if (j)
			out->str[len++] = ',';
		size_t cl = strlen(c->str);
		memcpy(out->str + len, c->str, cl);
		len += cl;
	}
	out->str[len++] = ')';
	out->str[len] = '\0';
	out->nnodes = off;
	out->nparams = out->springs + out->dampers + out->inerters;
}

bool isd_layout_has_bridge(const struct isd_layout *l)
{
	for (size_t j = 0; j < l->nnodes && j < ISD_LAYOUT_MAXNODES; ++j)
		if (l->node[j].kind == ISD_NET_BRIDGE)
			return true;
	return false;
}

/* The bridge of the branches br[0 .. 5) in its canonical order. */
static void bridge(const struct isd_layout *const *br, struct isd_layout *out)
{
	struct isd_layout cand;
	for (size_t g = 0; g < ISD_LAYOUT_BRIDGE_SYMMETRIES; ++g) {
		const struct isd_layout *kids[ISD_NET_BRIDGE_ARMS];
		for (size_t i = 0; i < ISD_NET_BRIDGE_ARMS; ++i)
			kids[i] = br[isd_layout_bridge_symmetry[g][i]];
		join(ISD_NET_BRIDGE, kids, ISD_NET_BRIDGE_ARMS, g ? &cand : out);
		if (g && strcmp(cand.str, out->str) < 0)
			*out = cand;
	}
}

/* Whether the five branches are one element each, all of one kind: a
 * network that is one element of that kind. */
static bool one_kind(const struct isd_layout *const *br)
{
	for (size_t i = 1; i < ISD_NET_BRIDGE_ARMS; ++i)
		if (br[i] != br[0])
			return false;
	return true;
}

static bool within(const struct isd_layout *l, size_t S, size_t D, size_t B, size_t N)
{
	return l->springs <= S && l->dampers <= D && l->inerters <= B && l->nparams <= N;
}

static enum isd_status push(struct list *L, const struct isd_layout *l)
{
	if (L->n == L->cap) {
		size_t cap = L->cap ? 2 * L->cap : 256;
		struct isd_layout *v = realloc(L->v, cap * sizeof *v);
		if (!v)
			return isd_errorf(L->dg, ISD_LOC_NONE, ISD_E_NOMEM,
			                  "out of memory listing the bridge layouts");
		L->v = v;
		L->cap = cap;
	}
	L->v[L->n++] = *l;
	return ISD_OK;
}

enum isd_status isd_layouts_bridges(size_t S, size_t D, size_t B, size_t N,
                                    struct isd_layout **list, size_t *n, struct isd_diag *dg)
{
	*list = NULL;
	*n = 0;
	if (N > ISD_LAYOUT_BRIDGE_MAXELEM)
		N = ISD_LAYOUT_BRIDGE_MAXELEM;
	if (N < ISD_NET_BRIDGE_ARMS)
		return ISD_OK;
	/* the branches: the three elements first, then the six two-element
	 * pairs of different kinds */
	struct isd_layout *parts;
	size_t nparts;
	enum isd_status st = isd_layouts_enumerate_max(1, 1, 1, 2, &parts, &nparts, dg);
	if (st != ISD_OK)
		return st;
	struct list L = {.dg = dg};
	size_t nel = 0; /* parts[0 .. nel) are the elements, the pairs follow */
	while (nel < nparts && parts[nel].nparams == 1)
		++nel;
	enum { SINGLES = 243 }; /* 3^5 assignments of the five branches */
	const struct isd_layout *br[ISD_NET_BRIDGE_ARMS];
	struct isd_layout b5, l;
	for (unsigned code = 0; code < SINGLES && !st; ++code) {
		for (unsigned i = 0, c = code; i < ISD_NET_BRIDGE_ARMS; ++i, c /= 3)
			br[i] = &parts[c % 3];
		if (one_kind(br))
			continue;
		bridge(br, &b5);
		if (within(&b5, S, D, B, N))
			st = push(&L, &b5);
		/* with one more element in parallel or in series; "B(" sorts
		 * before every element's letter, so the bridge is the first child */
		for (size_t x = 0; x < nel && N > ISD_NET_BRIDGE_ARMS && !st; ++x)
			for (int k = 0; k < 2 && !st; ++k) {
				const struct isd_layout *kids[2] = {&b5, &parts[x]};
				join(k ? ISD_NET_SERIES : ISD_NET_PARALLEL, kids, 2, &l);
				if (within(&l, S, D, B, N))
					st = push(&L, &l);
			}
	}
	/* one branch a pair: its place, the pair, the four single elements */
	for (size_t at = 0; at < ISD_NET_BRIDGE_ARMS && N > ISD_NET_BRIDGE_ARMS && !st; ++at)
		for (size_t pr = nel; pr < nparts && !st; ++pr)
			for (unsigned code = 0; code < SINGLES / 3 && !st; ++code) {
				for (unsigned i = 0, c = code; i < ISD_NET_BRIDGE_ARMS; ++i) {
					if (i == at) {
						br[i] = &parts[pr];
					} else {
						br[i] = &parts[c % 3];
						c /= 3;
					}
				}
				bridge(br, &l);
				if (within(&l, S, D, B, N))
					st = push(&L, &l);
			}
	if (!st && L.n) {
		qsort(L.v, L.n, sizeof *L.v, by_size_then_str);
		size_t k = 1;
		for (size_t i = 1; i < L.n; ++i)
			if (strcmp(L.v[i].str, L.v[k - 1].str) != 0)
				L.v[k++] = L.v[i];
		L.n = k;
	}
	isd_layouts_free(parts);
	if (st) {
		free(L.v);
		return st;
	}
	*list = L.v;
	*n = L.n;
	return ISD_OK;
}

enum isd_status isd_layouts_with_bridges(size_t S, size_t D, size_t B, size_t N,
                                         struct isd_layout **list, size_t *n,
                                         struct isd_diag *dg)
{
	struct isd_layout *sp = NULL, *br = NULL;
	size_t nsp = 0, nbr = 0;
	*list = NULL;
	*n = 0;
	enum isd_status st = isd_layouts_enumerate_max(S, D, B, N, &sp, &nsp, dg);
	if (st == ISD_OK)
		st = isd_layouts_bridges(S, D, B, N, &br, &nbr, dg);
	if (st == ISD_OK && nbr) {
		struct isd_layout *all = malloc((nsp + nbr) * sizeof *all);
		if (!all) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory listing the layouts");
		} else {
			size_t i = 0, k = 0, m = 0;
			while (i < nsp || k < nbr)
				all[m++] = k == nbr || (i < nsp && sp[i].nparams <= br[k].nparams) ? sp[i++]
				                                                                    : br[k++];
			isd_layouts_free(sp);
			sp = all;
			nsp = m;
		}
	}
	isd_layouts_free(br);
	if (st != ISD_OK) {
		isd_layouts_free(sp);
		return st;
	}
	*list = sp;
	*n = nsp;
	return ISD_OK;
}
