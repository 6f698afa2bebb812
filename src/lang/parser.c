/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "parser.h"

#include "hints.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/suggest.h"
#include "isd/units.h"

/* Deeper nesting than this is refused rather than risking the C stack. */
enum { MAX_NEST = 200 };

struct parser {
	struct isd_arena *a;
	const char *text;
	size_t len;
	uint32_t src;
	struct isd_lexer lx;    /* statement by statement */
	struct isd_tokens toks; /* the current statement's */
	size_t pos;
	struct isd_diag *dg; /* error of the current statement */
	int nest;
	bool nomem;
	bool done;           /* the last statement has been read */
	bool closure;        /* the statement has a lambda or fn definition */
};

struct isd_parser {
	struct parser p;
};

static const struct isd_token *peek(const struct parser *p) { return &p->toks.v[p->pos]; }
static const struct isd_token *peek_at(const struct parser *p, size_t k)
{
	size_t i = p->pos + k;
	return i < p->toks.n ? &p->toks.v[i] : &p->toks.v[p->toks.n - 1];
}
static bool at(const struct parser *p, enum isd_tok k) { return peek(p)->kind == k; }
/* A name token spelled `w` (the contextual keywords step and points). */
static bool at_word(const struct parser *p, const char *w)
{
	const struct isd_token *t = peek(p);
	return t->kind == ISD_TOK_NAME && t->len == strlen(w) && memcmp(p->text + t->off, w, t->len) == 0;
}
static const struct isd_token *advance(struct parser *p)
{
	const struct isd_token *t = peek(p);
	if (t->kind != ISD_TOK_EOF)
		++p->pos;
	return t;
}
static struct isd_loc tloc(const struct parser *p, const struct isd_token *t)
{
	return (struct isd_loc){p->src, t->off, t->len};
}
static struct isd_loc span(struct isd_loc a, struct isd_loc b)
{
	uint32_t end = b.off + b.len > a.off + a.len ? b.off + b.len : a.off + a.len;
	return (struct isd_loc){a.src, a.off, end - a.off};
}
static bool failed(const struct parser *p) { return p->dg->code != ISD_OK || p->nomem; }

static struct isd_node *new_node(struct parser *p, enum isd_node_kind k, struct isd_loc loc)
{
	struct isd_node *n = ISD_ANEW(p->a, struct isd_node);
	if (!n) {
		p->nomem = true;
		return NULL;
	}
	n->kind = k;
	n->loc = loc;
	n->oploc = loc;
	if (k == ISD_NODE_LAMBDA || k == ISD_NODE_FNDEF)
		p->closure = true;
	return n;
}

static const char *tok_text(struct parser *p, const struct isd_token *t)
{
	const char *s = isd_arena_strndup(p->a, p->text + t->off, t->len);
	if (!s)
		p->nomem = true;
	return s;
}

/* "expected X, found Y" at the current token. */
static struct isd_node *expected(struct parser *p, const char *what)
{
	const struct isd_token *t = peek(p);
	if (t->kind == ISD_TOK_ERROR)
		return NULL; /* the lexer already said why */
	if (t->kind == ISD_TOK_NAME || t->kind == ISD_TOK_NUM)
		isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "expected %s, found %s '%.*s'", what,
		           isd_tok_name(t->kind), (int)(t->len > 40 ? 40 : t->len), p->text + t->off);
	else if (t->kind == ISD_TOK_ASSIGN)
		isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX,
		           "expected %s, found '=' ('=' assigns, only at the start of a statement; to "
		           "compare, write ==)", what);
	else
		isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "expected %s, found %s", what,
		           isd_tok_name(t->kind));
	return NULL;
}

static struct isd_node *parse_expr(struct parser *p);

/* Closing bracket `close` for the opener token `open`; notes the opener. */
static bool expect_close(struct parser *p, enum isd_tok close, const struct isd_token *open)
{
	if (at(p, close)) {
		advance(p);
		return true;
	}
	char what[32];
	snprintf(what, sizeof what, "%s", isd_tok_name(close));
	expected(p, what);
	isd_diag_notef(p->dg, tloc(p, open), "to match this %s", isd_tok_name(open->kind));
	return false;
}

/* Room for one more element in an arena array v of n elements (capacity
 * *cap), doubling it when full; the old copy stays in the arena until the
 * arena is reset.  NULL when out of memory. */
static void *reserve(struct parser *p, void *v, size_t n, size_t *cap, size_t size)
{
	if (n < *cap)
		return v;
	size_t nc = *cap ? *cap * 2 : 4;
	void *nv = isd_arena_alloc(p->a, nc, size);
	if (!nv) {
		p->nomem = true;
		return NULL;
	}
	if (n)
		memcpy(nv, v, n * size);
	*cap = nc;
	return nv;
}

static char *decode_string(struct parser *p, const struct isd_token *t);

/* args: (name '=' | name ':')? expr, separated by ',', a trailing ',' allowed. */
static bool parse_args(struct parser *p, enum isd_tok close, const struct isd_token *open,
                       bool keys, struct isd_arg **out, size_t *nout)
{
	size_t n = 0, cap = 0;
	struct isd_arg *v = NULL;
	while (!at(p, close)) {
		struct isd_arg arg = {0};
		const struct isd_token *t = peek(p);
		enum isd_tok sep = keys ? ISD_TOK_COLON : ISD_TOK_ASSIGN;
		if ((t->kind == ISD_TOK_NAME || (keys && t->kind == ISD_TOK_STR)) &&
		    peek_at(p, 1)->kind == sep) {
			if (t->kind == ISD_TOK_STR) {
				/* a key written as a string means the string, escapes decoded */
				if (!(arg.name = decode_string(p, t)))
					return false;
			} else {
				arg.name = tok_text(p, t);
			}
			arg.nameloc = tloc(p, t);
			advance(p);
			advance(p);
		} else if (keys) {
			if (t->kind == ISD_TOK_NAME && peek_at(p, 1)->kind == ISD_TOK_ASSIGN)
				isd_errorf(p->dg, tloc(p, peek_at(p, 1)), ISD_E_SYNTAX,
				           "a record's fields are written name: value ({%.*s: ...})",
				           (int)(t->len > 40 ? 40 : t->len), p->text + t->off);
			else
				expected(p, "a field name followed by ':'");
			return false;
		}
		arg.value = parse_expr(p);
		if (!arg.value)
			return false;
		if (!(v = reserve(p, v, n, &cap, sizeof *v)))
			return false;
		v[n++] = arg;
		if (at(p, ISD_TOK_COMMA)) {
			advance(p);
			continue;
		}
		if (!at(p, close))
			break;
	}
	if (!expect_close(p, close, open))
		return false;
	*out = v;
	*nout = n;
	return true;
}

