/* isd — roads as language values.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_MODEL_ROAD_H
#define ISD_LANG_MODEL_ROAD_H

#include "isd/road.h"
#include "isd/tracks.h"
#include "value.h"

extern const struct isd_model_type isd_type_road;
extern const struct isd_model_type isd_type_tracks;

/* Wrap a left/right pair (its references pass to the value, also on failure). */
bool isd_val_tracks(struct isd_tracks *t, struct isd_value *out);

/* Wrap r (its reference passes to the value, also on failure). */
bool isd_val_road(struct isd_road *r, struct isd_value *out);

#endif
