/* isd — the net under the nan policy: no value the language holds, prints
 * or exports is undefined (nan).  Every operation that would make one is an
 * error where it happens; these checks catch what a model might still give.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_DEFINED_H
#define ISD_LANG_DEFINED_H

#include <stdbool.h>
#include <stddef.h>

#include <math.h>

#include "eval.h"
#include "model_run.h"
#include "model_table.h"
#include "value.h"

/* True when v holds a nan: a number, or one inside a list, record, table or
 * run; `where` (n bytes) then says where (" at element 2", " in field 'J1'",
 * " in column 'zs', row 4 (freq = 3 Hz)"), "" for a plain number. */
bool isd_value_find_nan(struct isd_value v, char *where, size_t n);

/* ISD_OK when v holds no nan, else the error "<what> is undefined
 * (nan)<where>" at loc (`what` is "response(): the result", "this value"). */
enum isd_status isd_check_defined(struct isd_ctx *cx, struct isd_value v, struct isd_loc loc,
                                  const char *what) ISD_MUST_CHECK;
/* The same with `what` given as a format, formatted only when v holds a
 * nan: the check runs after every builtin call and field read, and almost
 * never finds one. */
enum isd_status isd_check_definedf(struct isd_ctx *cx, struct isd_value v, struct isd_loc loc,
                                   const char *fmt, ...) ISD_MUST_CHECK
	__attribute__((format(printf, 4, 5)));

/* A value that plainly holds no nan, told without a walk: anything but a
 * number (unless nan), a table, a run or a list or record; a list or record
 * only when flat with such elements.  False means "walk it" (usually still
 * defined): the check after every builtin call asks this first. */
static inline bool isd_leaf_plainly_defined(struct isd_value v)
{
	switch (v.kind) {
	case ISD_V_NUM:
		return !isnan(v.u.q.x);
	case ISD_V_LIST:
	case ISD_V_RECORD:
		return false;
	case ISD_V_OBJ: {
		const struct isd_model_type *t = ((const struct isd_model_obj *)v.u.o)->type;
		return t != &isd_type_table && t != &isd_type_run;
	}
	default:
		return true;
	}
}

static inline bool isd_value_plainly_defined(struct isd_value v)
{
	const struct isd_value *el;
	size_t n;
	if (v.kind == ISD_V_LIST) {
		el = ((const struct isd_list *)v.u.o)->v;
		n = ((const struct isd_list *)v.u.o)->n;
	} else if (v.kind == ISD_V_RECORD) {
		el = ((const struct isd_record *)v.u.o)->v;
		n = ((const struct isd_record *)v.u.o)->n;
	} else {
		return isd_leaf_plainly_defined(v);
	}
	for (size_t i = 0; i < n; ++i)
		if (!isd_leaf_plainly_defined(el[i]))
			return false;
	return true;
}

#endif
