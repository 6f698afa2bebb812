/* SPDX-License-Identifier: GPL-3.0-or-later
 * A bridge layout's series–parallel forms by the delta–wye and wye–delta
 * transforms of three like elements (bridge_wye.h). */
#include "bridge_wye.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* The branches of each form, in the order its formulas name them. */
static const unsigned char form_arms[ISD_WYE_FORMS][3] = {
	{0, 1, 4}, /* triangle over 1, p, q: a, b, e */
	{2, 3, 4}, /* triangle over p, q, 2: c, d, e */
	{0, 2, 4}, /* star at p: a, c, e */
	{1, 3, 4}, /* star at q: b, d, e */
};

/* A tree under construction: the layout's nodes, the form's new ones. */
enum { POOL = 3 * ISD_LAYOUT_MAXNODES };
struct node {
	enum isd_net_kind kind;
	size_t nk;
	int kid[ISD_LAYOUT_MAXELEM];
	int expr; /* an element: how its value is made */
	char str[ISD_LAYOUT_MAXSTR];
};
struct work {
	struct node t[POOL];
	size_t nt, ne;
	struct isd_wye *w;
	bool ok;
};

static bool is_element(enum isd_net_kind k)
{
	return k == ISD_NET_SPRING || k == ISD_NET_DAMPER || k == ISD_NET_INERTER;
}

static int new_expr(struct work *wk, int op, int src, int k0, int k1)
{
	if (wk->ne >= ISD_WYE_EXPRS) {
		wk->ok = false;
		return 0;
	}
	wk->w->e[wk->ne] = (struct isd_wye_expr){.op = op, .src = src, .kid = {k0, k1}};
	return (int)wk->ne++;
}

static int new_node(struct work *wk, enum isd_net_kind kind)
{
	if (wk->nt >= POOL) {
		wk->ok = false;
		return 0;
	}
	wk->t[wk->nt] = (struct node){.kind = kind};
	return (int)wk->nt++;
}

static int element(struct work *wk, enum isd_net_kind kind, int src)
{
	int id = new_node(wk, kind);
	wk->t[id].expr = new_expr(wk, 0, src, 0, 0);
	return id;
}

static int pair(struct work *wk, enum isd_net_kind kind, int x, int y)
{
	int id = new_node(wk, kind);
	wk->t[id].nk = 2;
	wk->t[id].kid[0] = x;
	wk->t[id].kid[1] = y;
	return id;
}

/* The series–parallel network that replaces the bridge of branches br[]
 * in form f, the transform's three elements of kind k being the sources
 * np, np + 1, np + 2 (their values in isd_wye_to_sp's order). */
static int replace(struct work *wk, int f, enum isd_net_kind k, const int *br)
{
	int n = (int)wk->w->np;
	int n0 = element(wk, k, n), n1 = element(wk, k, n + 1), n2 = element(wk, k, n + 2);
	enum isd_net_kind S = ISD_NET_SERIES, P = ISD_NET_PARALLEL;
	switch (f) {
	case 0: /* star o: 1-o n0, o-p n1, o-q n2; then c, d */
		return pair(wk, S, n0, pair(wk, P, pair(wk, S, n1, br[2]), pair(wk, S, n2, br[3])));
	case 1: /* star o: o-2 n0, p-o n1, q-o n2; a, b before */
		return pair(wk, S, pair(wk, P, pair(wk, S, br[0], n1), pair(wk, S, br[1], n2)), n0);
	case 2: /* triangle 1-2 n0, 1-q n1, 2-q n2; b, d beside */
		return pair(wk, P, n0, pair(wk, S, pair(wk, P, br[1], n1), pair(wk, P, br[3], n2)));
	default: /* triangle 1-2 n0, 1-p n1, 2-p n2; a, c beside */
		return pair(wk, P, n0, pair(wk, S, pair(wk, P, br[0], n1), pair(wk, P, br[2], n2)));
	}
}

/* Node j of l as a tree (*param: the next value index), its bridge in
 * form f; wk->ok false when the form does not apply. */
