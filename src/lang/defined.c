/* SPDX-License-Identifier: GPL-3.0-or-later
 * Finding an undefined number (nan) anywhere in a value, and the error that
 * names where it is.  One pass over what was just computed: cheap next to
 * computing it. */
#include "defined.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "isd/numfmt.h"
#include "model_run.h"
#include "model_table.h"

/* Prefix `head` to the description already in where (nested values). */
static void prepend(char *where, size_t n, const char *head)
{
	char tail[256];
	snprintf(tail, sizeof tail, "%s", where);
	snprintf(where, n, "%s%s", head, tail);
}

/* A number column's value at row r with its unit, as the table shows it. */
static void cell_text(const struct isd_table_col *c, size_t r, char *buf, size_t n)
{
	char num[40], unit[64];
	isd_fmt_double(num, sizeof num, c->num[r] / c->unit_factor, 6);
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

bool isd_value_find_nan(struct isd_value v, char *where, size_t n)
{
	char head[160];
	where[0] = '\0';
	switch (v.kind) {
	case ISD_V_NUM:
		return isnan(v.u.q.x);
	case ISD_V_LIST: {
		const struct isd_list *l = (const struct isd_list *)v.u.o;
		for (size_t i = 0; i < l->n; ++i)
			if (isd_value_find_nan(l->v[i], where, n)) {
				snprintf(head, sizeof head, " at element %zu", i);
				prepend(where, n, head);
				return true;
			}
		return false;
	}
	case ISD_V_RECORD: {
		const struct isd_record *r = (const struct isd_record *)v.u.o;
		for (size_t i = 0; i < r->n; ++i)
			if (isd_value_find_nan(r->v[i], where, n)) {
				snprintf(head, sizeof head, " in field '%s'", r->keys[i]);
				prepend(where, n, head);
				return true;
			}
		return false;
	}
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

enum isd_status isd_check_defined(struct isd_ctx *cx, struct isd_value v, struct isd_loc loc,
                                  const char *what)
{
	char where[256];
	if (!isd_value_find_nan(v, where, sizeof where))
		return ISD_OK;
	return isd_errorf(cx->dg, loc, ISD_E_NUMERIC, "%s is undefined (nan)%s", what, where);
}
