/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/freqgrid.h"

#include <math.h>

enum isd_status isd_freq_logspace(double w0, double w1, size_t n, double *w, struct isd_diag *dg)
{
	if (n == 0 || !isfinite(w0) || !isfinite(w1) || !(w0 > 0) || (n > 1 && !(w1 > w0)))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "log-spaced frequencies need 0 < from < to, both finite, and at "
		                  "least one point (got %g to %g rad/s, %zu points)",
		                  w0, w1, n);
	double l0 = log(w0), l1 = log(w1);
	for (size_t i = 0; i < n; ++i)
		w[i] = n == 1 ? w0 : exp(l0 + (l1 - l0) * (double)i / (double)(n - 1));
	if (n > 1) {
		w[0] = w0;
		w[n - 1] = w1;
	}
	return ISD_OK;
}

enum isd_status isd_freq_linspace(double w0, double w1, size_t n, double *w, struct isd_diag *dg)
{
	if (n == 0 || !isfinite(w0) || !isfinite(w1) || w0 < 0 || (n > 1 && !(w1 > w0)))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "linearly spaced frequencies need 0 <= from < to, both finite, "
		                  "and at least one point (got %g to %g rad/s, %zu points)",
		                  w0, w1, n);
	for (size_t i = 0; i < n; ++i)
		w[i] = n == 1 ? w0 : w0 + (w1 - w0) * (double)i / (double)(n - 1);
	if (n > 1)
		w[n - 1] = w1;
	return ISD_OK;
}
