/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/half.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/body.h"
#include "isd/h2.h"
#include "isd/linalg.h"
#include "isd/matfun.h"
#include "isd/units.h"

static const char *const hout_names[ISD_HOUT_N] = {"zs",     "pitch",  "acc",    "pitch_acc",
                                                   "defl_f", "defl_r", "tyre_f", "tyre_r"};
static const struct isd_dim hout_dims[ISD_HOUT_N] = {
	ISD_DIM_LENGTH,  ISD_DIM_ANGLE, ISD_DIM_ACC, ISD_DIM_ANGULAR_ACC,
	ISD_DIM_LENGTH,  ISD_DIM_LENGTH, ISD_DIM_FORCE, ISD_DIM_FORCE};

const char *isd_hout_name(enum isd_hout o)
{
	return (unsigned)o < ISD_HOUT_N ? hout_names[o] : "?";
}

enum isd_status isd_half_check(const struct isd_half *car, struct isd_diag *dg)
{
	static const char *const what[] = {
		"body mass ms", "pitch inertia Iy", "front distance a", "rear distance b",
		"front unsprung mass mu_f", "rear unsprung mass mu_r", "front tyre stiffness kt_f",
		"rear tyre stiffness kt_r"};
	static const char *const unit[] = {"kg", "kg*m^2", "m", "m", "kg", "kg", "N/m", "N/m"};
	const double v[] = {car->ms, car->Iy, car->a, car->b,
	                    car->mu_f, car->mu_r, car->kt_f, car->kt_r};
	for (int i = 0; i < 8; ++i)
		if (!isfinite(v[i]) || !(v[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "half car: %s must be positive and finite (got %g %s)", what[i],
			                  v[i], unit[i]);
	if (!isfinite(car->ct_f) || car->ct_f < 0 || !isfinite(car->ct_r) || car->ct_r < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "half car: tyre damping must be zero or positive and finite (got "
		                  "%g and %g N*s/m)", car->ct_f, car->ct_r);
	for (int i = 0; i < 8; ++i)
		if (isd_param_range("half car", what[i], v[i], unit[i], dg))
			return ISD_E_ARG;
	if (isd_param_range("half car", "front tyre damping ct_f", car->ct_f, "N*s/m", dg) ||
	    isd_param_range("half car", "rear tyre damping ct_r", car->ct_r, "N*s/m", dg))
		return ISD_E_ARG;
	if (!car->strut_f || !car->strut_r)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "half car: no %s strut network",
		                  car->strut_f ? "rear" : "front");
	return ISD_OK;
}

/* The half car as a body (body.h): heave and pitch (nose-up) on the front
 * corner a ahead of the centre of mass and the rear one b behind it. */
enum isd_status isd_half_sim_model(const struct isd_half *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_half_check(car, dg);
	if (st)
		return st;
	double a = car->a, b = car->b, L = a + b;
	struct isd_body bd = {.who = "half car", .k = 2, .e = 0, .N = 2, .p = ISD_HOUT_N,
	                      .names = hout_names, .dims = hout_dims};
	bd.M[0] = car->ms;
	bd.M[3] = car->Iy;
	bd.corner[0] = (struct isd_body_corner){.J = {1, a}, .mu = car->mu_f, .kt = car->kt_f,
	                                        .ct = car->ct_f, .lag = 0, .strut = car->strut_f};
	bd.corner[1] = (struct isd_body_corner){.J = {1, -b}, .mu = car->mu_r, .kt = car->kt_r,
	                                        .ct = car->ct_r, .lag = L, .strut = car->strut_r};
	/* heave and pitch from the attachments, exact for a rigid body */
	const struct isd_body_out out[ISD_HOUT_N] = {
		[ISD_HOUT_ZS] = {ISD_BODY_POS, 0, {b / L, a / L}},
		[ISD_HOUT_PITCH] = {ISD_BODY_POS, 0, {1 / L, -1 / L}},
		[ISD_HOUT_ACC] = {ISD_BODY_ACC, 0, {0}},
		[ISD_HOUT_PITCH_ACC] = {ISD_BODY_ACC, 1, {0}},
		[ISD_HOUT_DEFL_F] = {ISD_BODY_DEFL, 0, {0}},
		[ISD_HOUT_DEFL_R] = {ISD_BODY_DEFL, 1, {0}},
		[ISD_HOUT_TYRE_F] = {ISD_BODY_TYRE, 0, {0}},
		[ISD_HOUT_TYRE_R] = {ISD_BODY_TYRE, 1, {0}}};
	bd.out = out;
	return isd_body_sim_model(&bd, md, dg);
}

enum isd_status isd_sim_half(const struct isd_half *car, const struct isd_road *road, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (st)
		return st;
	st = isd_sim_run(&md, &road, 1, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}
