/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/full.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/h2.h"
#include "isd/linalg.h"
#include "isd/matfun.h"
#include "isd/units.h"

static const char *const fout_names[ISD_FOUT_N] = {
        "zs",    "acc",   "pitch", "roll",  "pitch_acc", "roll_acc", "defl1",
        "defl2", "defl3", "defl4", "tyre1", "tyre2",     "tyre3",    "tyre4"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim fout_dims[ISD_FOUT_N] = {
        {{0, 2, 0, 0, 0}},  {{0, 2, -4, 0, 0}}, {{0, 0, 0, 2, 0}},  {{0, 0, 0, 2, 0}},
        {{0, 0, -4, 2, 0}}, {{0, 0, -4, 2, 0}}, {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},
        {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},  {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}},
        {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}};
static const char *const corner_names[4] = {"front-left", "front-right", "rear-left", "rear-right"};

const char *isd_fout_name(enum isd_fout o)
{
	return (unsigned)o < ISD_FOUT_N ? fout_names[o] : "?";
}

const char *isd_full_input_name(enum isd_full_input in)
{
	static const char *const names[] = {"both", "left", "right", "anti"};
	return (unsigned)in <= ISD_FIN_ANTI ? names[in] : "?";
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

/* State layout of full.h. */
enum { D1 = 0, T1 = 4, VZ = 8, VT = 9, VP = 10, VU1 = 11, XQ = 15 };
#define NG 7 /* generalised coordinates zs, theta, phi, zu1..zu4 */

/* full.h's equations in its coordinates: the mass matrix with the
 * struts' inertances, inverted by LAPACK, times the generalised forces of
 * the strut forces (without inertance) and the tyre loads. */
enum isd_status isd_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_full_check(car, dg);
	if (st)
		return st;
	struct isd_net_real re[4];
	memset(re, 0, sizeof re);
	double *gen = NULL;
	for (int i = 0; i < 4; ++i)
		if ((st = isd_net_realize(car->strut[i], &re[i], dg)))
			goto out;
	size_t nq[4], q0[4], n = XQ, p = ISD_FOUT_N;
	for (int i = 0; i < 4; ++i) {
		nq[i] = re[i].sp.n;
		q0[i] = n;
		n += nq[i];
	}
	if ((st = isd_sim_model_alloc(md, n, p, 4, dg)))
		goto out;
	double a = car->a, b = car->b, L = a + b, h = car->track / 2;
	const double xs[4] = {a, a, -b, -b}, ys[4] = {h, -h, h, -h};
	double dv[4][NG];
	memset(dv, 0, sizeof dv);
	for (int i = 0; i < 4; ++i) {
		dv[i][0] = 1;
		dv[i][1] = xs[i];
		dv[i][2] = ys[i];
		dv[i][3 + i] = -1;
	}

	/* M = diag(ms, Iy, Ix, mu_1..4) + sum b_i d_i d_i^T, inverted. */
	double Mm[NG * NG] = {0}, Mi[NG * NG] = {0};
	const double md0[NG] = {car->ms,    car->Iy,    car->Ix,   car->mu[0],
	                        car->mu[1], car->mu[2], car->mu[3]};
	for (int r = 0; r < NG; ++r) {
		Mm[r + NG * r] = md0[r];
		Mi[r + NG * r] = 1.0;
	}
	for (int i = 0; i < 4; ++i)
		for (int r = 0; r < NG; ++r)
			for (int c = 0; c < NG; ++c)
				Mm[r + NG * c] += re[i].b_inf * dv[i][r] * dv[i][c];
	int ng = NG, ipiv[NG], info = 0;
	dgesv_(&ng, &ng, Mm, &ng, ipiv, Mi, &ng, &info);
	if (info != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC, "full car: singular mass matrix");
		goto out;
	}
	/* gen[c][x]: generalised force c per unit state x; genw[c][k] per unit
	 * road velocity k. */
	gen = calloc(NG * n, sizeof *gen);
	if (!gen) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
		goto out;
	}
	double genw[NG][4] = {{0}};
	double *A = md->A, *Bw = md->Bw, *C = md->C;
	for (int i = 0; i < 4; ++i) {
		size_t di = (size_t)(D1 + i), ti = (size_t)(T1 + i), vui = (size_t)(VU1 + i);
		for (int c = 0; c < NG; ++c) {
			/* strut force G_i = k0 d_i + c0 d_i' + C_q q_i, d_i' = d_i . v */
			gen[c * n + di] -= dv[i][c] * re[i].k0;
			for (int cc = 0; cc < NG; ++cc)
				gen[c * n + VZ + (size_t)cc] -= dv[i][c] * re[i].c0 * dv[i][cc];
			for (size_t j = 0; j < nq[i]; ++j)
				gen[c * n + q0[i] + j] -= dv[i][c] * re[i].sp.C[j];
		}
		/* tyre load P_i = kt delta_i + ct (zui' - w_i) on wheel row 3 + i */
		gen[(size_t)(3 + i) * n + ti] -= car->kt[i];
		gen[(size_t)(3 + i) * n + vui] -= car->ct[i];
		genw[3 + i][i] += car->ct[i];
		/* kinematics */
		for (int c = 0; c < NG; ++c)
			A[di + (VZ + (size_t)c) * n] = dv[i][c];
		A[ti + vui * n] = 1.0;
		Bw[ti + (size_t)i * n] = -1.0;
		/* strut states q' = A_q q + B_q d_i' */
		for (size_t r = 0; r < nq[i]; ++r) {
			for (size_t s = 0; s < nq[i]; ++s)
				A[q0[i] + r + (q0[i] + s) * n] = re[i].sp.A[r + s * nq[i]];
			for (int c = 0; c < NG; ++c)
				A[q0[i] + r + (VZ + (size_t)c) * n] += re[i].sp.B[r] * dv[i][c];
		}
	}
	for (int r = 0; r < NG; ++r) {
		for (size_t x = 0; x < n; ++x) {
			double s = 0;
			for (int c = 0; c < NG; ++c)
				s += Mi[r + NG * c] * gen[(size_t)c * n + x];
			A[VZ + (size_t)r + x * n] = s;
		}
		for (int k = 0; k < 4; ++k) {
			double s = 0;
			for (int c = 0; c < NG; ++c)
				s += Mi[r + NG * c] * genw[c][k];
			Bw[VZ + (size_t)r + (size_t)k * n] = s;
		}
	}
	/* Outputs.  z_bi = d_i + delta_i + z_ri. */
	double *Dz = md->Dz, *Dw = md->Dw;
	const double wz[4] = {b / (2 * L), b / (2 * L), a / (2 * L), a / (2 * L)};
	const double wp[4] = {1 / (2 * L), 1 / (2 * L), -1 / (2 * L), -1 / (2 * L)};
	const double wr[4] = {1 / (4 * h), -1 / (4 * h), 1 / (4 * h), -1 / (4 * h)};
	for (size_t i = 0; i < 4; ++i) {
		C[ISD_FOUT_ZS + (D1 + i) * p] = C[ISD_FOUT_ZS + (T1 + i) * p] = wz[i];
		Dz[ISD_FOUT_ZS + i * p] = wz[i];
		C[ISD_FOUT_PITCH + (D1 + i) * p] = C[ISD_FOUT_PITCH + (T1 + i) * p] = wp[i];
		Dz[ISD_FOUT_PITCH + i * p] = wp[i];
		C[ISD_FOUT_ROLL + (D1 + i) * p] = C[ISD_FOUT_ROLL + (T1 + i) * p] = wr[i];
		Dz[ISD_FOUT_ROLL + i * p] = wr[i];
	}
	for (size_t x = 0; x < n; ++x) {
		C[ISD_FOUT_ACC + x * p] = A[VZ + x * n];
		C[ISD_FOUT_PITCH_ACC + x * p] = A[VT + x * n];
		C[ISD_FOUT_ROLL_ACC + x * p] = A[VP + x * n];
	}
	for (size_t k = 0; k < 4; ++k) {
		Dw[ISD_FOUT_ACC + k * p] = Bw[VZ + k * n];
		Dw[ISD_FOUT_PITCH_ACC + k * p] = Bw[VT + k * n];
		Dw[ISD_FOUT_ROLL_ACC + k * p] = Bw[VP + k * n];
	}
	for (size_t i = 0; i < 4; ++i) {
		C[ISD_FOUT_DEFL1 + i + (D1 + i) * p] = 1.0;
		C[ISD_FOUT_TYRE1 + i + (T1 + i) * p] = car->kt[i];
		C[ISD_FOUT_TYRE1 + i + (VU1 + i) * p] = car->ct[i];
		Dw[ISD_FOUT_TYRE1 + i + i * p] = -car->ct[i];
	}
	md->lag[2] = md->lag[3] = L;
	md->track[1] = md->track[3] = 1;
	md->names = fout_names;
	md->dims = fout_dims;
