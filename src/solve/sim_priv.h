/* isd — what the two simulation methods share (private to src/solve).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_SIM_PRIV_H
#define ISD_SOLVE_SIM_PRIV_H

#include "isd/sim.h"

/* A checked simulation problem in the transformed coordinates
 * x~ = x - Bw z (sim.h): x~' = A x~ + G z,  y = C x~ + Cz z + Dw z'. */
struct sim_prep {
	const struct isd_sim_model *md;
	const struct isd_road *road[ISD_SIM_MAXIN]; /* the road of each input (borrowed) */
	double V;                    /* m/s, 0 when no road needs it */
	double tau[ISD_SIM_MAXIN];   /* delay of each input, s */
	size_t n, p, m;
	size_t nsamp;                /* output samples */
	double dt;                   /* s */
	double T;                    /* time of the last sample, s */
	double eps;                  /* times closer than this are one time, s */
	double zmax;                 /* bound of |z| on all inputs, m (1 if 0) */
	double *G;                   /* n*m: A Bw + Bz */
	double *Cz;                  /* p*m: C Bw + Dz */
	double *brk;                 /* nbrk break times in (eps, T - eps), sorted */
	size_t nbrk;
};

/* Check everything and fill sp (fini it afterwards, also on failure). */
enum isd_status sim_prep_init(struct sim_prep *sp, const struct isd_sim_model *md,
                              const struct isd_road *const *roads, size_t nroads, double V,
                              const struct isd_sim_opts *o, struct isd_diag *dg);
void sim_prep_fini(struct sim_prep *sp);
/* A run with the model's names and dimensions; NULL-checked by the caller
 * through the status. */
enum isd_status sim_run_alloc(const struct sim_prep *sp, struct isd_run **out,
                              struct isd_diag *dg);
/* Sample i of the run from the transformed state xt at time t, the road
 * taken on the piece around t_ref. */
void sim_output(const struct sim_prep *sp, double t, double t_ref, const double *xt,
                struct isd_run *run, size_t i);
/* Road heights of every input at t on the piece around t_ref. */
void sim_inputs(const struct sim_prep *sp, double t, double t_ref, double *z, double *zdot);

/* The exact method (sim_exact.c). */
enum isd_status sim_exact(const struct sim_prep *sp, const struct isd_sim_opts *o,
                          struct isd_run *run, struct isd_diag *dg);

#endif
