/* isd — what to write instead of forms other languages have and isd
 * leaves out on purpose (def, while, end, return, ...): the hint an error
 * at such a word adds.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_HINTS_H
#define ISD_LANG_HINTS_H

#include <stdbool.h>
#include <stddef.h>

/* The hint for the word w[0..len) used as another language's keyword, or
 * NULL.  `statement_start`: the word begins a statement that did not parse
 * (`if x > 1`), where `if` too gets one. */
const char *isd_foreign_keyword_hint(const char *w, size_t len, bool statement_start);

#endif
