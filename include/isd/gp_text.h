/* isd — the one place where strings become gnuplot code.
 *
 * The rule: nothing a script says is executed by gnuplot.  gnuplot runs a
 * shell command for text in backquotes, substitutes @name macros, and
 * reads '<command' (data) and '|command' (output) as pipes; a line break
 * ends a command and starts the next, a backslash at the end of a line
 * (comments included) joins the next line to it, and an argument that
 * starts with '-' is an option.  So every string isd writes into a
 * gnuplot script or command line goes through this module:
 *  - text (titles, axis labels, legend names) is a single-quoted gnuplot
 *    string, where gnuplot expands nothing and reads no escape ('' is one
 *    quote); control characters become spaces and bytes that are not
 *    UTF-8 become '?' (isd_printable_len), so no line break can occur;
 *  - a file name is a single-quoted string too, written "./name" when it
 *    is relative, so it never starts with '<', '|', '-', '+', '~' or '$';
 *    a name with a control character cannot be written faithfully and is
 *    refused (isd_gp_file_ok);
 *  - a comment gets the text's replacements and a space after a final
 *    backslash.
 * Checked against gnuplot 5.4 (tests/golden/hostile.c runs the written
 * scripts by hand).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_GP_TEXT_H
#define ISD_ISD_GP_TEXT_H

#include <stdbool.h>
#include <stdio.h>

/* text as a single-quoted gnuplot string. */
void isd_gp_put_text(FILE *f, const char *text);
/* Whether path can be named in a gnuplot script: not empty, no control
 * character. */
bool isd_gp_file_ok(const char *path);
/* path (isd_gp_file_ok) as a single-quoted gnuplot string, "./" before a
 * relative one. */
void isd_gp_put_file(FILE *f, const char *path);
/* "# " lead text "\n": lead is isd's own words, text any string. */
void isd_gp_put_comment(FILE *f, const char *lead, const char *text);

#endif
