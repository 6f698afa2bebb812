/* isd — the piecewise CVODE integration of a nonlinear model: the samples
 * between the road's breaks, a restart at each break with the state the
 * model gives it across the break, Ctrl-C, progress, the counters.  The
 * air-spring quarter car and stroke (src/core/sim_air.c) and the struts
 * with nonlinear inerter devices (src/core/sim_device.c) differ only in
 * their equations, so they hand those over as a table of callbacks and
 * one loop serves both.  Private to libisd ("solve/cvode_piecewise.h").
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_CVODE_PIECEWISE_H
#define ISD_SOLVE_CVODE_PIECEWISE_H

#include <stddef.h>

#include "isd/diag.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/status.h"

/* A model as the driver sees it.  Every callback gets the context pointer
 * given to isd_cv_piecewise; states are plain arrays of n doubles. */
struct isd_cv_model {
	const char *what; /* names a failed CVODE call: "WHAT failed at t = ..." */
	/* dy = f(t, y).  0; 1 for a trial state CVODE should retry with a
	 * smaller step; -1 to stop.  Ctrl-C is the driver's (checked before). */
	int (*rhs)(void *ctx, double t, const double *y, double *dy);
	/* The dense Jacobian df/dy, entry (i, j) at J[i + j ld]; 0 as rhs.
	 * NULL: CVODE's difference quotients. */
	int (*jac)(void *ctx, double t, const double *y, double *J, size_t ld);
	/* nroots functions g(t, y) (0 as rhs) whose zero ends the run: CVODE
	 * stops on the first and at_root turns it into the run's diagnostic,
	 * which[k] != 0 for each g_k found zero (NULL when CVODE cannot say). */
	size_t nroots;
	int (*roots)(void *ctx, double t, const double *y, double *g);
	enum isd_status (*at_root)(void *ctx, double t, const double *y, const int *which,
	                           struct isd_diag *dg);
	/* A piece [ta, tb] between breaks starts (also once before the first
	 * step): a model driven by a road reads the road on that piece. */
	void (*piece)(void *ctx, double ta, double tb);
	/* At the break t, y the state just before it, still on the old piece:
	 * turn it into the state just after (a height jump's impulse);
	 * t_after is a time past t inside the next piece.  NULL: continuous. */
	void (*jump)(void *ctx, double t, double t_after, double *y);
	/* The run's outputs at sample time t with state y into out[0..nout). */
	void (*sample)(void *ctx, double t, const double *y, double *out);
};

/* What one run integrates. */
struct isd_cv_problem {
	size_t n;           /* states; 0: outputs algebraic in t, no CVODE at all */
	const double *y0;   /* the n states at t = 0 */
	const double *atol; /* the n absolute tolerances */
	const double *brk;  /* the nbrk restart times, sorted, inside (0, T) */
	size_t nbrk;
};

/* Integrate model m (context ctx) with BDF from pb->y0 at t = 0, tolerances
 * o->rtol and pb->atol, at most o->max_steps steps per output interval,
 * filling the run->n samples i o->dt of run (its outputs from m->sample)
 * and run->stats.  A sample on a break belongs to the piece after it (the
 * outputs are right-continuous).  ISD_E_SOLVER (a CVODE failure, named
 * with m->what), ISD_E_INTERRUPT, ISD_E_NOMEM, or at_root's status. */
enum isd_status isd_cv_piecewise(const struct isd_cv_model *m, void *ctx,
                                 const struct isd_cv_problem *pb, const struct isd_sim_opts *o,
                                 struct isd_run *run, struct isd_diag *dg) ISD_MUST_CHECK;

/* The height jump of road (at speed V) across its break t: the height
 * read on the piece after it (about t_after) minus the one read on the
 * piece before (about t_before), for a jump callback's impulse. */
double isd_cv_height_jump(const struct isd_road *road, double V, double t, double t_before,
                          double t_after);

/* The breaks of road (read at speed V) inside (0, T), sorted, into a new
 * *brk of *nbrk entries (NULL when none; free it in every case).
 * ISD_E_NOMEM. */
enum isd_status isd_cv_road_breaks(const struct isd_road *road, double V, double T, double **brk,
                                   size_t *nbrk, struct isd_diag *dg) ISD_MUST_CHECK;

#endif
