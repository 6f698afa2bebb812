/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/full.h"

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

static const char *const fout_names[ISD_FOUT_N] = {
        "zs",    "acc",   "pitch", "roll",  "pitch_acc", "roll_acc", "defl1",
        "defl2", "defl3", "defl4", "tyre1", "tyre2",     "tyre3",    "tyre4"};
static const struct isd_dim fout_dims[ISD_FOUT_N] = {
        ISD_DIM_LENGTH,  ISD_DIM_ACC, ISD_DIM_ANGLE,  ISD_DIM_ANGLE,
        ISD_DIM_ANGULAR_ACC, ISD_DIM_ANGULAR_ACC, ISD_DIM_LENGTH,  ISD_DIM_LENGTH,
        ISD_DIM_LENGTH,  ISD_DIM_LENGTH,  ISD_DIM_FORCE, ISD_DIM_FORCE,
        ISD_DIM_FORCE, ISD_DIM_FORCE};
static const char *const corner_names[4] = {"front-left", "front-right", "rear-left", "rear-right"};

const char *isd_fout_name(enum isd_fout o)
{
	return (unsigned)o < ISD_FOUT_N ? fout_names[o] : "?";
}

enum isd_status isd_full_check(const struct isd_full *car, struct isd_diag *dg)
{
	static const char *const what[] = {"body mass ms",     "roll inertia Ix",
	                                   "pitch inertia Iy", "front distance a",
	                                   "rear distance b",  "track"};
	static const char *const unit[] = {"kg", "kg*m^2", "kg*m^2", "m", "m", "m"};
	const double v[] = {car->ms, car->Ix, car->Iy, car->a, car->b, car->track};
	for (int i = 0; i < 6; ++i)
		if (!isfinite(v[i]) || !(v[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "full car: %s must be positive and finite (got %g %s)",
			                  what[i], v[i], unit[i]);
	for (int i = 0; i < 4; ++i) {
		if (!isfinite(car->mu[i]) || !(car->mu[i] > 0))
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: unsprung mass mu[%d] (%s) must be positive and finite "
			        "(got %g kg)",
			        i + 1, corner_names[i], car->mu[i]);
		if (!isfinite(car->kt[i]) || !(car->kt[i] > 0))
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: tyre stiffness kt[%d] (%s) must be positive and finite "
			        "(got %g N/m)",
			        i + 1, corner_names[i], car->kt[i]);
		if (!isfinite(car->ct[i]) || car->ct[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: tyre damping ct[%d] (%s) must be zero or positive and "
			        "finite (got %g N*s/m)",
			        i + 1, corner_names[i], car->ct[i]);
		if (!car->strut[i])
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "full car: no strut network at corner %d (%s)", i + 1,
			                  corner_names[i]);
	}
	for (int i = 0; i < 6; ++i)
		if (isd_param_range("full car", what[i], v[i], unit[i], dg))
			return ISD_E_ARG;
	for (int i = 0; i < 4; ++i)
		if (isd_param_range("full car", "unsprung mass mu", car->mu[i], "kg", dg) ||
		    isd_param_range("full car", "tyre stiffness kt", car->kt[i], "N/m", dg) ||
		    isd_param_range("full car", "tyre damping ct", car->ct[i], "N*s/m", dg))
			return ISD_E_ARG;
	return ISD_OK;
}

/* State layout of full.h (body.h's for four corners). */
enum { D1 = 0, T1 = 4, VZ = 8, VT = 9, VP = 10, VU1 = 11, XQ = 15 };

/* The full car as a body (body.h): heave, pitch (nose-up) and roll (right
 * side down) on corners FL, FR, RL, RR at x = (a, a, -b, -b), y = (h, -h,
 * h, -h), the left wheels on track 0, the right ones on track 1. */
enum isd_status isd_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_full_check(car, dg);
	if (st)
		return st;
	double a = car->a, b = car->b, L = a + b, h = car->track / 2;
	const double xs[4] = {a, a, -b, -b}, ys[4] = {h, -h, h, -h};
	struct isd_body bd = {.who = "full car", .k = 3, .e = 0, .N = 4, .p = ISD_FOUT_N,
	                      .names = fout_names, .dims = fout_dims};
	bd.M[0] = car->ms;
	bd.M[4] = car->Iy;
	bd.M[8] = car->Ix;
	for (int i = 0; i < 4; ++i)
		bd.corner[i] = (struct isd_body_corner){
			.J = {1, xs[i], ys[i]}, .mu = car->mu[i], .kt = car->kt[i], .ct = car->ct[i],
			.lag = i < 2 ? 0 : L, .track = (unsigned)(i % 2), .strut = car->strut[i]};
	/* heave, pitch and roll from the attachments, exact for a rigid body */
	struct isd_body_out out[ISD_FOUT_N] = {
		[ISD_FOUT_ZS] = {ISD_BODY_POS, 0, {b / (2 * L), b / (2 * L), a / (2 * L), a / (2 * L)}},
		[ISD_FOUT_PITCH] = {ISD_BODY_POS, 0,
		                    {1 / (2 * L), 1 / (2 * L), -1 / (2 * L), -1 / (2 * L)}},
		[ISD_FOUT_ROLL] = {ISD_BODY_POS, 0,
		                   {1 / (4 * h), -1 / (4 * h), 1 / (4 * h), -1 / (4 * h)}},
		[ISD_FOUT_ACC] = {ISD_BODY_ACC, 0, {0}},
		[ISD_FOUT_PITCH_ACC] = {ISD_BODY_ACC, 1, {0}},
		[ISD_FOUT_ROLL_ACC] = {ISD_BODY_ACC, 2, {0}}};
	for (size_t i = 0; i < 4; ++i) {
		out[ISD_FOUT_DEFL1 + i] = (struct isd_body_out){ISD_BODY_DEFL, i, {0}};
		out[ISD_FOUT_TYRE1 + i] = (struct isd_body_out){ISD_BODY_TYRE, i, {0}};
	}
	bd.out = out;
	return isd_body_sim_model(&bd, md, dg);
}

enum isd_status isd_sim_full(const struct isd_full *car, const struct isd_tracks *tr, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg)
{
	*out = NULL;
	if (!tr || !tr->left || !tr->right)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "full car: simulate needs a %s track",
		                  tr && tr->left ? "right" : "left");
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (st)
		return st;
	const struct isd_road *roads[2] = {tr->left, tr->right};
	st = isd_sim_run(&md, roads, 2, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}
