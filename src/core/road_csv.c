/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/road.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest data line we parse; a header line may be longer (it is skipped). */
#define LINE_MAX_LEN 255
/* Largest profile file we read into memory (bytes). */
#define FILE_MAX_BYTES (1024L * 1024L * 1024L)

/* A printable excerpt of line[0..len) for a message: at most 40 bytes,
 * control bytes and bytes above 0x7e shown as '?'. */
static void excerpt(const char *line, size_t len, char *out, size_t n)
{
	size_t k = 0, lim = len < 40 ? len : 40;
	for (size_t i = 0; i < lim && k + 1 < n; ++i) {
		unsigned char c = (unsigned char)line[i];
		out[k++] = c >= 0x20 && c < 0x7f ? (char)c : '?';
	}
	if (len > lim && k + 4 < n) {
		memcpy(out + k, "...", 3);
		k += 3;
	}
	out[k] = '\0';
}

static bool is_blank(char c) { return c == ' ' || c == '\t'; }

/* Two numbers separated by a comma, semicolon, tab or spaces, optionally
 * surrounded by blanks: "12.5, -0.003".  buf is NUL-terminated. */
static bool two_numbers(const char *buf, double *x, double *z)
{
	const char *p = buf;
	char *end;
	while (is_blank(*p))
		++p;
	errno = 0;
	*x = strtod(p, &end);
	if (end == p)
		return false;
	p = end;
	bool sep = false;
	while (is_blank(*p)) {
		++p;
		sep = true;
	}
	if (*p == ',' || *p == ';') {
		++p;
		sep = true;
	}
	if (!sep)
		return false;
	while (is_blank(*p))
		++p;
	*z = strtod(p, &end);
	if (end == p)
		return false;
	p = end;
	while (is_blank(*p))
		++p;
	return *p == '\0';
}

/* Append (x, z) to the growing arrays. */
static bool push(double **xs, double **zs, size_t *n, size_t *cap, double x, double z)
{
	if (*n == *cap) {
		size_t nc = *cap ? 2 * *cap : 256;
		double *a = realloc(*xs, nc * sizeof *a);
		if (!a)
			return false;
		*xs = a;
		double *b = realloc(*zs, nc * sizeof *b);
		if (!b)
			return false;
		*zs = b;
		*cap = nc;
	}
	(*xs)[*n] = x;
	(*zs)[*n] = z;
	++*n;
	return true;
}

/* Line by line over text[0..len): the line number counts '\n'. */
enum isd_status isd_road_profile_parse(const char *name, const char *text, size_t len,
                                       enum isd_road_outside outside, struct isd_road **out,
                                       struct isd_diag *dg)
{
	*out = NULL;
	if (!name)
		name = "<profile>";
	double *xs = NULL, *zs = NULL;
	size_t n = 0, cap = 0, lineno = 0, pos = 0;
	bool first = true;
	enum isd_status st = ISD_OK;
	char buf[LINE_MAX_LEN + 1], ex[64];
	/* Skip a UTF-8 byte order mark. */
	if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
		pos = 3;
	while (pos < len) {
		++lineno;
		const char *line = text + pos;
		const char *nl = memchr(line, '\n', len - pos);
		size_t ll = nl ? (size_t)(nl - line) : len - pos;
		pos += ll + (nl ? 1 : 0);
		if (ll > 0 && line[ll - 1] == '\r')
			--ll;
		if (memchr(line, '\0', ll)) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
			                "%s:%zu: unexpected NUL byte (not a text file?)", name, lineno);
			goto out;
		}
		size_t i = 0;
		while (i < ll && (is_blank(line[i])))
			++i;
		if (i == ll || line[i] == '#')
			continue;
		double x = 0, z = 0;
		bool ok = ll <= LINE_MAX_LEN;
		if (ok) {
			memcpy(buf, line, ll);
			buf[ll] = '\0';
			ok = two_numbers(buf, &x, &z);
		}
		if (!ok && first) { /* a header */
			first = false;
			continue;
		}
		first = false;
		if (!ok) {
			excerpt(line, ll, ex, sizeof ex);
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
			                ll > LINE_MAX_LEN
			                        ? "%s:%zu: line too long (expected two numbers, got '%s')"
			                        : "%s:%zu: expected two numbers (distance,height), got '%s'",
			                name, lineno, ex);
			goto out;
		}
		if (!isfinite(x) || !isfinite(z)) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
			                "%s:%zu: numbers must be finite (got %g and %g)", name, lineno, x,
			                z);
			goto out;
		}
		if (n > 0 && !(x > xs[n - 1])) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
			                "%s:%zu: distance %g m does not come after the previous one "
			                "(%g m); distances must increase", name, lineno, x, xs[n - 1]);
			goto out;
		}
		if (n >= ISD_ROAD_MAXPOINTS) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "%s:%zu: more than %d points", name,
			                lineno, ISD_ROAD_MAXPOINTS);
			goto out;
		}
		if (!push(&xs, &zs, &n, &cap, x, z)) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "%s: out of memory", name);
			goto out;
		}
	}
	if (n < 2) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                "%s: a profile needs at least two points (distance,height), found %zu",
		                name, n);
		goto out;
	}
	st = isd_road_profile(xs, zs, n, ISD_ROAD_SPACE, outside, out, dg);
out:
	free(xs);
	free(zs);
	return st;
}

enum isd_status isd_road_profile_read(const char *path, enum isd_road_outside outside,
                                      struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot open '%s': %s", path,
		                  strerror(errno));
	char *text = NULL;
	size_t len = 0, cap = 0;
	enum isd_status st = ISD_OK;
	for (;;) {
		if (len == cap) {
			if (cap >= (size_t)FILE_MAX_BYTES) {
				st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
				                "%s: file larger than %ld bytes", path, FILE_MAX_BYTES);
				goto out;
			}
			size_t nc = cap ? 2 * cap : 65536;
			char *t = realloc(text, nc);
			if (!t) {
				st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "%s: out of memory", path);
				goto out;
			}
			text = t;
			cap = nc;
		}
		size_t k = fread(text + len, 1, cap - len, fp);
		len += k;
		if (k == 0)
			break;
	}
	if (ferror(fp)) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot read '%s': %s", path,
		                strerror(errno));
		goto out;
	}
	st = isd_road_profile_parse(path, text ? text : "", len, outside, out, dg);
out:
	free(text);
	fclose(fp);
	return st;
}
