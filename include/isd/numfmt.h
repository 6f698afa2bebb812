/* isd — number formatting shared by every writer.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_NUMFMT_H
#define ISD_ISD_NUMFMT_H

#include <stddef.h>

/* x as %.*g in the C locale with a short exponent (1e6, 5e-7), "0" for ±0,
 * "inf", "-inf", "nan".  digits <= 0: the shortest text that reads back as x. */
void isd_fmt_double(char *buf, size_t n, double x, int digits);

#endif
