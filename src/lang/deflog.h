/* isd — the session's record of its definitions, from which save() writes
 * a script that makes them again: the source text of every top-level
 * assignment and fn definition in the order they ran, the global names
 * each mentions, and the names clear() removed.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_DEFLOG_H
#define ISD_LANG_DEFLOG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "ast.h"

struct isd_deflog_event {
	char *name;   /* the name defined or cleared (owned) */
	char *text;   /* the defining statement as written (owned); NULL: cleared */
	char **reads; /* global names the statement mentions (owned) */
	size_t nreads;
	bool same_stmt; /* made by the statement of the event before (a for
	                 * loop defines several names): written once, with it */
};

struct isd_deflog {
	struct isd_deflog_event *v;
	size_t n, cap;
};

void isd_deflog_init(struct isd_deflog *log);
void isd_deflog_fini(struct isd_deflog *log);

/* Record that `stmt` (a statement that ran) defined `name`: its text is
 * prefix followed by text[0..len).  False when out of memory (nothing
 * recorded). */
bool isd_deflog_define(struct isd_deflog *log, const char *name, const char *prefix,
                       const char *text, size_t len, const struct isd_node *stmt);
/* The same for a statement that defined several names (a for loop: its
 * variable and what its body assigns): one event per name, written as
 * one statement.  names[0..n), n >= 1. */
bool isd_deflog_define_all(struct isd_deflog *log, const char *const *names, size_t n,
                           const char *text, size_t len, const struct isd_node *stmt);
/* Record that `name` was removed.  False when out of memory. */
bool isd_deflog_clear(struct isd_deflog *log, const char *name);

/* Write to f the statements that make the names for which live(name, ud)
 * holds, as a script: the latest definition of each (except "_"), and,
 * before it, every earlier definition a statement written reads, so that
 * each statement sees the values it saw (a function's body reads the
 * globals when it is called: they count as read where it is called).
 * Names defined on the way but not live are cleared at the end.  False
 * when out of memory (f may hold part of it). */
bool isd_deflog_write(const struct isd_deflog *log, bool (*live)(const char *name, void *ud),
                      void *ud, FILE *f);

#endif
