/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "repl/complete.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "isd/units.h"
#include "lang/session.h"

/* Frames of brackets deeper than this are still counted but lose their
 * callee name; completion then falls back to plain names. */
#define MAX_FRAMES 64

/* The SI prefixes accepted by isd_unit_parse (µ as MICRO SIGN and as GREEK
 * SMALL LETTER MU); a candidate is kept only if the whole symbol parses, so
 * this list only has to be a superset. */
static const char *const si_prefixes[] = {"n", "u", "\xc2\xb5", "\xce\xbc", "m",
                                          "c", "k", "M",        "G"};

enum last_tok { T_NONE, T_NUM, T_UNIT, T_IDENT, T_OPEN, T_COMMA, T_CLOSE, T_OTHER };

struct frame {
	bool call;       /* '(' right after a callee name (not after `fn name`) */
	size_t name_off; /* callee name: text[name_off .. name_off + name_len) */
	size_t name_len;
	size_t open; /* offset of the bracket */
};

/* What the scan of text[0..start) found. */
struct context {
	enum isd_cpl_kind kind;
	const struct frame *call; /* innermost open bracket, when it is a call */
};

static bool is_ident_start(unsigned char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80;
}

static bool is_digit(unsigned char c)
{
	return c >= '0' && c <= '9';
}

static bool is_ident(unsigned char c)
{
	return is_ident_start(c) || is_digit(c);
}

static bool is_break(unsigned char c)
{
	return c == '\0' || strchr(ISD_COMPLETE_BREAKS, c) != NULL;
}

static bool word_is(const char *text, size_t off, size_t len, const char *w)
{
	return strlen(w) == len && memcmp(text + off, w, len) == 0;
}

/* Offset just past a string opened at text[i] == '"', or `limit` when it is
 * still open there (*open set). */
static size_t skip_string(const char *text, size_t i, size_t limit, bool *open)
{
	for (++i; i < limit; ++i) {
		if (text[i] == '\\' && i + 1 < limit)
			++i;
		else if (text[i] == '"')
			return i + 1;
	}
	*open = true;
	return limit;
}

/* Offset just after the opening quote of the string open at `end`, or
 * SIZE_MAX when `end` is not inside a string. */
static size_t open_string(const char *text, size_t end)
{
	for (size_t i = 0; i < end;) {
		if (text[i] == '#') {
			while (i < end && text[i] != '\n')
				++i;
		} else if (text[i] == '"') {
			bool open = false;
			size_t q = i;
			i = skip_string(text, i, end, &open);
			if (open)
				return q + 1;
		} else {
			++i;
		}
	}
	return SIZE_MAX;
}

bool isd_complete_in_string(const char *text, size_t end)
{
	return open_string(text, end) != SIZE_MAX;
}

size_t isd_complete_word_start(const char *text, size_t end)
{
	size_t q = open_string(text, end);
	if (q != SIZE_MAX)
		return q;
	size_t s = end;
	while (s > 0 && !is_break((unsigned char)text[s - 1]))
		--s;
	return s;
}

/* Length of the numeric literal at the start of w[0..n): digits, then an
 * exponent "e12" only when digits follow the 'e' ('.', '+' and '-' end a
 * word, so they never appear here). */
static size_t number_prefix(const char *w, size_t n)
{
	size_t i = 0;
	while (i < n && is_digit((unsigned char)w[i]))
		++i;
	if (i > 0 && i + 1 < n && (w[i] == 'e' || w[i] == 'E') &&
	    is_digit((unsigned char)w[i + 1])) {
		i += 2;
		while (i < n && is_digit((unsigned char)w[i]))
			++i;
	}
	return i;
}

/* A unit after its first symbol: ('*' | '/') symbol, '^' '-'? digits.
 * Returns the offset where it ends; *at_word is set when it ends at `start`
 * right after '*' or '/', i.e. the word being completed is the next symbol. */
static size_t scan_unit_tail(const char *text, size_t i, size_t start, bool *at_word)
{
	while (i < start) {
		char c = text[i];
		if (c == '*' || c == '/') {
			if (i + 1 == start) {
				*at_word = true;
				return start;
			}
			if (!is_ident_start((unsigned char)text[i + 1]))
				return i;
			++i;
			while (i < start && is_ident((unsigned char)text[i]))
				++i;
		} else if (c == '^') {
			++i;
			if (i < start && text[i] == '-')
				++i;
			while (i < start && is_digit((unsigned char)text[i]))
				++i;
		} else {
			return i;
		}
	}
	return i;
}

/* Scan text[0..start) with a lenient lexer that never fails on partial
 * input, and decide which rule applies to the word at `start`.  `frames`
 * (MAX_FRAMES of them) receives the open brackets. */
