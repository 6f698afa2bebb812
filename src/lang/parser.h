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

/* Parse text as statements into arena `a`.  Returns ISD_OK, ISD_E_INCOMPLETE
 * (prog->incomplete: more input could complete it), ISD_E_SYNTAX (errors in
 * prog->errors, one per statement, after resynchronising at each statement
 * end) or ISD_E_NOMEM. */
enum isd_status isd_parse(struct isd_arena *a, const char *text, size_t len, uint32_t src,
                          struct isd_program *prog) ISD_MUST_CHECK;

#endif
