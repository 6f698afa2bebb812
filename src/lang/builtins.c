/* SPDX-License-Identifier: GPL-3.0-or-later
 * The builtins table, its argument helpers, and the core builtins
 * (help, digits, print, type, quit). */
#include "builtins.h"
#include "choice.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "isd/suggest.h"
#include "angle_note.h"
#include "parser.h"
#include "print.h"
#include "show.h"

/* The sections of the table, in the order help() lists them. */
static const struct isd_builtin *const sections[] = {
	isd_builtins_core,
	isd_builtins_math,
	isd_builtins_list,
	isd_builtins_net,
	isd_builtins_synth,
	isd_builtins_air,
	isd_builtins_inerter,
	isd_builtins_car,
	isd_builtins_analysis,
	isd_builtins_locus,
	isd_builtins_vehicle,
	isd_builtins_road,
	isd_builtins_sim,
	isd_builtins_iso,
	isd_builtins_sweep,
	isd_builtins_optim,
	isd_builtins_explore,
	isd_builtins_best,
	isd_builtins_pareto,
	isd_builtins_random,
	isd_builtins_montecarlo,
	isd_builtins_worst,
	isd_builtins_io,
	isd_builtins_plot,
	isd_builtins_tour,
	isd_builtins_lesson,
	isd_builtins_session,
};

const struct isd_builtin *isd_builtin_at(size_t i)
{
	for (size_t s = 0; s < sizeof sections / sizeof sections[0]; ++s) {
		const struct isd_builtin *b = sections[s];
		for (; b->name; ++b, --i)
			if (i == 0)
				return b;
	}
	return NULL;
}

const struct isd_builtin *isd_builtin_find(const char *name)
{
	for (size_t s = 0; s < sizeof sections / sizeof sections[0]; ++s)
		for (const struct isd_builtin *b = sections[s]; b->name; ++b)
			if (strcmp(b->name, name) == 0)
				return b;
	return NULL;
}

enum isd_status isd_check_files(struct isd_ctx *cx, const struct isd_call *c)
{
	if (!cx->no_files)
		return ISD_OK;
	return isd_errorf(cx->dg, c->loc, ISD_E_IO, "%s(): writing files is disabled in this session",
	                  c->bi->name);
}

enum isd_status isd_arg_error(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                              enum isd_status code, const char *fmt, ...)
{
	char msg[ISD_DIAG_MSG];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	const char *const *params = c->params ? c->params : c->bi->params;
	size_t np = 0;
	while (params[np])
		++np;
	/* the binder sets the locations of the parameters only */
	struct isd_loc loc = i < np && i < ISD_MAX_PARAMS ? c->locs[i] : c->loc;
	if (i < np && strcmp(params[i], ISD_KWARGS) != 0)
		return isd_errorf(cx->dg, loc, code, "%s(): '%s' %s", c->bi->name, params[i], msg);
	return isd_errorf(cx->dg, loc, code, "%s(): %s", c->bi->name, msg);
}

enum isd_status isd_arg_num(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                            struct isd_dim want, double *x)
{
	char dw[64], dg[64];
	struct isd_value v = c->args[i];
	/* the usual case first: a number of exactly the dimension asked */
	if (c->present[i] && v.kind == ISD_V_NUM && memcmp(&v.u.q.dim, &want, sizeof want) == 0 &&
	    !isnan(v.u.q.x)) {
		*x = v.u.q.x;
		return ISD_OK;
	}
	if (!c->present[i])
		return isd_arg_error(cx, c, i, ISD_E_ARG, "is missing");
	if (v.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be %s%s, got %s",
		                     isd_dim_is_none(want) ? "" : isd_article(isd_dim_describe(want, dw, sizeof dw)),
		                     isd_dim_is_none(want) ? "a number" : dw, isd_val_a_type_name(v));
	if (!isd_dim_compatible(v.u.q.dim, want)) {
		isd_dim_describe(want, dw, sizeof dw);
		isd_dim_describe(v.u.q.dim, dg, sizeof dg);
		const char *hint = isd_dim_mixup_hint(v.u.q.dim, want);
		return isd_arg_error(cx, c, i, ISD_E_DIM, "must be %s%s, got %s%s%s%s%s", isd_article(dw),
		                     dw, isd_article(dg), dg, hint ? " (" : "", hint ? hint : "",
		                     hint ? ")" : "");
	}
	if (isnan(v.u.q.x))
		return isd_arg_error(cx, c, i, ISD_E_ARG, "is not a number (NaN)");
	isd_angle_note_arg(cx, c, i, v, want);
	*x = v.u.q.x;
	return ISD_OK;
}