static int from_layout(struct work *wk, const struct isd_layout *l, size_t j, size_t *param, int f)
{
	const struct isd_layout_node *nd = &l->node[j];
	if (nd->nkids == 0)
		return element(wk, nd->kind, (int)(*param)++);
	int kids[ISD_LAYOUT_MAXELEM];
	size_t first[ISD_LAYOUT_MAXELEM];
	for (size_t k = 0; k < nd->nkids && k < ISD_LAYOUT_MAXELEM; ++k) {
		first[k] = *param;
		kids[k] = from_layout(wk, l, nd->kid[k], param, f);
	}
	if (nd->kind != ISD_NET_BRIDGE) {
		int id = new_node(wk, nd->kind);
		wk->t[id].nk = nd->nkids;
		memcpy(wk->t[id].kid, kids, nd->nkids * sizeof kids[0]);
		return id;
	}
	enum isd_net_kind k = l->node[nd->kid[form_arms[f][0]]].kind;
	for (size_t i = 0; i < 3; ++i) {
		const struct isd_layout_node *arm = &l->node[nd->kid[form_arms[f][i]]];
		if (arm->nkids != 0 || arm->kind != k)
			wk->ok = false;
		wk->w->arm[i] = first[form_arms[f][i]];
	}
	return replace(wk, f, k, kids);
}

/* Node id in reduced form: children of its own kind spliced in, like
 * elements merged (their values combined in series or in parallel); a
 * node left with one child is that child. */
static int reduce(struct work *wk, int id)
{
	struct node *t = &wk->t[id];
	if (t->nk == 0)
		return id;
	int kids[2 * ISD_LAYOUT_MAXELEM];
	size_t nk = 0;
	for (size_t k = 0; k < t->nk; ++k) {
		int c = reduce(wk, t->kid[k]);
		const struct node *cn = &wk->t[c];
		if (cn->kind == t->kind)
			for (size_t q = 0; q < cn->nk && nk < 2 * ISD_LAYOUT_MAXELEM; ++q)
				kids[nk++] = cn->kid[q];
		else if (nk < 2 * ISD_LAYOUT_MAXELEM)
			kids[nk++] = c;
	}
	int op = t->kind == ISD_NET_SERIES ? 1 : 2;
	for (size_t a = 0; a < nk; ++a)
		for (size_t b = a + 1; b < nk;) {
			struct node *x = &wk->t[kids[a]];
			const struct node *y = &wk->t[kids[b]];
			if (!is_element(x->kind) || x->kind != y->kind) {
				++b;
				continue;
			}
			x->expr = new_expr(wk, op, 0, x->expr, y->expr);
			memmove(&kids[b], &kids[b + 1], (nk - b - 1) * sizeof kids[0]);
			--nk;
		}
	if (nk == 1)
		return kids[0];
	if (nk > ISD_LAYOUT_MAXELEM) {
		wk->ok = false;
		nk = ISD_LAYOUT_MAXELEM;
	}
	t->nk = nk;
	memcpy(t->kid, kids, nk * sizeof kids[0]);
	return id;
}

/* The canonical string of node id, its children sorted by theirs. */
static void canonical(struct work *wk, int id)
{
	struct node *t = &wk->t[id];
	if (t->nk == 0) {
		t->str[0] = t->kind == ISD_NET_SPRING ? 'S' : t->kind == ISD_NET_DAMPER ? 'D' : 'I';
		t->str[1] = '\0';
		return;
	}
	for (size_t k = 0; k < t->nk; ++k)
		canonical(wk, t->kid[k]);
	/* by insertion: qsort's comparison could not reach the pool */
	for (size_t a = 1; a < t->nk; ++a)
		for (size_t b = a; b > 0 && strcmp(wk->t[t->kid[b - 1]].str, wk->t[t->kid[b]].str) > 0;
		     --b) {
			int x = t->kid[b];
			t->kid[b] = t->kid[b - 1];
			t->kid[b - 1] = x;
		}
	char str[ISD_LAYOUT_MAXSTR];
	size_t cap = sizeof str;
	size_t used = (size_t)snprintf(str, cap, "%c(", t->kind == ISD_NET_SERIES ? 'S' : 'P');
	for (size_t k = 0; k < t->nk && used < cap; ++k)
		used += (size_t)snprintf(str + used, cap - used, "%s%s", k ? "," : "",
		                         wk->t[t->kid[k]].str);
	if (used + 1 < cap)
		snprintf(str + used, cap - used, ")");
	else
		wk->ok = false;
	memcpy(t->str, str, sizeof str);
}

