/* isd — runs (time simulations) as language values.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_MODEL_RUN_H
#define ISD_LANG_MODEL_RUN_H

#include "isd/sim.h"
#include "value.h"

extern const struct isd_model_type isd_type_run;

/* Wrap r (ownership passes to the value, also on failure). */
bool isd_val_run(struct isd_run *r, struct isd_value *out);

#endif