/* params: '(' [name ['=' expr] {',' name ['=' expr]}] ')' */
static bool parse_params(struct parser *p, bool defaults, struct isd_param **out, size_t *nout)
{
	const struct isd_token *open = advance(p);
	size_t n = 0, cap = 0;
	struct isd_param *v = NULL;
	while (!at(p, ISD_TOK_RPAREN)) {
		if (!at(p, ISD_TOK_NAME)) {
			expected(p, "a parameter name");
			return false;
		}
		const struct isd_token *t = advance(p);
		struct isd_param prm = {tok_text(p, t), tloc(p, t), NULL};
		for (size_t i = 0; i < n; ++i)
			if (prm.name && strcmp(v[i].name, prm.name) == 0) {
				isd_errorf(p->dg, prm.loc, ISD_E_SYNTAX, "parameter '%s' appears twice",
				           prm.name);
				return false;
			}
		if (defaults && at(p, ISD_TOK_ASSIGN)) {
			advance(p);
			prm.def = parse_expr(p);
			if (!prm.def)
				return false;
		} else if (n && v[n - 1].def) {
			isd_errorf(p->dg, prm.loc, ISD_E_SYNTAX,
			           "parameter '%s' needs a default value: it follows one that has one",
			           prm.name ? prm.name : "");
			return false;
		}
		if (!(v = reserve(p, v, n, &cap, sizeof *v)))
			return false;
		v[n++] = prm;
		if (at(p, ISD_TOK_COMMA)) {
			advance(p);
			continue;
		}
		if (!at(p, ISD_TOK_RPAREN))
			break;
	}
	if (!expect_close(p, ISD_TOK_RPAREN, open))
		return false;
	*out = v;
	*nout = n;
	return true;
}

/* Is the '(' at the current position the start of `(a, b) -> body`? */
static bool lambda_ahead(const struct parser *p)
{
	size_t k = 1;
	if (peek_at(p, k)->kind != ISD_TOK_RPAREN) {
		for (;;) {
			if (peek_at(p, k)->kind != ISD_TOK_NAME)
				return false;
			++k;
			if (peek_at(p, k)->kind == ISD_TOK_COMMA) {
				++k;
				continue;
			}
			break;
		}
		if (peek_at(p, k)->kind != ISD_TOK_RPAREN)
			return false;
	}
	return peek_at(p, k + 1)->kind == ISD_TOK_ARROW;
}

static struct isd_node *parse_lambda_body(struct parser *p, struct isd_node *lam)
{
	advance(p); /* -> */
	lam->a = parse_expr(p);
	if (!lam->a)
		return NULL;
	lam->loc = span(lam->loc, lam->a->loc);
	return lam;
}

/* "unknown unit 'lb' (write lbm for the pound mass or lbf for the pound
 * force)" for the symbol at l, in the unit text that starts at unit_off.
 * After a number (after_number) an unknown symbol after '/' or '*' is most
 * often a variable written against the unit (1 cycle/T): the message says
 * how to divide by it.  (After `in` no variable can follow.)  Otherwise the
 * closest unit symbol, when one is close. */
static void unknown_unit(struct parser *p, struct isd_loc l, uint32_t unit_off, bool after_number)
{
	const char *sym = p->text + l.off;
	const char *hint = isd_unit_unknown_hint(sym, l.len);
	char var[160] = "";
	if (!hint && after_number && l.off > unit_off && (sym[-1] == '/' || sym[-1] == '*')) {
		snprintf(var, sizeof var, "if %.*s is a variable, write spaces around the operator: %.*s %c %.*s",
		         (int)l.len, sym, (int)(l.off - 1 - unit_off), p->text + unit_off, sym[-1],
		         (int)l.len, sym);
		hint = var;
	}
	struct isd_suggest sg;
	const char *best = hint ? NULL : isd_unit_suggest(sym, l.len, &sg);
	if (best)
		isd_errorf(p->dg, l, ISD_E_NAME, "unknown unit '%.*s' (did you mean '%s'?)", (int)l.len,
		           sym, best);
	else
		isd_errorf(p->dg, l, ISD_E_NAME, "unknown unit '%.*s'%s%s%s", (int)l.len, sym,
		           hint ? " (" : "", hint ? hint : "", hint ? ")" : "");
}

static struct isd_node *parse_number(struct parser *p)
{
	const struct isd_token *t = advance(p);
	/* strtod needs the token alone (the text goes on: "0x1" would read as
	 * hex); it reads any number of digits exactly, so the copy is whole */
	char *digits = isd_arena_strndup(p->a, p->text + t->off, t->len);
	struct isd_node *node = new_node(p, ISD_NODE_NUM, tloc(p, t));
	if (!digits || !node) {
		p->nomem = true;
		return NULL;
	}
	double x = strtod(digits, NULL);
	if (!isfinite(x)) {
		if (t->len > 40)
			isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "number '%.20s...' (%u characters) is too large",
			           digits, (unsigned)t->len);
		else
			isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "number '%s' is too large", digits);
		return NULL;
	}
	node->num = x;
	node->dim = ISD_DIM_NONE;
	if (at(p, ISD_TOK_UNIT)) {
		const struct isd_token *u = advance(p);
		struct isd_unit unit;
		size_t bad_off = 0, bad_len = 0;
		enum isd_status st = isd_unit_parse(p->text + u->off, u->len, &unit, &bad_off, &bad_len);
		if (st != ISD_OK) {
			struct isd_loc l = {p->src, u->off + (uint32_t)bad_off,
			                    (uint32_t)(bad_len ? bad_len : 1)};
			if (st == ISD_E_NAME)
				unknown_unit(p, l, u->off, true);
			else
				isd_errorf(p->dg, tloc(p, u), ISD_E_SYNTAX, "malformed unit '%.*s'",
				           (int)u->len, p->text + u->off);
			return NULL;
		}
		node->num = x * unit.factor;
		node->dim = unit.dim;
		node->loc = span(node->loc, tloc(p, u));
		if (!isfinite(node->num)) {
			isd_errorf(p->dg, node->loc, ISD_E_SYNTAX, "number is too large");
			return NULL;
		}
	}
	return node;
}

