/* SPDX-License-Identifier: GPL-3.0-or-later
 * plot (gnuplot script, data, and a PNG/SVG when gnuplot is installed) and
 * show (the same plot drawn in the terminal). */
#include <langinfo.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "builtins.h"
#include "isd/plot.h"
#include "model_run.h"
#include "model_table.h"

/* Parameters shared by plot and show, after the value (and plot's file). */
enum { P_X, P_Y, P_TITLE, P_LOGX, P_LOGY, P_DB, P_NSHARED };

static enum isd_status flag(struct isd_ctx *cx, const struct isd_call *c, size_t i, enum isd_plot_flag *f)
{
	if (!c->present[i])
		return ISD_OK;
	bool on = false;
	enum isd_status st = isd_arg_bool(cx, c, i, &on);
	if (st == ISD_OK)
		*f = on ? ISD_PLOT_ON : ISD_PLOT_OFF;
	return st;
}

/* The plot of `value` (a table, a run, a list of runs or a record of named
 * runs) with the options from argument `first` on. */
static enum isd_status build(struct isd_ctx *cx, const struct isd_call *c, size_t first,
                             struct isd_plot_spec *spec)
{
	struct isd_plot_opts o = {0};
	enum isd_status st;
	const char *x = NULL;
	const char *ys[16];
	size_t ny = 0;
	isd_plot_init(spec);
	if (c->present[first + P_X] && (st = isd_arg_str(cx, c, first + P_X, &x)) != ISD_OK)
		return st;
	if (c->present[first + P_Y]) {
		struct isd_value y = c->args[first + P_Y];
		const struct isd_value *v = &y;
		size_t n = 1;
		if (y.kind == ISD_V_LIST) {
			v = ((const struct isd_list *)y.u.o)->v;
			n = ((const struct isd_list *)y.u.o)->n;
		}
		if (n > sizeof ys / sizeof ys[0])
			return isd_arg_error(cx, c, first + P_Y, ISD_E_ARG, "names more than 16 curves");
		for (size_t i = 0; i < n; ++i) {
			if (v[i].kind != ISD_V_STR)
				return isd_arg_error(cx, c, first + P_Y, ISD_E_TYPE,
				                     "must be a column name or a list of them, in quotes");
			ys[ny++] = ((const struct isd_str *)v[i].u.o)->s;
		}
	}
	if (c->present[first + P_TITLE] && (st = isd_arg_str(cx, c, first + P_TITLE, &o.title)) != ISD_OK)
		return st;
	if ((st = flag(cx, c, first + P_LOGX, &o.logx)) != ISD_OK ||
	    (st = flag(cx, c, first + P_LOGY, &o.logy)) != ISD_OK ||
	    (st = flag(cx, c, first + P_DB, &o.db)) != ISD_OK)
		return st;

	struct isd_value v = c->args[0];
	const struct isd_table *t = isd_val_model_as(v, &isd_type_table);
	if (t) {
		st = isd_plot_from_table(t, x, ny ? ys : NULL, ny, &o, spec, cx->dg);
	} else {
		/* runs: one, a list, or a record naming them for the legend */
		const struct isd_run *runs[16];
		const char *names[16];
		size_t nr = 0;
		const struct isd_value *items = &v;
		const struct isd_record *rec = NULL;
		size_t n = 1;
		if (v.kind == ISD_V_LIST) {
			items = ((const struct isd_list *)v.u.o)->v;
			n = ((const struct isd_list *)v.u.o)->n;
		} else if (v.kind == ISD_V_RECORD) {
			rec = (const struct isd_record *)v.u.o;
			items = rec->v;
			n = rec->n;
		}
		if (n > 16)
			return isd_arg_error(cx, c, 0, ISD_E_ARG, "holds more than 16 runs");
		if (n == 0)
			return isd_arg_error(cx, c, 0, ISD_E_ARG,
			                     "must be a table, a run, or a list or record of runs, got an empty %s",
			                     rec ? "record" : "list");
		for (size_t i = 0; i < n; ++i) {
			const struct isd_run *r = isd_val_model_as(items[i], &isd_type_run);
			if (!r)
				return isd_arg_error(cx, c, 0, ISD_E_TYPE,
				                     "must be a table, a run, or a list or record of runs, got %s%s",
				                     n > 1 || rec ? "an element that is " : "",
				                     isd_val_a_type_name(items[i]));
			runs[nr] = r;
			names[nr++] = rec ? rec->keys[i] : NULL;
		}
		if (x && strcmp(x, "t") != 0)
			return isd_arg_error(cx, c, first + P_X, ISD_E_ARG, "of a run is always time, \"t\"");
		st = isd_plot_from_runs(runs, names, nr, ny ? ys : NULL, ny, &o, spec, cx->dg);
	}
	if (st != ISD_OK) {
		/* a column that is not there: point at the argument that named it */
		size_t arg = c->present[first + P_Y] ? first + P_Y : first + P_X;
		bool named = st == ISD_E_NAME && c->present[arg];
		isd_diag_default_loc(cx->dg, named ? c->locs[arg] : c->loc);
	}
	return st;
}

