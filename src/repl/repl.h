/* isd — the read-eval-print loop and the shared end-of-input report.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_REPL_REPL_H
#define ISD_REPL_REPL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

struct isd_session;

/* Read entries from `in` and run each through session `s` (borrowed) until
 * end of input or `quit`.  An entry that ends inside a bracket or after an
 * operator is continued on the next line (prompt "... "); an error prints
 * its diagnostic and the loop goes on; Ctrl-C drops the entry being typed
 * or stops the running one; with `editing`, Ctrl-D at "... " drops the
 * entry and Ctrl-D at "isd> " ends the loop.  A line ending in '\' is
 * continued, as in a script.  `editing`: GNU readline on the terminal, with
 * history, completion and a banner; otherwise plain lines with the prompts
 * written to `out` (--interactive).  Installs the SIGINT handler.
 * Returns the exit status: 0, or 1 when the reader cannot be set up. */
int isd_repl_run(struct isd_session *s, FILE *in, FILE *out, FILE *err, bool editing);

/* Print to `err` the diagnostic for text that ended unfinished (the session
 * answered ISD_E_INCOMPLETE and no more input will come), pointing just
 * after its last visible character. */
void isd_repl_report_incomplete(FILE *err, const char *name, const char *text, size_t len,
                                uint32_t first_line);

#endif
