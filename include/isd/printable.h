/* isd — printable text: which bytes of a string a terminal or another
 * program may be shown as they are.  Used wherever isd writes a string it
 * did not compose (titles, column and run names) where a control character
 * would act instead of showing: a gnuplot script, a terminal plot.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_PRINTABLE_H
#define ISD_ISD_PRINTABLE_H

#include <stddef.h>

/* The length in bytes (1 to 4) of the printable character that starts at
 * s, or 0 when the byte at s (not the terminating NUL) must be replaced:
 * a control character (C0, DEL, C1: line breaks, escapes) or a byte that is
 * not part of well-formed UTF-8 (so no decoder can read a control out of
 * it).  The caller writes a replacement for that one byte and goes on. */
size_t isd_printable_len(const char *s);

#endif
