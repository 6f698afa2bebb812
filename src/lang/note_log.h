/* isd — notes printed once per source location.
 *
 * A note tells how isd read something that could have been meant another
 * way (see angle_note.h).  It is printed on the session's warning stream
 * as `file:line:col: note: ...` with the source line and a caret, but only
 * the first time a run reaches that location: a note inside a function
 * that map() calls a thousand times prints once.  The log is shared by the
 * threads of a sweep (under its lock) and emptied when the session starts
 * running a new text, so a REPL entry that reaches the location again
 * shows the note again.
 *
 * In a threaded sweep the first point to reach a location in time is not
 * the first in grid order, so there a note is not claimed when it is
 * made: the point writes it into its buffered warning stream, marked with
 * its location (isd_note_log_print_marked), and the buffers are written
 * out in grid order through isd_note_log_write, which keeps a marked note
 * only when its location is new.  The output is then a serial run's.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_NOTE_LOG_H
#define ISD_LANG_NOTE_LOG_H

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"

struct isd_note_log {
	pthread_mutex_t lock;
	const struct isd_sources *sources; /* the session's, for the source lines */
	struct isd_loc *seen;              /* locations noted in this run */
	size_t n, cap;
};

void isd_note_log_init(struct isd_note_log *log, const struct isd_sources *sources);
void isd_note_log_fini(struct isd_note_log *log);
/* Forget the locations noted so far (a new run). */
void isd_note_log_reset(struct isd_note_log *log);

/* The source text at loc (NULL when loc has none), its length in *len. */
const char *isd_note_log_text(const struct isd_note_log *log, struct isd_loc loc, size_t *len);

/* True (and loc is remembered) when no note was printed at loc in this
 * run; a log that cannot grow answers true, so a note is never lost. */
bool isd_note_log_first(struct isd_note_log *log, struct isd_loc loc);

/* True when a note was printed at loc in this run (loc is not added). */
bool isd_note_log_seen(struct isd_note_log *log, struct isd_loc loc);

/* The note as isd_note_log_print would print it, marked with loc for
 * isd_note_log_write, which decides whether it is printed. */
void isd_note_log_print_marked(const struct isd_note_log *log, FILE *out, struct isd_loc loc,
                               const char *msg);

/* Write text[len] to out, each marked note in it only when its location
 * is new to the log (then remembered); log NULL: the text as it is, marks
 * and all (for an inner sweep whose stream is an outer point's buffer). */
void isd_note_log_write(struct isd_note_log *log, FILE *out, const char *text, size_t len);

/* Print `note: msg` at loc on out (with the source line when loc has one). */
void isd_note_log_print(const struct isd_note_log *log, FILE *out, struct isd_loc loc,
                        const char *msg);

#endif
