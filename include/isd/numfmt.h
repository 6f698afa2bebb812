/* isd — number formatting shared by every writer.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_NUMFMT_H
#define ISD_ISD_NUMFMT_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/units.h"

/* x as %.*g in the C locale with a short exponent (1e6, 5e-7), "0" for ±0,
 * "inf", "-inf", "nan".  digits <= 0: the shortest text that reads back as x. */
void isd_fmt_double(char *buf, size_t n, double x, int digits);

/* A number as isd shows it everywhere (print, table cells, CSV): x, already
 * in its shown unit, of dimension dim; has_unit says a display unit is set
 * (`x in mm`, a table column's unit).  A plain whole number (dimensionless,
 * no display unit) below 1e15 in size is a count or an index and gets all
 * its digits, which a double holds exactly (len(0 .. 999999) is 1000000,
 * not 1e6); anything else is a measurement: isd_fmt_double with digits. */
void isd_fmt_number(char *buf, size_t n, double x, struct isd_dim dim, bool has_unit, int digits);

#endif
