/* SPDX-License-Identifier: GPL-3.0-or-later
 * A run: prints as a table of RMS and peak per output; run.t and run.<out>
 * are the samples as lists, len(run) their count, run.method the method
 * that ran ("exact" or "cvode"). */
#include "model_run.h"

#include <stdlib.h>
#include <string.h>

#include "eval.h"
#include "model_table.h"

static void run_free(void *p) { isd_run_free(p); }

static void run_print(FILE *out, const void *p, int digits, bool csv)
{
	const struct isd_run *r = p;
	struct isd_table *t = NULL;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	if (!csv)
		fprintf(out, "run: %zu samples every %g s to %g s, method %s\n", r->n, r->dt,
		        r->n ? r->t[r->n - 1] : 0.0, isd_sim_method_name(r->method));
	if (isd_run_summary(r, &t, &dg) != ISD_OK)
		return;
	isd_print_table(out, t, digits, csv);
	isd_table_free(t);
}

static int column(const struct isd_run *r, const double *v, struct isd_dim dim, struct isd_value *out)
{
	struct isd_list *l = isd_list_new(r->n);
	if (!l)
		return ISD_E_NOMEM;
	for (size_t i = 0; i < r->n; ++i)
		l->v[i] = isd_val_num(v[i], dim);
	*out = isd_val_list(l);
	return ISD_OK;
}

static int run_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const struct isd_run *r = p;
	if (strcmp(name, "t") == 0)
		return column(r, r->t, isd_dim_make(0, 0, 1, 0, 0), out);
	long k = isd_run_find(r, name);
	if (k < 0 && strcmp(name, "method") == 0) {
		const char *m = isd_sim_method_name(r->method);
		return isd_val_str(m, strlen(m), out) ? ISD_OK : ISD_E_NOMEM;
	}
	if (k < 0)
		return ISD_E_NAME;
	return column(r, isd_run_col(r, (size_t)k), r->dims[k], out);
}

static size_t run_len(const void *p) { return ((const struct isd_run *)p)->n; }

static const char *run_field_name(const void *p, size_t i)
{
	const struct isd_run *r = p;
	if (i == 0)
		return "t";
	if (i - 1 < r->nout)
		return r->names[i - 1];
	return i - 1 == r->nout ? "method" : NULL;
}

const struct isd_model_type isd_type_run = {
	.name = "run",
	.free = run_free,
	.print = run_print,
	.field = run_field,
	.len = run_len,
	.field_name = run_field_name,
	.a_name = "a run",
};

bool isd_val_run(struct isd_run *r, struct isd_value *out)
{
	return isd_val_model(&isd_type_run, r, out);
}
