/* The quarter car as a body of one coordinate on one corner (body.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/body.h"

#include <string.h>

static const char *const qb_names[ISD_QBOUT_N] = {"zs", "acc", "defl", "tyre"};
static const struct isd_dim qb_dims[ISD_QBOUT_N] = {
        ISD_DIM_LENGTH, ISD_DIM_ACC, ISD_DIM_LENGTH, ISD_DIM_FORCE};
static const struct isd_body_out qb_out[ISD_QBOUT_N] = {{ISD_BODY_POS, 0, {1}},
                                                        {ISD_BODY_ACC, 0, {0}},
                                                        {ISD_BODY_DEFL, 0, {0}},
                                                        {ISD_BODY_TYRE, 0, {0}}};

enum isd_status isd_quarter_body_model(const struct isd_quarter *car, struct isd_sim_model *md,
                                       struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_quarter_check(car, dg);
	if (st)
		return st;
	struct isd_body b = {.who = "quarter car",
	                     .k = 1,
	                     .e = 0,
	                     .N = 1,
	                     .p = ISD_QBOUT_N,
	                     .out = qb_out,
	                     .names = qb_names,
	                     .dims = qb_dims};
	b.M[0] = car->ms;
	b.corner[0] = (struct isd_body_corner){
	        .J = {1}, .mu = car->mu, .kt = car->kt, .ct = car->ct, .strut = car->strut};
	return isd_body_sim_model(&b, md, dg);
}
