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

#endif
