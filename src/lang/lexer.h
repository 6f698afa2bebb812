/* isd — lexer: source text to tokens.  Tokens point into the source.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_LEXER_H
#define ISD_LANG_LEXER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "isd/diag.h"

enum isd_tok {
	ISD_TOK_EOF,
	ISD_TOK_NEWLINE, /* statement end: newline or ';' */
	ISD_TOK_NUM,     /* number; an attached unit follows as ISD_TOK_UNIT */
	ISD_TOK_UNIT,    /* unit text right after a number or after 'in' */
	ISD_TOK_STR,
	ISD_TOK_NAME,
	/* keywords */
	ISD_TOK_FN,
	ISD_TOK_FOR,
	ISD_TOK_IN,
	ISD_TOK_AND,
	ISD_TOK_OR,
	ISD_TOK_NOT,
	ISD_TOK_TRUE,
	ISD_TOK_FALSE,
	/* punctuation */
	ISD_TOK_LPAREN,
	ISD_TOK_RPAREN,
	ISD_TOK_LBRACK,
	ISD_TOK_RBRACK,
	ISD_TOK_LBRACE,
	ISD_TOK_RBRACE,
	ISD_TOK_COMMA,
	ISD_TOK_COLON,
	ISD_TOK_DOT,
	ISD_TOK_DOTDOT,
	ISD_TOK_ASSIGN,
	ISD_TOK_ARROW,
	ISD_TOK_PLUS,
	ISD_TOK_MINUS,
	ISD_TOK_STAR,
	ISD_TOK_SLASH,
	ISD_TOK_CARET,
	ISD_TOK_EQ,
	ISD_TOK_NE,
	ISD_TOK_LT,
	ISD_TOK_LE,
	ISD_TOK_GT,
	ISD_TOK_GE,
	ISD_TOK_QUESTION, /* '?': `?name` at the start of a statement is help("name") */
	ISD_TOK_ERROR, /* lexical error; message in the token list's diag */
};

struct isd_token {
	enum isd_tok kind;
	uint32_t off, len; /* byte range in the source */
};

struct isd_tokens {
	struct isd_token *v;
	size_t n, cap;
	bool incomplete;     /* text ends inside a bracket or after an operator or ',' */
	uint32_t open_off;   /* innermost unclosed bracket (when incomplete by bracket) */
	bool open_bracket;   /* incomplete because of an unclosed bracket */
	bool trailing_backslash; /* incomplete because the text ends in '\\' */
};

/* Brackets whose opening offsets are kept (deeper ones are only counted). */
enum { ISD_LEX_MAX_DEPTH = 256 };

/* Lexing one statement at a time, so that a script's tokens need not all
 * exist at once: the state carried from one statement to the next. */
struct isd_lexer {
	const char *text;
	size_t len, pos;
	uint32_t src;
	enum isd_tok last;                    /* the last token made */
	uint32_t open[ISD_LEX_MAX_DEPTH];     /* offsets of unclosed brackets */
	bool block[ISD_LEX_MAX_DEPTH];        /* that bracket is a loop body's '{' */
	size_t depth;
	size_t deep;                          /* brackets beyond ISD_LEX_MAX_DEPTH */
	/* In the header of a for loop (`for x in xs {`) begun at bracket depth
	 * for_depth: there `in` takes no unit, and the '{' that follows an
	 * operand opens the body, in which newlines separate statements. */
	bool for_header;
	size_t for_depth;
};

void isd_lexer_init(struct isd_lexer *lx, const char *text, size_t len, uint32_t src);
/* Replace out's tokens by the next statement's: up to and including the
 * ISD_TOK_NEWLINE that ends it, or to the end of the text, where
 * ISD_TOK_EOF ends them and out's incomplete fields are set.  Errors and
 * the result as for isd_lex; out keeps its array between calls (free it
 * with isd_tokens_fini). */
enum isd_status isd_lex_statement(struct isd_lexer *lx, struct isd_tokens *out,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

/* Tokenise text[0..len).  The token array always ends with ISD_TOK_EOF.
 * Lexical errors (unknown character, unterminated string, bad number) are
 * recorded in dg (first one only) and produce an ISD_TOK_ERROR token.
 * Returns ISD_E_NOMEM on allocation failure, else ISD_OK; free with
 * isd_tokens_fini. */
enum isd_status isd_lex(const char *text, size_t len, uint32_t src, struct isd_tokens *out,
                        struct isd_diag *dg) ISD_MUST_CHECK;
void isd_tokens_fini(struct isd_tokens *t);

const char *isd_tok_name(enum isd_tok k);

/* The keywords, one per line (`isd --list-keywords`, for the editor syntax
 * files): the reserved words, then the words that are keywords only after a
 * range, each followed by a tab and "after a range". */
void isd_lex_write_keywords(FILE *out);

#endif