static void scan_context(const char *text, size_t start, struct frame *frames, struct context *cx)
{
	size_t depth = 0; /* open brackets, including unrecorded ones */
	enum last_tok last = T_NONE;
	size_t id_off = 0, id_len = 0; /* the last identifier */
	bool after_fn = false;         /* that identifier followed `fn` */
	size_t i = 0;

	cx->kind = ISD_CPL_NAME;
	cx->call = NULL;
	while (i < start) {
		unsigned char c = (unsigned char)text[i];
		if (c == ' ' || c == '\t' || c == '\r') {
			++i;
		} else if (c == '\n' || c == ';') {
			if (depth == 0 || c == ';')
				last = T_NONE;
			++i;
		} else if (c == '#') {
			while (i < start && text[i] != '\n')
				++i;
			if (i == start) {
				cx->kind = ISD_CPL_NONE;
				return;
			}
		} else if (c == '"') {
			bool open = false;
			i = skip_string(text, i, start, &open);
			if (open) {
				cx->kind = ISD_CPL_FILE;
				return;
			}
			last = T_OTHER;
		} else if (is_digit(c) ||
		           (c == '.' && i + 1 < start && is_digit((unsigned char)text[i + 1]))) {
			while (i < start && (is_digit((unsigned char)text[i]) || text[i] == '.'))
				++i;
			if (i + 1 < start && (text[i] == 'e' || text[i] == 'E') &&
			    (is_digit((unsigned char)text[i + 1]) ||
			     ((text[i + 1] == '-' || text[i + 1] == '+') && i + 2 < start &&
			      is_digit((unsigned char)text[i + 2])))) {
				i += 2;
				while (i < start && is_digit((unsigned char)text[i]))
					++i;
			}
			last = T_NUM;
		} else if (is_ident_start(c)) {
			size_t off = i;
			while (i < start && is_ident((unsigned char)text[i]))
				++i;
			if (last == T_NUM ||
			    (last == T_IDENT && word_is(text, id_off, id_len, "in"))) {
				bool at_word = false;
				i = scan_unit_tail(text, i, start, &at_word);
				if (at_word) {
					cx->kind = ISD_CPL_UNIT;
					return;
				}
				last = T_UNIT;
			} else {
				after_fn = last == T_IDENT && word_is(text, id_off, id_len, "fn");
				id_off = off;
				id_len = i - off;
				last = T_IDENT;
			}
		} else if (c == '(' || c == '[' || c == '{') {
			if (depth < MAX_FRAMES) {
				struct frame *f = &frames[depth];
				f->call = c == '(' && last == T_IDENT && !after_fn &&
				          !word_is(text, id_off, id_len, "fn");
				f->name_off = id_off;
				f->name_len = id_len;
				f->open = i;
			}
			++depth;
			last = T_OPEN;
			++i;
		} else if (c == ')' || c == ']' || c == '}') {
			if (depth > 0)
				--depth;
			last = T_CLOSE;
			++i;
		} else if (c == ',') {
			last = T_COMMA;
			++i;
		} else {
			last = T_OTHER;
			++i;
		}
	}

	if (start > 0 && text[start - 1] == '.' && (start < 2 || text[start - 2] != '.')) {
		cx->kind = ISD_CPL_NONE; /* a field: the value's fields are not known here */
		return;
	}
	if (last == T_NUM || (last == T_IDENT && word_is(text, id_off, id_len, "in"))) {
		cx->kind = ISD_CPL_UNIT;
		return;
	}
	if (depth > 0 && depth <= MAX_FRAMES && frames[depth - 1].call &&
	    (last == T_OPEN || last == T_COMMA))
		cx->call = &frames[depth - 1];
	cx->kind = cx->call ? ISD_CPL_PARAM : ISD_CPL_NAME;
}

/* Append a malloc'ed copy of a[0..na) followed by b[0..nb) to the list.
 * Returns ISD_OK or ISD_E_NOMEM. */
static enum isd_status push2(struct isd_completion *c, const char *a, size_t na, const char *b,
                             size_t nb)
{
	if (c->n + 1 >= c->cap) {
		size_t cap = c->cap ? 2 * c->cap : 32;
		char **v = realloc(c->v, cap * sizeof *v);
		if (!v)
			return ISD_E_NOMEM;
		c->v = v;
		c->cap = cap;
	}
	char *s = malloc(na + nb + 1);
	if (!s)
		return ISD_E_NOMEM;
	memcpy(s, a, na);
	memcpy(s + na, b, nb);
	s[na + nb] = '\0';
	c->v[c->n++] = s;
	return ISD_OK;
}

static bool has_prefix(const char *s, const char *p, size_t np)
{
	return strncmp(s, p, np) == 0;
}

/* Units that complete `part` (n bytes), each prefixed by lead[0..nlead). */
static enum isd_status add_units(struct isd_completion *c, const char *lead, size_t nlead,
                                 const char *part, size_t n)
{
	const char *const *names = isd_unit_names();
	for (size_t i = 0; names[i]; ++i)
		if (has_prefix(names[i], part, n) &&
		    push2(c, lead, nlead, names[i], strlen(names[i])))
			return ISD_E_NOMEM;
	for (size_t p = 0; p < sizeof si_prefixes / sizeof si_prefixes[0]; ++p) {
		size_t np = strlen(si_prefixes[p]);
		if (n < np || memcmp(part, si_prefixes[p], np) != 0)
			continue;
		for (size_t i = 0; names[i]; ++i) {
			if (!has_prefix(names[i], part + np, n - np))
				continue;
			char sym[64];
			size_t ns = strlen(names[i]);
			if (np + ns >= sizeof sym)
				continue;
			memcpy(sym, si_prefixes[p], np);
			memcpy(sym + np, names[i], ns + 1);
			struct isd_unit u;
			size_t bad_off, bad_len;
			if (isd_unit_parse(sym, np + ns, &u, &bad_off, &bad_len) != ISD_OK)
				continue;
			/* A prefix that spells a whole unit ("min") was listed above. */
			if (push2(c, lead, nlead, sym, np + ns))
				return ISD_E_NOMEM;
		}
	}
	return ISD_OK;
}

