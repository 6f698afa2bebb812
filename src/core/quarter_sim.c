/* The quarter car in the one linear model form (lti.h) and its
 * simulation: the model builder over isd_quarter_ss_physical and the thin
 * wrapper over the engine (sim.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/quarter.h"

#include <string.h>

#include "isd/sim.h"

static const char *const quarter_names[ISD_QOUT_N] = {"zs", "zu", "acc", "defl", "tyre"};
static const struct isd_dim quarter_dims[ISD_QOUT_N] = {ISD_DIM_LENGTH, ISD_DIM_LENGTH, ISD_DIM_ACC,
                                                        ISD_DIM_LENGTH, ISD_DIM_FORCE};

enum isd_status isd_quarter_sim_model(const struct isd_quarter *car, struct isd_sim_model *md,
                                      struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	struct isd_ss ss;
	enum isd_status st = isd_quarter_ss_physical(car, &ss, dg);
	if (st)
		return st;
	if ((st = isd_sim_model_alloc(md, ss.n, ss.p, 1, dg))) {
		isd_ss_fini(&ss);
		return st;
	}
	memcpy(md->A, ss.A, ss.n * ss.n * sizeof *md->A);
	memcpy(md->Bw, ss.B, ss.n * sizeof *md->Bw);
	memcpy(md->C, ss.C, ss.p * ss.n * sizeof *md->C);
	memcpy(md->Dw, ss.D, ss.p * sizeof *md->Dw);
	md->names = quarter_names;
	md->dims = quarter_dims;
	isd_ss_fini(&ss);
	return ISD_OK;
}

enum isd_status isd_sim_quarter(const struct isd_quarter *car, const struct isd_road *road,
                                double V, const struct isd_sim_opts *o, struct isd_run **out,
                                struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_quarter_sim_model(car, &md, dg);
	if (st)
		return st;
	st = isd_sim_run(&md, &road, 1, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}
