/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/textbuf.h"

#include <stdarg.h>
#include <stdio.h>

void isd_textbuf_vprintf(struct isd_textbuf *t, const char *fmt, va_list ap)
{
	size_t room = t->len < t->n ? t->n - t->len : 0;
	int k = vsnprintf(room ? t->buf + t->len : NULL, room, fmt, ap);
	if (k > 0)
		t->len += (size_t)k;
}

void isd_textbuf_printf(struct isd_textbuf *t, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	isd_textbuf_vprintf(t, fmt, ap);
	va_end(ap);
}
