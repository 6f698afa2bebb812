/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "print.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "isd/numfmt.h"
#include "isd/printable.h"
#include "isd/units.h"

void isd_format_num(char *buf, size_t n, struct isd_value v, int digits)
{
	char num[64], unit[64];
	const struct isd_disp_unit *du = v.u.q.disp;
	double x = du ? v.u.q.x / du->factor : v.u.q.x;
	/* a count prints all its digits, a measurement digits() of them */
	isd_fmt_number(num, sizeof num, x, v.u.q.dim, du != NULL, digits);
	if (du)
		snprintf(unit, sizeof unit, "%s", du->text);
	else
		isd_dim_si_unit(v.u.q.dim, unit, sizeof unit);
	if (unit[0])
		snprintf(buf, n, "%s %s", num, unit);
	else
		snprintf(buf, n, "%s", num);
}

static void print_chars_quoted(FILE *out, const char *s, size_t len)
{
	fputc('"', out);
	for (size_t i = 0; i < len; ++i) {
		char c = s[i];
		if (c == '"' || c == '\\')
			fprintf(out, "\\%c", c);
		else if (c == '\n')
			fputs("\\n", out);
		else if (c == '\t')
			fputs("\\t", out);
		else
			fputc(c, out);
	}
	fputc('"', out);
}

const char *isd_quote_text(char *buf, size_t n, const char *s, size_t len)
{
	/* room for the closing quote, "..." and the NUL */
	enum { TAIL = 5 };
	if (n < TAIL + 1) {
		if (n)
			buf[0] = '\0';
		return buf;
	}
	size_t w = 0;
	buf[w++] = '"';
	size_t i = 0;
	while (i < len) {
		char piece[8];
		size_t k = 0, step = 1;
		char c = s[i];
		size_t plen = c == '\0' ? 0 : isd_printable_len(s + i);
		if (c == '"' || c == '\\')
			k = (size_t)snprintf(piece, sizeof piece, "\\%c", c);
		else if (c == '\n')
			k = (size_t)snprintf(piece, sizeof piece, "\\n");
		else if (c == '\t')
			k = (size_t)snprintf(piece, sizeof piece, "\\t");
		else if (plen == 0 || i + plen > len)
			k = (size_t)snprintf(piece, sizeof piece, "\\x%02X", (unsigned)(unsigned char)c);
		else {
			memcpy(piece, s + i, plen);
			k = step = plen;
		}
		if (w + k + TAIL > n)
			break;
		memcpy(buf + w, piece, k);
		w += k;
		i += step;
	}
	if (i < len) {
		memcpy(buf + w, "\"...", 4);
		w += 4;
	} else
		buf[w++] = '"';
	buf[w] = '\0';
	return buf;
}

/* Significant digits of printed numbers: with --csv the output is for other
 * programs, so every number is the shortest text that reads back exactly
 * (as export() writes files), whatever digits() says. */
static int shown_digits(const struct isd_ctx *cx) { return cx->csv ? 0 : cx->digits; }

static void print_str_quoted(FILE *out, const struct isd_str *s)
{
	print_chars_quoted(out, s->s, s->len);
}

/* A record key that is a plain name prints as it is; any other (written
 * as a string: {"n l": 1}) quoted with escapes, as it would be typed. */
