/* isd — the range of a model's physical parameters.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_PARAM_H
#define ISD_ISD_PARAM_H

#include "isd/diag.h"
#include "isd/status.h"

/* Every mass, inertia, stiffness, damping, inertance and length of a model
 * lies within [ISD_PARAM_MIN, ISD_PARAM_MAX] in SI units (zero too where a
 * parameter may be zero).  The characteristic polynomials multiply up to
 * ten such values, and 1e30^10 = 1e300 still fits a double (1.8e308), so no
 * analysis overflows into inf or nan; the range is still 25 orders of
 * magnitude beyond any vehicle each way. */
#define ISD_PARAM_MIN 1e-30
#define ISD_PARAM_MAX 1e30

/* ISD_E_ARG saying "<who>: <what> = <x> <unit> is outside ..." when x is not
 * zero and outside the range; ISD_OK otherwise (call it after the sign and
 * finiteness checks, which keep their own messages). */
enum isd_status isd_param_range(const char *who, const char *what, double x, const char *unit,
                                struct isd_diag *dg) ISD_MUST_CHECK;

#endif
