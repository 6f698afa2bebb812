/* SPDX-License-Identifier: GPL-3.0-or-later
 * The poles of a model in the one linear form (lti.h). */
#include "isd/lti.h"

#include <stdlib.h>

#include "isd/linalg.h"
#include "lti_internal.h"

enum isd_status isd_lti_poles(const struct isd_sim_model *md, struct isd_mode *v, size_t cap,
                              size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_lti_reduced r;
	enum isd_status st = isd_lti_reduce(md, &r, dg);
	if (st)
		return st;
	double *wr = malloc((2 * r.n + 1) * sizeof *wr);
	if (!wr)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for the poles");
	else if (!(st = isd_la_eig(r.n, r.A, wr, wr + r.n, dg)))
		st = isd_modes_from_eig(wr, wr + r.n, r.n, r.n, v, cap, n, dg);
	free(wr);
	isd_lti_reduced_fini(&r);
	return st;
}

enum isd_status isd_lti_modes(const struct isd_sim_model *md, struct isd_table **out,
                              struct isd_diag *dg)
{
	*out = NULL;
	struct isd_mode *v = malloc((md->n + 1) * sizeof *v);
	if (!v)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for the poles");
	size_t n;
	enum isd_status st = isd_lti_poles(md, v, md->n, &n, dg);
	if (!st)
		st = isd_modes_table(v, n, out, dg);
	free(v);
	return st;
}
