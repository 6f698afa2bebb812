/* isd — rewriting a layout into other layouts of its family, exactly.
 *
 * The admittances a series, parallel or bridge network realises depend
 * only on the sets its parts realise, so two rules rewrite a layout into
 * layouts of the same family without comparing any admittances:
 *  - substitution: a part (a subtree, or two or more of the children of a
 *    series or parallel node) that is a layout of a known family may be
 *    replaced by another member of that family;
 *  - the ladder lemma: for one element kind x (admittance v s^o) and any
 *    network Y, S(x, P(x, Y)) and P(x, S(x, Y)) realise the same
 *    admittances.  With Y = s^o Z, P(c1, S(c2, Z)) = ((c1 + c2) Z +
 *    c1 c2)/(Z + c2) and S(c3, P(c4, Z)) = (c3 Z + c3 c4)/(Z + c3 + c4) in
 *    units of s^o; scaling all of Y's values by mu scales Z, and c3 =
 *    c1 + c2, c4 = c1 (c1 + c2)/c2, mu = ((c1 + c2)/c2)^2 map the first
 *    onto the second, c1 = c3 c4/(c3 + c4), c2 = c3 - c1, 1/mu back, so
 *    positive values map onto positive values both ways.
 * A rewritten network is put in canonical form (isd_layout_canonical),
 * which merges like elements that come to meet: two springs in series are
 * a spring, and every positive spring is two in series, so that too keeps
 * the family.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_FAMILY_REWRITE_H
#define ISD_LANG_FAMILY_REWRITE_H

#include <stdbool.h>
#include <stddef.h>

/* Room for a rewritten layout's string: a member substituted for a part
 * may have more elements than the part. */
#define ISD_REWRITE_MAXSTR 160

/* The canonical string (isd/layouts.h) of a layout string that need not
 * be canonical: nested series (parallel) nodes flattened, like elements of
 * one node merged, a node left with one child replaced by it, children
 * sorted by strcmp, a bridge "B(a,b,c,d,e)" in the least of its four
 * symmetric orders and a bridge of five like elements one element.  False
 * for a malformed string or one longer than cap allows. */
bool isd_layout_canonical(const char *in, char *out, size_t cap);

/* The other members of the family of the layout `part` (a canonical
 * string): up to max of their canonical strings in out, and their count;
 * 0 when part is no layout of a known family. */
typedef size_t (*isd_rewrite_members)(const char *part, const char **out, size_t max, void *ud);
/* One rewritten layout (canonical); true to stop. */
typedef bool (*isd_rewrite_visit)(const char *form, void *ud);

/* Every rewrite of the canonical layout `form` by one substitution or one
 * use of the ladder lemma, to visit (a form may come more than once).
 * True when visit stopped it. */
bool isd_layout_rewrites(const char *form, isd_rewrite_members members, isd_rewrite_visit visit,
                         void *ud);

#endif
