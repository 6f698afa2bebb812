/* isd — enumeration of series–parallel suspension layouts.
 *
 * A layout is the shape of a network of springs, dampers and inerters with
 * the element values left free.  isd_layouts_enumerate() lists, once each,
 * every distinct series–parallel layout that uses at most S springs, D
 * dampers and B inerters (every count vector (s, d, b) with s <= S, d <= D,
 * b <= B and s + d + b >= 1).
 *
 * Canonical form.  A layout is an element, or a series or parallel node of
 * two or more children where
 *  - no child is a node of the same kind (series and parallel are
 *    associative, so S(a, S(b, c)) is written S(a, b, c)), and
 *  - the children are sorted by the byte order (strcmp) of their canonical
 *    strings (series and parallel are commutative).
 * The canonical string writes a spring "S", a damper "D", an inerter "I",
 * a series node "S(...)" and a parallel node "P(...)" with the children
 * joined by ",": e.g. "P(D,S,S(I,S))".  Two layouts are the same exactly
 * when their canonical strings are equal.
 *
 * Reducible layouts are dropped: a series or parallel node with two or
 * more element children of the same kind (two springs, two dampers or two
 * inerters directly in series or directly in parallel), because those
 * elements combine into one element of that kind and the layout equals a
 * smaller one, which is listed.  Nothing else is dropped: different
 * topologies can still give the same family of admittances for special
 * reasons (e.g. equivalences that are not series/parallel reductions);
 * they are kept as separate layouts.  A repeated identical non-element
 * child, as in S(P(D,S),P(D,S)), is not reducible by this rule and is kept.
 *
 * The list is ordered by the number of elements, then by canonical string.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_LAYOUTS_H
#define ISD_ISD_LAYOUTS_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/network.h"
#include "isd/status.h"

/* Largest budget S + D + B accepted by isd_layouts_enumerate(), and
 * largest total N of isd_layouts_enumerate_max(). */
#define ISD_LAYOUT_MAXELEM 8
/* How many layouts of any mix of at most ISD_LAYOUT_MAXELEM elements there
 * are, and of at most one element more (the list that is refused): counts
 * the unit test checks by an independent count. */
#define ISD_LAYOUT_COUNT_MAX 78695
#define ISD_LAYOUT_COUNT_ABOVE 440251
/* A tree of n elements has at most 2 n - 1 nodes. */
#define ISD_LAYOUT_MAXNODES (2 * ISD_LAYOUT_MAXELEM - 1)
/* Room for the canonical string of the largest layout (5 n - 4 chars). */
#define ISD_LAYOUT_MAXSTR 48

struct isd_layout_node {
	enum isd_net_kind kind;                 /* element, series, parallel or bridge */
	unsigned char nkids;                    /* 0 for an element, 5 for a bridge, else >= 2 */
	unsigned char kid[ISD_LAYOUT_MAXELEM];  /* indices into isd_layout.node */
};

/* node[0] is the root and the nodes are stored in depth-first preorder:
 * a node's first child follows it and each later child follows the whole
 * subtree of the previous one.  The parameters (element values) of a
 * layout are its elements in that order: depth first, left to right, i.e.
 * the order in which they appear in the canonical string. */
struct isd_layout {
	size_t nnodes;
	struct isd_layout_node node[ISD_LAYOUT_MAXNODES];
	size_t springs, dampers, inerters; /* element counts per kind */
	size_t nparams;                    /* springs + dampers + inerters */
	char str[ISD_LAYOUT_MAXSTR];       /* canonical string, NUL-terminated */
};

/* Every distinct layout within the budget of S springs, D dampers and B
 * inerters (definition above).  *list gets a malloc'ed array of *n layouts
 * owned by the caller (release with isd_layouts_free); both are left NULL /
 * 0 on failure.  ISD_E_ARG when S + D + B is 0 or above ISD_LAYOUT_MAXELEM,
 * ISD_E_NOMEM. */
enum isd_status isd_layouts_enumerate(size_t S, size_t D, size_t B, struct isd_layout **list,
                                      size_t *n, struct isd_diag *dg) ISD_MUST_CHECK;
/* Like isd_layouts_enumerate with a limit on the total as well: every
 * distinct layout with at most S springs, D dampers, B inerters and N
 * elements in all (every (s, d, b) with s <= S, d <= D, b <= B and
 * 1 <= s + d + b <= N).  A kind's limit may exceed N (S = D = B = N gives
 * every mix of at most N elements).  ISD_E_ARG when min(N, S + D + B) is 0
 * or above ISD_LAYOUT_MAXELEM, ISD_E_NOMEM. */
