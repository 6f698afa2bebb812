/* Frozen copies of the half car, full car and six-motion vehicle
 * assemblers from before the rigid-body assembler (ref_half.c,
 * ref_full.c, ref_vehicle.c): an independent reference for test_body.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_REF_ASSEMBLERS_H
#define ISD_TESTS_REF_ASSEMBLERS_H

#include "isd/full.h"
#include "isd/half.h"
#include "isd/lti.h"
#include "isd/vehicle.h"

/* LAPACK's dgesv, called as the frozen copies did (the library keeps its
 * LAPACK prototypes private to its wrappers). */
void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b,
            const int *ldb, int *info);

enum isd_status ref_half_sim_model(const struct isd_half *car, struct isd_sim_model *md,
                                   struct isd_diag *dg);
enum isd_status ref_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
                                   struct isd_diag *dg);
enum isd_status ref_vehicle_sim_model(const struct isd_vehicle *v, struct isd_sim_model *md,
                                      struct isd_diag *dg);

#endif
