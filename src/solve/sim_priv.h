/* isd — what the two simulation methods share (private to src/solve).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_SIM_PRIV_H
#define ISD_SOLVE_SIM_PRIV_H

#include <complex.h>
#include <stdbool.h>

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
enum isd_status isd_sim_prep_init(struct sim_prep *sp, const struct isd_sim_model *md,
                                  const struct isd_road *const *roads, size_t nroads, double V,
                                  const struct isd_sim_opts *o, struct isd_diag *dg);
void isd_sim_prep_fini(struct sim_prep *sp);
/* A run with the model's names and dimensions; NULL-checked by the caller
 * through the status. */
enum isd_status isd_sim_run_alloc(const struct sim_prep *sp, struct isd_run **out,
                                  struct isd_diag *dg);
/* Sample i of the run from the transformed state xt at time t, the road
 * taken on the piece around t_ref. */
void isd_sim_output(const struct sim_prep *sp, double t, double t_ref, const double *xt,
                    struct isd_run *run, size_t i);
/* Road heights of every input at t on the piece around t_ref (zdot NULL:
 * heights only). */
void isd_sim_inputs(const struct sim_prep *sp, double t, double t_ref, double *z, double *zdot);

/* The sinusoids of the roads on a smooth piece and their exact
 * steady-state response (sim_sines.c).  On a piece each input is
 *     z_k(t) = c0_k + c1_k (t - ta) + sum_j Im(c_j e^(j w_j t)),
 * the sinusoids' steady state is x_p = sum_j Im(P_j e^(j w_j t)) with
 * P_j = (j w_j I - A)^-1 G_k c_j, and their part of the outputs is
 * sum_j Im(Y_j e^(j w_j t)), Y_j = C P_j + (Cz_k + j w_j Dw_k) c_j.  That
 * part is computed by blocks of SIM_BLOCK samples from t_b: with
 * Z_j = Y_j e^(j w_j t_b), sample t_b + k dt gets sum_j Im(Z_j rho_jk),
 * rho_jk = e^(j w_j k dt) tabled once per set of frequencies: a product of
 * fixed length, no trigonometry and no road evaluation per sample. */
#define SIM_BLOCK 64
struct sim_sines {
	size_t cap, nt;        /* room for sinusoids, sinusoids on the piece */
	double complex *cm;    /* n*n + n: a complex solve */
	double complex *P;     /* cap * n: state phasors */
	double *w;             /* cap: frequencies, rad/s */
	double *tr, *ti;       /* cap * SIM_BLOCK: rho, term j at [j * SIM_BLOCK + k] */
	double *Yr, *Yi;       /* p * cap: output phasors, output o at [o * cap + j] */
	double *acc;           /* p * SIM_BLOCK: the phasor part of the current block */
	double *wprev;         /* cap: frequencies the tables were made for */
	size_t ntprev, nblk;   /* their count; blocks done on the piece */
	double *br, *bi;       /* cap: e^(j w SIM_BLOCK dt) */
	double *er, *ei;       /* cap: e^(j w t) at the current block */
	double *pa, *pw, *pp;  /* piece terms of one input */
	size_t pcap;
	double complex *c;     /* cap: complex amplitude of each sinusoid */
	size_t *kin;           /* cap: its input */
	bool loaded;           /* a piece is loaded (c, kin, w, P, Y valid) */
	bool same;             /* the last load found the previous piece's sinusoids */
};
enum isd_status isd_sim_sines_init(struct sim_sines *ss, const struct sim_prep *sp,
                                   struct isd_diag *dg);
void isd_sim_sines_fini(struct sim_sines *ss);
/* Load the piece around t_ref, starting at ta: c0[k], c1[k] get each
 * input's polynomial part (value at ta, slope), the sinusoids their
 * phasors (ss->same: the previous piece's, unchanged).  False, with the frequency in *w_bad, when a road frequency is
 * on an undamped mode (no steady state). */
bool isd_sim_sines_load(struct sim_sines *ss, const struct sim_prep *sp, double ta, double t_ref,
                        double *c0, double *c1, double *w_bad);
/* x[0..n) += x_p(t). */
void isd_sim_sines_state(const struct sim_sines *ss, const struct sim_prep *sp, double t,
                         double *x);
/* acc = the phasor part of the SIM_BLOCK samples from t (consecutive
 * blocks of a piece must be asked for in order). */
void isd_sim_sines_block(struct sim_sines *ss, const struct sim_prep *sp, double t);

/* The exact method (sim_exact.c).  When a road frequency meets an
 * undamped mode: with no_steady_state NULL, ISD_E_NUMERIC with the
 * frequency in dg; else *no_steady_state = true and ISD_E_NUMERIC, dg
 * untouched (the caller falls back to CVODE). */
enum isd_status isd_sim_exact(const struct sim_prep *sp, const struct isd_sim_opts *o,
                              struct isd_run *run, bool *no_steady_state,
                              struct isd_diag *dg);

/* out = E s for the N x N column-major E, skipping the zero entries of s
 * (most of a vehicle's state is zero at rest and on smooth roads): the
 * right-hand side of the integrator and the exact method's steps. */
static inline void isd_sim_matvec(size_t N, const double *E, const double *s, double *out)
{
	for (size_t i = 0; i < N; ++i)
		out[i] = 0;
	for (size_t j = 0; j < N; ++j) {
		double sj = s[j];
		if (sj == 0)
			continue;
		const double *e = E + j * N;
		for (size_t i = 0; i < N; ++i)
			out[i] += e[i] * sj;
	}
}

/* Whether sample time ti belongs to the piece that ends at tb (the break
 * ib, or the end of the run when ib is past the breaks): a sample on a
 * break belongs to the next piece (right-continuous). */
static inline bool isd_sim_in_piece(const struct sim_prep *sp, double ti, double tb, size_t ib)
{
	return ib < sp->nbrk ? ti < tb - sp->eps : ti <= tb + sp->eps;
}

#endif
