/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "lexer.h"

#include "isd/units.h"

#include <stdlib.h>
#include <string.h>

/* One statement's worth of lexing: the state that carries over. */
struct lexer {
	struct isd_lexer *st;
	const char *s;
	size_t len;
	struct isd_tokens *out;
	struct isd_diag *dg;
};

static const struct {
	const char *word;
	enum isd_tok kind;
} keywords[] = {
	{"fn", ISD_TOK_FN},       {"for", ISD_TOK_FOR},       {"in", ISD_TOK_IN},
	{"and", ISD_TOK_AND},     {"or", ISD_TOK_OR},         {"not", ISD_TOK_NOT},
	{"true", ISD_TOK_TRUE},   {"false", ISD_TOK_FALSE},
};

/* Words that are never a unit after a number, though they lex as names:
 * `step` and `points` are keywords only after a range (`0 .. 1 step 0.1`),
 * so that step(1 cm) and points = 200 stay ordinary names. */
static const char *const not_units[] = {"step", "points"};

void isd_lex_write_keywords(FILE *out)
{
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; ++i)
		fprintf(out, "%s\n", keywords[i].word);
	for (size_t i = 0; i < sizeof not_units / sizeof not_units[0]; ++i)
		fprintf(out, "%s\tafter a range\n", not_units[i]);
}

const char *isd_tok_name(enum isd_tok k)
{
	switch (k) {
	case ISD_TOK_EOF: return "end of input";
	case ISD_TOK_QUESTION: return "'?'";
	case ISD_TOK_NEWLINE: return "end of line";
	case ISD_TOK_NUM: return "number";
	case ISD_TOK_UNIT: return "unit";
	case ISD_TOK_STR: return "string";
	case ISD_TOK_NAME: return "name";
	case ISD_TOK_FN: return "'fn'";
	case ISD_TOK_FOR: return "'for'";
	case ISD_TOK_IN: return "'in'";
	case ISD_TOK_AND: return "'and'";
	case ISD_TOK_OR: return "'or'";
	case ISD_TOK_NOT: return "'not'";
	case ISD_TOK_TRUE: return "'true'";
	case ISD_TOK_FALSE: return "'false'";
	case ISD_TOK_LPAREN: return "'('";
	case ISD_TOK_RPAREN: return "')'";
	case ISD_TOK_LBRACK: return "'['";
	case ISD_TOK_RBRACK: return "']'";
	case ISD_TOK_LBRACE: return "'{'";
	case ISD_TOK_RBRACE: return "'}'";
	case ISD_TOK_COMMA: return "','";
	case ISD_TOK_COLON: return "':'";
	case ISD_TOK_DOT: return "'.'";
	case ISD_TOK_DOTDOT: return "'..'";
	case ISD_TOK_ASSIGN: return "'='";
	case ISD_TOK_ARROW: return "'->'";
	case ISD_TOK_PLUS: return "'+'";
	case ISD_TOK_MINUS: return "'-'";
	case ISD_TOK_STAR: return "'*'";
	case ISD_TOK_SLASH: return "'/'";
	case ISD_TOK_CARET: return "'^'";
	case ISD_TOK_EQ: return "'=='";
	case ISD_TOK_NE: return "'!='";
	case ISD_TOK_LT: return "'<'";
	case ISD_TOK_LE: return "'<='";
	case ISD_TOK_GT: return "'>'";
	case ISD_TOK_GE: return "'>='";
	case ISD_TOK_ERROR: return "invalid token";
	}
	return "token";
}

static bool push(struct lexer *lx, enum isd_tok kind, size_t off, size_t len)
{
	struct isd_tokens *t = lx->out;
	if (t->n == t->cap) {
		size_t cap = t->cap ? t->cap * 2 : 64;
		struct isd_token *v = realloc(t->v, cap * sizeof *v);
		if (!v)
			return false;
		t->v = v;
		t->cap = cap;
	}
	t->v[t->n++] = (struct isd_token){kind, (uint32_t)off, (uint32_t)len};
	lx->st->last = kind;
	if (kind == ISD_TOK_NEWLINE)
		lx->st->for_header = false; /* a loop header ends with its statement */
	return true;
}

static enum isd_tok last_kind(const struct lexer *lx) { return lx->st->last; }

/* After these a newline does not end the statement (LANGUAGE.md: "after a
 * binary operator or ','"); keywords that need an operand count too. */
