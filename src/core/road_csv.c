/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/road.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "road_csv_header.h"

/* Longest data line we parse, and longest header line. */
#define LINE_MAX_LEN 255
#define HEADER_MAX_LEN 4096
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

/* Numbers separated by a comma, semicolon, tab or blanks (one comma or
 * semicolon per gap), optionally surrounded by blanks: "12.5, -0.003".
 * buf is NUL-terminated.  The count, at most max (more is an error), or
 * 0 when the line is not numbers alone. */
static size_t numbers(const char *buf, double *v, size_t max)
{
	const char *p = buf;
	size_t n = 0;
	while (is_blank(*p))
		++p;
	for (;;) {
		char *end;
		errno = 0;
		double x = strtod(p, &end);
		if (end == p || n == max)
			return 0;
		v[n++] = x;
		p = end;
		bool sep = false;
		while (is_blank(*p)) {
			++p;
			sep = true;
		}
		if (*p == ',' || *p == ';') {
			++p;
			sep = true;
			while (is_blank(*p))
				++p;
		} else if (*p == '\0') {
			return n;
		}
		if (!sep)
			return 0;
	}
}

/* Which columns hold the position and the height, and their units. */
struct columns {
	size_t n;      /* numbers per data line */
	size_t ix, iz; /* position and height columns */
	double fx, fz; /* their factors to SI */
	enum isd_road_domain dom;
};

static const struct isd_dim dim_length = ISD_DIM_LENGTH, dim_time = ISD_DIM_TIME;

/* A column that reads as a length: no unit (metres, the default) or a
 * length unit. */
static bool is_length(const struct isd_csv_col *c)
{
	return !c->has_unit || isd_dim_compatible(c->unit.dim, dim_length);
}

/* From a header: the height is the last column (a length); the position
 * the first other column that is a length (a distance: space), else the
 * first that is a time (a time road).  So export(sample(road)), which
 * writes t, x, z, reads back against distance. */
static enum isd_status pick_columns(const char *name, size_t lineno, const struct isd_csv_header *h,
                                    struct columns *c, struct isd_diag *dg)
{
	char what[64];
	if (h->n < 2)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_IO,
		        "%s:%zu: the header names %zu column, a profile needs two (distance "
		        "or time, then height)",
		        name, lineno, h->n);
	const struct isd_csv_col *z = &h->col[h->n - 1];
	if (!is_length(z))
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_IO,
		        "%s:%zu:%zu: column %zu '%s': the height must be a length, got %s", name,
		        lineno, z->pos, h->n, z->text,
		        isd_dim_describe(z->unit.dim, what, sizeof what));
	c->n = h->n;
	c->iz = h->n - 1;
	c->fz = z->unit.factor;
	for (int pass = 0; pass < 2; ++pass) {
		for (size_t k = 0; k + 1 < h->n; ++k) {
			const struct isd_csv_col *x = &h->col[k];
			bool fits = pass == 0 ? is_length(x)
			                      : x->has_unit &&
			                                isd_dim_compatible(x->unit.dim, dim_time);
			if (fits) {
				c->ix = k;
				c->fx = x->unit.factor;
				c->dom = pass == 0 ? ISD_ROAD_SPACE : ISD_ROAD_TIME;
				return ISD_OK;
			}
		}
	}
	const struct isd_csv_col *x = &h->col[0];
	return isd_errorf(
	        dg, ISD_LOC_NONE, ISD_E_IO,
	        "%s:%zu:%zu: column 1 '%s': the position must be a distance or a time, got "
	        "%s",
	        name, lineno, x->pos, x->text, isd_dim_describe(x->unit.dim, what, sizeof what));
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

/* Line by line over text[0..len): the line number counts '\n'.  Without
 * a header: two numbers a line, distance and height in metres. */
/* The error for a data line of `got` numbers where the columns need `ncols`
 * (the line itself quoted, shortened); returns ISD_E_IO. */
static enum isd_status count_error(const char *name, size_t lineno, const char *line, size_t ll,
                                   size_t ncols, struct isd_diag *dg)
{
	char ex[64];
	excerpt(line, ll, ex, sizeof ex);
	if (ll > LINE_MAX_LEN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                  "%s:%zu: line too long (expected %zu numbers, got '%s')", name,
		                  lineno, ncols, ex);
	else if (ncols != 2)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                  "%s:%zu: expected %zu numbers (one per column of "
		                  "the header), "
		                  "got '%s'",
		                  name, lineno, ncols, ex);
	else
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                  "%s:%zu: expected two numbers (distance,height), got '%s'", name,
		                  lineno, ex);
}

