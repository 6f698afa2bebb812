/* isd — families of layouts: layouts that realise the same set of
 * admittances (equal Q up to renaming of the values).
 *
 * Two layouts are compared only when their normalised admittances (the
 * denominator's leading coefficient 1) have the same shape: the degrees of
 * numerator and denominator and which coefficients are identically zero
 * (zero at random values).  Two layouts of one shape are compared at
 * two random draws of the values of each, unless rewrites settle it
 * first: layouts that one substitution of a part by another member of the
 * part's family, or one use of the ladder lemma, takes one to the other
 * are of one family, exactly (family_rewrite.h), and so are chains of
 * them (classes by union-find; a class that reaches two families found
 * by comparisons leaves both unsettled).  The layouts are taken by element count, so that the families of
 * all smaller layouts are known.  "B realises Q_A(x)" is
 * decided first by synthesize's exact decision (isd_synth_decide: the
 * values pinned and the realisation verified, or an exclusion with a
 * witness), and only where it is undecided by a fit of B's values (least
 * squares on the logarithms of the coefficients, minimize's "auto", then
 * Levenberg-Marquardt) whose end counts only when the network it gives
 * passes synthesize's check on the dense grid.  One exclusion puts the
 * layouts apart; every draw realised both ways makes them one family;
 * anything else (a fit that did not end at a verified realisation, which
 * proves nothing, no exclusion on a second decision of the open draws
 * with ten times the boxes, nor at further draws decided exactly) leaves
 * the pair unsettled, and both families are
 * reported unsettled rather than merged or split by a tolerance.  A
 * family is a set, not a shape: layouts of one shape whose coefficients
 * satisfy different inequalities are different families.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_EXPLORE_FAMILY_H
#define ISD_LANG_EXPLORE_FAMILY_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/layouts.h"
#include "isd/status.h"

/* Checked to here: the 551 layouts of at most 5 elements in seconds,
 * every pair settled; of six elements, the 413 of at most one spring, two
 * dampers and three inerters in some twelve seconds of processor time and
 * the 749 of at most two of each in thirty, every pair settled.  The 2,753
 * of at most 6 take some five minutes of processor time, two and a half
 * on two threads (866 families, 49 layouts unsettled; before the draws away
 * from near cancellations and the values pinned where a branch vanishes
 * on the imaginary axis 871 and 166, before the classes of
 * chained rewrites 874 and 215, before the further draws 386, before the
 * rewrites twenty minutes of one core, 979 families and 937 unsettled):
 * what is left are pairs of one shape that neither realise the other's
 * draws nor are excluded at any, most with three or four dampers, as
 * P(D,S(P(D,I),P(D,S(I,S)))) against P(D,S(D,P(I,S(D,P(I,S))))).  With
 * bridges six elements cost more: the 920 layouts of the (2, 2, 2) budget
 * take twelve minutes of processor time (578 families, 9 layouts
 * unsettled; 23 before the draws and values of the line above, in
 * seventeen).  Seven elements are not checked. */
#define ISD_FAMILY_MAX_ELEMENTS 6

/* family[i] (0-based, numbered in the order of each family's first
 * member) and degree[i] (the McMillan degree of layout i's admittance: the
 * larger of its numerator's and denominator's degree) for the n layouts;
 * settled[i] false when layout i's family met an unsettled pair (a layout
 * of another family neither excluded nor verified to realise it), so that
 * its membership is not proved.
 * ISD_E_NOMEM, or the status of a failed analysis (in dg);
 * ISD_E_INTERRUPT on Ctrl-C. */
enum isd_status isd_layout_families(const struct isd_layout *const *layouts, size_t n,
                                    size_t *family, int *degree, bool *settled,
                                    struct isd_diag *dg);

/* The same in steps, for a caller that runs the groups on several threads:
 * the layouts' shapes and groups (layouts of one shape; different shapes
 * are different families, so the groups are independent but for the
 * rewrites, which read the families of smaller layouts), then for each
 * level 1 .. isd_family_work_levels() in turn (set by
 * isd_family_work_level, between the groups' runs) each group (groups 0 ..
 * isd_family_work_groups() - 1, in any order, each once, on any thread;
 * the statuses as above), which takes the group's layouts of that many
 * elements; then the result, which is isd_layout_families' whatever the
 * order of the groups.  The layouts must outlive w. */
struct isd_family_work;
enum isd_status isd_family_work_new(const struct isd_layout *const *layouts, size_t n,
                                    struct isd_family_work **w, struct isd_diag *dg);
size_t isd_family_work_groups(const struct isd_family_work *w);
size_t isd_family_work_levels(const struct isd_family_work *w);
void isd_family_work_level(struct isd_family_work *w, size_t level);
enum isd_status isd_family_work_group(struct isd_family_work *w, size_t group,
                                      struct isd_diag *dg);
void isd_family_work_result(struct isd_family_work *w, size_t *family, int *degree,
                            bool *settled);
void isd_family_work_free(struct isd_family_work *w);

/* Whether layout a realises the admittance of layout b at b's random draw
 * `draw` (0 and 1 are the draws families compares; a draw whose poles and
 * zeros nearly meet is drawn again, explore_family.c): *yes
 * when the exact decision or a fit gives a realisation that passes
 * synthesize's check on the dense grid; false for an exclusion and for an
 * undecided case alike. */
enum isd_status isd_layout_realises_draw(const struct isd_layout *a, const struct isd_layout *b,
                                         unsigned draw, bool *yes, struct isd_diag *dg);
/* Whether the exact decision with `boxes` boxes excludes that layout a
 * realises the admittance of b at b's draw `draw` (*yes: a witness). */
enum isd_status isd_layout_excluded_from_draw(const struct isd_layout *a, const struct isd_layout *b,
                                              unsigned draw, long boxes, bool *yes,
                                              struct isd_diag *dg);

#endif
