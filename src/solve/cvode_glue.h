/* isd — what the CVODE integrations (src/solve/sim_cvode.c for the
 * linear model form, src/core/sim_air.c for the nonlinear air spring,
 * src/core/sim_device.c for struts with real inerter devices) share: CVODE's messages kept for the diagnostic, a failed call as a
 * diagnostic, the counters (the nonlinear models' piecewise loop itself:
 * cvode_piecewise.h).  Private to libisd: the air spring reaches it
 * as "solve/cvode_glue.h", a model calling down into the numerics.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_CVODE_GLUE_H
#define ISD_SOLVE_CVODE_GLUE_H

#include <stdbool.h>
#include <stddef.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "isd/diag.h"
#include "isd/sim.h"
#include "isd/status.h"

/* Filled while CVODE runs: by the right-hand side on Ctrl-C, by
 * isd_cv_on_error with CVODE's first error (never stderr; warnings dropped). */
struct cv_report {
	bool interrupted;
	char msg[ISD_DIAG_MSG];
};

/* CVodeSetErrHandlerFn's handler; its user data is a struct cv_report. */
void isd_cv_on_error(int code, const char *module, const char *function, char *msg, void *report);

/* A failed CVODE call as a diagnostic: "WHAT failed at t = ...: CALL
 * returned FLAG_NAME: message", or ISD_E_INTERRUPT after Ctrl-C. */
enum isd_status isd_cv_fail(const struct cv_report *r, const char *what, const char *call, int flag,
                            double t, struct isd_diag *dg);

/* One CVODE integration: its context, state and tolerance vectors, BDF
 * integrator and dense direct solver, set up and torn down the same way
 * by both integrations. */
struct isd_cv {
	SUNContext sun;
	N_Vector y;    /* the state, n entries (the initial one before start) */
	N_Vector atol; /* the absolute tolerance of each state */
	SUNMatrix J;
	SUNLinearSolver LS;
	void *mem;
};
/* The context and the two vectors of n entries, zeroed, for the caller to
 * fill.  ISD_E_SOLVER, ISD_E_NOMEM; close cv afterwards in every case. */
enum isd_status isd_cv_open(struct isd_cv *cv, size_t n, struct isd_diag *dg) ISD_MUST_CHECK;
/* The integrator from cv->y at t = 0: the multistep method lmm (CV_BDF,
 * CV_ADAMS), CVODE's messages into rep, tolerances rtol and cv->atol,
 * user data, the dense solver with the
 * Jacobian jac (NULL: CVODE's difference quotients), at most max_steps
 * steps per output interval (0: ISD_SIM_MAXSTEPS).  A failure is named
 * with `what` as isd_cv_fail does. */
enum isd_status isd_cv_start(struct isd_cv *cv, int lmm, CVRhsFn rhs, CVLsJacFn jac,
                             void *user, struct cv_report *rep, double rtol, long max_steps,
                             const char *what, struct isd_diag *dg) ISD_MUST_CHECK;
void isd_cv_close(struct isd_cv *cv); /* NULL-safe parts, idempotent */

/* Add the integrator's counters since the last (re)initialisation. */
void isd_cv_add_stats(void *mem, struct isd_run_stats *s);

/* Run a CVODE call; on failure set st from isd_cv_fail (at time t, into dg)
 * and goto out. */
#define CV_CHECK(report, what, call, expr)                                                   \
	do {                                                                                  \
		int flag_ = (expr);                                                           \
		if (flag_ < 0) {                                                              \
			st = isd_cv_fail((report), (what), (call), flag_, t, dg);                  \
			goto out;                                                             \
		}                                                                             \
	} while (0)

/* For a nonlinear model: the options isd_sim_run would accept, CVODE only
 * (ISD_SIM_EXACT refused with "simulate: <exact_refused>"), and *nsamp the
 * number of output samples.  ISD_E_ARG. */
enum isd_status isd_cv_nonlinear_samples(const struct isd_sim_opts *o, const char *exact_refused,
                                         size_t *nsamp, struct isd_diag *dg) ISD_MUST_CHECK;
/* A run of nsamp samples with nout outputs named names[] (copied) of
 * dimensions dims[], its method CVODE (the only one for a nonlinear
 * model).  ISD_E_NOMEM. */
enum isd_status isd_cv_run_new(size_t nout, size_t nsamp, double dt, const char *const *names,
                               const struct isd_dim *dims, struct isd_run **out,
                               struct isd_diag *dg) ISD_MUST_CHECK;

/* The road and speed of a nonlinear quarter-car run: a road given, and a
 * positive finite speed when the road is in space; *Vused the speed the
 * road is read at (0 for a road in time).  ISD_E_ARG. */
enum isd_status isd_cv_road_speed(const struct isd_road *road, double V, double *Vused,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

#endif
