/* isd — what the two CVODE integrations (src/solve/sim_cvode.c for the
 * linear model form, src/core/sim_air.c for the nonlinear air spring)
 * share: CVODE's messages kept for the diagnostic, a failed call as a
 * diagnostic, the counters.  Private to libisd: the air spring reaches it
 * as "solve/cvode_glue.h", a model calling down into the numerics.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_CVODE_GLUE_H
#define ISD_SOLVE_CVODE_GLUE_H

#include <stdbool.h>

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

#endif
