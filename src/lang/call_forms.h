/* isd — choosing a builtin's signature for a call, and naming the builtin
 * and parameter in the call's errors (call.c binds with them).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_CALL_FORMS_H
#define ISD_LANG_CALL_FORMS_H

#include "builtins.h"

struct isd_arg;

/* The second form of builtin `bi` that this call selects, or NULL for the
 * builtin's own parameter list: the first argument (positional, or by the
 * form's first name) is of the form's type, or there is no first argument
 * and every keyword is one of the form's (and not all are the builtin's). */
const struct isd_builtin_form *isd_builtin_form_select_from(const struct isd_builtin_form *first,
                                                            const struct isd_builtin *bi,
                                                            const struct isd_value *vals,
                                                            const struct isd_arg *argnodes,
                                                            size_t nargs);
/* Every builtin call asks; most builtins have no second form, which the
 * first letter of the few forms' names settles here, without a call. */
static inline const struct isd_builtin_form *isd_builtin_form_select(const struct isd_builtin *bi,
                                                                     const struct isd_value *vals,
                                                                     const struct isd_arg *argnodes,
                                                                     size_t nargs)
{
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		if (f->name[0] == bi->name[0])
			return isd_builtin_form_select_from(f, bi, vals, argnodes, nargs);
	return NULL;
}

/* The synopsis of a form of bi other than `form` (NULL: the builtin's own
 * list) that has a parameter `name`, or NULL. */
const char *isd_builtin_form_with(const struct isd_builtin *bi, const struct isd_builtin_form *form,
                                  const char *name);

/* After a builtin call failed: make its message name the builtin (and the
 * parameter of the argument it points at) unless it does already. */
void isd_call_name_error(struct isd_diag *dg, const struct isd_call *c);

#endif