static bool continues(enum isd_tok k)
{
	switch (k) {
	case ISD_TOK_COMMA: case ISD_TOK_COLON: case ISD_TOK_DOTDOT: case ISD_TOK_ASSIGN:
	case ISD_TOK_ARROW: case ISD_TOK_PLUS: case ISD_TOK_MINUS: case ISD_TOK_STAR:
	case ISD_TOK_SLASH: case ISD_TOK_CARET: case ISD_TOK_EQ: case ISD_TOK_NE:
	case ISD_TOK_LT: case ISD_TOK_LE: case ISD_TOK_GT: case ISD_TOK_GE:
	case ISD_TOK_AND: case ISD_TOK_OR: case ISD_TOK_NOT: case ISD_TOK_IN:
	case ISD_TOK_DOT: case ISD_TOK_FN:
		return true;
	default:
		return false;
	}
}

static bool is_alpha(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
static bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

/* µ (U+00B5) and μ (U+03BC) may start a unit. */
static size_t micro_len(const char *s, size_t n)
{
	if (n >= 2 && (unsigned char)s[0] == 0xC2 && (unsigned char)s[1] == 0xB5)
		return 2;
	if (n >= 2 && (unsigned char)s[0] == 0xCE && (unsigned char)s[1] == 0xBC)
		return 2;
	return 0;
}

static bool unit_start(const struct lexer *lx, size_t p)
{
	if (p >= lx->len)
		return false;
	unsigned char c = (unsigned char)lx->s[p];
	return is_alpha(c) || c == '%' || micro_len(lx->s + p, lx->len - p);
}

static bool is_keyword_at(const struct lexer *lx, size_t p)
{
	size_t e = p;
	while (e < lx->len && (is_alpha((unsigned char)lx->s[e]) || is_digit((unsigned char)lx->s[e])))
		++e;
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; ++i)
		if (strlen(keywords[i].word) == e - p && memcmp(lx->s + p, keywords[i].word, e - p) == 0)
			return true;
	for (size_t i = 0; i < sizeof not_units / sizeof not_units[0]; ++i)
		if (strlen(not_units[i]) == e - p && memcmp(lx->s + p, not_units[i], e - p) == 0)
			return true;
	return false;
}

static bool lex_error(struct lexer *lx, size_t off, size_t len, const char *msg)
{
	isd_errorf(lx->dg, (struct isd_loc){lx->st->src, (uint32_t)off, (uint32_t)len}, ISD_E_SYNTAX,
	           "%s", msg);
	return push(lx, ISD_TOK_ERROR, off, len);
}

static bool lex_number(struct lexer *lx)
{
	size_t p = lx->st->pos, q = p;
	while (q < lx->len && is_digit((unsigned char)lx->s[q]))
		++q;
	/* a '.' belongs to the number unless it starts '..' */
	if (q < lx->len && lx->s[q] == '.' && !(q + 1 < lx->len && lx->s[q + 1] == '.')) {
		++q;
		while (q < lx->len && is_digit((unsigned char)lx->s[q]))
			++q;
	}
	if (q < lx->len && (lx->s[q] == 'e' || lx->s[q] == 'E')) {
		size_t r = q + 1;
		if (r < lx->len && (lx->s[r] == '+' || lx->s[r] == '-'))
			++r;
		if (r < lx->len && is_digit((unsigned char)lx->s[r])) {
			while (r < lx->len && is_digit((unsigned char)lx->s[r]))
				++r;
			q = r;
		}
	}
	if (!push(lx, ISD_TOK_NUM, p, q - p))
		return false;
	lx->st->pos = q;
	/* A name right after a number (spaces allowed) is its unit, unless it is a keyword. */
	size_t u = q;
	while (u < lx->len && (lx->s[u] == ' ' || lx->s[u] == '\t'))
		++u;
	if (unit_start(lx, u) && !is_keyword_at(lx, u)) {
		size_t e = u + isd_unit_scan(lx->s + u, lx->len - u);
		if (!push(lx, ISD_TOK_UNIT, u, e - u))
			return false;
		lx->st->pos = e;
	}
	return true;
}

