/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "road_csv_header.h"

#include <stdio.h>
#include <string.h>

static bool is_blank(char c)
{
	return c == ' ' || c == '\t';
}
static bool is_sep(char c)
{
	return c == ',' || c == ';' || c == '\t';
}

/* Copy src[0..n) into dst (size cap), cut, NUL-terminated, control bytes
 * shown as '?' (the text goes into messages). */
static void copy_cut(char *dst, size_t cap, const char *src, size_t n)
{
	size_t k = n < cap - 1 ? n : cap - 1;
	for (size_t i = 0; i < k; ++i) {
		unsigned char c = (unsigned char)src[i];
		dst[i] = c >= 0x20 && c != 0x7f ? (char)c : '?';
	}
	dst[k] = '\0';
}

static void trim(const char **s, size_t *n)
{
	while (*n && is_blank(**s)) {
		++*s;
		--*n;
	}
	while (*n && is_blank((*s)[*n - 1]))
		--*n;
}

/* One field f[0..n) (quotes already removed) at byte column pos. */
static enum isd_status field(const char *file, size_t lineno, size_t pos, const char *f, size_t n,
                             struct isd_csv_header *h, struct isd_diag *dg)
{
	if (h->n == ISD_CSV_MAXCOLS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                  "%s:%zu:%zu: the header has more than %d columns", file, lineno,
		                  pos, ISD_CSV_MAXCOLS);
	trim(&f, &n);
	struct isd_csv_col *c = &h->col[h->n];
	memset(c, 0, sizeof *c);
	c->pos = pos;
	c->unit.factor = 1;
	copy_cut(c->text, sizeof c->text, f, n);
	const char *lb = memchr(f, '[', n);
	size_t nn = lb ? (size_t)(lb - f) : n;
	const char *name = f;
	trim(&name, &nn);
	copy_cut(c->name, sizeof c->name, name, nn);
	if (lb) {
		size_t off = (size_t)(lb - f);
		const char *rb = memchr(lb, ']', n - off);
		size_t after = rb ? n - (size_t)(rb - f) - 1 : 0;
		if (!rb || after > 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_IO, "%s:%zu:%zu: column %zu '%s': %s", file,
			        lineno, pos, h->n + 1, c->text,
			        rb ? "text after the unit's ']' (expected 'name [unit]')"
			           : "the unit's '[' is not closed (expected 'name [unit]')");
		const char *u = lb + 1;
		size_t un = (size_t)(rb - u);
		trim(&u, &un);
		c->has_unit = true;
		if (un > 0) {
			size_t bad_off = 0, bad_len = 0;
			enum isd_status st = isd_unit_parse(u, un, &c->unit, &bad_off, &bad_len);
			if (st != ISD_OK) {
				char ut[64];
				copy_cut(ut, sizeof ut, u, un);
				return isd_errorf(
				        dg, ISD_LOC_NONE, ISD_E_IO,
				        "%s:%zu:%zu: column %zu '%s': %s '%s'", file, lineno,
				        pos + (size_t)(u - f), h->n + 1, c->text,
				        st == ISD_E_NAME ? "unknown unit" : "malformed unit", ut);
			}
		}
	}
	++h->n;
	return ISD_OK;
}

/* Commas, semicolons or tabs outside quotes: delimited; else blanks. */
static bool delimited(const char *line, size_t len)
{
	bool q = false;
	for (size_t i = 0; i < len; ++i) {
		if (line[i] == '"')
			q = !q;
		else if (!q && is_sep(line[i]))
			return true;
	}
	return false;
}

enum isd_status isd_csv_header_parse(const char *file, size_t lineno, const char *line, size_t len,
                                     struct isd_csv_header *h, struct isd_diag *dg)
{
	h->n = 0;
	enum isd_status st = ISD_OK;
	size_t i = 0;
	if (delimited(line, len)) {
		for (;;) {
			size_t start = i;
			while (i < len && is_blank(line[i]) && line[i] != '\t')
				++i;
			if (i < len && line[i] == '"') {
				/* RFC 4180: "" inside quotes is one quote */
				char buf[256];
				size_t k = 0, q0 = i++;
				for (;;) {
					if (i >= len)
						return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
						                  "%s:%zu:%zu: column %zu: the "
						                  "quote is not closed",
						                  file, lineno, q0 + 1, h->n + 1);
					if (line[i] == '"' && i + 1 < len && line[i + 1] == '"') {
						i += 2;
						if (k < sizeof buf)
							buf[k++] = '"';
					} else if (line[i] == '"') {
						++i;
						break;
					} else {
						if (k < sizeof buf)
							buf[k++] = line[i];
						++i;
					}
				}
				while (i < len && !is_sep(line[i]))
					++i;
				st = field(file, lineno, q0 + 1, buf, k, h, dg);
			} else {
				while (i < len && !is_sep(line[i]))
					++i;
				st = field(file, lineno, start + 1, line + start, i - start, h, dg);
			}
			if (st != ISD_OK || i >= len)
				return st;
			++i; /* the separator */
		}
	}
	/* blanks: a token that starts with '[' is the unit of the one before */
	while (i < len) {
		while (i < len && is_blank(line[i]))
			++i;
		if (i >= len)
			break;
		size_t start = i;
		while (i < len && !is_blank(line[i]))
			++i;
		size_t j = i;
		while (j < len && is_blank(line[j]))
			++j;
		if (j < len && line[j] == '[') {
			const char *rb = memchr(line + j, ']', len - j);
			i = rb ? (size_t)(rb - line) + 1 : len;
		}
		if ((st = field(file, lineno, start + 1, line + start, i - start, h, dg)) != ISD_OK)
			return st;
	}
	return ISD_OK;
}
