/* SPDX-License-Identifier: GPL-3.0-or-later
 * Output builtins: export. */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>

#include "builtins.h"
#include "defined.h"
#include "isd/atomic_file.h"
#include "isd/numfmt.h"
#include "model_run.h"
#include "model_table.h"

/* A list or record as a table of one row per element / one row. */
static enum isd_status to_table(struct isd_ctx *cx, const struct isd_call *c, struct isd_value v,
                                struct isd_table **out)
{
	if (v.kind == ISD_V_LIST) {
		const struct isd_list *l = (const struct isd_list *)v.u.o;
		struct isd_table *t = isd_table_new(l->n);
		if (!t)
			return isd_err_nomem(cx, c->loc);
		const struct isd_value *first = l->n ? &l->v[0] : NULL;
		if (first && first->kind != ISD_V_NUM) {
			isd_table_free(t);
			return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a list of numbers to export, not of %ss",
			                     isd_val_type_name(*first));
		}
		struct isd_dim dim = first ? first->u.q.dim : ISD_DIM_NONE;
		const struct isd_disp_unit *du = first ? first->u.q.disp : NULL;
		double *col = isd_table_add_num(t, "value", dim, du ? du->text : NULL, du ? du->factor : 1);
		if (!col) {
			isd_table_free(t);
			return isd_err_nomem(cx, c->loc);
		}
		for (size_t i = 0; i < l->n; ++i) {
			if (l->v[i].kind != ISD_V_NUM || !isd_dim_compatible(l->v[i].u.q.dim, dim)) {
				isd_table_free(t);
				return isd_arg_error(cx, c, 0, ISD_E_TYPE,
				                     "must hold numbers of one kind to export (element %zu differs)", i);
			}
			col[i] = l->v[i].u.q.x;
		}
		*out = t;
		return ISD_OK;
	}
	const struct isd_record *r = (const struct isd_record *)v.u.o;
	struct isd_table *t = isd_table_new(1);
	if (!t)
		return isd_err_nomem(cx, c->loc);
	for (size_t i = 0; i < r->n; ++i) {
		const struct isd_value *e = &r->v[i];
		bool okc = true;
		if (e->kind == ISD_V_NUM) {
			const struct isd_disp_unit *du = e->u.q.disp;
			double *col = isd_table_add_num(t, r->keys[i], e->u.q.dim, du ? du->text : NULL,
			                                du ? du->factor : 1);
			if (col)
				col[0] = e->u.q.x;
			okc = col != NULL;
		} else if (e->kind == ISD_V_STR || e->kind == ISD_V_BOOL) {
			char **col = isd_table_add_str(t, r->keys[i]);
			const char *s = e->kind == ISD_V_STR ? ((const struct isd_str *)e->u.o)->s
			                                     : (e->u.b ? "true" : "false");
			if (col)
				col[0] = strdup(s);
			okc = col && col[0];
		} else {
			isd_table_free(t);
			return isd_arg_error(cx, c, 0, ISD_E_TYPE, "field '%s' is %s, which has no CSV form",
			                     r->keys[i], isd_val_a_type_name(*e));
		}
		if (!okc) {
			isd_table_free(t);
			return isd_err_nomem(cx, c->loc);
		}
	}
	*out = t;
	return ISD_OK;
}

/* A run as a table: t [s], then every output. */
static enum isd_status run_table(struct isd_ctx *cx, const struct isd_call *c, const struct isd_run *r,
                                 struct isd_table **out)
{
	struct isd_table *t = isd_table_new(r->n);
	double *col = t ? isd_table_add_num(t, "t", isd_dim_make(0, 0, 1, 0, 0), NULL, 1) : NULL;
	if (col)
		memcpy(col, r->t, r->n * sizeof *col);
	for (size_t k = 0; col && k < r->nout; ++k)
		if ((col = isd_table_add_num(t, r->names[k], r->dims[k], NULL, 1)))
			memcpy(col, isd_run_col(r, k), r->n * sizeof *col);
	if (!col) {
		isd_table_free(t);
		return isd_err_nomem(cx, c->loc);
	}
	*out = t;
	return ISD_OK;
}