static bool lex_string(struct lexer *lx)
{
	size_t p = lx->st->pos, q = p + 1;
	while (q < lx->len && lx->s[q] != '"' && lx->s[q] != '\n') {
		if (lx->s[q] == '\\' && q + 1 < lx->len && lx->s[q + 1] != '\n')
			++q;
		++q;
	}
	if (q >= lx->len || lx->s[q] != '"') {
		lx->st->pos = q;
		return lex_error(lx, p, 1, "unterminated string");
	}
	lx->st->pos = q + 1;
	return push(lx, ISD_TOK_STR, p, q + 1 - p);
}

static void open_bracket(struct lexer *lx, size_t off)
{
	struct isd_lexer *st = lx->st;
	if (st->depth < ISD_LEX_MAX_DEPTH) {
		st->block[st->depth] = false;
		st->open[st->depth++] = (uint32_t)off;
	} else
		++st->deep;
}

static bool close_bracket(struct lexer *lx)
{
	struct isd_lexer *st = lx->st;
	if (st->deep) {
		--st->deep;
		return true;
	}
	if (st->depth) {
		--st->depth;
		return true;
	}
	return false;
}

void isd_lexer_init(struct isd_lexer *st, const char *text, size_t len, uint32_t src)
{
	memset(st, 0, sizeof *st);
	st->text = text;
	st->len = len;
	st->src = src;
	st->last = ISD_TOK_NEWLINE;
}

/* Whether the innermost open bracket is a loop body's '{'. */
static bool in_block(const struct isd_lexer *st)
{
	return st->deep == 0 && st->depth > 0 && st->block[st->depth - 1];
}

/* Whether the next token starts a statement: at the start of the text, after
 * a statement's end, or first in a loop body. */
static bool statement_start(const struct lexer *lx)
{
	enum isd_tok last = last_kind(lx);
	return last == ISD_TOK_NEWLINE || (last == ISD_TOK_LBRACE && in_block(lx->st));
}

/* Whether a token of this kind can end an operand (so a '{' after it in a
 * loop header opens the body rather than a record). */
static bool ends_operand(enum isd_tok k)
{
	switch (k) {
	case ISD_TOK_NAME: case ISD_TOK_NUM: case ISD_TOK_UNIT: case ISD_TOK_STR:
	case ISD_TOK_RPAREN: case ISD_TOK_RBRACK: case ISD_TOK_RBRACE:
	case ISD_TOK_TRUE: case ISD_TOK_FALSE:
		return true;
	default:
		return false;
	}
}

/* A name or keyword starting at p (an alphabetic character); after `in`, the
 * unit that follows is one token.  False when out of memory. */
static bool lex_word(struct lexer *lx, size_t p)
{
	struct isd_lexer *st = lx->st;
	const char *text = lx->s;
	size_t len = lx->len;
	bool okp;
	size_t q = p;
	while (q < len && (is_alpha((unsigned char)text[q]) || is_digit((unsigned char)text[q])))
		++q;
	enum isd_tok k = ISD_TOK_NAME;
	for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; ++i)
		if (strlen(keywords[i].word) == q - p && memcmp(text + p, keywords[i].word, q - p) == 0)
			k = keywords[i].kind;
	if (k == ISD_TOK_FOR && statement_start(lx)) {
		st->for_header = true;
		st->for_depth = st->depth + st->deep;
	}
	okp = push(lx, k, p, q - p);
	st->pos = q;
	if (okp && k == ISD_TOK_IN && !(st->for_header && st->for_depth == st->depth + st->deep)) {
		size_t u = q;
		while (u < len && (text[u] == ' ' || text[u] == '\t'))
			++u;
		if (unit_start(lx, u) && !is_keyword_at(lx, u)) {
			size_t e = u + isd_unit_scan(text + u, len - u);
			okp = push(lx, ISD_TOK_UNIT, u, e - u);
			st->pos = e;
		}
	}
	return okp;
}

/* The length of the name or plain number (digits and '.') at p, 0 if none. */
static size_t simple_operand(const char *s, size_t len, size_t p)
{
	size_t q = p;
	while (q < len && (is_alpha((unsigned char)s[q]) || is_digit((unsigned char)s[q]) || s[q] == '.'))
		++q;
	return q - p;
}

/* `x % 3`: '%' is the percent unit after a number and no operator, so a
 * remainder is written with mod; named with the operands when they are a
 * name or a number each side. */