out:
	free(gen);
	for (int i = 0; i < 4; ++i)
		isd_net_real_fini(&re[i]);
	if (st)
		isd_sim_model_fini(md);
	return st;
}

/* The analyses: the one linear analysis over the model (lti.h), which
 * eliminates the warp through the model's invariant. */

enum isd_status isd_full_poles(const struct isd_full *car, struct isd_mode *v, size_t cap,
                               size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_poles(&md, v, cap, n, dg);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_full_modes(const struct isd_full *car, struct isd_table **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_modes(&md, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

/* Weight of the left and right tracks for each input selection. */
static enum isd_status input_weights(enum isd_full_input in, double wt[2], struct isd_diag *dg)
{
	static const double w[][2] = {{1, 1}, {1, 0}, {0, 1}, {1, -1}};
	if ((int)in < 0 || (size_t)in >= sizeof w / sizeof w[0])
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "full car: unknown road input %d",
		                  (int)in);
	wt[0] = w[in][0];
	wt[1] = w[in][1];
	return ISD_OK;
}

enum isd_status isd_full_freq(const struct isd_full *car, double V, enum isd_full_input in,
                              const double *w, size_t n, double *const re[ISD_FOUT_N],
                              double *const im[ISD_FOUT_N], struct isd_diag *dg)
{
	double wt[2];
	struct isd_sim_model md;
	enum isd_status st = input_weights(in, wt, dg);
	if (st || (st = isd_full_sim_model(car, &md, dg)))
		return st;
	double *buf = malloc(2 * ISD_FOUT_N * (n ? n : 1) * sizeof *buf);
	if (!buf)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
	else if (!(st = isd_lti_freq(&md, V, wt, w, n, buf, buf + ISD_FOUT_N * n, dg)))
		for (size_t o = 0; o < ISD_FOUT_N; ++o) {
			if (re[o])
				memcpy(re[o], buf + o * n, n * sizeof *buf);
			if (im[o])
				memcpy(im[o], buf + (ISD_FOUT_N + o) * n, n * sizeof *buf);
		}
	free(buf);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_full_response(const struct isd_full *car, double V, enum isd_full_input in,
                                  const double *w, size_t n, struct isd_table **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	double wt[2];
	struct isd_sim_model md;
	enum isd_status st = input_weights(in, wt, dg);
	if (st || (st = isd_full_sim_model(car, &md, dg)))
		return st;
	st = isd_lti_response(&md, V, wt, w, n, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_full_rms(const struct isd_full *car, double V, double kappa, double rho,
                             struct isd_full_rms *out, struct isd_diag *dg)
{
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st) {
		struct isd_lti_road road = {V, kappa, rho, ISD_WEIGHT_NONE, 0};
		char reason[ISD_FOUT_N + 1][ISD_LTI_REASON];
		double J[ISD_FOUT_N + 1];
		st = isd_lti_rms(&md, &road, J, reason, dg);
		for (int o = 0; o < ISD_FOUT_N; ++o) {
			out->J[o] = J[o];
			memcpy(out->reason[o], reason[o], sizeof out->reason[o]);
		}
	}
	isd_sim_model_fini(&md);
	return st;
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
