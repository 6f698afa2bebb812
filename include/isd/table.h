/* isd — tables: named columns of numbers (with a dimension) or strings.
 * Results of response(), modes(), sweep(), compare() ...; printed aligned,
 * exported as CSV.  Numbers are stored in SI.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_TABLE_H
#define ISD_ISD_TABLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "isd/status.h"
#include "isd/units.h"

struct isd_table_col {
	char *name;         /* column name, e.g. "freq", "zs_mag" (owned) */
	struct isd_dim dim; /* dimension of the numbers */
	char *unit;         /* display unit text ("Hz", "mm"), NULL for SI (owned) */
	double unit_factor; /* SI value of one display unit (1 when unit is NULL) */
	double *num;        /* nrow numbers, or NULL for a string column (owned) */
	char **str;         /* nrow strings for a string column (owned), else NULL */
};

struct isd_table {
	size_t nrow;
	size_t ncol, cap;
	struct isd_table_col *cols;
};

/* An empty table with nrow rows; NULL when out of memory.  Free with isd_table_free. */
struct isd_table *isd_table_new(size_t nrow);
void isd_table_free(struct isd_table *t);
/* Add a number column (zero-filled) and return a pointer to its nrow numbers,
 * or NULL when out of memory.  `unit` may be NULL (SI). */
double *isd_table_add_num(struct isd_table *t, const char *name, struct isd_dim dim,
                          const char *unit, double unit_factor);
/* Add a string column of NULLs and return its array (fill with malloc'd strings). */
char **isd_table_add_str(struct isd_table *t, const char *name);
/* A deep copy of t, or NULL when out of memory. */
struct isd_table *isd_table_copy(const struct isd_table *t);
/* Show column i in `unit` (SI value of one unit: factor); false when out of memory. */
bool isd_table_set_unit(struct isd_table *t, size_t i, const char *unit, double factor);
/* Column index by name, or -1. */
long isd_table_find(const struct isd_table *t, const char *name);

/* Aligned text: header "name [unit]", numbers as isd_fmt_number shows them
 * (`digits` significant digits for a measurement, every digit of a count). */
void isd_table_fprint(FILE *out, const struct isd_table *t, int digits);
/* RFC 4180 CSV with "name [unit]" headers; eol "\r\n" for files (the RFC),
 * "\n" for a terminal. */
void isd_table_fprint_csv(FILE *out, const struct isd_table *t, int digits, const char *eol);

#endif