/* The text of string literal t with its escapes decoded (\" \\ \n \t), in
 * the arena; NULL after an error (reported) or when out of memory. */
static char *decode_string(struct parser *p, const struct isd_token *t)
{
	char *s = isd_arena_alloc(p->a, t->len, 1);
	if (!s) {
		p->nomem = true;
		return NULL;
	}
	size_t n = 0;
	for (uint32_t i = t->off + 1; i < t->off + t->len - 1; ++i) {
		char c = p->text[i];
		if (c == '\\') {
			char d = p->text[++i];
			switch (d) {
			case 'n': c = '\n'; break;
			case 't': c = '\t'; break;
			case '"': c = '"'; break;
			case '\\': c = '\\'; break;
			default:
				isd_errorf(p->dg, (struct isd_loc){p->src, i - 1, 2}, ISD_E_SYNTAX,
				           "unknown escape '\\%c' (use \\\" \\\\ \\n or \\t)", d);
				return NULL;
			}
		}
		s[n++] = c;
	}
	s[n] = '\0';
	return s;
}

static struct isd_node *parse_string(struct parser *p)
{
	const struct isd_token *t = advance(p);
	struct isd_node *node = new_node(p, ISD_NODE_STR, tloc(p, t));
	if (!node || !(node->str = decode_string(p, t)))
		return NULL;
	return node;
}

static struct isd_node *parse_primary(struct parser *p)
{
	const struct isd_token *t = peek(p);
	struct isd_node *n;
	switch (t->kind) {
	case ISD_TOK_NUM:
		return parse_number(p);
	case ISD_TOK_STR:
		return parse_string(p);
	case ISD_TOK_TRUE:
	case ISD_TOK_FALSE:
		advance(p);
		n = new_node(p, ISD_NODE_BOOL, tloc(p, t));
		if (n)
			n->boolean = t->kind == ISD_TOK_TRUE;
		return n;
	case ISD_TOK_NAME:
		advance(p);
		n = new_node(p, ISD_NODE_NAME, tloc(p, t));
		if (!n || !(n->str = tok_text(p, t)))
			return NULL;
		if (at(p, ISD_TOK_ARROW)) { /* x -> body */
			struct isd_node *lam = new_node(p, ISD_NODE_LAMBDA, tloc(p, t));
			struct isd_param *prm = ISD_ANEW(p->a, struct isd_param);
			if (!lam || !prm) {
				p->nomem = true;
				return NULL;
			}
			*prm = (struct isd_param){n->str, n->loc, NULL};
			lam->params = prm;
			lam->nparams = 1;
			return parse_lambda_body(p, lam);
		}
		return n;
	case ISD_TOK_LPAREN:
		if (lambda_ahead(p)) {
			struct isd_node *lam = new_node(p, ISD_NODE_LAMBDA, tloc(p, t));
			if (!lam || !parse_params(p, false, &lam->params, &lam->nparams))
				return NULL;
			return parse_lambda_body(p, lam);
		}
		advance(p);
		n = parse_expr(p);
		if (!n)
			return NULL;
		if (!expect_close(p, ISD_TOK_RPAREN, t))
			return NULL;
		n->loc = span(tloc(p, t), tloc(p, &p->toks.v[p->pos - 1]));
		return n;
	case ISD_TOK_LBRACK:
		advance(p);
		n = new_node(p, ISD_NODE_LIST, tloc(p, t));
		if (!n || !parse_args(p, ISD_TOK_RBRACK, t, false, &n->args, &n->nargs))
			return NULL;
		for (size_t i = 0; i < n->nargs; ++i)
			if (n->args[i].name) {
				isd_errorf(p->dg, n->args[i].nameloc, ISD_E_SYNTAX,
				           "a list holds values, not 'name = value' (use a record: {name: value})");
				return NULL;
			}
		n->loc = span(n->loc, tloc(p, &p->toks.v[p->pos - 1]));
		return n;
	case ISD_TOK_LBRACE:
		advance(p);
		n = new_node(p, ISD_NODE_RECORD, tloc(p, t));
		if (!n || !parse_args(p, ISD_TOK_RBRACE, t, true, &n->args, &n->nargs))
			return NULL;
		for (size_t i = 0; i < n->nargs; ++i)
			for (size_t j = 0; j < i; ++j)
				if (strcmp(n->args[i].name, n->args[j].name) == 0) {
					isd_errorf(p->dg, n->args[i].nameloc, ISD_E_SYNTAX,
					           "field '%s' appears twice", n->args[i].name);
					return NULL;
				}
		n->loc = span(n->loc, tloc(p, &p->toks.v[p->pos - 1]));
		return n;
	case ISD_TOK_UNIT:
		isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "a unit must follow a number");
		return NULL;
	case ISD_TOK_FOR:
		isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX,
		           "a for loop is a statement, not a value (in an expression, "
		           "map((x) -> ..., xs) gives the list of values)");
		return NULL;
	default:
		return expected(p, "an expression");
	}
}

/* `7 % 3`: the number 7 percent, then an operand where the statement
 * should end.  The error for it says how a remainder is written (true
 * when this is the case and the error is made). */
static bool percent_then_operand(struct parser *p)
{
	if (p->pos < 2)
		return false;
	const struct isd_token *u = &p->toks.v[p->pos - 1], *num = &p->toks.v[p->pos - 2];
	const struct isd_token *t = peek(p);
	if (u->kind != ISD_TOK_UNIT || u->len != 1 || p->text[u->off] != '%' || num->kind != ISD_TOK_NUM)
		return false;
	if (t->kind == ISD_TOK_NUM || t->kind == ISD_TOK_NAME) {
		int alen = (int)(num->len > 24 ? 24 : num->len), blen = (int)(t->len > 24 ? 24 : t->len);
		isd_errorf(p->dg, tloc(p, u), ISD_E_SYNTAX,
		           "'%%' after a number is the percent unit: for the remainder write mod(%.*s, %.*s)",
		           alen, p->text + num->off, blen, p->text + t->off);
	} else if (t->kind == ISD_TOK_LPAREN) {
		isd_errorf(p->dg, tloc(p, u), ISD_E_SYNTAX,
		           "'%%' after a number is the percent unit: for the remainder write mod(a, b)");
	} else {
		return false;
	}
	return true;
}

