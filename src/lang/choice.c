/* SPDX-License-Identifier: GPL-3.0-or-later
 * The checker and the documentation of string parameters with a fixed set
 * of values, both read from the tables of options.c. */
#include "choice.h"

#include <string.h>

#include "isd/suggest.h"

const struct isd_option *isd_option_find(const char *builtin, const char *param)
{
	for (const struct isd_option *o = isd_options; o->builtin; ++o)
		if (strcmp(o->builtin, builtin) == 0 && strcmp(o->param, param) == 0)
			return o;
	return NULL;
}

/* `"a", "b" or "c"` into buf (truncated with "..." if it must be). */
static void list_values(const struct isd_choice *ch, char *buf, size_t n)
{
	size_t used = 0, count = 0;
	while (ch[count].value)
		++count;
	buf[0] = '\0';
	for (size_t k = 0; k < count && used < n; ++k) {
		const char *sep = k == 0 ? "" : k + 1 == count ? " or " : ", ";
		used += (size_t)snprintf(buf + used, n - used, "%s\"%s\"", sep, ch[k].value);
	}
	if (used >= n && n > 4)
		memcpy(buf + n - 4, "...", 4);
}

enum isd_status isd_arg_choice(struct isd_ctx *cx, const struct isd_call *c, size_t i, size_t *index)
{
	const char *s;
	enum isd_status st = isd_arg_str(cx, c, i, &s);
	if (st != ISD_OK)
		return st;
	const struct isd_option *o = isd_option_find(c->bi->name, c->params[i]);
	if (!o) /* a builtin calls this only for a parameter options.c lists */
		return isd_arg_error(cx, c, i, ISD_E_ARG, "has no list of accepted values (a defect of isd)");
	struct isd_suggest sg;
	isd_suggest_init(&sg, s);
	for (size_t k = 0; o->choices[k].value; ++k) {
		if (strcmp(o->choices[k].value, s) == 0) {
			*index = k;
			return ISD_OK;
		}
		isd_suggest_consider(&sg, o->choices[k].value);
	}
	char list[512];
	list_values(o->choices, list, sizeof list);
	const char *best = isd_suggest_best(&sg);
	if (best)
		return isd_arg_error(cx, c, i, ISD_E_ARG, "must be %s, got \"%s\" (did you mean \"%s\"?)", list,
		                     s, best);
	return isd_arg_error(cx, c, i, ISD_E_ARG, "must be %s, got \"%s\"", list, s);
}

/* The widest value of a table, quotes included. */
static int value_width(const struct isd_choice *ch)
{
	int w = 0;
	for (; ch->value; ++ch)
		if ((int)strlen(ch->value) + 2 > w)
			w = (int)strlen(ch->value) + 2;
	return w;
}

/* text from column col, wrapped before column 79 with continuation lines
 * indented to col. */
static void wrapped(FILE *out, const char *text, int col)
{
	int at = col;
	const char *p = text;
	while (*p) {
		size_t n = strcspn(p, " ");
		if (at > col && at + 1 + (int)n > 78) {
			fprintf(out, "\n%*s", col, "");
			at = col;
		} else if (at > col) {
			fputc(' ', out);
			++at;
		}
		fprintf(out, "%.*s", (int)n, p);
		at += (int)n;
		p += n;
		while (*p == ' ')
			++p;
	}
	fputc('\n', out);
}

void isd_options_help(FILE *out, const struct isd_builtin *b)
{
	for (const struct isd_option *o = isd_options; o->builtin; ++o) {
		if (strcmp(o->builtin, b->name) != 0)
			continue;
		fprintf(out, "  %s is one of:\n", o->param);
		int w = value_width(o->choices);
		for (const struct isd_choice *ch = o->choices; ch->value; ++ch) {
			/* the meanings in one column, two spaces after the widest value */
			int pad = w - ((int)strlen(ch->value) + 2) + 2;
			int n = fprintf(out, "    \"%s\"%*s", ch->value, pad, "");
			wrapped(out, ch->means, n);
		}
	}
}

void isd_options_man(FILE *out, const struct isd_builtin *b, void (*roff)(FILE *, const char *))
{
	for (const struct isd_option *o = isd_options; o->builtin; ++o) {
		if (strcmp(o->builtin, b->name) != 0)
			continue;
		fputs(".br\n\\fI", out);
		roff(out, o->param);
		fputs("\\fR is one of:\n.RS\n.PD 0\n", out);
		for (const struct isd_choice *ch = o->choices; ch->value; ++ch) {
			fputs(".TP\n\\(dq", out);
			roff(out, ch->value);
			fputs("\\(dq\n", out);
			roff(out, ch->means);
			fputc('\n', out);
		}
		fputs(".PD\n.RE\n", out);
	}
}
