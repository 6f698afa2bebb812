/* isd — the REPL's history file, kept with GNU readline's history library.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_REPL_HISTORY_H
#define ISD_REPL_HISTORY_H

#include <stdbool.h>
#include <stdio.h>

/* Entries kept in the file (stifle_history). */
#define ISD_HISTORY_MAX 1000

/* The history file: $ISD_HISTORY, else $XDG_STATE_HOME/isd/history, else
 * ~/.local/state/isd/history; for the last two the directory is created.
 * Returns a malloc'ed path (caller frees), or NULL with a warning on `err`
 * when there is none (no HOME, a directory that cannot be made). */
char *isd_history_path(FILE *err);

/* Read the file into readline's history.  A missing file is not an error;
 * any other failure is a warning on `err`. */
void isd_history_load(const char *path, FILE *err);

/* Add a finished entry (possibly several lines joined by '\n') as one item,
 * unless it is blank or the same as the previous item, and append it to the
 * file `path` at once (NULL: no file).  false when the file cannot be
 * written (a warning on `err`): the caller stops using it. */
bool isd_history_add(const char *path, const char *entry, FILE *err);

/* At the end of a session: read `path` back (this session's items and any
 * other session's appended since), keep its last ISD_HISTORY_MAX items and
 * write them through a temporary file in the same directory renamed over
 * it; a failure is a warning on `err`. */
void isd_history_save(const char *path, FILE *err);

#endif
