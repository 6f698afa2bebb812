/* isd — air springs as language values.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_MODEL_AIR_H
#define ISD_LANG_MODEL_AIR_H

#include "isd/airspring.h"
#include "isd/network.h"
#include "value.h"

extern const struct isd_model_type isd_type_air;

/* An air spring, possibly in parallel with other networks (rest): the
 * value keeps the physical parameters for the nonlinear simulation and
 * the linearised network for everything else. */
struct isd_air_obj {
	struct isd_airspring_params p;
	struct isd_net *air;  /* the air spring linearised at its design load (owned ref) */
	struct isd_net *rest; /* networks in parallel with it, or NULL (owned ref) */
	struct isd_net *lin;  /* parallel(air, rest): what networks see (owned ref) */
};

/* The numeric parameters of airspring(), one row each: the keyword, which
 * is also the field that reads it back, and its dimension.  The
 * constructor and the fields both take their dimensions from here (and the
 * derived fields from the parameter they stand for: RF is an R), so that
 * a keyword and its field cannot disagree. */
struct isd_air_param {
	const char *name;
	struct isd_dim dim;
};
/* The row of a keyword, or NULL. */
const struct isd_air_param *isd_air_param(const char *name);

/* Wrap (takes ownership of a, also on failure). */
bool isd_val_air(struct isd_air_obj *a, struct isd_value *out);
/* The network a value stands for: a network, or an air spring's linear
 * form; NULL for anything else (borrowed). */
struct isd_net *isd_val_as_net(struct isd_value v);

#endif
