/* isd — frequency grids for the responses and sweeps.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_FREQGRID_H
#define ISD_ISD_FREQGRID_H

#include <stddef.h>

#include "isd/diag.h"
#include "isd/status.h"

/* n log-spaced (resp. linearly spaced) frequencies from w0 to w1 inclusive
 * into w[0..n).  Log spacing needs 0 < w0 < w1; linear 0 <= w0 < w1; n >= 2
 * (n = 1 gives w0).  ISD_E_ARG otherwise. */
enum isd_status isd_freq_logspace(double w0, double w1, size_t n, double *w,
                                  struct isd_diag *dg) ISD_MUST_CHECK;
enum isd_status isd_freq_linspace(double w0, double w1, size_t n, double *w,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

#endif
