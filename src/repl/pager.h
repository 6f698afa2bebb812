/* isd — a pager for output longer than the terminal: $PAGER (default
 * "less -FRX"), run without a shell.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_REPL_PAGER_H
#define ISD_REPL_PAGER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* The pager of a REPL whose output is `out` (a terminal) and warnings `err`. */
struct isd_pager {
	FILE *out, *err;
	bool warned; /* a pager that cannot run is named once */
};

/* For isd_session_set_pager (ud: a struct isd_pager).  Pipes text into the
 * pager and waits for it when the text needs more rows than the terminal
 * has; returns false, having shown nothing, when it fits, when out is not
 * a terminal, when PAGER is set but blank, or when the pager cannot be
 * started (then a warning, once).  The command is PAGER split at blanks,
 * with no quoting: it is run directly (posix_spawnp), never by a shell,
 * and nothing of a script's text ever reaches it. */
bool isd_pager_show(void *ud, const char *text, size_t len);

#endif