static void remainder_hint(const struct lexer *lx, size_t p, char *msg, size_t n)
{
	const struct isd_tokens *t = lx->out;
	const struct isd_token *prev = t->n ? &t->v[t->n - 1] : NULL;
	size_t q = p + 1;
	while (q < lx->len && (lx->s[q] == ' ' || lx->s[q] == '\t'))
		++q;
	size_t blen = simple_operand(lx->s, lx->len, q);
	if (prev && (prev->kind == ISD_TOK_NAME || prev->kind == ISD_TOK_NUM) && blen && blen <= 24 &&
	    prev->len <= 24)
		snprintf(msg, n, "unexpected '%%' (for the remainder write mod(%.*s, %.*s); '%%' is the "
		         "percent unit, right after a number: 45 %%)", (int)prev->len, lx->s + prev->off,
		         (int)blen, lx->s + q);
	else
		snprintf(msg, n, "unexpected '%%' (for the remainder write mod(a, b); '%%' is the "
		         "percent unit, right after a number: 45 %%)");
}

/* An operator or bracket starting at p (its first byte c), or the error for a
 * character that starts no token.  False when out of memory. */
static bool lex_punct(struct lexer *lx, unsigned char c, size_t p)
{
	struct isd_lexer *st = lx->st;
	const char *text = lx->s;
	size_t len = lx->len;
	bool okp;
	enum isd_tok k = ISD_TOK_ERROR;
	size_t n = 1;
	char d = st->pos + 1 < len ? text[st->pos + 1] : '\0';
	switch (c) {
	case '(': k = ISD_TOK_LPAREN; open_bracket(lx, p); break;
	case '[': k = ISD_TOK_LBRACK; open_bracket(lx, p); break;
	case '{':
		k = ISD_TOK_LBRACE;
		open_bracket(lx, p);
		if (st->for_header && st->for_depth + 1 == st->depth + st->deep &&
		    ends_operand(last_kind(lx)) && st->deep == 0) {
			st->block[st->depth - 1] = true; /* the loop's body */
			st->for_header = false;
		}
		break;
	case ')': k = ISD_TOK_RPAREN; close_bracket(lx); break;
	case ']': k = ISD_TOK_RBRACK; close_bracket(lx); break;
	case '}': k = ISD_TOK_RBRACE; close_bracket(lx); break;
	case ',': k = ISD_TOK_COMMA; break;
	case ':': k = ISD_TOK_COLON; break;
	case '?': k = ISD_TOK_QUESTION; break;
	case '+': k = ISD_TOK_PLUS; break;
	case '*': k = ISD_TOK_STAR; break;
	case '/': k = ISD_TOK_SLASH; break;
	case '^': k = ISD_TOK_CARET; break;
	case '.':
		if (d == '.') { k = ISD_TOK_DOTDOT; n = 2; } else k = ISD_TOK_DOT;
		break;
	case '-':
		if (d == '>') { k = ISD_TOK_ARROW; n = 2; } else k = ISD_TOK_MINUS;
		break;
	case '=':
		if (d == '=') { k = ISD_TOK_EQ; n = 2; } else k = ISD_TOK_ASSIGN;
		break;
	case '!':
		if (d == '=') { k = ISD_TOK_NE; n = 2; }
		break;
	case '<':
		if (d == '=') { k = ISD_TOK_LE; n = 2; } else k = ISD_TOK_LT;
		break;
	case '>':
		if (d == '=') { k = ISD_TOK_GE; n = 2; } else k = ISD_TOK_GT;
		break;
	default: break;
	}
	if (k == ISD_TOK_ERROR) {
		/* report the whole UTF-8 character */
		size_t q = p + 1;
		while (q < len && ((unsigned char)text[q] & 0xC0) == 0x80)
			++q;
		char msg[160];
		if (c == '!')
			snprintf(msg, sizeof msg, "unexpected '!' (use 'not' or '!=')");
		else if (c == '%')
			remainder_hint(lx, p, msg, sizeof msg);
		else if (c == '&' || c == '|')
			snprintf(msg, sizeof msg, "unexpected '%c' (write '%s')", c, c == '&' ? "and" : "or");
		else if (c == '~')
			snprintf(msg, sizeof msg, "unexpected '~' (write %s)", d == '=' ? "!= for not equal" : "'not'");
		else if (c >= 0x20 && c < 0x7f)
			snprintf(msg, sizeof msg, "unexpected character '%c'", c);
		else
			snprintf(msg, sizeof msg, "unexpected character");
		st->pos = q;
		okp = lex_error(lx, p, q - p, msg);
	} else {
		okp = push(lx, k, p, n);
		st->pos = p + n;
	}
	return okp;
}

