/* isd — what the two CVODE integrations share (see cvode_glue.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "cvode_glue.h"

#include <stdio.h>
#include <stdlib.h>

#include <cvode/cvode.h>

void isd_cv_on_error(int code, const char *module, const char *function, char *msg, void *report)
{
	struct cv_report *r = report;
	if (code > 0 || r->msg[0])
		return;
	snprintf(r->msg, sizeof r->msg, "%s: %s", function ? function : (module ? module : "CVODE"),
	         msg ? msg : "");
}

enum isd_status isd_cv_fail(const struct cv_report *r, const char *what, const char *call, int flag,
                            double t, struct isd_diag *dg)
{
	if (r->interrupted)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "simulation interrupted at t = %.6g s",
		                  t);
	char *name = CVodeGetReturnFlagName(flag);
	enum isd_status st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER,
	                                "%s failed at t = %.6g s: %s returned %s%s%s", what, t, call,
	                                name ? name : "an error", r->msg[0] ? ": " : "", r->msg);
	free(name);
	return st;
}

void isd_cv_add_stats(void *mem, struct isd_run_stats *s)
{
	long v = 0, e = 0, c = 0;
	if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS)
		s->steps += v;
	if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS)
		s->rhs += v;
	if (CVodeGetNumLinSolvSetups(mem, &v) == CV_SUCCESS)
		s->setups += v;
	if (CVodeGetNumErrTestFails(mem, &e) == CV_SUCCESS &&
	    CVodeGetNumNonlinSolvConvFails(mem, &c) == CV_SUCCESS)
		s->fails += e + c;
}
