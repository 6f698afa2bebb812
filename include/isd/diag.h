/* isd — diagnostics: source locations, the error sink, and the printer.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_DIAG_H
#define ISD_ISD_DIAG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "isd/status.h"

/* A byte range in one source text.  `src` indexes the session's list of
 * sources; ISD_SRC_NONE means "no location yet" (library code reports
 * errors without one and the evaluator fills in the call's location). */
struct isd_loc {
	uint32_t src; /* index of the source, or ISD_SRC_NONE */
	uint32_t off; /* byte offset of the first byte */
	uint32_t len; /* length in bytes (0: a point, shown as a caret) */
};
#define ISD_SRC_NONE UINT32_MAX
#define ISD_LOC_NONE ((struct isd_loc){ISD_SRC_NONE, 0, 0})

/* One source text: a file, a REPL entry, `-e` code. */
struct isd_source {
	char *name;          /* "model.isd", "<stdin>", "<cmdline>" (owned) */
	char *text;          /* the text (owned, NUL-terminated) */
	size_t len;          /* bytes in text */
	uint32_t first_line; /* line number of the text's first line */
};

/* The sources of a session; texts stay alive for the whole session so that
 * a function defined in one entry can report errors in a later one. */
struct isd_sources {
	struct isd_source *v;
	size_t n, cap;
};

void isd_sources_init(struct isd_sources *ss);
void isd_sources_fini(struct isd_sources *ss);
/* Copies name and text; returns the new index, or ISD_SRC_NONE when out of memory. */
uint32_t isd_sources_add(struct isd_sources *ss, const char *name, const char *text, size_t len,
                         uint32_t first_line);

/* The error sink: the first error of a statement.  Later errors are ignored
 * until isd_diag_clear() so that one mistake gives one message. */
#define ISD_DIAG_MSG 512
struct isd_diag {
	enum isd_status code;   /* ISD_OK when empty */
	struct isd_loc loc;     /* where: the span underlined with '~' */
	uint32_t caret;         /* byte offset of the '^' (loc.off unless set) */
	char msg[ISD_DIAG_MSG]; /* the message, without "error: " */
	struct isd_loc note_loc;     /* optional secondary location */
	char note[ISD_DIAG_MSG];     /* optional note ("to match this '('"), "" if none */
};

void isd_diag_clear(struct isd_diag *dg);

/* Record an error (if none is recorded yet) and return `code`.  Never allocates. */
enum isd_status isd_errorf(struct isd_diag *dg, struct isd_loc loc, enum isd_status code,
                           const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* isd_errorf(dg, loc, ISD_E_NOMEM, "out of memory"): the one wording of an
 * allocation failure, at `loc` (ISD_LOC_NONE in library code). */
enum isd_status isd_error_nomem(struct isd_diag *dg, struct isd_loc loc);
/* Attach a note to the recorded error. */
void isd_diag_notef(struct isd_diag *dg, struct isd_loc loc, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* Give the recorded error a location if it has none (library errors). */
void isd_diag_default_loc(struct isd_diag *dg, struct isd_loc loc);

/* Format a reason (why a measure is infinite, why a test failed) into the
 * caller's buffer why[0..n): the library's analyses explain themselves this
 * way without a sink.  A NULL `why` or n == 0 writes nothing, so callers
 * that do not want the reason pass NULL. */
void isd_say(char *why, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Print as
 *   name:LINE:COL: error: message
 *      12 | source line
 *         |     ~~~~^~~~
 * Columns are 1-based code points; tabs in the source are copied to the
 * underline so that it stays aligned. */
void isd_diag_print(FILE *out, const struct isd_diag *dg, const struct isd_sources *ss);

/* Print a note that stands alone (not attached to an error), in the same
 * form with "note" for "error" and the caret at the start of loc. */
void isd_diag_print_note(FILE *out, const struct isd_sources *ss, struct isd_loc loc,
                         const char *msg);

/* 1-based line and column (in code points) of byte `off` of source `src`. */
void isd_loc_line_col(const struct isd_sources *ss, uint32_t src, uint32_t off, uint32_t *line,
                      uint32_t *col);

#endif
