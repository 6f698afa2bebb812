/* isd — parser: tokens to statements (recursive descent).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_PARSER_H
#define ISD_LANG_PARSER_H

#include "ast.h"
#include "isd/arena.h"
#include "lexer.h"

enum { ISD_PARSE_MAX_ERRORS = 20 };

struct isd_program {
	struct isd_node **stmts;
	size_t n;
	struct isd_diag errors[ISD_PARSE_MAX_ERRORS]; /* one per bad statement */
	size_t nerrors;
	bool incomplete; /* the only error is that the input ended too soon */
};

/* Statement-at-a-time parsing: tokens exist for one statement at a time,
 * and the caller may drop each tree once it is done with it.  The text
 * must outlive the parser. */
struct isd_parser;

/* NULL when out of memory. */
struct isd_parser *isd_parser_new(struct isd_arena *a, const char *text, size_t len, uint32_t src);
void isd_parser_free(struct isd_parser *p); /* NULL-safe */
/* The next statement of the text, its tree in the arena, into *stmt (NULL
 * after the last).  ISD_E_SYNTAX: its error is in *err, the parser has
 * moved on to the next statement, and *at_end says the error is that the
 * text ended too soon (inside a bracket, after an operator).  ISD_E_NOMEM:
 * stop. */
enum isd_status isd_parser_next(struct isd_parser *p, struct isd_node **stmt, struct isd_diag *err,
                                bool *at_end) ISD_MUST_CHECK;
/* Whether the last statement has a lambda or a fn definition: values may
 * then point into its tree (function bodies and parameters). */
bool isd_parser_made_closure(const struct isd_parser *p);
/* Where the last statement ends: the offset of the newline, ';' or end of
 * the text after it (its text is from its tree's loc.off to here, with any
 * comment and blanks before the end). */
uint32_t isd_parser_statement_end(const struct isd_parser *p);

/* Parse text as statements into arena `a`.  Returns ISD_OK, ISD_E_INCOMPLETE
 * (prog->incomplete: more input could complete it), ISD_E_SYNTAX (errors in
 * prog->errors, one per statement, after resynchronising at each statement
 * end) or ISD_E_NOMEM. */
enum isd_status isd_parse(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                          struct isd_program *prog) ISD_MUST_CHECK;
/* The same checks and errors, keeping no tree: the arena is as it was, and
 * prog->stmts stays empty. */
enum isd_status isd_parse_check(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                                struct isd_program *prog) ISD_MUST_CHECK;

/* The number text[0..len) spells as isd writes one: a number literal
 * (`3`, `0.897`, `2.5e-3`), an optional sign before it and an optional unit
 * after it (`60 kN/m`, `45 %`), blanks (spaces, tabs) around; read by the
 * lexer and parser themselves, so it means what the same text means in a
 * script.  ISD_OK with *x in SI and *dim.  Anything else (empty, text
 * after the number, an expression, a name, a line break) is ISD_E_SYNTAX
 * with why = ""; an unknown unit (ISD_E_NAME), a malformed unit or a number
 * beyond a double (ISD_E_SYNTAX) put the parser's reason in why[0..nwhy).
 * ISD_E_NOMEM when out of memory. */
enum isd_status isd_parse_number_text(const char *text, size_t len, double *x, struct isd_dim *dim,
                                      char *why, size_t nwhy) ISD_MUST_CHECK;

#endif
