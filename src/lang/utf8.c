/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "utf8.h"

static int continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

size_t isd_utf8_next(const char *s, size_t len, size_t i)
{
	unsigned char c = (unsigned char)s[i];
	size_t more;
	unsigned char lo = 0x80, hi = 0xBF; /* the allowed range of the second byte */
	if (c < 0x80)
		return i + 1;
	if (c >= 0xC2 && c <= 0xDF) {
		more = 1;
	} else if (c >= 0xE0 && c <= 0xEF) {
		more = 2;
		if (c == 0xE0)
			lo = 0xA0; /* no overlong forms */
		else if (c == 0xED)
			hi = 0x9F; /* no surrogates */
	} else if (c >= 0xF0 && c <= 0xF4) {
		more = 3;
		if (c == 0xF0)
			lo = 0x90;
		else if (c == 0xF4)
			hi = 0x8F; /* nothing beyond U+10FFFF */
	} else {
		return i + 1;
	}
	if (i + more >= len) /* cut short by the end */
		return i + 1;
	unsigned char c1 = (unsigned char)s[i + 1];
	if (c1 < lo || c1 > hi)
		return i + 1;
	for (size_t k = 2; k <= more; ++k)
		if (!continuation((unsigned char)s[i + k]))
			return i + 1;
	return i + 1 + more;
}

size_t isd_utf8_count(const char *s, size_t len)
{
	size_t n = 0;
	for (size_t i = 0; i < len; i = isd_utf8_next(s, len, i))
		++n;
	return n;
}

size_t isd_utf8_offset(const char *s, size_t len, size_t k)
{
	size_t i = 0;
	for (; i < len && k > 0; --k)
		i = isd_utf8_next(s, len, i);
	return i;
}