static bool key_is_name(const char *k)
{
	if (!(k[0] == '_' || (k[0] >= 'a' && k[0] <= 'z') || (k[0] >= 'A' && k[0] <= 'Z')))
		return false;
	for (const char *p = k; *p; ++p)
		if (!(*p == '_' || (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
		      (*p >= '0' && *p <= '9')))
			return false;
	return true;
}

static void print_key(FILE *out, const char *k)
{
	if (key_is_name(k))
		fputs(k, out);
	else
		print_chars_quoted(out, k, strlen(k));
}

/* The width print_key takes. */
static size_t key_width(const char *k)
{
	if (key_is_name(k))
		return strlen(k);
	size_t w = 2;
	for (const char *p = k; *p; ++p)
		w += (*p == '"' || *p == '\\' || *p == '\n' || *p == '\t') ? 2 : 1;
	return w;
}

/* Longest list printed in full; longer ones show their head and tail. */
enum { LIST_SHOW = 1000, LIST_EDGE = 10 };

static void print_list(struct isd_ctx *cx, FILE *out, const struct isd_list *l)
{
	fputc('[', out);
	for (size_t i = 0; i < l->n; ++i) {
		if (l->n > LIST_SHOW && i == LIST_EDGE) {
			fprintf(out, ", ... %zu more ...", l->n - 2 * LIST_EDGE);
			i = l->n - LIST_EDGE - 1;
			continue;
		}
		if (i)
			fputs(", ", out);
		isd_print_inner(cx, out, l->v[i]);
	}
	fputc(']', out);
}

const char *isd_shown_unit(struct isd_value v, char *buf, size_t n)
{
	if (v.u.q.disp)
		snprintf(buf, n, "%s", v.u.q.disp->text);
	else
		isd_dim_si_unit(v.u.q.dim, buf, n);
	return buf;
}

/* Records print on one line when short, else one field per line. */
static void print_record(struct isd_ctx *cx, FILE *out, const struct isd_record *r, bool top)
{
	if (cx->csv && top) {
		for (size_t i = 0; i < r->n; ++i) {
			char unit[64] = "";
			const struct isd_value *v = &r->v[i];
			if (v->kind == ISD_V_NUM) {
				isd_shown_unit(*v, unit, sizeof unit);
			}
			if (i)
				fputc(',', out);
			print_key(out, r->keys[i]);
			fprintf(out, "%s%s%s", unit[0] ? " [" : "", unit, unit[0] ? "]" : "");
		}
		fputc('\n', out);
		for (size_t i = 0; i < r->n; ++i) {
			if (i)
				fputc(',', out);
			const struct isd_value *v = &r->v[i];
			char num[64];
			if (v->kind == ISD_V_NUM) {
				double x = v->u.q.disp ? v->u.q.x / v->u.q.disp->factor : v->u.q.x;
				isd_fmt_number(num, sizeof num, x, v->u.q.dim, v->u.q.disp != NULL,
				               shown_digits(cx));
				fputs(num, out);
			} else if (v->kind == ISD_V_STR) {
				print_str_quoted(out, (const struct isd_str *)v->u.o);
			} else {
				fputc('"', out);
				isd_print_inner(cx, out, *v);
				fputc('"', out);
			}
		}
		return;
	}
	/* measure the one-line form */
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	bool multiline = true;
	if (m) {
		fputc('{', m);
		for (size_t i = 0; i < r->n; ++i) {
			if (i)
				fputs(", ", m);
			print_key(m, r->keys[i]);
			fputs(": ", m);
			isd_print_inner(cx, m, r->v[i]);
		}
		fputc('}', m);
		fclose(m);
		multiline = top && (len > 78 || memchr(buf, '\n', len));
		if (!multiline)
			fwrite(buf, 1, len, out);
		free(buf);
	}
	if (!multiline)
		return;
	size_t w = 0;
	for (size_t i = 0; i < r->n; ++i)
		if (key_width(r->keys[i]) > w)
			w = key_width(r->keys[i]);
	fputs("{\n", out);
	for (size_t i = 0; i < r->n; ++i) {
		fputs("  ", out);
		print_key(out, r->keys[i]);
		fprintf(out, "%*s : ", (int)(w - key_width(r->keys[i])), "");
		isd_print_inner(cx, out, r->v[i]);
		fputc('\n', out);
	}
	fputc('}', out);
}

static void print_any(struct isd_ctx *cx, FILE *out, struct isd_value v, bool top)
{
	char buf[160];
	if (isd_stack_low(&cx->stack) && (v.kind == ISD_V_LIST || v.kind == ISD_V_RECORD)) {
		/* nested deeper than the stack lets us follow, and printing has no
		 * way to fail: the rest is elided, as the middle of a long list is */
		fputs(v.kind == ISD_V_LIST ? "[...]" : "{...}", out);
		return;
	}
	switch (v.kind) {
	case ISD_V_NONE:
		fputs("none", out);
		break;
	case ISD_V_NUM:
		isd_format_num(buf, sizeof buf, v, shown_digits(cx));
		fputs(buf, out);
		break;
	case ISD_V_BOOL:
		fputs(v.u.b ? "true" : "false", out);
		break;
	case ISD_V_STR:
		if (top)
			fwrite(((struct isd_str *)v.u.o)->s, 1, ((struct isd_str *)v.u.o)->len, out);
		else
			print_str_quoted(out, (struct isd_str *)v.u.o);
		break;
	case ISD_V_LIST:
		print_list(cx, out, (struct isd_list *)v.u.o);
		break;
	case ISD_V_RECORD:
		print_record(cx, out, (struct isd_record *)v.u.o, top);
		break;
	case ISD_V_FUNC: {
		const struct isd_func *f = (const struct isd_func *)v.u.o;
		fprintf(out, "%s%s(", strcmp(f->name, "lambda") == 0 ? "" : "fn ",
		        strcmp(f->name, "lambda") == 0 ? "" : f->name);
		for (size_t i = 0; i < f->nparams; ++i)
			fprintf(out, "%s%s", i ? ", " : "", f->params[i].name);
		fputs(strcmp(f->name, "lambda") == 0 ? ") -> ..." : ")", out);
		break;
	}
	case ISD_V_BUILTIN:
		fprintf(out, "builtin %s", v.u.bi->synopsis);
		break;
	case ISD_V_OBJ: {
		const struct isd_model_obj *m = (const struct isd_model_obj *)v.u.o;
		m->type->print(out, m->p, shown_digits(cx), cx->csv && top);
		break;
	}
	}
}

void isd_print_value(struct isd_ctx *cx, FILE *out, struct isd_value v) { print_any(cx, out, v, true); }
void isd_print_inner(struct isd_ctx *cx, FILE *out, struct isd_value v) { print_any(cx, out, v, false); }