enum isd_status isd_arg_num_or(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                               struct isd_dim want, double def, double *x)
{
	if (!c->present[i]) {
		*x = def;
		return ISD_OK;
	}
	return isd_arg_num(cx, c, i, want, x);
}

enum isd_status isd_arg_count(struct isd_ctx *cx, const struct isd_call *c, size_t i, long lo,
                              long hi, long *n)
{
	double x;
	enum isd_status st = isd_arg_num(cx, c, i, ISD_DIM_NONE, &x);
	if (st != ISD_OK)
		return st;
	if (x != floor(x) || x < (double)lo || x > (double)hi)
		return isd_arg_error(cx, c, i, ISD_E_ARG, "must be a whole number from %ld to %ld, got %g",
		                     lo, hi, x);
	*n = (long)x;
	return ISD_OK;
}

enum isd_status isd_arg_bool(struct isd_ctx *cx, const struct isd_call *c, size_t i, bool *b)
{
	if (!c->present[i])
		return ISD_OK;
	if (c->args[i].kind != ISD_V_BOOL)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be true or false, got %s",
		                     isd_val_a_type_name(c->args[i]));
	*b = c->args[i].u.b;
	return ISD_OK;
}

enum isd_status isd_arg_str(struct isd_ctx *cx, const struct isd_call *c, size_t i, const char **s)
{
	struct isd_value v = c->args[i];
	if (v.kind != ISD_V_STR)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be a string, got %s",
		                     isd_val_a_type_name(v));
	*s = ((const struct isd_str *)v.u.o)->s;
	return ISD_OK;
}

enum isd_status isd_arg_type(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                             enum isd_vkind kind, const char *what)
{
	struct isd_value v = c->args[i];
	bool okk = v.kind == kind || (kind == ISD_V_FUNC && v.kind == ISD_V_BUILTIN);
	if (!okk)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be %s%s, got %s", isd_article(what),
		                     what, isd_val_a_type_name(v));
	return ISD_OK;
}

/* ---- help ---------------------------------------------------------------- */

static void print_entry(FILE *out, const struct isd_builtin *b)
{
	fprintf(out, "%s\n", b->synopsis);
	/* indent the help text by two spaces, line by line */
	const char *p = b->help;
	while (*p) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		fprintf(out, "  %.*s\n", (int)n, p);
		p += n;
		if (*p)
			++p;
	}
	isd_options_help(out, b);
	fprintf(out, "  example: %s\n", b->example);
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		if (strcmp(f->name, b->name) == 0)
			fprintf(out, "  example: %s\n", f->example);
}

/* Whether topic is one of the help topics. */
static bool is_help_topic(const char *topic)
{
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		if (strcmp(t->name, topic) == 0)
			return true;
	return false;
}

/* The builtins in the order of the help topics (the table is grouped by
 * source file, and a topic such as roads spans several), each topic's in
 * table order; builtins of a topic that is no help topic come last.  One
 * pass over the table per topic. */
void isd_builtins_each_by_topic(void (*visit)(const struct isd_builtin *b, void *ud), void *ud)
{
	size_t nsections = sizeof sections / sizeof sections[0];
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		for (size_t s = 0; s < nsections; ++s)
			for (const struct isd_builtin *b = sections[s]; b->name; ++b)
				if (strcmp(b->topic, t->name) == 0)
					visit(b, ud);
	for (size_t s = 0; s < nsections; ++s)
		for (const struct isd_builtin *b = sections[s]; b->name; ++b)
			if (!is_help_topic(b->topic))
				visit(b, ud);
}

struct overview {
	FILE *out;
	const char *topic; /* of the builtin before */
	size_t col;
};

/* One builtin's name in help()'s list, under its topic's heading. */
static void overview_name(const struct isd_builtin *b, void *ud)
{
	struct overview *o = ud;
	if (!o->topic || strcmp(o->topic, b->topic) != 0) {
		o->topic = b->topic;
		fprintf(o->out, "\nBuiltins (%s):\n ", o->topic); /* ends the line before */
		o->col = 1;
	}
	size_t w = strlen(b->name) + 1;
	if (o->col + w > 78) {
		fputs("\n ", o->out);
		o->col = 1;
	}
	fprintf(o->out, " %s", b->name);
	o->col += w;
}