static enum isd_status bi_export(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	if (isd_check_files(cx, c) != ISD_OK)
		return ISD_E_IO;
	(void)out;
	const char *path;
	enum isd_status st = isd_arg_str(cx, c, 1, &path);
	if (st != ISD_OK)
		return st;
	struct isd_value v = c->args[0];
	/* a file for other programs never holds nan (see the nan policy) */
	if ((st = isd_check_defined(cx, v, c->locs[0], "export(): the value")) != ISD_OK)
		return st;
	const struct isd_table *t = isd_val_model_as(v, &isd_type_table);
	const struct isd_run *run = isd_val_model_as(v, &isd_type_run);
	struct isd_table *own = NULL;
	if (run) {
		if ((st = run_table(cx, c, run, &own)) != ISD_OK)
			return st;
		t = own;
	} else if (!t) {
		if (v.kind != ISD_V_LIST && v.kind != ISD_V_RECORD)
			return isd_arg_error(cx, c, 0, ISD_E_TYPE,
			                     "must be a table, a run, a record or a list to export, got %s",
			                     isd_val_a_type_name(v));
		if ((st = to_table(cx, c, v, &own)) != ISD_OK)
			return st;
		t = own;
	}
	struct isd_atomic_file af;
	if ((st = isd_atomic_open(&af, path, cx->dg)) == ISD_OK) {
		/* full precision in files: what is exported reads back exactly */
		isd_table_fprint_csv(af.f, t, 0, "\r\n");
		st = isd_atomic_commit(&af, cx->dg);
	}
	if (st != ISD_OK && cx->dg->loc.src == ISD_SRC_NONE) {
		cx->dg->loc = c->locs[1];
		cx->dg->caret = c->locs[1].off;
	}
	isd_table_free(own);
	return st;
}

/* folder(path): make the folder (and its parents) if missing; the path. */
static enum isd_status bi_folder(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	if (isd_check_files(cx, c) != ISD_OK)
		return ISD_E_IO;
	const char *path;
	enum isd_status st = isd_arg_str(cx, c, 0, &path);
	if (st != ISD_OK)
		return st;
	size_t n = strlen(path);
	if (n == 0 || n >= 4096)
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "must be a folder name of 1 to 4095 characters");
	char buf[4096];
	memcpy(buf, path, n + 1);
	for (size_t i = 1; i <= n; ++i) {
		if (buf[i] != '/' && buf[i] != '\0')
			continue;
		char keep = buf[i];
		buf[i] = '\0';
		struct stat sb;
		if (stat(buf, &sb) != 0) {
			if (mkdir(buf, 0777) != 0 && errno != EEXIST)
				return isd_errorf(cx->dg, c->locs[0], ISD_E_IO, "folder(): cannot make '%s': %s",
				                  buf, strerror(errno));
		} else if (!S_ISDIR(sb.st_mode)) {
			return isd_errorf(cx->dg, c->locs[0], ISD_E_IO, "folder(): 'path' names a file, not a folder: \"%s\"",
			                  buf);
		}
		buf[i] = keep;
	}
	return isd_val_str(path, n, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static const char *const p_export[] = {"value", "file", NULL};
static const char *const p_folder[] = {"path", NULL};

const struct isd_builtin isd_builtins_io[] = {
	{"export", p_export, 2, false, bi_export, "export(value, file)",
	 "Write a table, run, record or list of numbers to a CSV file (RFC 4180, header\n"
	 "\"name [unit]\", numbers in the column's unit to full precision).\n"
	 "The file is written to a temporary name and renamed, so a failure never\n"
	 "leaves half a file; a link is written through to its target, a FIFO or\n"
	 "device in place, and an existing file keeps its permissions.",
	 "export({J1: 1.79 m/s^2, J5: 5.9 mm}, \"/tmp/isd_example.csv\")", "output"},
	{"folder", p_folder, 1, false, bi_folder, "folder(path)",
	 "Make the folder `path` (and the folders above it) if it does not exist,\n"
	 "and return the path: figures = folder(\"figures\") then\n"
	 "plot(r, figures + \"/r.png\").",
	 "folder(\"isd-example-output\")", "output"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
