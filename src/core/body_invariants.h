/* The invariants of a rigid body on more corners than it has coordinates
 * (body.h, "Invariants"): an internal part of the assembler.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_CORE_BODY_INVARIANTS_H
#define ISD_CORE_BODY_INVARIANTS_H

#include "isd/body.h"

/* Fill md->r, md->L and md->V0 of the assembled model md of b, k0[i] the
 * static stiffness of strut i.  ISD_E_ARG for a body coordinate no corner
 * moves (the kinematic rows have rank < k), ISD_E_NUMERIC for invariants
 * without independent static equilibria (L V0 singular), ISD_E_NOMEM. */
enum isd_status isd_body_invariants(const struct isd_body *b, const char *who, const double *k0,
                                    struct isd_sim_model *md, struct isd_diag *dg) ISD_MUST_CHECK;

#endif
