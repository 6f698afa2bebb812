/* isd — the model form without what has no stationary answer: its
 * invariants eliminated and its pure integrators dropped (lti.h).  Shared by
 * the poles and the RMS measures.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_LTI_REDUCE_H
#define ISD_SOLVE_LTI_REDUCE_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/lti.h"

/* xi' = A xi + F z'(t),  y = C xi + Dz z(t) + Dw z'(t), on the kept
 * states; drift[o] when output o reads a dropped pure integrator. */
struct isd_lti_reduced {
	size_t n, p, m; /* kept states, outputs, inputs */
	double *A;      /* n*n */
	double *F;      /* n*m */
	double *C;      /* p*n */
	double *Dz;     /* p*m, with the invariants' road-height terms */
	double *Dw;     /* p*m */
	bool *drift;    /* p */
};

/* Fill r from md (md must have Bz = 0: every body model has).  ISD_E_ARG
 * for a road-height input or an invariant whose equilibria are degenerate
 * (L V0 singular), ISD_E_NOMEM.  Fini r afterwards (also on failure). */
enum isd_status isd_lti_reduce(const struct isd_sim_model *md, struct isd_lti_reduced *r,
                               struct isd_diag *dg) ISD_MUST_CHECK;
void isd_lti_reduced_fini(struct isd_lti_reduced *r);

#endif
