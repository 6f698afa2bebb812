/* SPDX-License-Identifier: GPL-3.0-or-later
 * A table value: printed aligned (CSV with --csv), `t.column` is a list
 * in the column's unit, `t[i]` the i-th row as a record, len(t) the rows. */
#include "model_table.h"

#include <stdlib.h>
#include <string.h>

#include "eval.h"
#include "isd/diag.h"

static void table_free(void *p) { isd_table_free(p); }

/* Tables longer than this print their first TABLE_HEAD and last TABLE_TAIL rows. */
enum { TABLE_SHOW = 60, TABLE_HEAD = 20, TABLE_TAIL = 5 };

void isd_print_table(FILE *out, const struct isd_table *t, int digits, bool csv)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	if (!m)
		return;
	if (csv)
		isd_table_fprint_csv(m, t, digits, "\n");
	else
		isd_table_fprint(m, t, digits);
	fclose(m);
	/* the caller ends the value's line */
	if (len && buf[len - 1] == '\n')
		--len;
	if (csv || t->nrow <= TABLE_SHOW) {
		fwrite(buf, 1, len, out);
		free(buf);
		return;
	}
	/* a long table shows its head and tail; export() and t[i] give it all */
	size_t line = 0, i = 0;
	size_t skip_from = 1 + TABLE_HEAD, skip_to = 1 + t->nrow - TABLE_TAIL;
	while (i < len) {
		const char *nl = memchr(buf + i, '\n', len - i);
		size_t end = nl ? (size_t)(nl - buf) + 1 : len;
		if (line < skip_from || line >= skip_to)
			fwrite(buf + i, 1, end - i, out);
		else if (line == skip_from)
			fprintf(out, "... %zu more rows (t[i], rows(t) or export() give every one) ...\n",
			        t->nrow - TABLE_HEAD - TABLE_TAIL);
		i = end;
		++line;
	}
	free(buf);
}

static void table_print(FILE *out, const void *p, int digits, bool csv)
{
	isd_print_table(out, p, digits, csv);
}

/* Numbers of a column keep the column's display unit. */
static struct isd_value cell(struct isd_ctx *cx, const struct isd_table_col *c, size_t r, bool *okp)
{
	struct isd_value v;
	if (c->num) {
		v = isd_val_num(c->num[r], c->dim);
		if (c->unit) {
			struct isd_unit u = {c->unit_factor, c->dim};
			v.u.q.disp = isd_ctx_unit(cx, c->unit, u);
		}
		return v;
	}
	const char *s = c->str[r] ? c->str[r] : "";
	if (!isd_val_str(s, strlen(s), &v)) {
		*okp = false;
		return isd_val_none();
	}
	return v;
}

static int table_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	const struct isd_table *t = p;
	long k = isd_table_find(t, name);
	if (k < 0)
		return ISD_E_NAME;
	const struct isd_table_col *c = &t->cols[k];
	struct isd_list *l = isd_list_new(t->nrow);
	if (!l)
		return ISD_E_NOMEM;
	bool okp = true;
	for (size_t r = 0; r < t->nrow && okp; ++r)
		l->v[r] = cell(ctx, c, r, &okp);
	*out = isd_val_list(l);
	if (!okp) {
		isd_val_unref(*out);
		*out = isd_val_none();
		return ISD_E_NOMEM;
	}
	return ISD_OK;
}

static size_t table_len(const void *p) { return ((const struct isd_table *)p)->nrow; }

static int table_index(const void *p, size_t i, struct isd_value *out, void *ctx)
{
	const struct isd_table *t = p;
	struct isd_record *r = isd_record_new(t->ncol);
	if (!r)
		return ISD_E_NOMEM;
	for (size_t k = 0; k < t->ncol; ++k) {
		bool okp = true;
		struct isd_value v = cell(ctx, &t->cols[k], i, &okp);
		if (!okp || !isd_record_set(r, k, t->cols[k].name, v)) {
			isd_val_unref(isd_val_record(r));
			return ISD_E_NOMEM;
		}
	}
	*out = isd_val_record(r);
	return ISD_OK;
}

static const char *table_field_name(const void *p, size_t i)
{
	const struct isd_table *t = p;
	return i < t->ncol ? t->cols[i].name : NULL;
}

/* t in unit: a copy whose columns of exactly the unit's dimension show in
 * the unit (so `in Hz` converts frequencies, not the 1/s of acc_v). */
static int table_in_unit(const void *p, const struct isd_disp_unit *du, struct isd_value *out,
                         char *why, size_t nwhy)
{
	struct isd_table *c = isd_table_copy(p);
	if (!c)
		return ISD_E_NOMEM;
	bool any = false;
	for (size_t i = 0; i < c->ncol; ++i)
		if (c->cols[i].num && isd_dim_eq(c->cols[i].dim, du->dim)) {
			if (!isd_table_set_unit(c, i, du->text, du->factor)) {
				isd_table_free(c);
				return ISD_E_NOMEM;
			}
			c->cols[i].dim = du->dim;
			any = true;
		}
	if (!any) {
		isd_table_free(c);
		char d[64];
		isd_say(why, nwhy, "no column of this table is %s", isd_dim_describe(du->dim, d, sizeof d));
		return ISD_E_DIM;
	}
	return isd_val_table(c, out) ? ISD_OK : ISD_E_NOMEM;
}

const struct isd_model_type isd_type_table = {
	.name = "table",
	.free = table_free,
	.print = table_print,
	.field = table_field,
	.len = table_len,
	.index = table_index,
	.field_name = table_field_name,
	.a_name = "a table",
	.in_unit = table_in_unit,
};

bool isd_val_table(struct isd_table *t, struct isd_value *out)
{
	return isd_val_model(&isd_type_table, t, out);
}
