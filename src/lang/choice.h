/* isd — string parameters that take one of a fixed set of values.  Each
 * set is one table (options.c): the argument checker accepts exactly its
 * values, a wrong value's error lists them, and help() and isd(7) print
 * them with what each means, so the documentation cannot differ from what
 * is accepted.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_CHOICE_H
#define ISD_LANG_CHOICE_H

#include <stddef.h>
#include <stdio.h>

#include "builtins.h"

/* One accepted value and what it selects. */
struct isd_choice {
	const char *value;
	const char *means;
};

/* The accepted values of parameter `param` of builtin `builtin`,
 * terminated by an entry with value == NULL. */
struct isd_option {
	const char *builtin;
	const char *param;
	const struct isd_choice *choices;
};

/* Every such parameter, terminated by an entry with builtin == NULL. */
extern const struct isd_option isd_options[];

/* The option of builtin's parameter, NULL if it takes no fixed set. */
const struct isd_option *isd_option_find(const char *builtin, const char *param);

/* Argument i (present) as the index of its value in its option's table.
 * Not a string, or not one of the values: an error at the argument that
 * lists the accepted values (and the nearest one). */
enum isd_status isd_arg_choice(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                               size_t *index) ISD_MUST_CHECK;

/* The accepted values of every option of builtin b, for help() (plain
 * text, indented by two spaces) and for isd(7) (roff). */
void isd_options_help(FILE *out, const struct isd_builtin *b);
void isd_options_man(FILE *out, const struct isd_builtin *b, void (*roff)(FILE *, const char *));

#endif
