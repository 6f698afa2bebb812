/* isd — tables as language values.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_MODEL_TABLE_H
#define ISD_LANG_MODEL_TABLE_H

#include <stdbool.h>
#include <stdio.h>

#include "isd/table.h"
#include "value.h"

extern const struct isd_model_type isd_type_table;

/* Print t aligned (or as CSV) without its final newline, as values print. */
void isd_print_table(FILE *out, const struct isd_table *t, int digits, bool csv);

/* Wrap t (ownership passes to the value, also on failure). */
bool isd_val_table(struct isd_table *t, struct isd_value *out);

#endif
