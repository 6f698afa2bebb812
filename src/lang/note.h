/* isd — notes on the session's warning stream.
 *
 * A note says how isd read something that could have been meant another
 * way (angle_note.h), or that a result is not what it seems: an optimum on
 * a bound of its search box is the box's answer, not the design's, and an
 * optimisation that spent its whole evaluation budget may not have
 * converged (the records say so too: at_bound, maxeval_hit, explore's
 * at_bound column).  It prints as `file:line:col: note: ...` with the
 * source line and a caret, once per source location per run
 * (note_log.h), so a minimize inside a sweep notes once; in a threaded
 * sweep, as the serial run would.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_NOTE_H
#define ISD_LANG_NOTE_H

#include "eval.h"

/* Whether a note at `at` is to be printed: the session has a warning
 * stream and this run has not noted `at` yet (outside a threaded sweep,
 * `at` is then remembered).  Asked before a note is composed. */
bool isd_note_due(struct isd_ctx *cx, struct isd_loc at);

/* Print `note: msg` at `at` on cx->err, after what cx->out holds. */
void isd_note_print(struct isd_ctx *cx, struct isd_loc at, const char *msg);

#endif