/* Whether position x (SI) may follow the n points xs read so far: it must
 * increase, and the profile must stay within ISD_ROAD_MAXPOINTS.  ISD_E_IO
 * naming the line otherwise. */
static enum isd_status check_next(const char *name, size_t lineno, enum isd_road_domain dom,
                                  const double *xs, size_t n, double x, struct isd_diag *dg)
{
	const char *what = dom == ISD_ROAD_TIME ? "time" : "distance";
	const char *unit = dom == ISD_ROAD_TIME ? "s" : "m";
	if (n > 0 && !(x > xs[n - 1]))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                  "%s:%zu: %s %g %s does not come after the previous one "
		                  "(%g %s); %ss must increase",
		                  name, lineno, what, x, unit, xs[n - 1], unit, what);
	if (n >= ISD_ROAD_MAXPOINTS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "%s:%zu: more than %d points", name,
		                  lineno, ISD_ROAD_MAXPOINTS);
	return ISD_OK;
}

enum isd_status isd_road_profile_parse(const char *name, const char *text, size_t len,
                                       enum isd_road_outside outside, struct isd_road **out,
                                       struct isd_diag *dg)
{
	*out = NULL;
	if (!name)
		name = "<profile>";
	double *xs = NULL, *zs = NULL;
	size_t n = 0, cap = 0, lineno = 0, pos = 0;
	bool first = true, hdr_units = false;
	struct columns cols = {2, 0, 1, 1.0, 1.0, ISD_ROAD_SPACE};
	struct isd_csv_header hdr = {0};
	enum isd_status st = ISD_OK;
	char buf[LINE_MAX_LEN + 1];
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
		double v[ISD_CSV_MAXCOLS];
		size_t got = 0;
		if (ll <= LINE_MAX_LEN) {
			memcpy(buf, line, ll);
			buf[ll] = '\0';
			got = numbers(buf, v, ISD_CSV_MAXCOLS);
		}
		if (got == 0 && first) { /* the header: its units and columns */
			first = false;
			if (ll > HEADER_MAX_LEN) {
				st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
				                "%s:%zu: header line longer than %d bytes", name,
				                lineno, HEADER_MAX_LEN);
				goto out;
			}
			if ((st = isd_csv_header_parse(name, lineno, line, ll, &hdr, dg)))
				goto out;
			for (size_t k = 0; k < hdr.n; ++k)
				hdr_units = hdr_units || hdr.col[k].has_unit;
			/* one plain name is a title, not columns (see below) */
			if (!hdr_units && hdr.n < 2) {
				hdr.n = 0;
				continue;
			}
			if ((st = pick_columns(name, lineno, &hdr, &cols, dg)))
				goto out;
			continue;
		}
		first = false;
		if (hdr.n && !hdr_units && n == 0 && got == 2 && cols.n != 2) {
			/* a title line without units ("road A, measured 2024"), as
			 * before headers had units: distance,height in metres */
			cols = (struct columns){2, 0, 1, 1.0, 1.0, ISD_ROAD_SPACE};
			hdr.n = 0;
		}
		if (got != cols.n) {
			st = count_error(name, lineno, line, ll, cols.n, dg);
			goto out;
		}
		double x = v[cols.ix] * cols.fx, z = v[cols.iz] * cols.fz;
		if (!isfinite(x) || !isfinite(z)) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
			                "%s:%zu: numbers must be finite (got %g and %g in SI)",
			                name, lineno, x, z);
			goto out;
		}
		if ((st = check_next(name, lineno, cols.dom, xs, n, x, dg)))
			goto out;
		if (!push(&xs, &zs, &n, &cap, x, z)) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "%s: out of memory", name);
			goto out;
		}
	}
	if (n < 2) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO,
		                "%s: a profile needs at least two points (%s,height), found %zu",
		                name, cols.dom == ISD_ROAD_TIME ? "time" : "distance", n);
		goto out;
	}
	st = isd_road_profile(xs, zs, n, cols.dom, outside, out, dg);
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