/* The topics in a column as wide as the longest name, then the builtins
 * of each topic once, wrapped before column 79. */
void isd_builtins_help_overview(FILE *out)
{
	fputs("isd: inerter suspension design.  help(\"name\") for a builtin or a topic.\n\nTopics:\n", out);
	int width = 0;
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		if ((int)strlen(t->name) > width)
			width = (int)strlen(t->name);
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		fprintf(out, "  %-*s  %s\n", width, t->name, t->title);
	struct overview o = {out, NULL, 0};
	isd_builtins_each_by_topic(overview_name, &o);
	fputs("\n", out);
}

/* help()'s page, written to o. */
static enum isd_status help_page(struct isd_ctx *cx, const struct isd_call *c, FILE *o)
{
	if (!c->present[0]) {
		isd_builtins_help_overview(o);
		return ISD_OK;
	}
	struct isd_value v = c->args[0];
	const char *name = NULL;
	if (v.kind == ISD_V_BUILTIN) {
		print_entry(o, v.u.bi);
		return ISD_OK;
	}
	if (v.kind == ISD_V_FUNC) {
		const struct isd_func *f = (const struct isd_func *)v.u.o;
		isd_print_value(cx, o, v);
		fprintf(o, "\n  a function defined in this session (%zu parameter%s)\n", f->nparams,
		        f->nparams == 1 ? "" : "s");
		return ISD_OK;
	}
	if (v.kind != ISD_V_STR)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a name in quotes or a function, got %s",
		                     isd_val_a_type_name(v));
	name = ((const struct isd_str *)v.u.o)->s;
	const struct isd_builtin *b = isd_builtin_find(name);
	if (b) {
		print_entry(o, b);
		return ISD_OK;
	}
	/* a keyword is documented by the topic of its statement */
	if (strcmp(name, "for") == 0)
		name = "syntax";
	else if (strcmp(name, "fn") == 0)
		name = "functions";
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		if (strcmp(t->name, name) == 0) {
			fprintf(o, "%s\n\n%s", t->title, t->text);
			bool any = false;
			for (size_t i = 0; isd_builtin_at(i); ++i)
				if (strcmp(isd_builtin_at(i)->topic, t->name) == 0) {
					if (!any)
						fputs("\nBuiltins:\n", o);
					any = true;
					fprintf(o, "  %s\n", isd_builtin_at(i)->synopsis);
				}
			return ISD_OK;
		}
	struct isd_suggest sg;
	isd_suggest_init(&sg, name);
	for (size_t i = 0; isd_builtin_at(i); ++i)
		isd_suggest_consider(&sg, isd_builtin_at(i)->name);
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		isd_suggest_consider(&sg, t->name);
	if (isd_suggest_best(&sg))
		return isd_arg_error(cx, c, 0, ISD_E_NAME,
		                     "names no builtin or topic: '%s' (did you mean '%s'? help() lists them)",
		                     name, isd_suggest_best(&sg));
	return isd_arg_error(cx, c, 0, ISD_E_NAME, "names no builtin or topic: '%s' (help() lists them)", name);
}

static enum isd_status bi_help(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	(void)out;
	struct isd_show sh;
	isd_show_open(cx, &sh);
	enum isd_status st = help_page(cx, c, sh.f);
	isd_show_close(cx, &sh);
	return st;
}

static enum isd_status bi_digits(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	long n;
	if (!c->present[0]) {
		*out = isd_val_num(cx->digits, ISD_DIM_NONE);
		return ISD_OK;
	}
	enum isd_status st = isd_arg_count(cx, c, 0, 1, 17, &n);
	if (st == ISD_OK)
		cx->digits = (int)n;
	return st;
}

static enum isd_status bi_print(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	(void)out;
	for (size_t i = 0; i < c->nrest; ++i) {
		if (i)
			fputc(' ', cx->out);
		isd_print_value(cx, cx->out, c->rest[i]);
	}
	fputc('\n', cx->out);
	return ISD_OK;
}