/* A name, call, index, field or parenthesised expression may take a unit. */
static bool unit_may_follow(const struct parser *p, const struct isd_node *e)
{
	return e->kind == ISD_NODE_NAME || e->kind == ISD_NODE_CALL || e->kind == ISD_NODE_INDEX ||
	       e->kind == ISD_NODE_SLICE ||
	       e->kind == ISD_NODE_FIELD || e->kind == ISD_NODE_LIST ||
	       (e->loc.len && p->text[e->loc.off + e->loc.len - 1] == ')');
}

/* The unit text starting at the current NAME token, applied to e as
 * e * (1 unit).  The unit's tokens are consumed. */
static struct isd_node *parse_juxtaposed_unit(struct parser *p, struct isd_node *e)
{
	const struct isd_token *t = peek(p);
	size_t ulen = isd_unit_scan(p->text + t->off, p->len - t->off);
	struct isd_unit unit;
	size_t bad_off = 0, bad_len = 0;
	if (ulen == 0)
		return expected(p, "end of statement");
	enum isd_status st = isd_unit_parse(p->text + t->off, ulen, &unit, &bad_off, &bad_len);
	if (st != ISD_OK) {
		/* not a unit after all: the usual complaint about a stray name */
		return expected(p, "an operator or end of statement");
	}
	uint32_t end = t->off + (uint32_t)ulen;
	while (peek(p)->kind != ISD_TOK_EOF && peek(p)->off < end)
		advance(p);
	struct isd_node *u = new_node(p, ISD_NODE_NUM, (struct isd_loc){p->src, t->off, (uint32_t)ulen});
	if (!u)
		return NULL;
	u->num = unit.factor;
	u->dim = unit.dim;
	struct isd_node *n = new_node(p, ISD_NODE_BINARY, span(e->loc, u->loc));
	if (!n)
		return NULL;
	n->op = ISD_OP_MUL;
	n->a = e;
	n->b = u;
	n->oploc = u->loc;
	return n;
}

static struct isd_node *parse_postfix(struct parser *p)
{
	struct isd_node *e = parse_primary(p);
	while (e) {
		const struct isd_token *t = peek(p);
		struct isd_node *n;
		if (t->kind == ISD_TOK_LPAREN) {
			if (e->kind == ISD_NODE_NUM && percent_then_operand(p))
				return NULL; /* `7 % (3)` */
			advance(p);
			n = new_node(p, ISD_NODE_CALL, e->loc);
			if (!n)
				return NULL;
			n->a = e;
			n->oploc = tloc(p, t);
			if (!parse_args(p, ISD_TOK_RPAREN, t, false, &n->args, &n->nargs))
				return NULL;
			if (n->nargs > 1 && n->args[0].name && e->kind == ISD_NODE_NAME &&
			    strcmp(e->str, "if") == 0 && strcmp(n->args[0].name, "condition") != 0 &&
			    strcmp(n->args[0].name, "then") != 0 && strcmp(n->args[0].name, "else") != 0) {
				/* if(x = 1, a, b): a comparison meant */
				isd_errorf(p->dg, n->args[0].nameloc, ISD_E_SYNTAX,
				           "if(): '%s = ...' passes an argument named %s; to compare, write "
				           "%s == ...", n->args[0].name, n->args[0].name, n->args[0].name);
				return NULL;
			}
			for (size_t i = 0; i + 1 < n->nargs; ++i)
				if (n->args[i].name && !n->args[i + 1].name) {
					isd_errorf(p->dg, n->args[i + 1].value->loc, ISD_E_SYNTAX,
					           "positional argument after keyword argument '%s'",
					           n->args[i].name);
					return NULL;
				}
		} else if (t->kind == ISD_TOK_LBRACK) {
			/* xs[i], or the slice xs[a:b] with either end left out */
			advance(p);
			n = new_node(p, ISD_NODE_INDEX, e->loc);
			if (!n)
				return NULL;
			n->a = e;
			n->oploc = tloc(p, t);
			if (!at(p, ISD_TOK_COLON) && !(n->b = parse_expr(p)))
				return NULL;
			if (at(p, ISD_TOK_COLON)) {
				advance(p);
				n->kind = ISD_NODE_SLICE;
				if (!at(p, ISD_TOK_RBRACK) && !(n->c = parse_expr(p)))
					return NULL;
				if (at(p, ISD_TOK_COLON)) {
					isd_errorf(p->dg, tloc(p, peek(p)), ISD_E_SYNTAX,
					           "a slice has no step: xs[a:b] (every other element: "
					           "map((i) -> xs[i], 0 .. len(xs) - 1 step 2))");
					return NULL;
				}
			}
			if (!expect_close(p, ISD_TOK_RBRACK, t))
				return NULL;
		} else if (t->kind == ISD_TOK_DOT) {
			advance(p);
			if (!at(p, ISD_TOK_NAME))
				return expected(p, "a field name after '.'");
			const struct isd_token *f = advance(p);
			n = new_node(p, ISD_NODE_FIELD, e->loc);
			if (!n || !(n->str = tok_text(p, f)))
				return NULL;
			n->a = e;
			n->oploc = tloc(p, f);
		} else if (t->kind == ISD_TOK_NAME && unit_may_follow(p, e)) {
			/* `2*pi rad/s`, `(a + b) kg`, `d mm`: a unit after an expression
			 * multiplies by it (juxtaposition means nothing else). */
			if (!(n = parse_juxtaposed_unit(p, e)))
				return NULL;
		} else {
			return e;
		}
		n->loc = span(e->loc, tloc(p, &p->toks.v[p->pos - 1]));
		e = n;
	}
	return e;
}

static struct isd_node *binary(struct parser *p, enum isd_op op, const struct isd_token *t,
                               struct isd_node *l, struct isd_node *r)
{
	if (!l || !r)
		return NULL;
	struct isd_node *n = new_node(p, ISD_NODE_BINARY, span(l->loc, r->loc));
	/* `19 kN / m`: a name after a spaced '*' or '/' behind a number with a
	 * unit may be meant as part of the unit; an unknown one says so */
	if ((op == ISD_OP_MUL || op == ISD_OP_DIV) && r->kind == ISD_NODE_NAME &&
	    l->kind == ISD_NODE_NUM && !isd_dim_eq(l->dim, ISD_DIM_NONE))
		r->boolean = true;
	if (n) {
		n->op = op;
		n->a = l;
		n->b = r;
		n->oploc = tloc(p, t);
	}
	return n;
}

