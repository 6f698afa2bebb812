/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/table.h"

#include "isd/numfmt.h"

#include <stdlib.h>
#include <string.h>

struct isd_table *isd_table_new(size_t nrow)
{
	struct isd_table *t = calloc(1, sizeof *t);
	if (t)
		t->nrow = nrow;
	return t;
}

void isd_table_free(struct isd_table *t)
{
	if (!t)
		return;
	for (size_t i = 0; i < t->ncol; ++i) {
		struct isd_table_col *c = &t->cols[i];
		free(c->name);
		free(c->unit);
		free(c->num);
		if (c->str)
			for (size_t r = 0; r < t->nrow; ++r)
				free(c->str[r]);
		free(c->str);
	}
	free(t->cols);
	free(t);
}

static struct isd_table_col *add_col(struct isd_table *t, const char *name)
{
	if (t->ncol == t->cap) {
		size_t cap = t->cap ? t->cap * 2 : 8;
		struct isd_table_col *v = realloc(t->cols, cap * sizeof *v);
		if (!v)
			return NULL;
		t->cols = v;
		t->cap = cap;
	}
	struct isd_table_col *c = &t->cols[t->ncol];
	memset(c, 0, sizeof *c);
	c->name = strdup(name);
	c->unit_factor = 1;
	return c->name ? c : NULL;
}

double *isd_table_add_num(struct isd_table *t, const char *name, struct isd_dim dim,
                          const char *unit, double unit_factor)
{
	struct isd_table_col *c = add_col(t, name);
	if (!c)
		return NULL;
	c->dim = dim;
	c->num = calloc(t->nrow ? t->nrow : 1, sizeof *c->num);
	if (unit) {
		c->unit = strdup(unit);
		c->unit_factor = unit_factor;
	}
	if (!c->num || (unit && !c->unit)) {
		free(c->name);
		free(c->num);
		free(c->unit);
		return NULL;
	}
	++t->ncol;
	return c->num;
}

char **isd_table_add_str(struct isd_table *t, const char *name)
{
	struct isd_table_col *c = add_col(t, name);
	if (!c)
		return NULL;
	c->str = calloc(t->nrow ? t->nrow : 1, sizeof *c->str);
	if (!c->str) {
		free(c->name);
		return NULL;
	}
	++t->ncol;
	return c->str;
}

struct isd_table *isd_table_copy(const struct isd_table *t)
{
	struct isd_table *c = isd_table_new(t->nrow);
	if (!c)
		return NULL;
	for (size_t i = 0; i < t->ncol; ++i) {
		const struct isd_table_col *src = &t->cols[i];
		if (src->num) {
			double *v = isd_table_add_num(c, src->name, src->dim, src->unit, src->unit_factor);
			if (!v)
				goto fail;
			memcpy(v, src->num, t->nrow * sizeof *v);
		} else {
			char **v = isd_table_add_str(c, src->name);
			if (!v)
				goto fail;
			for (size_t r = 0; r < t->nrow; ++r)
				if (src->str[r] && !(v[r] = strdup(src->str[r])))
					goto fail;
		}
	}
	return c;
fail:
	isd_table_free(c);
	return NULL;
}

bool isd_table_set_unit(struct isd_table *t, size_t i, const char *unit, double factor)
{
	char *u = strdup(unit);
	if (!u)
		return false;
	free(t->cols[i].unit);
	t->cols[i].unit = u;
	t->cols[i].unit_factor = factor;
	return true;
}

long isd_table_find(const struct isd_table *t, const char *name)
{
	for (size_t i = 0; i < t->ncol; ++i)
		if (strcmp(t->cols[i].name, name) == 0)
			return (long)i;
	return -1;
}

static void header(char *buf, size_t n, const struct isd_table_col *c)
{
	char si[64];
	const char *u = c->unit;
	if (!u && c->num) {
		isd_dim_si_unit(c->dim, si, sizeof si);
		u = si;
	}
	if (u && u[0])
		snprintf(buf, n, "%s [%s]", c->name, u);
	else
		snprintf(buf, n, "%s", c->name);
}

static void cell(char *buf, size_t n, const struct isd_table_col *c, size_t r, int digits)
{
	if (c->num)
		isd_fmt_number(buf, n, c->num[r] / c->unit_factor, c->dim, c->unit != NULL, digits);
	else
		snprintf(buf, n, "%s", c->str[r] ? c->str[r] : "");
}

static size_t utf8_width(const char *s)
{
	size_t w = 0;
	for (; *s; ++s)
		if (((unsigned char)*s & 0xC0) != 0x80)
			++w;
	return w;
}

/* Columns are sized first; numbers are right-aligned, strings left-aligned. */
void isd_table_fprint(FILE *out, const struct isd_table *t, int digits)
{
	size_t *w = calloc(t->ncol ? t->ncol : 1, sizeof *w);
	char buf[512];
	if (!w)
		return;
	for (size_t i = 0; i < t->ncol; ++i) {
		header(buf, sizeof buf, &t->cols[i]);
		w[i] = utf8_width(buf);
		for (size_t r = 0; r < t->nrow; ++r) {
			cell(buf, sizeof buf, &t->cols[i], r, digits);
			size_t cw = utf8_width(buf);
			if (cw > w[i])
				w[i] = cw;
		}
	}
	for (size_t i = 0; i < t->ncol; ++i) {
		header(buf, sizeof buf, &t->cols[i]);
		size_t pad = w[i] - utf8_width(buf);
		if (t->cols[i].num)
			fprintf(out, "%s%*s%s", i ? "  " : "", (int)pad, "", buf);
		else
			fprintf(out, "%s%s%*s", i ? "  " : "", buf, i + 1 < t->ncol ? (int)pad : 0, "");
	}
	fputc('\n', out);
	for (size_t r = 0; r < t->nrow; ++r) {
		for (size_t i = 0; i < t->ncol; ++i) {
			cell(buf, sizeof buf, &t->cols[i], r, digits);
			size_t pad = w[i] - utf8_width(buf);
			if (t->cols[i].num)
				fprintf(out, "%s%*s%s", i ? "  " : "", (int)pad, "", buf);
			else
				fprintf(out, "%s%s%*s", i ? "  " : "", buf, i + 1 < t->ncol ? (int)pad : 0, "");
		}
		fputc('\n', out);
	}
	free(w);
}

/* RFC 4180: fields with a comma, quote or line break are quoted, quotes doubled. */
static void csv_field(FILE *out, const char *s)
{
	if (!strpbrk(s, ",\"\r\n")) {
		fputs(s, out);
		return;
	}
	fputc('"', out);
	for (; *s; ++s) {
		if (*s == '"')
			fputc('"', out);
		fputc(*s, out);
	}
	fputc('"', out);
}

void isd_table_fprint_csv(FILE *out, const struct isd_table *t, int digits, const char *eol)
{
	char buf[512];
	for (size_t i = 0; i < t->ncol; ++i) {
		if (i)
			fputc(',', out);
		header(buf, sizeof buf, &t->cols[i]);
		csv_field(out, buf);
	}
	fputs(eol, out);
	for (size_t r = 0; r < t->nrow; ++r) {
		for (size_t i = 0; i < t->ncol; ++i) {
			if (i)
				fputc(',', out);
			cell(buf, sizeof buf, &t->cols[i], r, digits);
			csv_field(out, buf);
		}
		fputs(eol, out);
	}
}