/* Tokens from st->pos on, appended to out: to the end of the text (EOF
 * pushed), or when one_statement, to the first statement end pushed. */
static enum isd_status lex_run(struct isd_lexer *st, struct isd_tokens *out, struct isd_diag *dg,
                               bool one_statement)
{
	struct lexer lx = {.st = st, .s = st->text, .len = st->len, .out = out, .dg = dg};
	const char *text = st->text;
	size_t len = st->len;
	bool trailing_backslash = false;
	/* A '#!' first line is a comment like any other '#' line. */
	while (st->pos < len) {
		unsigned char c = (unsigned char)text[st->pos];
		size_t p = st->pos;
		bool okp = true;
		if (c == ' ' || c == '\t' || c == '\r') {
			++st->pos;
			continue;
		}
		if (c == '#') {
			while (st->pos < len && text[st->pos] != '\n')
				++st->pos;
			continue;
		}
		if (c == '\n' || c == ';') {
			++st->pos;
			bool ends = false;
			if (in_block(st)) {
				/* in a loop body: a statement ends, the loop goes on */
				enum isd_tok last = last_kind(&lx);
				if (last != ISD_TOK_NEWLINE && last != ISD_TOK_LBRACE &&
				    (c == ';' || !continues(last)))
					okp = push(&lx, ISD_TOK_NEWLINE, p, 1);
			} else if (c == ';' || (st->depth + st->deep == 0 && !continues(last_kind(&lx)))) {
				if (last_kind(&lx) != ISD_TOK_NEWLINE || c == ';') {
					okp = push(&lx, ISD_TOK_NEWLINE, p, 1);
					ends = true;
				}
			}
			if (!okp)
				goto nomem;
			if (ends && one_statement)
				return ISD_OK;
			continue;
		}
		if (c == '\\' && st->pos + 1 < len && text[st->pos + 1] == '\n') {
			st->pos += 2; /* explicit line continuation */
			continue;
		}
		if (c == '\\' && st->pos + 1 == len) {
			/* The text ends in a continuation: the REPL reads the next
			 * line (its entries have no final newline), a script has
			 * ended too soon. */
			st->pos = len;
			trailing_backslash = true;
			if (!lex_error(&lx, len, 0, "unexpected end of input after '\\'"))
				goto nomem;
			continue;
		}
		if (is_digit(c) || (c == '.' && st->pos + 1 < len && is_digit((unsigned char)text[st->pos + 1]))) {
			okp = lex_number(&lx);
		} else if (is_alpha(c)) {
			okp = lex_word(&lx, p);
		} else if (c == '"') {
			okp = lex_string(&lx);
		} else {
			okp = lex_punct(&lx, c, p);
		}
		if (!okp)
			goto nomem;
	}
	out->incomplete = st->depth + st->deep > 0 || continues(last_kind(&lx)) || trailing_backslash;
	out->trailing_backslash = trailing_backslash;
	out->open_bracket = st->depth + st->deep > 0;
	out->open_off = st->depth ? st->open[st->depth - 1] : 0;
	if (!push(&lx, ISD_TOK_EOF, len, 0))
		goto nomem;
	return ISD_OK;
nomem:
	isd_tokens_fini(out);
	return isd_error_nomem(dg, ISD_LOC_NONE);
}

enum isd_status isd_lex_statement(struct isd_lexer *st, struct isd_tokens *out, struct isd_diag *dg)
{
	out->n = 0;
	out->incomplete = out->open_bracket = out->trailing_backslash = false;
	out->open_off = 0;
	return lex_run(st, out, dg, true);
}

enum isd_status isd_lex(const char *text, size_t len, uint32_t src, struct isd_tokens *out,
                        struct isd_diag *dg)
{
	struct isd_lexer st;
	isd_lexer_init(&st, text, len, src);
	memset(out, 0, sizeof *out);
	return lex_run(&st, out, dg, false);
}

void isd_tokens_fini(struct isd_tokens *t)
{
	free(t->v);
	t->v = NULL;
	t->n = t->cap = 0;
}
