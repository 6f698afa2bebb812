/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "hints.h"

#include <string.h>

static const struct {
	const char *word;
	bool start_only; /* a hint only where the statement did not parse */
	const char *hint;
} hints[] = {
	{"def", false, "functions are defined with fn: fn f(x) = expression"},
	{"function", false, "functions are defined with fn: fn f(x) = expression"},
	{"lambda", false, "a lambda is written (x) -> expression"},
	{"return", false, "a function's value is its expression: fn f(x) = expression"},
	{"while", false, "there is no while loop; for x in list { ... } runs over a list, "
	                 "for i in 0 .. 9 { ... } over a range"},
	{"end", false, "a for loop's body is closed by '}'; there is no 'end'"},
	{"endfor", false, "a for loop's body is closed by '}'; there is no 'end'"},
	{"endwhile", false, "a for loop's body is closed by '}'; there is no 'end'"},
	{"endif", false, "if is a function, if(condition, then, else); there is no 'end'"},
	{"endfunction", false, "functions are defined with fn: fn f(x) = expression; there is no 'end'"},
	{"else", false, "if is a function: if(condition, then, else)"},
	{"elif", false, "if is a function: if(condition, then, if(condition2, then2, else))"},
	{"elseif", false, "if is a function: if(condition, then, if(condition2, then2, else))"},
	{"if", true, "if is a function: if(condition, then, else)"},
	{"let", false, "assign with name = expression"},
	{"var", false, "assign with name = expression"},
	{"const", false, "assign with name = expression"},
};

const char *isd_foreign_keyword_hint(const char *w, size_t len, bool statement_start)
{
	for (size_t i = 0; i < sizeof hints / sizeof hints[0]; ++i)
		if (strlen(hints[i].word) == len && memcmp(hints[i].word, w, len) == 0 &&
		    (statement_start || !hints[i].start_only))
			return hints[i].hint;
	return NULL;
}
