/* isd — text appended to a caller's buffer, with snprintf's contract: len
 * counts what the whole text needs, buf[0..n) holds as much of it as fits,
 * NUL-terminated when n > 0 and something was written.  The describers of
 * polynomials, roads and networks build their text this way.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_TEXTBUF_H
#define ISD_ISD_TEXTBUF_H

#include <stdarg.h>
#include <stddef.h>

struct isd_textbuf {
	char *buf;
	size_t n, len;
};

void isd_textbuf_printf(struct isd_textbuf *t, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void isd_textbuf_vprintf(struct isd_textbuf *t, const char *fmt, va_list ap)
	__attribute__((format(printf, 2, 0)));

#endif