enum isd_status isd_layouts_enumerate_max(size_t S, size_t D, size_t B, size_t N,
                                          struct isd_layout **list, size_t *n,
                                          struct isd_diag *dg) ISD_MUST_CHECK;
/* The bridge layouts (isd_net_bridge) of five and six elements, those
 * that no series–parallel layout lists and that synthesis searches after
 * the series–parallel layouts of their size (every network of at most six
 * elements is one of these or series–parallel: the Wheatstone bridge is
 * the only non-series–parallel two-terminal graph of five edges, and a
 * six-edge one is a bridge with one branch a pair, or a bridge with one
 * more element in series or in parallel, K4 among them).  Written
 * "B(a,b,c,d,e)" with the branches in the order of isd_net_bridge; of the
 * four orders the bridge's symmetries give (swap the terminals: a<->c,
 * b<->d; mirror p and q: a<->b, c<->d; both) the least by strcmp is the
 * canonical one.  Listed:
 *  - five elements: every assignment of spring, damper and inerter to the
 *    five branches, one per symmetry class, but for the three of one kind
 *    throughout, which are one element (ISD_LAYOUT_BRIDGES_5 = 78);
 *  - six elements: a bridge of five single elements with one branch a
 *    two-element series or parallel pair of different kinds, and
 *    P(B(...),x) and S(B(...),x) for a bridge of single elements (not all
 *    of one kind) and an element x (ISD_LAYOUT_BRIDGES_6 = 1116).
 * Budget as isd_layouts_enumerate_max: at most S springs, D dampers, B
 * inerters and N elements (bridges need N >= 5; none otherwise, *n = 0).
 * Ordered by element count, then canonical string.  *list is malloc'ed
 * (isd_layouts_free); ISD_E_NOMEM. */
#define ISD_LAYOUT_BRIDGE_MAXELEM 6
#define ISD_LAYOUT_BRIDGES_5      78
#define ISD_LAYOUT_BRIDGES_6      1116
/* The orders of the branches a, b, c, d, e that give the same network, by
 * which the canonical string is chosen: as given, terminals swapped
 * (a<->c, b<->d), p and q mirrored (a<->b, c<->d), both. */
#define ISD_LAYOUT_BRIDGE_SYMMETRIES 4
extern const unsigned char isd_layout_bridge_symmetry[ISD_LAYOUT_BRIDGE_SYMMETRIES]
                                                     [ISD_NET_BRIDGE_ARMS];
enum isd_status isd_layouts_bridges(size_t S, size_t D, size_t B, size_t N,
                                    struct isd_layout **list, size_t *n,
                                    struct isd_diag *dg) ISD_MUST_CHECK;
/* Whether the layout has a bridge node. */
bool isd_layout_has_bridge(const struct isd_layout *layout);
/* The layouts of isd_layouts_enumerate_max and of isd_layouts_bridges for
 * one budget in one list: of each size the series-parallel layouts, then
 * the bridge layouts (each part in its own order).  *list is malloc'ed
 * (isd_layouts_free); ISD_E_ARG and ISD_E_NOMEM as those two. */
enum isd_status isd_layouts_with_bridges(size_t S, size_t D, size_t B, size_t N,
                                         struct isd_layout **list, size_t *n,
                                         struct isd_diag *dg) ISD_MUST_CHECK;
/* Release a list from isd_layouts_enumerate (NULL-safe). */
void isd_layouts_free(struct isd_layout *list);

/* Build the network of a layout (a bridge node included) with the element
 * values values[0 .. nparams) in SI (N/m, N*s/m, kg), in the layout's
 * parameter order.  *out
 * gets a new node with one reference.  ISD_E_ARG for a value that is not
 * positive and finite or a malformed layout (not in preorder, a node with
 * fewer than two children, a bridge without five), and whatever
 * isd_net_series/parallel/bridge return. */
enum isd_status isd_layout_build(const struct isd_layout *layout, const double *values,
                                 struct isd_net **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* Number of free parameters (elements) of the layout. */
size_t isd_layout_nparams(const struct isd_layout *layout);
/* Kind (ISD_NET_SPRING, _DAMPER or _INERTER) of parameter i; ISD_NET_SERIES,
 * which is no element kind, when i >= nparams. */
enum isd_net_kind isd_layout_param_kind(const struct isd_layout *layout, size_t i);

#endif