static enum isd_status bi_type(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const char *t = isd_val_type_name(c->args[0]);
	return isd_val_str(t, strlen(t), out) ? ISD_OK
	                                      : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_quit(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	(void)c;
	(void)out;
	cx->quit = true;
	return ISD_OK;
}

static enum isd_status bi_if(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	if (c->args[0].kind != ISD_V_BOOL)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a boolean, got %s",
		                     isd_val_a_type_name(c->args[0]));
	*out = c->args[c->args[0].u.b ? 1 : 2];
	isd_val_ref(*out);
	return ISD_OK;
}

static enum isd_status bi_str(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	if (!m)
		return isd_err_nomem(cx, c->loc);
	isd_print_value(cx, m, c->args[0]);
	fclose(m);
	bool okv = isd_val_str(buf, len, out);
	free(buf);
	return okv ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* The number a string spells, read by the language's own lexer and parser
 * (isd_parse_number_text), so number(s) means what s means in a script. */
static enum isd_status bi_number(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const char *s;
	enum isd_status st = isd_arg_str(cx, c, 0, &s);
	if (st != ISD_OK)
		return st;
	size_t len = ((const struct isd_str *)c->args[0].u.o)->len;
	double x;
	struct isd_dim dim;
	char why[ISD_DIAG_MSG / 2], quoted[96];
	st = isd_parse_number_text(s, len, &x, &dim, why, sizeof why);
	if (st == ISD_OK) {
		*out = isd_val_num(x, dim);
		return ISD_OK;
	}
	if (st == ISD_E_NOMEM)
		return isd_err_nomem(cx, c->loc);
	isd_quote_text(quoted, sizeof quoted, s, len);
	return isd_arg_error(cx, c, 0, ISD_E_ARG,
	                     "must be a number as isd writes one, with an optional unit (\"3\", "
	                     "\"2.5e-3 m\", \"60 kN/m\"), got %s%s%s%s", quoted, why[0] ? " (" : "", why,
	                     why[0] ? ")" : "");
}

static const char *const p_none[] = {NULL};
static const char *const p_name[] = {"name", NULL};
static const char *const p_n[] = {"n", NULL};
static const char *const p_x[] = {"x", NULL};
static const char *const p_s[] = {"s", NULL};
static const char *const p_if[] = {"condition", "then", "else", NULL};

const struct isd_builtin isd_builtins_core[] = {
	{"help", p_name, 0, false, bi_help, "help(name)",
	 "Without an argument: the topics and every builtin.  With a builtin's name or\n"
	 "a topic in quotes (or the function itself): its page.",
	 "help(\"sqrt\")", "core"},
	{"digits", p_n, 0, false, bi_digits, "digits(n)",
	 "Show numbers with n significant digits from now on (1 to 17; default 6).\n"
	 "Without an argument, the current setting.",
	 "digits(8)", "core"},
	{"print", p_none, 0, true, bi_print, "print(value, ...)",
	 "Print the values on one line, separated by spaces (strings without quotes).",
	 "print(\"stiffness:\", 19 kN/m)", "core"},
	{"str", p_x, 1, false, bi_str, "str(x)",
	 "The text that printing x would show, as a string.",
	 "str(7.9 Hz in rad/s)", "core"},
	{"number", p_s, 1, false, bi_number, "number(s)",
	 "The number the string s spells, written as in a script: a number with an\n"
	 "optional sign and an optional unit after it (\"3\", \"-2.5e-3 m\", \"60 kN/m\",\n"
	 "\"45 %\"), blanks around it allowed.  Anything else is an error: an empty\n"
	 "string, text after the number, an expression (\"1+1\"), nan or inf, an\n"
	 "unknown unit.  For a script's arguments: number(args[0]).",
	 "number(\"60 kN/m\") in kN/m", "core"},
	{"type", p_x, 1, false, bi_type, "type(x)",
	 "The kind of value: \"number\", \"boolean\", \"string\", \"list\", \"record\",\n"
	 "\"function\", or a model kind such as \"network\".",
	 "type(19 kN/m)", "core"},
	{"if", p_if, 3, false, bi_if, "if(condition, then, else)",
	 "then when condition is true, else otherwise.  Only the chosen branch is\n"
	 "evaluated, so functions may recurse through if().",
	 "if(2 > 1, \"yes\", \"no\")", "core"},
	{"quit", p_none, 0, false, bi_quit, "quit()",
	 "End the session (also: exit(), a bare quit or exit, or Ctrl-D at the prompt).",
	 "quit()", "core"},
	{"exit", p_none, 0, false, bi_quit, "exit()",
	 "The same as quit().",
	 "exit()", "core"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
