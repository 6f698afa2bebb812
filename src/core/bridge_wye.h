/* SPDX-License-Identifier: GPL-3.0-or-later
 * A bridge layout that is series–parallel in disguise (bridge_wye.c).
 *
 * In the bridge of include/isd/network.h (a: 1-p, b: 1-q, c: p-2,
 * d: q-2, e: p-q) the branches a, b, e form a triangle over nodes 1, p,
 * q and c, d, e one over p, q, 2; a, c, e meet at node p alone and b, d,
 * e at q.  When the three branches of a triangle are elements of one
 * kind, the delta–wye transform replaces them by a star of three elements
 * of that kind, and when those of a star are, the wye–delta transform
 * replaces them by a triangle: either way the network becomes
 * series–parallel.  An element of kind K has the admittance v s^o (o = -1,
 * 0, 1), so the transform acts on the values v alone (star value at a
 * node = the sum of the triangle's pairwise products over the branch
 * opposite it; triangle value = the product of its ends' star values over
 * their sum): it maps positive values to positive values, and its inverse
 * does too.  Merging like elements in series or in parallel maps onto
 * every positive merged value.  Hence the bridge realises exactly the
 * admittances its series–parallel form realises, and deciding the form
 * decides the bridge. */
#ifndef ISD_CORE_BRIDGE_WYE_H
#define ISD_CORE_BRIDGE_WYE_H

#include <stddef.h>

#include "isd/layouts.h"

/* Two triangles and two stars. */
#define ISD_WYE_FORMS 4
/* The sources of a form's values: the bridge layout's values, then the
 * three the transform makes; and the merges of like elements. */
enum { ISD_WYE_SOURCES = ISD_LAYOUT_MAXELEM + 3, ISD_WYE_EXPRS = 2 * ISD_WYE_SOURCES };

struct isd_wye_expr {
	int op;   /* 0: source src; 1: in series, 2: in parallel, of kid[0], kid[1] */
	int src;  /* a source index (op 0) */
	int kid[2];
};

struct isd_wye {
	struct isd_layout sp;      /* the series–parallel form, canonical and reduced */
	int form;                  /* 0, 1: triangle a b e, c d e; 2, 3: star a c e, b d e */
	size_t np;                 /* the bridge layout's values */
	size_t arm[3];             /* the value indices of the three transformed branches */
	struct isd_wye_expr e[ISD_WYE_EXPRS];
	int value[ISD_LAYOUT_MAXELEM]; /* sp's value i is expression value[i] */
};

/* The series–parallel forms of layout l, one for each triangle or star of
 * three like elements of its bridge node, into forms[0 .. returned); 0
 * when l has no bridge or its bridge no such triangle or star. */
size_t isd_wye_forms(const struct isd_layout *l, struct isd_wye forms[ISD_WYE_FORMS]);
/* The form's values (w->sp's order) of the bridge layout's values. */
void isd_wye_to_sp(const struct isd_wye *w, const double *bridge, double *sp);
/* Bridge values that give the form's values sp (a merged value shared out
 * equally), positive when sp's are. */
void isd_wye_from_sp(const struct isd_wye *w, const double *sp, double *bridge);

#endif