static struct isd_node *parse_unary(struct parser *p);

/* '^' binds tighter than unary minus and is right-associative: -2^2 = -4, 2^3^2 = 512. */
static struct isd_node *parse_power(struct parser *p)
{
	struct isd_node *l = parse_postfix(p);
	if (l && at(p, ISD_TOK_CARET)) {
		const struct isd_token *t = advance(p);
		/* each '^' recurses for its right operand: a^b^c^... nests */
		if (++p->nest > MAX_NEST) {
			isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "expression nested too deeply");
			return NULL;
		}
		struct isd_node *r = parse_unary(p);
		--p->nest;
		return binary(p, ISD_OP_POW, t, l, r);
	}
	return l;
}

static struct isd_node *parse_unary(struct parser *p)
{
	if (at(p, ISD_TOK_MINUS) || at(p, ISD_TOK_PLUS)) {
		const struct isd_token *t = advance(p);
		if (++p->nest > MAX_NEST) {
			isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "expression nested too deeply");
			return NULL;
		}
		struct isd_node *a = parse_unary(p);
		--p->nest;
		if (!a)
			return NULL;
		struct isd_node *n = new_node(p, ISD_NODE_UNARY, span(tloc(p, t), a->loc));
		if (n) {
			n->op = t->kind == ISD_TOK_MINUS ? ISD_OP_NEG : ISD_OP_PLUS;
			n->a = a;
			n->oploc = tloc(p, t);
		}
		return n;
	}
	return parse_power(p);
}

static struct isd_node *parse_mul(struct parser *p)
{
	struct isd_node *l = parse_unary(p);
	while (l && (at(p, ISD_TOK_STAR) || at(p, ISD_TOK_SLASH))) {
		const struct isd_token *t = advance(p);
		l = binary(p, t->kind == ISD_TOK_STAR ? ISD_OP_MUL : ISD_OP_DIV, t, l, parse_unary(p));
	}
	return l;
}

static struct isd_node *parse_add(struct parser *p)
{
	struct isd_node *l = parse_mul(p);
	while (l && (at(p, ISD_TOK_PLUS) || at(p, ISD_TOK_MINUS))) {
		const struct isd_token *t = advance(p);
		l = binary(p, t->kind == ISD_TOK_PLUS ? ISD_OP_ADD : ISD_OP_SUB, t, l, parse_mul(p));
	}
	return l;
}

static struct isd_node *parse_range(struct parser *p)
{
	struct isd_node *l = parse_add(p);
	if (!l || !at(p, ISD_TOK_DOTDOT))
		return l;
	const struct isd_token *t = advance(p);
	struct isd_node *r = parse_add(p);
	if (!r)
		return NULL;
	struct isd_node *n = new_node(p, ISD_NODE_RANGE, span(l->loc, r->loc));
	if (!n)
		return NULL;
	n->a = l;
	n->b = r;
	n->oploc = tloc(p, t);
	if (at_word(p, "step") || at_word(p, "points")) {
		n->points = at_word(p, "points");
		advance(p);
		if (!(n->c = parse_add(p)))
			return NULL;
		n->loc = span(n->loc, n->c->loc);
	}
	return n;
}

static struct isd_node *parse_cmp(struct parser *p)
{
	struct isd_node *l = parse_range(p);
	for (;;) {
		enum isd_op op;
		switch (peek(p)->kind) {
		case ISD_TOK_EQ: op = ISD_OP_EQ; break;
		case ISD_TOK_NE: op = ISD_OP_NE; break;
		case ISD_TOK_LT: op = ISD_OP_LT; break;
		case ISD_TOK_LE: op = ISD_OP_LE; break;
		case ISD_TOK_GT: op = ISD_OP_GT; break;
		case ISD_TOK_GE: op = ISD_OP_GE; break;
		default: return l;
		}
		if (!l)
			return NULL;
		const struct isd_token *t = advance(p);
		l = binary(p, op, t, l, parse_range(p));
	}
}

static struct isd_node *parse_not(struct parser *p)
{
	if (at(p, ISD_TOK_NOT)) {
		const struct isd_token *t = advance(p);
		if (++p->nest > MAX_NEST) {
			isd_errorf(p->dg, tloc(p, t), ISD_E_SYNTAX, "expression nested too deeply");
			return NULL;
		}
		struct isd_node *a = parse_not(p);
		--p->nest;
		if (!a)
			return NULL;
		struct isd_node *n = new_node(p, ISD_NODE_UNARY, span(tloc(p, t), a->loc));
		if (n) {
			n->op = ISD_OP_NOT;
			n->a = a;
			n->oploc = tloc(p, t);
		}
		return n;
	}
	return parse_cmp(p);
}

static struct isd_node *parse_and(struct parser *p)
{
	struct isd_node *l = parse_not(p);
	while (l && at(p, ISD_TOK_AND)) {
		const struct isd_token *t = advance(p);
		l = binary(p, ISD_OP_AND, t, l, parse_not(p));
	}
	return l;
}

static struct isd_node *parse_or(struct parser *p)
{
	struct isd_node *l = parse_and(p);
	while (l && at(p, ISD_TOK_OR)) {
		const struct isd_token *t = advance(p);
		l = binary(p, ISD_OP_OR, t, l, parse_and(p));
	}
	return l;
}

/* expr: or_expr ['in' unit] */
static struct isd_node *parse_expr(struct parser *p)
{
	if (++p->nest > MAX_NEST) {
		isd_errorf(p->dg, tloc(p, peek(p)), ISD_E_SYNTAX, "expression nested too deeply");
		return NULL;
	}
	struct isd_node *e = parse_or(p);
	while (e && at(p, ISD_TOK_IN)) {
		advance(p);
		if (!at(p, ISD_TOK_UNIT)) {
			e = expected(p, "a unit after 'in'");
			break;
		}
		const struct isd_token *u = advance(p);
		struct isd_node *n = new_node(p, ISD_NODE_IN, span(e->loc, tloc(p, u)));
		if (!n) {
			e = NULL;
			break;
		}
		size_t bad_off = 0, bad_len = 0;
		enum isd_status st = isd_unit_parse(p->text + u->off, u->len, &n->unit, &bad_off, &bad_len);
		if (st != ISD_OK) {
			struct isd_loc l = {p->src, u->off + (uint32_t)bad_off, (uint32_t)(bad_len ? bad_len : 1)};
			if (st == ISD_E_NAME)
				unknown_unit(p, l, u->off, false);
			else
				isd_errorf(p->dg, tloc(p, u), ISD_E_SYNTAX, "malformed unit '%.*s'", (int)u->len,
				           p->text + u->off);
			e = NULL;
			break;
		}
		n->a = e;
		n->oploc = tloc(p, u);
		n->str = tok_text(p, u);
		e = n;
	}
	--p->nest;
	return e;
}

