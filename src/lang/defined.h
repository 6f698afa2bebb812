/* isd — the net under the nan policy: no value the language holds, prints
 * or exports is undefined (nan).  Every operation that would make one is an
 * error where it happens; these checks catch what a model might still give.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_DEFINED_H
#define ISD_LANG_DEFINED_H

#include <stdbool.h>
#include <stddef.h>

#include "eval.h"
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

#endif
