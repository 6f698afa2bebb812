/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/vehicle.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/body.h"
#include "isd/linalg.h"
#include "isd/units.h"

#define GRAV   9.80665 /* standard gravity, m/s^2 */
#define TWO_PI 6.283185307179586476925286766559

static const char *const vout_names[ISD_VOUT_N] = {
        "zs",    "acc",   "pitch", "roll",    "pitch_acc", "roll_acc",
        "defl1", "defl2", "defl3", "defl4",   "tyre1",     "tyre2",
        "tyre3", "tyre4", "yaw",   "yaw_acc", "lat_acc",   "lon_acc"};
static const struct isd_dim vout_dims[ISD_VOUT_N] = {
        ISD_DIM_LENGTH,  ISD_DIM_ACC, ISD_DIM_ANGLE,  ISD_DIM_ANGLE,
        ISD_DIM_ANGULAR_ACC, ISD_DIM_ANGULAR_ACC, ISD_DIM_LENGTH,  ISD_DIM_LENGTH,
        ISD_DIM_LENGTH,  ISD_DIM_LENGTH,  ISD_DIM_FORCE, ISD_DIM_FORCE,
        ISD_DIM_FORCE, ISD_DIM_FORCE, ISD_DIM_ANGLE,  ISD_DIM_ANGULAR_ACC,
        ISD_DIM_ACC, ISD_DIM_ACC};
static const char *const corner_names[4] = {"front-left", "front-right", "rear-right", "rear-left"};
/* Paper corner i is full.h corner full_of[i]. */
static const int full_of[4] = {0, 1, 3, 2};

const char *isd_vout_name(enum isd_vout o)
{
	return (unsigned)o < ISD_VOUT_N ? vout_names[o] : "?";
}

const char *isd_zs_at_name(enum isd_zs_at z)
{
	static const char *const names[] = {"body", "R"};
	return (unsigned)z <= ISD_ZS_AT_R ? names[z] : "?";
}

const char *isd_paper_kind_name(enum isd_paper_kind k)
{
	static const char *const names[] = {"periodic", "humps", "coupled"};
	return (unsigned)k <= ISD_PAPER_COUPLED ? names[k] : "?";
}

/* Append a warning to rep (NULL: none kept), dropping those beyond
 * ISD_VEHICLE_MAXWARN. */
__attribute__((format(printf, 2, 3))) static void warnf(struct isd_vehicle_report *rep,
                                                        const char *fmt, ...)
{
	if (!rep || rep->nwarn >= ISD_VEHICLE_MAXWARN)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(rep->warn[rep->nwarn++], sizeof rep->warn[0], fmt, ap);
	va_end(ap);
}

/* Generalised coordinates: zs, theta, phi, zu1..zu4 (forced), X, Y, psi. */
#define NG 10
enum { QX = 7, QY = 8, QPSI = 9 };

/* The mass matrix of vehicle.h without strut inertance, column-major NG*NG. */
static void mass_matrix(const struct isd_vehicle *v, double *M)
{
	memset(M, 0, NG * NG * sizeof *M);
	double msH = v->ms * v->H, cpy = v->Ixz + v->ms * v->H * v->Ls;
	const double dg[NG] = {v->ms,
	                       v->Iy + msH * v->H,
	                       v->Ix + msH * v->H,
	                       v->mu[0],
	                       v->mu[1],
	                       v->mu[2],
	                       v->mu[3],
	                       v->m,
	                       v->m,
	                       v->I};
	for (int i = 0; i < NG; ++i)
		M[i + NG * i] = dg[i];
	if (v->zs_at == ISD_ZS_AT_R) {
		/* the body's centre of mass heaves by zs + Ls theta */
		M[1 + NG * 1] += v->ms * v->Ls * v->Ls;
		M[0 + NG * 1] = M[1 + NG * 0] = v->ms * v->Ls;
	}
	M[QX + NG * 1] = M[1 + NG * QX] = -msH;
	M[QY + NG * 2] = M[2 + NG * QY] = -msH;
	M[QPSI + NG * 2] = M[2 + NG * QPSI] = -cpy;
}

