/* isd — the characters of a string: strings hold UTF-8 bytes, and len,
 * indexing and slicing count characters (code points), so len("héllo") is
 * 5.  A byte that does not belong to a well-formed UTF-8 sequence counts
 * as one character of its own, so every byte string has a length.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_UTF8_H
#define ISD_LANG_UTF8_H

#include <stddef.h>

/* The byte offset just after the character that starts at byte i < len. */
size_t isd_utf8_next(const char *s, size_t len, size_t i);
/* The number of characters of s[0..len). */
size_t isd_utf8_count(const char *s, size_t len);
/* The byte offset of character k (len when k is the count or beyond). */
size_t isd_utf8_offset(const char *s, size_t len, size_t k);

#endif
