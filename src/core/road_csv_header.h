/* isd — the header line of a profile CSV file, as export() writes it:
 * fields `name [unit]` (or a plain `name`) separated by commas, semicolons
 * or tabs (RFC 4180 quotes allowed), or by blanks outside the brackets.
 * Private to src/core (road_csv.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_CORE_ROAD_CSV_HEADER_H
#define ISD_CORE_ROAD_CSV_HEADER_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/status.h"
#include "isd/units.h"

/* Most columns a profile file may have (export(sample(...)) writes 3). */
#define ISD_CSV_MAXCOLS 16

struct isd_csv_col {
	char text[64];        /* the field as written (for messages), cut at 63 bytes */
	char name[32];        /* before the bracket, trimmed, cut at 31 bytes */
	bool has_unit;        /* a [unit] was given */
	struct isd_unit unit; /* its factor to SI and dimension (factor 1 without) */
	size_t pos;           /* 1-based byte column of the field in its line */
};

struct isd_csv_header {
	size_t n;
	struct isd_csv_col col[ISD_CSV_MAXCOLS];
};

/* Parse line[0..len) (no line break) of file `file`, line `lineno`.
 * ISD_E_IO naming file:line:col, the column and the unit for an unknown
 * or malformed unit, an unclosed bracket, an unclosed quote, too many
 * columns. */
enum isd_status isd_csv_header_parse(const char *file, size_t lineno, const char *line, size_t len,
                                     struct isd_csv_header *h, struct isd_diag *dg) ISD_MUST_CHECK;

#endif