enum isd_status isd_vehicle_check(const struct isd_vehicle *v, struct isd_vehicle_report *rep,
                                  struct isd_diag *dg)
{
	if (rep)
		memset(rep, 0, sizeof *rep);
	static const char *const what[] = {
	        "vehicle mass m",        "body mass ms",        "body roll inertia Ix",
	        "body pitch inertia Iy", "body yaw inertia Iz", "vehicle yaw inertia I",
	        "front distance a",      "rear distance e",     "half tread d"};
	static const char *const unit[] = {"kg",     "kg", "kg*m^2", "kg*m^2", "kg*m^2",
	                                   "kg*m^2", "m",  "m",      "m"};
	const double x[] = {v->m, v->ms, v->Ix, v->Iy, v->Iz, v->I, v->a, v->e, v->d};
	for (int i = 0; i < 9; ++i)
		if (!isfinite(x[i]) || !(x[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: %s must be positive and finite (got %g %s)",
			                  what[i], x[i], unit[i]);
	for (int i = 0; i < 9; ++i)
		if (isd_param_range("vehicle", what[i], x[i], unit[i], dg))
			return ISD_E_ARG;
	if (!isfinite(v->H) || v->H < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "vehicle: roll centre height H must be zero or positive and "
		                  "finite (got %g m)",
		                  v->H);
	if (!isfinite(v->Ls))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "vehicle: centre of mass distance Ls must be finite (got %g m)",
		                  v->Ls);
	if (!isfinite(v->Ixz))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "vehicle: product of inertia Ixz must be finite (got %g kg*m^2)",
		                  v->Ixz);
	for (int i = 0; i < 4; ++i) {
		if (!isfinite(v->mu[i]) || !(v->mu[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: unsprung mass mu%d (%s) must be positive and "
			                  "finite (got %g kg)",
			                  i + 1, corner_names[i], v->mu[i]);
		if (!isfinite(v->kt[i]) || !(v->kt[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: tyre stiffness kt%d (%s) must be positive and "
			                  "finite (got %g N/m)",
			                  i + 1, corner_names[i], v->kt[i]);
		if (!isfinite(v->ct[i]) || v->ct[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "vehicle: tyre damping ct%d (%s) must be zero or positive "
			        "and finite (got %g N*s/m)",
			        i + 1, corner_names[i], v->ct[i]);
		if (!v->strut[i])
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: no strut network at corner %d (%s)", i + 1,
			                  corner_names[i]);
	}
	if ((unsigned)v->zs_at > ISD_ZS_AT_R)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "vehicle: unknown zs_at %d",
		                  (int)v->zs_at);
	/* axle distances from the body's centre of mass */
	double a_cm = v->a, e_cm = v->e;
	if (v->zs_at == ISD_ZS_AT_R) {
		a_cm = v->a - v->Ls;
		e_cm = v->e + v->Ls;
		if (!(a_cm > 0 && e_cm > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: with zs at R the body's centre of mass, Ls "
			                  "ahead of R, must lie between the axles: Ls must be "
			                  "between -e and a (got Ls = %g m, a = %g m, e = %g m)",
			                  v->Ls, v->a, v->e);
	}
	double msH = v->ms * v->H, cpy = v->Ixz + msH * v->Ls;
	double roll_eff = v->Ix + msH * v->H - msH * msH / v->m - cpy * cpy / v->I;
	if (rep) {
		rep->roll_eff = roll_eff;
		rep->mass_sum = v->ms + v->mu[0] + v->mu[1] + v->mu[2] + v->mu[3];
	}
	if (v->Ix * v->Iz <= v->Ixz * v->Ixz)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "vehicle: the body inertia is indefinite: Ix Iz < Ixz^2 (Ix = %g "
		                  "kg*m^2, Iz = %g kg*m^2, Ixz = %g kg*m^2)",
		                  v->Ix, v->Iz, v->Ixz);
	double M[NG * NG];
	mass_matrix(v, M);
	if (isd_la_cholesky(NG, M, NULL))
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "vehicle: the mass matrix is not positive definite: the roll inertia left "
		        "to the body, Ix + ms H^2 - (ms H)^2/m - (Ixz + ms H Ls)^2/I = %g kg*m^2, "
		        "or the pitch inertia Iy + ms H^2 - (ms H)^2/m = %g kg*m^2 is not positive "
		        "(Ix = %g kg*m^2, Iy = %g kg*m^2, I = %g kg*m^2, Ixz = %g kg*m^2, "
		        "H = %g m, Ls = %g m, m = %g kg)",
		        roll_eff, v->Iy + msH * v->H - msH * msH / v->m, v->Ix, v->Iy, v->I, v->Ixz,
		        v->H, v->Ls, v->m);
	if (!rep)
		return ISD_OK;
	if (fabs(v->m - rep->mass_sum) > ISD_VEHICLE_MASS_RTOL * v->m)
		warnf(rep,
		      "vehicle mass m = %g kg differs from ms + mu1 + mu2 + mu3 + mu4 = %g kg "
		      "by %+.3g%%",
		      v->m, rep->mass_sum, 100 * (v->m - rep->mass_sum) / rep->mass_sum);
	if (v->I < v->Iz)
		warnf(rep,
		      "vehicle yaw inertia I = %g kg*m^2 is less than the body's Iz = %g kg*m^2",
		      v->I, v->Iz);
	double L = v->a + v->e;
	for (int i = 0; i < 4; ++i) {
		double share = v->ms * (i < 2 ? e_cm : a_cm) / (2 * L);
		double k = isd_net_static_stiffness(v->strut[i]);
		rep->k_static[i] = k;
		rep->sag[i] = k > 0 ? share * GRAV / k : INFINITY;
		if (!(k > 0))
			warnf(rep, "corner %d (%s): the strut has no static stiffness", i + 1,
			      corner_names[i]);
		else if (rep->sag[i] > ISD_VEHICLE_SAG_WARN)
			warnf(rep,
			      "corner %d (%s): static sag %.3g m (body share %.4g kg over the "
			      "strut's static stiffness %.4g N/m) exceeds %g m",
			      i + 1, corner_names[i], rep->sag[i], share, k, ISD_VEHICLE_SAG_WARN);
	}
	return ISD_OK;
}

void isd_vehicle_to_full(const struct isd_vehicle *v, struct isd_full *car)
{
	memset(car, 0, sizeof *car);
	car->ms = v->ms;
	car->Ix = v->Ix;
	car->Iy = v->Iy;
	double shift = v->zs_at == ISD_ZS_AT_R ? v->Ls : 0.0;
	car->a = v->a - shift;
	car->b = v->e + shift;
	car->track = 2 * v->d;
	for (int i = 0; i < 4; ++i) {
		int j = full_of[i];
		car->mu[j] = v->mu[i];
		car->kt[j] = v->kt[i];
		car->ct[j] = v->ct[i];
		car->strut[j] = v->strut[i];
	}
}

/* The base mass matrix of the body (body.h) over (zs, theta, phi, X, Y,
 * psi): mass_matrix() without the wheels, which the corners carry. */
static void body_mass(const struct isd_vehicle *v, double *Mb)
{
	static const int coord[6] = {0, 1, 2, QX, QY, QPSI};
	double M[NG * NG];
	mass_matrix(v, M);
	for (int c = 0; c < 6; ++c)
		for (int r = 0; r < 6; ++r)
			Mb[r + 6 * c] = M[coord[r] + NG * coord[c]];
}

/* vehicle.h's equations as a body (body.h): heave, pitch, roll forced by
 * the struts, X, Y, psi the extra coordinates (no force: their
 * accelerations are the lon_acc, lat_acc and yaw_acc outputs).  Corners in
 * the paper's order at x = (a, a, -e, -e), y = (d, -d, -d, d); 1 and 4 on
 * the left track, 2 and 3 on the right. */
enum isd_status isd_vehicle_sim_model(const struct isd_vehicle *v, struct isd_sim_model *md,
                                      struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_vehicle_check(v, NULL, dg);
	if (st)
		return st;
	double a = v->a, e = v->e, L = a + e, h = v->d;
	const double xs[4] = {a, a, -e, -e}, ys[4] = {h, -h, -h, h};
	static const unsigned side[4] = {0, 1, 1, 0};
	struct isd_body bd = {.who = "vehicle", .k = 3, .e = 3, .N = 4, .p = ISD_VOUT_N,
	                      .names = vout_names, .dims = vout_dims};
	body_mass(v, bd.M);
	for (int i = 0; i < 4; ++i)
		bd.corner[i] = (struct isd_body_corner){
			.J = {1, xs[i], ys[i]}, .mu = v->mu[i], .kt = v->kt[i], .ct = v->ct[i],
			.lag = i < 2 ? 0 : L, .track = side[i], .strut = v->strut[i]};
	/* Body positions from the attachments, exact for a rigid body; yaw
	 * from zero yaw momentum, (Ixz + ms H Ls)/I times roll. */
	double kyaw = (v->Ixz + v->ms * v->H * v->Ls) / v->I;
	const double wr[4] = {1 / (4 * h), -1 / (4 * h), -1 / (4 * h), 1 / (4 * h)};
	struct isd_body_out out[ISD_VOUT_N] = {
		[ISD_VOUT_ZS] = {ISD_BODY_POS, 0, {e / (2 * L), e / (2 * L), a / (2 * L), a / (2 * L)}},
		[ISD_VOUT_PITCH] = {ISD_BODY_POS, 0,
		                    {1 / (2 * L), 1 / (2 * L), -1 / (2 * L), -1 / (2 * L)}},
		[ISD_VOUT_ROLL] = {ISD_BODY_POS, 0, {wr[0], wr[1], wr[2], wr[3]}},
		[ISD_VOUT_YAW] = {ISD_BODY_POS, 0,
		                  {kyaw * wr[0], kyaw * wr[1], kyaw * wr[2], kyaw * wr[3]}},
		[ISD_VOUT_ACC] = {ISD_BODY_ACC, 0, {0}},
		[ISD_VOUT_PITCH_ACC] = {ISD_BODY_ACC, 1, {0}},
		[ISD_VOUT_ROLL_ACC] = {ISD_BODY_ACC, 2, {0}},
		[ISD_VOUT_LON_ACC] = {ISD_BODY_EXTRA_ACC, 0, {0}},
		[ISD_VOUT_LAT_ACC] = {ISD_BODY_EXTRA_ACC, 1, {0}},
		[ISD_VOUT_YAW_ACC] = {ISD_BODY_EXTRA_ACC, 2, {0}}};
	for (size_t i = 0; i < 4; ++i) {
		out[ISD_VOUT_DEFL1 + i] = (struct isd_body_out){ISD_BODY_DEFL, i, {0}};
		out[ISD_VOUT_TYRE1 + i] = (struct isd_body_out){ISD_BODY_TYRE, i, {0}};
	}
	bd.out = out;
	return isd_body_sim_model(&bd, md, dg);
}

enum isd_status isd_sim_vehicle_corners(const struct isd_vehicle *v,
                                        struct isd_road *const roads[4], double V,
                                        const struct isd_sim_opts *o, struct isd_run **out,
                                        struct isd_diag *dg)
{
	*out = NULL;
	for (int i = 0; i < 4; ++i)
		if (!roads[i])
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "vehicle: simulate needs a road under corner %d (%s)",
			                  i + 1, corner_names[i]);
	struct isd_sim_model md;
	enum isd_status st = isd_vehicle_sim_model(v, &md, dg);
	if (st)
		return st;
	/* each corner its own road */
	for (unsigned i = 0; i < 4; ++i)
		md.track[i] = i;
	const struct isd_road *r[4] = {roads[0], roads[1], roads[2], roads[3]};
	st = isd_sim_run(&md, r, 4, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_sim_vehicle(const struct isd_vehicle *v, const struct isd_tracks *tr, double V,
                                const struct isd_sim_opts *o, struct isd_run **out,
                                struct isd_diag *dg)
{
	*out = NULL;
	if (!tr || !tr->left || !tr->right)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "vehicle: simulate needs a %s track",
		                  tr && tr->left ? "right" : "left");
	struct isd_road *r[4] = {tr->left, tr->right, tr->right, tr->left};
	return isd_sim_vehicle_corners(v, r, V, o, out, dg);
}

/* ---- the paper's data ---- */

/* k1 || c1, or that in series with k2 || b || c2; a new reference. */
static enum isd_status paper_strut(double k1, double c1, double k2, double b, double c2, bool isd,
                                   struct isd_net **out, struct isd_diag *dg)
{
	*out = NULL;
	struct isd_net *e[5] = {NULL}, *s1 = NULL, *s2 = NULL;
	enum isd_status st;
	if ((st = isd_net_spring(k1, &e[0], dg)) || (st = isd_net_damper(c1, &e[1], dg)) ||
	    (st = isd_net_parallel(e, 2, &s1, dg)))
		goto out;
	if (!isd) {
		*out = s1;
		s1 = NULL;
		goto out;
	}
	if ((st = isd_net_spring(k2, &e[2], dg)) || (st = isd_net_inerter(b, &e[3], dg)) ||
	    (st = isd_net_damper(c2, &e[4], dg)) || (st = isd_net_parallel(e + 2, 3, &s2, dg)))
		goto out;
	struct isd_net *ser[2] = {s1, s2};
	st = isd_net_series(ser, 2, out, dg);
out:
	for (int i = 0; i < 5; ++i)
		isd_net_unref(e[i]);
	isd_net_unref(s1);
	isd_net_unref(s2);
	return st;
}

enum isd_status isd_vehicle_paper_data(struct isd_vehicle *v, bool corrected, bool isd,
                                       struct isd_diag *dg)
{
	memset(v, 0, sizeof *v);
	v->m = 1500;
	v->ms = 1342;
	v->mu[0] = v->mu[1] = 90;
	v->mu[2] = v->mu[3] = 70;
	v->Ix = 521;
	v->Iy = 2436;
	v->Iz = 2120;
	v->I = 2414;
	v->Ixz = 1165;
	v->H = 0.083;
	v->Ls = 0.12;
	v->a = 1.219;
	v->e = 1.252;
	v->d = 0.72;
	for (int i = 0; i < 4; ++i)
		v->kt[i] = 150e3;
	if (corrected) {
		v->Ixz = 116.5;
		v->m = v->ms + v->mu[0] + v->mu[1] + v->mu[2] + v->mu[3];
	}
	struct isd_net *f = NULL, *r = NULL;
	enum isd_status st;
	if ((st = paper_strut(19e3, 0.897e3, 10e3, 153, 1.194e3, isd, &f, dg)) ||
	    (st = paper_strut(14.7e3, 0.769e3, 10e3, 136, 1.068e3, isd, &r, dg))) {
		isd_net_unref(f);
		return st;
	}
	v->strut[0] = f;
	v->strut[1] = isd_net_ref(f);
	v->strut[2] = r;
	v->strut[3] = isd_net_ref(r);
	return ISD_OK;
}

void isd_vehicle_fini(struct isd_vehicle *v)
{
	if (!v)
		return;
	for (int i = 0; i < 4; ++i) {
		isd_net_unref(v->strut[i]);
		v->strut[i] = NULL;
	}
}

/* ---- the paper's roads ---- */

void isd_paper_road_init(struct isd_paper_road *p)
{
	memset(p, 0, sizeof *p);
	p->A1 = p->A2 = 0.03;
	p->w1 = 7.9;
	p->w2 = 20.3 + 10;
	p->A = 0.015;
	p->l1 = p->l2 = 0.5;
	p->L = 6;
	p->count = 3;
	p->side = ISD_PSIDE_LEFT;
	p->shift = 0;
}

/* The fitting periodic road of one corner: s metres further along the
 * road (a delay s/V), and, for a literal rear corner, built ahead by the
 * model's delay tau with the phase tau added. */
static enum isd_status paper_sines(const struct isd_paper_road *p, double s, bool rear_literal,
                                   double tau, double V, struct isd_road **out, struct isd_diag *dg)
{
	double amp[2] = {p->A1, p->A2}, f[2], ph[2];
	const double w[2] = {p->hz ? TWO_PI * p->w1 : p->w1, p->hz ? TWO_PI * p->w2 : p->w2};
	for (int j = 0; j < 2; ++j) {
		f[j] = w[j] / TWO_PI;
		ph[j] = -w[j] * s / V + (rear_literal ? w[j] * tau + tau : 0.0);
	}
	return isd_road_sines(amp, f, ph, 2, ISD_ROAD_TIME, out, dg);
}

enum isd_status isd_paper_roads(const struct isd_paper_road *p, enum isd_paper_kind kind, double wb,
                                double V, struct isd_road *roads[4], struct isd_diag *dg)
{
	for (int i = 0; i < 4; ++i)
		roads[i] = NULL;
	if (!isfinite(V) || !(V > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "paper road: speed must be positive and finite (got %g m/s)", V);
	if (!isfinite(wb) || !(wb > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "paper road: wheelbase must be positive and finite (got %g m)",
		                  wb);
	if ((unsigned)kind > ISD_PAPER_COUPLED)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "paper road: unknown kind %d",
		                  (int)kind);
	if ((unsigned)p->side > ISD_PSIDE_SHIFT)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "paper road: unknown side %d",
		                  (int)p->side);
	if (!isfinite(p->shift) || p->shift < 0)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "paper road: shift must be zero or positive and finite (got %g m)",
		        p->shift);
	double tau = wb / V;
	enum isd_status st = ISD_OK;
	for (int i = 0; i < 4 && !st; ++i) {
		bool right = i == 1 || i == 2, rear = i >= 2;
		if (right && p->side == ISD_PSIDE_LEFT) {
			st = isd_road_step(0, 0, ISD_ROAD_SPACE, &roads[i], dg);
			continue;
		}
		double s = right && p->side == ISD_PSIDE_SHIFT ? p->shift : 0.0;
		struct isd_road *sn = NULL, *hm = NULL;
		if (kind != ISD_PAPER_HUMPS)
			st = paper_sines(p, s, rear && p->phase, tau, V, &sn, dg);
		if (!st && kind != ISD_PAPER_PERIODIC)
			st = isd_road_humps(p->A, p->l1, p->l2, p->L, p->count, s, &hm, dg);
		if (!st) {
			if (sn && hm)
				st = isd_road_add(sn, hm, &roads[i], dg);
			else
				roads[i] = isd_road_ref(sn ? sn : hm);
		}
		isd_road_unref(sn);
		isd_road_unref(hm);
	}
	if (st)
		for (int i = 0; i < 4; ++i) {
			isd_road_unref(roads[i]);
			roads[i] = NULL;
		}
	return st;
}
