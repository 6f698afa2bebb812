/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/printable.h"

/* Whether byte b continues a UTF-8 sequence, within [lo, hi]. */
static int cont(unsigned char b, unsigned char lo, unsigned char hi)
{
	return b >= lo && b <= hi;
}

size_t isd_printable_len(const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	unsigned char b = p[0];
	if (b < 0x20 || b == 0x7f)
		return 0;
	if (b < 0x80)
		return 1;
	/* well-formed UTF-8 (Unicode table 3-7): no overlong forms, no
	 * surrogates, nothing past U+10FFFF */
	if (b >= 0xc2 && b <= 0xdf) {
		if (!cont(p[1], 0x80, 0xbf))
			return 0;
		/* U+0080..U+009F are the C1 controls (CSI among them) */
		return b == 0xc2 && p[1] < 0xa0 ? 0 : 2;
	}
	if (b >= 0xe0 && b <= 0xef) {
		unsigned char lo = b == 0xe0 ? 0xa0 : 0x80, hi = b == 0xed ? 0x9f : 0xbf;
		return cont(p[1], lo, hi) && cont(p[2], 0x80, 0xbf) ? 3 : 0;
	}
	if (b >= 0xf0 && b <= 0xf4) {
		unsigned char lo = b == 0xf0 ? 0x90 : 0x80, hi = b == 0xf4 ? 0x8f : 0xbf;
		return cont(p[1], lo, hi) && cont(p[2], 0x80, 0xbf) && cont(p[3], 0x80, 0xbf) ? 4 : 0;
	}
	return 0;
}
