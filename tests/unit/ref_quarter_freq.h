/* The previous isd_quarter_freq, frozen (ref_quarter_freq.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_REF_QUARTER_FREQ_H
#define ISD_TESTS_REF_QUARTER_FREQ_H

#include "isd/quarter.h"

/* The contract of isd_quarter_freq (isd/quarter.h). */
enum isd_status ref_quarter_freq(const struct isd_quarter_tf *tf, const double *w, size_t n,
                                 double *const mag[ISD_QOUT_N], double *const phase[ISD_QOUT_N],
                                 struct isd_diag *dg) ISD_MUST_CHECK;

#endif