/* `?name` at the start of a statement is help("name"), and `?` alone
 * help(): the short form at the prompt. */
static struct isd_node *parse_help_query(struct parser *p)
{
	const struct isd_token *q = advance(p);
	struct isd_node *callee = new_node(p, ISD_NODE_NAME, tloc(p, q));
	struct isd_node *call = new_node(p, ISD_NODE_CALL, tloc(p, q));
	if (!callee || !call || !(callee->str = isd_arena_strndup(p->a, "help", 4))) {
		p->nomem = true;
		return NULL;
	}
	call->a = callee;
	if (at(p, ISD_TOK_NEWLINE) || at(p, ISD_TOK_EOF))
		return call;
	if (!at(p, ISD_TOK_NAME))
		return expected(p, "a builtin's or a topic's name after '?' (as in ?sqrt)");
	const struct isd_token *name = advance(p);
	struct isd_node *arg = new_node(p, ISD_NODE_STR, tloc(p, name));
	struct isd_arg *args = ISD_ANEW(p->a, struct isd_arg);
	if (!arg || !args || !(arg->str = tok_text(p, name))) {
		p->nomem = true;
		return NULL;
	}
	args->value = arg;
	call->args = args;
	call->nargs = 1;
	call->loc = span(call->loc, arg->loc);
	return call;
}

/* An operator token glued to a following '=' (`+=`): the operator of a
 * compound assignment, else ISD_OP_NOT (none). */
static enum isd_op compound_op(const struct parser *p, size_t k)
{
	const struct isd_token *t = peek_at(p, k), *u = peek_at(p, k + 1);
	if (u->kind != ISD_TOK_ASSIGN || u->off != t->off + t->len)
		return ISD_OP_NOT;
	switch (t->kind) {
	case ISD_TOK_PLUS: return ISD_OP_ADD;
	case ISD_TOK_MINUS: return ISD_OP_SUB;
	case ISD_TOK_STAR: return ISD_OP_MUL;
	case ISD_TOK_SLASH: return ISD_OP_DIV;
	case ISD_TOK_CARET: return ISD_OP_POW;
	default: return ISD_OP_NOT;
	}
}

/* Whether the statement at a name may be an assignment: `x = `, `x += `,
 * `x++`, or x followed by an index, field or call (then the target is
 * parsed to see). */
static bool assignment_ahead(const struct parser *p)
{
	enum isd_tok k = peek_at(p, 1)->kind;
	return k == ISD_TOK_ASSIGN || k == ISD_TOK_LBRACK || k == ISD_TOK_DOT || k == ISD_TOK_LPAREN ||
	       compound_op(p, 1) != ISD_OP_NOT ||
	       ((k == ISD_TOK_PLUS || k == ISD_TOK_MINUS) && peek_at(p, 2)->kind == k &&
	        peek_at(p, 2)->off == peek_at(p, 1)->off + 1);
}

/* A target that is the variable itself or an element or field of it,
 * however deep: x, x[i], r.f, r.f[1].g. */
static bool is_target(const struct isd_node *e)
{
	while (e->kind == ISD_NODE_INDEX || e->kind == ISD_NODE_FIELD)
		e = e->a;
	return e->kind == ISD_NODE_NAME;
}

/* `target = expr` and `target op= expr` (x += 1 is x = x + 1); else, when
 * what follows the name is no assignment, the expression statement, parsed
 * afresh.  `f(a) = ...` and `x++` are errors that say what to write. */
static struct isd_node *parse_assignment(struct parser *p)
{
	size_t start = p->pos;
	const struct isd_token *t = peek(p);
	struct isd_node *target = parse_postfix(p);
	if (!target)
		return NULL;
	enum isd_op op = compound_op(p, 0);
	const struct isd_token *opt = peek(p);
	if (!at(p, ISD_TOK_ASSIGN) && op == ISD_OP_NOT) {
		enum isd_tok after = peek_at(p, 2)->kind;
		if ((at(p, ISD_TOK_PLUS) || at(p, ISD_TOK_MINUS)) && peek_at(p, 1)->kind == opt->kind &&
		    peek_at(p, 1)->off == opt->off + 1 && is_target(target) &&
		    (after == ISD_TOK_NEWLINE || after == ISD_TOK_EOF || after == ISD_TOK_RBRACE)) {
			const char *o = at(p, ISD_TOK_PLUS) ? "+" : "-";
			isd_errorf(p->dg, (struct isd_loc){p->src, opt->off, 2}, ISD_E_SYNTAX,
			           "isd has no '%s%s': write %.*s %s= 1", o, o,
			           (int)(opt->off - t->off > 40 ? 40 : opt->off - t->off), p->text + t->off, o);
			return NULL;
		}
		p->pos = start; /* not an assignment: an expression */
		return parse_expr(p);
	}
	if (target->kind == ISD_NODE_CALL) {
		isd_errorf(p->dg, tloc(p, opt), ISD_E_SYNTAX,
		           "a call cannot be assigned to; to define a function write fn %.*s = ...",
		           (int)(target->loc.len > 60 ? 60 : target->loc.len), p->text + target->loc.off);
		return NULL;
	}
	if (!is_target(target)) {
		isd_errorf(p->dg, tloc(p, opt), ISD_E_SYNTAX,
		           "only a variable, or an element or field of one, can be assigned to");
		return NULL;
	}
	advance(p);
	if (op != ISD_OP_NOT)
		advance(p);
	struct isd_node *n = new_node(p, ISD_NODE_ASSIGN, tloc(p, t));
	if (!n || !(n->str = tok_text(p, t)))
		return NULL;
	n->oploc = tloc(p, t);
	n->b = target->kind == ISD_NODE_NAME ? NULL : target;
	if (!(n->a = parse_expr(p)))
		return NULL;
	if (op != ISD_OP_NOT) {
		/* x op= e is x = x op e: the target, read, is the left operand */
		struct isd_node *bin = binary(p, op, opt, target, n->a);
		if (!bin)
			return NULL;
		n->a = bin;
	}
	n->loc = span(n->loc, n->a->loc);
	return n;
}

