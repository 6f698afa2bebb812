/* SPDX-License-Identifier: GPL-3.0-or-later
 * Finding an undefined number (nan) anywhere in a value, and the error that
 * names where it is.  One pass over what was just computed: cheap next to
 * computing it. */
#include "defined.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/numfmt.h"
#include "model_run.h"
#include "model_table.h"

/* A number column's value at row r with its unit, as the table shows it. */
static void cell_text(const struct isd_table_col *c, size_t r, char *buf, size_t n)
{
	char num[40], unit[64];
	isd_fmt_number(num, sizeof num, c->num[r] / c->unit_factor, c->dim, c->unit != NULL, 6);
	if (c->unit)
		snprintf(unit, sizeof unit, "%s", c->unit);
	else
		isd_dim_si_unit(c->dim, unit, sizeof unit);
	snprintf(buf, n, "%s%s%s", num, unit[0] ? " " : "", unit);
}

static bool table_nan(const struct isd_table *t, char *where, size_t n)
{
	for (size_t k = 0; k < t->ncol; ++k) {
		const struct isd_table_col *c = &t->cols[k];
		for (size_t r = 0; c->num && r < t->nrow; ++r) {
			if (!isnan(c->num[r]))
				continue;
			/* the row named by its first column (the frequency, the swept value) */
			const struct isd_table_col *key = &t->cols[0];
			char at[256] = "";
			if (k > 0 && key->num && !isnan(key->num[r])) {
				char v[128];
				cell_text(key, r, v, sizeof v);
				snprintf(at, sizeof at, " (%s = %s)", key->name, v);
			}
			snprintf(where, n, " in column '%s', row %zu%s", c->name, r, at);
			return true;
		}
	}
	return false;
}

static bool run_nan(const struct isd_run *run, char *where, size_t n)
{
	for (size_t i = 0; i < run->n; ++i)
		if (isnan(run->t[i])) {
			snprintf(where, n, " in the time of sample %zu", i);
			return true;
		}
	for (size_t k = 0; k < run->nout; ++k) {
		const double *y = isd_run_col(run, k);
		for (size_t i = 0; i < run->n; ++i)
			if (isnan(y[i])) {
				snprintf(where, n, " in output '%s' at t = %g s", run->names[k], run->t[i]);
				return true;
			}
	}
	return false;
}

/* A number or a table/run at the leaf of a walk: is it nan? */
static bool leaf_nan(struct isd_value v, char *where, size_t n)
{
	switch (v.kind) {
	case ISD_V_NUM:
		return isnan(v.u.q.x);
	case ISD_V_OBJ: {
		const struct isd_table *t = isd_val_model_as(v, &isd_type_table);
		if (t)
			return table_nan(t, where, n);
		const struct isd_run *run = isd_val_model_as(v, &isd_type_run);
		if (run)
			return run_nan(run, where, n);
		return false; /* networks, cars, roads: their constructors check their numbers */
	}
	default:
		return false;
	}
}

/* One open list or record of the walk, and the element it is at. */
struct walk_frame {
	struct isd_value v;
	size_t i;
};

/* The elements of a list or record value (NULL for any other kind). */
static const struct isd_value *elements(struct isd_value v, size_t *n)
{
	if (v.kind == ISD_V_LIST) {
		const struct isd_list *l = (const struct isd_list *)v.u.o;
		*n = l->n;
		return l->v;
	}
	if (v.kind == ISD_V_RECORD) {
		const struct isd_record *r = (const struct isd_record *)v.u.o;
		*n = r->n;
		return r->v;
	}
	*n = 0;
	return NULL;
}

/* " at element 2 in field 'J1'": the path of the walk, outermost first,
 * then the leaf's own description (already in where). */
static void describe_path(const struct walk_frame *fr, size_t depth, char *where, size_t n)
{
	char leaf[256];
	snprintf(leaf, sizeof leaf, "%s", where);
	size_t len = 0;
	where[0] = '\0';
	for (size_t d = 0; d < depth && len + 1 < n; ++d) {
		int w;
		if (fr[d].v.kind == ISD_V_LIST)
			w = snprintf(where + len, n - len, " at element %zu", fr[d].i);
		else
			w = snprintf(where + len, n - len, " in field '%s'",
			             ((const struct isd_record *)fr[d].v.u.o)->keys[fr[d].i]);
		if (w < 0)
			break;
		len += (size_t)w < n - len ? (size_t)w : n - len - 1;
	}
	if (len + 1 < n)
		snprintf(where + len, n - len, "%s", leaf);
}

/* Walks nested lists and records with a work list on the heap, not the C
 * stack: a value may be nested as deep as memory allows. */
bool isd_value_find_nan(struct isd_value v, char *where, size_t n)
{
	where[0] = '\0';
	size_t m;
	if (!elements(v, &m))
		return leaf_nan(v, where, n);
	struct walk_frame *fr = NULL;
	size_t depth = 0, cap = 0;
	struct walk_frame cur = {v, 0};
	for (;;) {
		const struct isd_value *el = elements(cur.v, &m);
		if (cur.i >= m) {
			if (depth == 0) {
				free(fr);
				return false;
			}
			cur = fr[--depth];
			++cur.i;
			continue;
		}
		struct isd_value e = el[cur.i];
		size_t sub;
		bool nested = elements(e, &sub) != NULL;
		if (nested) {
			/* room for e's frame, and for cur's in the path of a leaf */
			if (depth + 2 > cap) {
				size_t nc = cap ? 2 * cap : 16;
				struct walk_frame *g = realloc(fr, nc * sizeof *g);
				if (!g) {
					free(fr);
					snprintf(where, n, " (out of memory while checking it)");
					return true;
				}
				fr = g;
				cap = nc;
			}
			fr[depth++] = cur;
			cur = (struct walk_frame){e, 0};
			continue;
		}
		if (leaf_nan(e, where, n)) {
			if (depth < cap) {
				fr[depth] = cur;
				describe_path(fr, depth + 1, where, n);
			} else { /* at the top: no frame was needed */
				describe_path(&cur, 1, where, n);
			}
			free(fr);
			return true;
		}
		++cur.i;
	}
}

enum isd_status isd_check_defined(struct isd_ctx *cx, struct isd_value v, struct isd_loc loc,
                                  const char *what)
{
	char where[256];
	if (!isd_value_find_nan(v, where, sizeof where))
		return ISD_OK;
	return isd_errorf(cx->dg, loc, ISD_E_NUMERIC, "%s is undefined (nan)%s", what, where);
}

enum isd_status isd_check_definedf(struct isd_ctx *cx, struct isd_value v, struct isd_loc loc,
                                   const char *fmt, ...)
{
	char where[256], what[300];
	if (!isd_value_find_nan(v, where, sizeof where))
		return ISD_OK;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(what, sizeof what, fmt, ap);
	va_end(ap);
	return isd_errorf(cx->dg, loc, ISD_E_NUMERIC, "%s is undefined (nan)%s", what, where);
}
