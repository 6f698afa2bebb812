/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"

#include <math.h>

enum isd_status isd_param_range(const char *who, const char *what, double x, const char *unit,
                                struct isd_diag *dg)
{
	if (x == 0.0 || (fabs(x) >= ISD_PARAM_MIN && fabs(x) <= ISD_PARAM_MAX))
		return ISD_OK;
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
	                  "%s: %s = %g %s is outside the range isd computes with (%g to %g in SI "
	                  "units, so that no analysis overflows)",
	                  who, what, x, unit, ISD_PARAM_MIN, ISD_PARAM_MAX);
}
