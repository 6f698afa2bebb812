/* isd — showing values to the user.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_PRINT_H
#define ISD_LANG_PRINT_H

#include <stdio.h>

#include "eval.h"
#include "value.h"

/* A quantity with its unit: "19000 N/m", "49.6372 rad/s" (display unit if set). */
void isd_format_num(char *buf, size_t n, struct isd_value v, int digits);
/* The unit the number v is shown in, into buf: its display unit if set,
 * else its SI unit ("" for a plain number).  Returns buf. */
const char *isd_shown_unit(struct isd_value v, char *buf, size_t n);
/* Print a value as the REPL shows it (top-level strings without quotes). */
void isd_print_value(struct isd_ctx *cx, FILE *out, struct isd_value v);
/* Print a value nested in a list or record (strings quoted). */
void isd_print_inner(struct isd_ctx *cx, FILE *out, struct isd_value v);

/* s[0..len) for a message, as a string literal would be typed: in quotes,
 * with the escapes \" \\ \n \t, any other control character or byte that
 * is not UTF-8 as \xNN (so no message sends a control to the terminal),
 * cut with "..." after the quote when longer than buf holds.  Returns buf. */
const char *isd_quote_text(char *buf, size_t n, const char *s, size_t len);

#endif