/* Node id into w->sp in preorder; the values' expressions in w->value. */
static void emit(struct work *wk, int id)
{
	struct isd_layout *sp = &wk->w->sp;
	const struct node *t = &wk->t[id];
	if (sp->nnodes >= ISD_LAYOUT_MAXNODES || sp->nparams >= ISD_LAYOUT_MAXELEM) {
		wk->ok = false;
		return;
	}
	size_t me = sp->nnodes++;
	sp->node[me].kind = t->kind;
	sp->node[me].nkids = (unsigned char)t->nk;
	if (t->nk == 0) {
		wk->w->value[sp->nparams++] = t->expr;
		++*(t->kind == ISD_NET_SPRING   ? &sp->springs
		    : t->kind == ISD_NET_DAMPER ? &sp->dampers
		                                : &sp->inerters);
		return;
	}
	for (size_t k = 0; k < t->nk && wk->ok; ++k) {
		sp->node[me].kid[k] = (unsigned char)sp->nnodes;
		emit(wk, t->kid[k]);
	}
}


size_t isd_wye_forms(const struct isd_layout *l, struct isd_wye forms[ISD_WYE_FORMS])
{
	if (!isd_layout_has_bridge(l) || l->nparams > ISD_LAYOUT_MAXELEM)
		return 0;
	size_t n = 0;
	for (int f = 0; f < ISD_WYE_FORMS; ++f) {
		struct isd_wye *w = &forms[n];
		memset(w, 0, sizeof *w);
		w->form = f;
		w->np = l->nparams;
		struct work wk = {.w = w, .ok = true};
		size_t param = 0;
		int root = from_layout(&wk, l, 0, &param, f);
		if (wk.ok)
			root = reduce(&wk, root);
		if (wk.ok)
			canonical(&wk, root);
		if (wk.ok)
			emit(&wk, root);
		if (wk.ok) {
			snprintf(w->sp.str, sizeof w->sp.str, "%s", wk.t[root].str);
			++n;
		}
	}
	return n;
}

static double eval(const struct isd_wye *w, int e, const double *src)
{
	const struct isd_wye_expr *x = &w->e[e];
	if (x->op == 0)
		return src[x->src];
	double a = eval(w, x->kid[0], src), b = eval(w, x->kid[1], src);
	return x->op == 1 ? a * b / (a + b) : a + b;
}

void isd_wye_to_sp(const struct isd_wye *w, const double *bridge, double *sp)
{
	double src[ISD_WYE_SOURCES];
	memcpy(src, bridge, w->np * sizeof src[0]);
	double x = bridge[w->arm[0]], y = bridge[w->arm[1]], z = bridge[w->arm[2]];
	double *n = src + w->np;
	if (w->form < 2) {
		/* delta to wye: the star value at a node is the sum of the
		 * triangle's pairwise products over the branch opposite it (x, y,
		 * z = a, b, e: opposite 1 is e, opposite p is b, opposite q is a;
		 * c, d, e likewise with 2 for 1) */
		double s = x * y + x * z + y * z;
		n[0] = s / z;
		n[1] = s / y;
		n[2] = s / x;
	} else {
		/* wye to delta: a branch of the triangle is the product of its
		 * ends' star values over their sum (x, y, z = a, c, e to 1, 2, q:
		 * 1-2, 1-q, 2-q; b, d, e likewise with p for q) */
		double s = x + y + z;
		n[0] = x * y / s;
		n[1] = x * z / s;
		n[2] = y * z / s;
	}
	for (size_t i = 0; i < w->sp.nparams; ++i)
		sp[i] = eval(w, w->value[i], src);
}

/* Expression e takes the value v: in series each part twice it, in
 * parallel each half, which combine back to v. */
static void share(const struct isd_wye *w, int e, double v, double *src)
{
	const struct isd_wye_expr *x = &w->e[e];
	if (x->op == 0) {
		src[x->src] = v;
		return;
	}
	double part = x->op == 1 ? 2 * v : v / 2;
	share(w, x->kid[0], part, src);
	share(w, x->kid[1], part, src);
}

void isd_wye_from_sp(const struct isd_wye *w, const double *sp, double *bridge)
{
	double src[ISD_WYE_SOURCES] = {0};
	for (size_t i = 0; i < w->sp.nparams; ++i)
		share(w, w->value[i], sp[i], src);
	memcpy(bridge, src, w->np * sizeof src[0]);
	const double *n = src + w->np;
	double *x = &bridge[w->arm[0]], *y = &bridge[w->arm[1]], *z = &bridge[w->arm[2]];
	if (w->form < 2) { /* the inverse of delta to wye: wye to delta */
		double s = n[0] + n[1] + n[2];
		*x = n[0] * n[1] / s;
		*y = n[0] * n[2] / s;
		*z = n[1] * n[2] / s;
	} else { /* delta to wye */
		double s = n[0] * n[1] + n[0] * n[2] + n[1] * n[2];
		*x = s / n[2];
		*y = s / n[1];
		*z = s / n[0];
	}
}