static struct isd_node *parse_statement(struct parser *p);

/* for name in list { statements }: the body's statements are separated by
 * newlines or ';' (the lexer marks the body's braces). */
static struct isd_node *parse_for(struct parser *p)
{
	const struct isd_token *t = advance(p);
	if (!at(p, ISD_TOK_NAME))
		return expected(p, "the loop variable's name after 'for'");
	const struct isd_token *name = advance(p);
	struct isd_node *n = new_node(p, ISD_NODE_FOR, tloc(p, t));
	if (!n || !(n->str = tok_text(p, name)))
		return NULL;
	n->oploc = tloc(p, name);
	if (!at(p, ISD_TOK_IN))
		return expected(p, "'in' and a list (for x in xs { ... })");
	advance(p);
	if (!(n->a = parse_expr(p)))
		return NULL;
	if (!at(p, ISD_TOK_LBRACE))
		return expected(p, "'{' and the loop's body, on the line of 'for'");
	const struct isd_token *open = advance(p);
	if (++p->nest > MAX_NEST) {
		isd_errorf(p->dg, tloc(p, open), ISD_E_SYNTAX, "loops nested too deeply");
		return NULL;
	}
	size_t cap = 0;
	for (;;) {
		while (at(p, ISD_TOK_NEWLINE))
			advance(p);
		if (at(p, ISD_TOK_RBRACE) || at(p, ISD_TOK_EOF))
			break;
		struct isd_node *stmt = parse_statement(p);
		if (!stmt || failed(p))
			return NULL;
		if (!(n->args = reserve(p, n->args, n->nargs, &cap, sizeof *n->args)))
			return NULL;
		n->args[n->nargs++] = (struct isd_arg){NULL, stmt->loc, stmt, 0};
		if (!at(p, ISD_TOK_NEWLINE) && !at(p, ISD_TOK_RBRACE))
			return expected(p, "end of statement");
	}
	--p->nest;
	if (!expect_close(p, ISD_TOK_RBRACE, open))
		return NULL;
	n->loc = span(n->loc, tloc(p, &p->toks.v[p->pos - 1]));
	return n;
}

static struct isd_node *parse_statement(struct parser *p)
{
	const struct isd_token *t = peek(p);
	if (t->kind == ISD_TOK_QUESTION)
		return parse_help_query(p);
	if (t->kind == ISD_TOK_FOR)
		return parse_for(p);
	if (t->kind == ISD_TOK_FN) {
		advance(p);
		if (!at(p, ISD_TOK_NAME))
			return expected(p, "a function name after 'fn'");
		const struct isd_token *name = advance(p);
		struct isd_node *n = new_node(p, ISD_NODE_FNDEF, tloc(p, t));
		if (!n || !(n->str = tok_text(p, name)))
			return NULL;
		n->oploc = tloc(p, name);
		if (!at(p, ISD_TOK_LPAREN))
			return expected(p, "'(' and the parameters");
		if (!parse_params(p, true, &n->params, &n->nparams))
			return NULL;
		if (!at(p, ISD_TOK_ASSIGN))
			return expected(p, "'=' and the function body");
		advance(p);
		if (!(n->a = parse_expr(p)))
			return NULL;
		n->loc = span(n->loc, n->a->loc);
		return n;
	}
	if (t->kind == ISD_TOK_NAME && assignment_ahead(p))
		return parse_assignment(p);
	return parse_expr(p);
}

static void parser_init(struct parser *p, struct isd_arena *a, const char *text, size_t len,
                        uint32_t src)
{
	memset(p, 0, sizeof *p);
	p->a = a;
	p->text = text;
	p->len = len;
	p->src = src;
	isd_lexer_init(&p->lx, text, len, src);
}

struct isd_parser *isd_parser_new(struct isd_arena *a, const char *text, size_t len, uint32_t src)
{
	struct isd_parser *ps = malloc(sizeof *ps);
	if (ps)
		parser_init(&ps->p, a, text, len, src);
	return ps;
}

void isd_parser_free(struct isd_parser *ps)
{
	if (!ps)
		return;
	isd_tokens_fini(&ps->p.toks);
	free(ps);
}

bool isd_parser_made_closure(const struct isd_parser *ps) { return ps->p.closure; }

uint32_t isd_parser_statement_end(const struct isd_parser *ps) { return peek(&ps->p)->off; }

/* An error where the text ends, when the text ends inside a bracket or
 * after an operator: the REPL reads another line, a script reports where
 * the unclosed part began.  True when it is such an error. */
static bool explain_end(struct parser *p, struct isd_diag *err)
{
	if (!p->toks.incomplete || err->loc.off < p->len)
		return false;
	if (p->toks.open_bracket) {
		isd_diag_clear(err);
		struct isd_loc ol = {p->src, p->toks.open_off, 1};
		isd_errorf(err, ol, ISD_E_SYNTAX, "'%c' is never closed", p->text[p->toks.open_off]);
	} else if (err->msg[0] && !p->toks.trailing_backslash) {
		isd_diag_clear(err);
		struct isd_loc el = {p->src, (uint32_t)p->len, 0};
		isd_errorf(err, el, ISD_E_SYNTAX, "unexpected end of input after an operator");
	}
	return true;
}

/* `def f(x): ...`, `while x < 3`, `if x > 1`: a statement that begins with
 * another language's keyword and fails to parse right after it gets the
 * error that says what isd writes instead. */
static void foreign_keyword(struct parser *p, struct isd_diag *err)
{
	if (p->toks.n < 3 || err->code != ISD_E_SYNTAX)
		return;
	const struct isd_token *w = &p->toks.v[0], *next = &p->toks.v[1];
	if (w->kind != ISD_TOK_NAME || err->loc.off != next->off)
		return;
	const char *hint = isd_foreign_keyword_hint(p->text + w->off, w->len, true);
	if (!hint)
		return;
	isd_diag_clear(err);
	isd_errorf(err, tloc(p, w), ISD_E_SYNTAX, "'%.*s' is not isd: %s", (int)w->len,
	           p->text + w->off, hint);
}

