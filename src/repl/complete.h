/* isd — what Tab offers at a given point of an entry, independent of the
 * line editor so that it can be tested on plain strings.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_REPL_COMPLETE_H
#define ISD_REPL_COMPLETE_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/status.h"

struct isd_session;

/* Bytes that end a word for completion.  The line editor must split words
 * the same way (readline: rl_completer_word_break_characters). */
#define ISD_COMPLETE_BREAKS " \t\n\"'`@$><=;|&{(,)}[]+-*/^%!~.#:?\\"

enum isd_cpl_kind {
	ISD_CPL_NONE,  /* nothing to offer: a comment, a bare number, a field after '.' */
	ISD_CPL_NAME,  /* builtins, variables, keywords */
	ISD_CPL_UNIT,  /* a unit: after a number, after '*' or '/' inside a unit, after 'in' */
	ISD_CPL_PARAM, /* keyword parameters of the enclosing call, offered as "name = " */
	ISD_CPL_FILE,  /* inside a string: file names, left to the line editor */
};

struct isd_completion {
	enum isd_cpl_kind kind;
	char **v;      /* candidates (each malloc'ed), sorted, distinct */
	size_t n, cap; /* count and capacity of v */
};

/* Whether byte `end` of `text` lies inside a string (after an unclosed '"'
 * that is not in a comment). */
bool isd_complete_in_string(const char *text, size_t end);

/* Start of the word that ends at byte `end` of `text`: just after the last
 * byte from ISD_COMPLETE_BREAKS, or just after the opening quote when `end`
 * lies inside a string (as readline does with rl_completer_quote_characters). */
size_t isd_complete_word_start(const char *text, size_t end);

/* Candidates for replacing the word text[start..end).  `text` is the whole
 * entry up to the cursor (earlier continuation lines included, joined by
 * '\n'), so that a call opened on an earlier line still offers its keyword
 * names.  Each candidate replaces the whole word: a unit typed against its
 * number ("19k") keeps the number ("19kN").  c->kind says which rule applied;
 * for ISD_CPL_FILE and ISD_CPL_NONE the list is empty.  Keyword parameters
 * take precedence inside a call; when none matches, names are offered.
 * Free with isd_completion_fini (also after a failure).
 * Returns ISD_OK or ISD_E_NOMEM. */
enum isd_status isd_complete(struct isd_session *s, const char *text, size_t start, size_t end,
                             struct isd_completion *c) ISD_MUST_CHECK;

void isd_completion_fini(struct isd_completion *c);

#endif
