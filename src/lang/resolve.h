/* isd — the resolver: before a statement runs, each name in its tree is
 * told where its value lives (a parameter's slot in a call frame, a
 * builtin, or the global table), so evaluation looks up no name by
 * comparing strings.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_RESOLVE_H
#define ISD_LANG_RESOLVE_H

#include "ast.h"

/* Resolve every name of statement s (a top-level tree: no enclosing
 * function).  Writes only into s's own nodes, before anything evaluates
 * them: the tree is read-only afterwards, so threads may share it.  A tree
 * never resolved still evaluates, looking names up by name. */
void isd_resolve(struct isd_node *s);

#endif