/* Whether keyword `p` already appears as "p =" at the top level of the call
 * whose bracket is at text[open], before `start`. */
static bool param_given(const char *text, size_t open, size_t start, const char *p)
{
	size_t depth = 0, np = strlen(p);
	for (size_t i = open + 1; i < start;) {
		unsigned char ch = (unsigned char)text[i];
		if (ch == '"') {
			bool unused = false;
			i = skip_string(text, i, start, &unused);
		} else if (ch == '#') {
			while (i < start && text[i] != '\n')
				++i;
		} else if (ch == '(' || ch == '[' || ch == '{') {
			++depth;
			++i;
		} else if (ch == ')' || ch == ']' || ch == '}') {
			if (depth > 0)
				--depth;
			++i;
		} else if (is_ident_start(ch)) {
			size_t off = i;
			while (i < start && is_ident((unsigned char)text[i]))
				++i;
			if (depth > 0 || i - off != np || memcmp(text + off, p, np) != 0)
				continue;
			size_t j = i;
			while (j < start && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n'))
				++j;
			if (j < start && text[j] == '=' && (j + 1 >= start || text[j + 1] != '='))
				return true;
		} else {
			++i;
		}
	}
	return false;
}

struct name_ctx {
	struct isd_completion *c;
	const char *word;
	size_t n;
	enum isd_status st;
};

static void on_name(const char *name, void *ud)
{
	struct name_ctx *nc = ud;
	if (nc->st == ISD_OK && has_prefix(name, nc->word, nc->n))
		nc->st = push2(nc->c, name, strlen(name), "", 0);
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sort and drop repeats (a name can be both a builtin and a keyword). */
static void sort_unique(struct isd_completion *c)
{
	if (c->n == 0)
		return;
	qsort(c->v, c->n, sizeof *c->v, cmp_str);
	size_t k = 1;
	for (size_t i = 1; i < c->n; ++i) {
		if (strcmp(c->v[i], c->v[k - 1]) == 0)
			free(c->v[i]);
		else
			c->v[k++] = c->v[i];
	}
	c->n = k;
}

enum isd_status isd_complete(struct isd_session *s, const char *text, size_t start, size_t end,
                             struct isd_completion *c)
{
	struct frame frames[MAX_FRAMES];
	struct context cx;
	const char *word = text + start;
	size_t n = end - start;
	enum isd_status st = ISD_OK;

	memset(c, 0, sizeof *c);
	scan_context(text, start, frames, &cx);
	c->kind = cx.kind;
	if (cx.kind == ISD_CPL_NONE || cx.kind == ISD_CPL_FILE)
		return ISD_OK;

	size_t nlead = number_prefix(word, n);
	if (nlead > 0) {
		/* "19k": a unit typed against its number, or a bare number. */
		if (nlead == n || !is_ident_start((unsigned char)word[nlead])) {
			c->kind = ISD_CPL_NONE;
			return ISD_OK;
		}
		c->kind = ISD_CPL_UNIT;
	}
	if (c->kind == ISD_CPL_UNIT) {
		st = add_units(c, word, nlead, word + nlead, n - nlead);
	} else {
		if (c->kind == ISD_CPL_PARAM) {
			char fname[128];
			const char *const *params = NULL;
			if (cx.call->name_len < sizeof fname) {
				memcpy(fname, text + cx.call->name_off, cx.call->name_len);
				fname[cx.call->name_len] = '\0';
				params = isd_session_params(s, fname);
			}
			for (size_t i = 0; st == ISD_OK && params && params[i]; ++i)
				if (params[i][0] != '*' && has_prefix(params[i], word, n) &&
				    !param_given(text, cx.call->open, start, params[i]))
					st = push2(c, params[i], strlen(params[i]), " = ", 3);
			if (c->n == 0)
				c->kind = ISD_CPL_NAME;
		}
		if (st == ISD_OK && c->kind == ISD_CPL_NAME) {
			struct name_ctx nc = {c, word, n, ISD_OK};
			isd_session_each_name(s, on_name, &nc);
			/* `?name` is help("name"): the topics are names there too */
			if (start > 0 && text[start - 1] == '?')
				isd_session_each_topic(on_name, &nc);
			st = nc.st;
		}
	}
	if (st == ISD_OK)
		sort_unique(c);
	return st;
}

void isd_completion_fini(struct isd_completion *c)
{
	for (size_t i = 0; i < c->n; ++i)
		free(c->v[i]);
	free(c->v);
	memset(c, 0, sizeof *c);
}