/* The next statement: see isd_parser_next. */
static enum isd_status next_statement(struct parser *p, struct isd_node **stmt,
                                      struct isd_diag *err, bool *at_end)
{
	*stmt = NULL;
	*at_end = false;
	isd_diag_clear(err);
	for (;;) {
		if (p->done)
			return ISD_OK;
		struct isd_diag lexdg;
		isd_diag_clear(&lexdg);
		if (isd_lex_statement(&p->lx, &p->toks, &lexdg) != ISD_OK) {
			*err = lexdg;
			return ISD_E_NOMEM;
		}
		p->pos = 0;
		p->done = p->toks.v[p->toks.n - 1].kind == ISD_TOK_EOF;
		if (at(p, ISD_TOK_NEWLINE) || at(p, ISD_TOK_EOF))
			continue; /* an empty statement */
		p->dg = err;
		p->nest = 0;
		p->closure = false;
		struct isd_node *s = parse_statement(p);
		if (s && !failed(p) && !at(p, ISD_TOK_NEWLINE) && !at(p, ISD_TOK_EOF)) {
			if (!percent_then_operand(p))
				expected(p, "end of statement");
			s = NULL;
		}
		if (p->nomem) {
			isd_diag_clear(err);
			return isd_error_nomem(err, ISD_LOC_NONE);
		}
		/* A lexical error in the statement wins: it explains the confusion
		 * (the parser stops at its token without a message of its own). */
		if (lexdg.code != ISD_OK) {
			*err = lexdg;
			s = NULL;
		}
		if (!s || failed(p)) {
			*at_end = p->done && explain_end(p, err);
			if (!*at_end)
				foreign_keyword(p, err);
			return ISD_E_SYNTAX;
		}
		*stmt = s;
		return ISD_OK;
	}
}

enum isd_status isd_parser_next(struct isd_parser *ps, struct isd_node **stmt, struct isd_diag *err,
                                bool *at_end)
{
	return next_statement(&ps->p, stmt, err, at_end);
}

/* Every statement of the text into prog, the trees kept in `a` when
 * `keep`, else dropped as soon as each is checked. */
static enum isd_status parse_all(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                                 struct isd_program *prog, bool keep)
{
	memset(prog, 0, sizeof *prog);
	struct parser p;
	parser_init(&p, a, text, len, src);
	size_t cap = 0;
	bool last_at_end = false;
	for (;;) {
		struct isd_arena_mark m = isd_arena_mark(a);
		struct isd_node *s;
		struct isd_diag dg;
		bool at_end;
		enum isd_status st = next_statement(&p, &s, &dg, &at_end);
		if (st == ISD_E_NOMEM) {
			isd_tokens_fini(&p.toks);
			prog->nerrors = 1;
			prog->errors[0] = dg;
			return ISD_E_NOMEM;
		}
		if (!keep)
			isd_arena_reset_to(a, m);
		if (st != ISD_OK) {
			if (prog->nerrors < ISD_PARSE_MAX_ERRORS)
				prog->errors[prog->nerrors++] = dg;
			last_at_end = at_end;
			continue;
		}
		if (!s)
			break;
		if (keep) {
			if (!(prog->stmts = reserve(&p, prog->stmts, prog->n, &cap, sizeof *prog->stmts))) {
				isd_tokens_fini(&p.toks);
				prog->nerrors = 1;
				isd_diag_clear(&prog->errors[0]);
				return isd_error_nomem(&prog->errors[0], ISD_LOC_NONE);
			}
			prog->stmts[prog->n++] = s;
		}
	}
	isd_tokens_fini(&p.toks);
	if (prog->nerrors) {
		prog->incomplete = prog->nerrors == 1 && last_at_end;
		return prog->incomplete ? ISD_E_INCOMPLETE : ISD_E_SYNTAX;
	}
	return ISD_OK;
}

enum isd_status isd_parse(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                          struct isd_program *prog)
{
	return parse_all(a, text, len, src, prog, true);
}

enum isd_status isd_parse_check(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                                struct isd_program *prog)
{
	return parse_all(a, text, len, src, prog, false);
}

/* Whether text[from..to) holds only spaces and tabs. */
static bool only_blanks(const char *text, size_t from, size_t to)
{
	for (size_t i = from; i < to; ++i)
		if (text[i] != ' ' && text[i] != '\t')
			return false;
	return true;
}

enum isd_status isd_parse_number_text(const char *text, size_t len, double *x, struct isd_dim *dim,
                                      char *why, size_t nwhy)
{
	if (nwhy)
		why[0] = '\0';
	struct isd_arena a;
	isd_arena_init(&a);
	struct parser p;
	parser_init(&p, &a, text, len, ISD_SRC_NONE);
	struct isd_diag dg, lexdg;
	isd_diag_clear(&dg);
	isd_diag_clear(&lexdg);
	p.dg = &dg;
	enum isd_status st = isd_lex_statement(&p.lx, &p.toks, &lexdg);
	if (st == ISD_OK) {
		/* the one statement must be [sign] NUM [UNIT] and nothing else: a
		 * line break or ';' would end it before EOF, a lexical error leaves
		 * an ERROR token, a comment leaves text after the last token */
		st = ISD_E_SYNTAX;
		const struct isd_token *v = p.toks.v;
		size_t i = 0;
		bool negative = false;
		if (v[i].kind == ISD_TOK_MINUS || v[i].kind == ISD_TOK_PLUS)
			negative = v[i++].kind == ISD_TOK_MINUS;
		if (lexdg.code == ISD_OK && v[i].kind == ISD_TOK_NUM && only_blanks(text, 0, v[0].off)) {
			p.pos = i;
			struct isd_node *num = parse_number(&p);
			const struct isd_token *last = &v[p.pos - 1];
			if (p.nomem) {
				st = ISD_E_NOMEM;
			} else if (!num) {
				st = dg.code != ISD_OK ? dg.code : ISD_E_SYNTAX;
				if (nwhy)
					snprintf(why, nwhy, "%s", dg.msg);
			} else if (at(&p, ISD_TOK_EOF) && only_blanks(text, last->off + last->len, len)) {
				*x = negative ? -num->num : num->num;
				*dim = num->dim;
				st = ISD_OK;
			}
		}
	}
	isd_tokens_fini(&p.toks);
	isd_arena_fini(&a);
	return st;
}
