/* SPDX-License-Identifier: GPL-3.0-or-later
 * The loop statement, for scripts that print as they go:
 *     for x in 0 .. 10 step 2 { print(x, x^2) }
 * It runs at the top level of a script, like the statements around it:
 * the loop variable is a global variable, bound to each element in turn
 * and left at the last one (untouched by an empty list), and the body's
 * assignments are global assignments, seen after the loop.  A statement
 * of the body that is not an assignment prints its value each time.
 * Ctrl-C stops the loop between statements, or inside one as anywhere. */
#include "env.h"
#include "eval_priv.h"
#include "isd/interrupt.h"

enum isd_status isd_exec_for(struct isd_ctx *cx, const struct isd_node *s)
{
	struct isd_value v;
	enum isd_status st = isd_eval(cx, s->a, NULL, &v);
	if (st != ISD_OK)
		return st;
	if (v.kind != ISD_V_LIST) {
		st = isd_errorf(cx->dg, s->a->loc, ISD_E_TYPE,
		                "a for loop runs over a list (a range such as 0 .. 10 is one), got %s%s",
		                isd_val_a_type_name(v),
		                v.kind == ISD_V_STR ? " (over its characters: for i in 0 .. len(s) - 1 "
		                                      "{ s[i] })" : "");
		isd_val_unref(v);
		return st;
	}
	/* the loop holds the list, whatever its body assigns */
	const struct isd_list *l = (const struct isd_list *)v.u.o;
	for (size_t i = 0; st == ISD_OK && i < l->n; ++i) {
		if (isd_interrupt_pending()) {
			st = isd_err_interrupted(cx, s->loc);
			break;
		}
		if ((st = isd_ctx_charge(cx, 1, s->loc)) != ISD_OK)
			break;
		isd_val_ref(l->v[i]);
		if (!isd_globals_set(cx->globals, s->str, l->v[i])) {
			st = isd_err_nomem(cx, s->loc);
			break;
		}
		for (size_t k = 0; st == ISD_OK && k < s->nargs; ++k)
			st = isd_exec(cx, s->args[k].value);
	}
	isd_val_unref(v);
	return st;
}