static enum isd_status bi_plot(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	if (isd_check_files(cx, c) != ISD_OK)
		return ISD_E_IO;
	(void)out;
	const char *path;
	enum isd_status st = isd_arg_str(cx, c, 1, &path);
	if (st != ISD_OK)
		return st;
	struct isd_plot_spec spec;
	if ((st = build(cx, c, 2, &spec)) == ISD_OK) {
		bool rendered = false;
		st = isd_plot_write_gnuplot(&spec, path, NULL, &rendered, cx->dg);
		if (st != ISD_OK && cx->dg->loc.src == ISD_SRC_NONE) {
			cx->dg->loc = c->locs[1];
			cx->dg->caret = c->locs[1].off;
		}
		size_t n = strlen(path);
		bool image = n > 3 && strcmp(path + n - 3, ".gp") != 0;
		if (st == ISD_OK && image && !rendered)
			fprintf(cx->err, "plot: wrote the gnuplot script and data for %s (gnuplot not found: no image)\n",
			        path);
	}
	isd_plot_fini(&spec);
	return st;
}

/* The terminal's size, or 80 x 24 when it is not one. */
static void term_size(int *w, int *h)
{
	struct winsize ws;
	*w = 80;
	*h = 24;
	if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col >= 30 &&
	    ws.ws_row >= 10) {
		*w = ws.ws_col;
		*h = ws.ws_row - 1 < 24 ? ws.ws_row - 1 : 24;
	}
}

static enum isd_status bi_show(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	(void)out;
	int w, h;
	term_size(&w, &h);
	long lw = w, lh = h;
	enum isd_status st;
	if ((c->present[7] && (st = isd_arg_count(cx, c, 7, 30, 1000, &lw)) != ISD_OK) ||
	    (c->present[8] && (st = isd_arg_count(cx, c, 8, 8, 500, &lh)) != ISD_OK))
		return st;
	/* braille when the terminal speaks UTF-8 and ascii is not asked for */
	const char *cs = nl_langinfo(CODESET);
	bool unicode = cs && strcmp(cs, "UTF-8") == 0;
	bool ascii = false;
	if ((st = isd_arg_bool(cx, c, 9, &ascii)) != ISD_OK)
		return st;
	unicode = unicode && !ascii;
	bool color = unicode && isatty(STDOUT_FILENO) && !getenv("NO_COLOR") && cx->out == stdout;
	struct isd_plot_spec spec;
	if ((st = build(cx, c, 1, &spec)) == ISD_OK) {
		fflush(cx->out);
		st = isd_plot_term(&spec, cx->out, (int)lw, (int)lh, unicode, color, cx->dg);
		if (st != ISD_OK)
			isd_diag_default_loc(cx->dg, c->loc);
	}
	isd_plot_fini(&spec);
	return st;
}

static const char *const p_plot[] = {"value", "file", "x", "y", "title", "logx", "logy", "db", NULL};
static const char *const p_show[] = {"value", "x", "y", "title", "logx", "logy", "db",
                                     "width", "height", "ascii", NULL};

const struct isd_builtin isd_builtins_plot[] = {
	{"plot", p_plot, 2, false, bi_plot,
	 "plot(value, file, x, y, title, logx, logy, db)",
	 "Plot a table (a response, a sweep, modes) or runs (one, a list, or a record\n"
	 "{name: run} whose names label the curves) to `file`: a gnuplot script\n"
	 "<file>.gp and its data <file>.dat, and, when gnuplot is installed, the\n"
	 "image itself for a .png or .svg file (a .gp file: the script only).  x and\n"
	 "y name columns (y may be a list); by default a response shows zs and zu\n"
	 "against f in Hz on log axes, a run every output sharing the first one's\n"
	 "unit against t, a locus im against re with one curve per branch.  logx,\n"
	 "logy and db (20 log10 of magnitudes) override the defaults.  Axes carry\n"
	 "the quantity and its unit.  The three files change together or not at\n"
	 "all, and no title or name is ever run as a command (FILES AND SECURITY\n"
	 "in isd(7)).",
	 "plot(response(quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m))), 0.5 Hz, 20 Hz), \"response.gp\")",
	 "output"},
	{"show", p_show, 1, false, bi_show,
	 "show(value, x, y, title, logx, logy, db, width, height, ascii)",
	 "The plot of plot(), drawn in the terminal: braille dots on a UTF-8\n"
	 "terminal (in colour at a terminal unless NO_COLOR is set), ASCII marks\n"
	 "otherwise or with ascii = true; sized to the window unless width and\n"
	 "height say otherwise.",
	 "show(response(quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m))), 0.5 Hz, 20 Hz), ascii = true)",
	 "output"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
