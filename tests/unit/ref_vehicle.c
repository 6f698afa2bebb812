/* A frozen copy of the six-motion vehicle assembler as it was before the rigid-body
 * assembler (src/core/body.c) replaced it, kept verbatim (only renamed
 * ref_vehicle_sim_model, with the tables and helpers it uses) as an independent
 * reference for test_body (ref_assemblers.h).  Do not update it with the
 * library: it is the reference the new assembler is checked against.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ref_assemblers.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"

static const char *const vout_names[ISD_VOUT_N] = {
        "zs",    "acc",   "pitch", "roll",    "pitch_acc", "roll_acc",
        "defl1", "defl2", "defl3", "defl4",   "tyre1",     "tyre2",
        "tyre3", "tyre4", "yaw",   "yaw_acc", "lat_acc",   "lon_acc"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim vout_dims[ISD_VOUT_N] = {
        {{0, 2, 0, 0, 0}},  {{0, 2, -4, 0, 0}}, {{0, 0, 0, 2, 0}},  {{0, 0, 0, 2, 0}},
        {{0, 0, -4, 2, 0}}, {{0, 0, -4, 2, 0}}, {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},
        {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},  {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}},
        {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}, {{0, 0, 0, 2, 0}},  {{0, 0, -4, 2, 0}},
        {{0, 2, -4, 0, 0}}, {{0, 2, -4, 0, 0}}};

/* Generalised coordinates: zs, theta, phi, zu1..zu4 (forced), X, Y, psi. */
#define NB 7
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
	M[QX + NG * 1] = M[1 + NG * QX] = -msH;
	M[QY + NG * 2] = M[2 + NG * QY] = -msH;
	M[QPSI + NG * 2] = M[2 + NG * QPSI] = -cpy;
}

/* State layout of vehicle.h (as full.h). */
enum { D1 = 0, T1 = 4, VZ = 8, VT = 9, VP = 10, VU1 = 11, XQ = 15 };

/* vehicle.h's equations: q'' = M^-1 f with M the mass matrix plus the
 * struts' inertances (inverted by LAPACK once), f the generalised forces
 * of the strut forces (without inertance) and tyre loads, zero on X, Y,
 * psi.  The first seven rows of M^-1 f give the state derivatives, the
 * last three the lon_acc, lat_acc and yaw_acc outputs. */
enum isd_status ref_vehicle_sim_model(const struct isd_vehicle *v, struct isd_sim_model *md,
                                      struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_vehicle_check(v, NULL, dg);
	if (st)
		return st;
	struct isd_net_real re[4];
	memset(re, 0, sizeof re);
	double *gen = NULL;
	for (int i = 0; i < 4; ++i)
		if ((st = isd_net_realize(v->strut[i], &re[i], dg)))
			goto out;
	size_t nq[4], q0[4], n = XQ, p = ISD_VOUT_N;
	for (int i = 0; i < 4; ++i) {
		nq[i] = re[i].sp.n;
		q0[i] = n;
		n += nq[i];
	}
	if ((st = isd_sim_model_alloc(md, n, p, 4, dg)))
		goto out;
	double a = v->a, e = v->e, L = a + e, h = v->d;
	const double xs[4] = {a, a, -e, -e}, ys[4] = {h, -h, -h, h};
	double dv[4][NB];
	memset(dv, 0, sizeof dv);
	for (int i = 0; i < 4; ++i) {
		dv[i][0] = 1;
		dv[i][1] = xs[i];
		dv[i][2] = ys[i];
		dv[i][3 + i] = -1;
	}
	double Mm[NG * NG], Mi[NG * NG] = {0};
	mass_matrix(v, Mm);
	for (int r = 0; r < NG; ++r)
		Mi[r + NG * r] = 1.0;
	for (int i = 0; i < 4; ++i)
		for (int r = 0; r < NB; ++r)
			for (int c = 0; c < NB; ++c)
				Mm[r + NG * c] += re[i].b_inf * dv[i][r] * dv[i][c];
	int ng = NG, ipiv[NG], info = 0;
	dgesv_(&ng, &ng, Mm, &ng, ipiv, Mi, &ng, &info);
	if (info != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC, "vehicle: singular mass matrix");
		goto out;
	}
	gen = calloc(NB * n, sizeof *gen);
	if (!gen) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "vehicle: out of memory");
		goto out;
	}
	double genw[NB][4] = {{0}};
	double *A = md->A, *Bw = md->Bw, *C = md->C;
	for (int i = 0; i < 4; ++i) {
		size_t di = (size_t)(D1 + i), ti = (size_t)(T1 + i), vui = (size_t)(VU1 + i);
		for (int c = 0; c < NB; ++c) {
			gen[c * n + di] -= dv[i][c] * re[i].k0;
			for (int cc = 0; cc < NB; ++cc)
				gen[c * n + VZ + (size_t)cc] -= dv[i][c] * re[i].c0 * dv[i][cc];
			for (size_t j = 0; j < nq[i]; ++j)
				gen[c * n + q0[i] + j] -= dv[i][c] * re[i].sp.C[j];
		}
		gen[(size_t)(3 + i) * n + ti] -= v->kt[i];
		gen[(size_t)(3 + i) * n + vui] -= v->ct[i];
		genw[3 + i][i] += v->ct[i];
		for (int c = 0; c < NB; ++c)
			A[di + (VZ + (size_t)c) * n] = dv[i][c];
		A[ti + vui * n] = 1.0;
		Bw[ti + (size_t)i * n] = -1.0;
		for (size_t r = 0; r < nq[i]; ++r) {
			for (size_t s = 0; s < nq[i]; ++s)
				A[q0[i] + r + (q0[i] + s) * n] = re[i].sp.A[r + s * nq[i]];
			for (int c = 0; c < NB; ++c)
				A[q0[i] + r + (VZ + (size_t)c) * n] += re[i].sp.B[r] * dv[i][c];
		}
	}
	/* Rows of M^-1 f: accelerations of the 7 forced coordinates into A,
	 * of X, Y, psi into the output rows. */
	static const int out_row[3] = {ISD_VOUT_LON_ACC, ISD_VOUT_LAT_ACC, ISD_VOUT_YAW_ACC};
	for (int r = 0; r < NG; ++r) {
		for (size_t x = 0; x < n; ++x) {
			double s = 0;
			for (int c = 0; c < NB; ++c)
				s += Mi[r + NG * c] * gen[(size_t)c * n + x];
			if (r < NB)
				A[VZ + (size_t)r + x * n] = s;
			else
				C[(size_t)out_row[r - NB] + x * p] = s;
		}
		for (int k = 0; k < 4; ++k) {
			double s = 0;
			for (int c = 0; c < NB; ++c)
				s += Mi[r + NG * c] * genw[c][k];
			if (r < NB)
				Bw[VZ + (size_t)r + (size_t)k * n] = s;
			else
				md->Dw[(size_t)out_row[r - NB] + (size_t)k * p] = s;
		}
	}
	/* Body positions from the attachments z_bi = d_i + delta_i + z_ri,
	 * exact for a rigid body; yaw from zero yaw momentum. */
	double *Dz = md->Dz, *Dw = md->Dw;
	double kyaw = (v->Ixz + v->ms * v->H * v->Ls) / v->I;
	const double wz[4] = {e / (2 * L), e / (2 * L), a / (2 * L), a / (2 * L)};
	const double wp[4] = {1 / (2 * L), 1 / (2 * L), -1 / (2 * L), -1 / (2 * L)};
	const double wr[4] = {1 / (4 * h), -1 / (4 * h), -1 / (4 * h), 1 / (4 * h)};
	for (size_t i = 0; i < 4; ++i) {
		C[ISD_VOUT_ZS + (D1 + i) * p] = C[ISD_VOUT_ZS + (T1 + i) * p] = wz[i];
		Dz[ISD_VOUT_ZS + i * p] = wz[i];
		C[ISD_VOUT_PITCH + (D1 + i) * p] = C[ISD_VOUT_PITCH + (T1 + i) * p] = wp[i];
		Dz[ISD_VOUT_PITCH + i * p] = wp[i];
		C[ISD_VOUT_ROLL + (D1 + i) * p] = C[ISD_VOUT_ROLL + (T1 + i) * p] = wr[i];
		Dz[ISD_VOUT_ROLL + i * p] = wr[i];
		C[ISD_VOUT_YAW + (D1 + i) * p] = C[ISD_VOUT_YAW + (T1 + i) * p] = kyaw * wr[i];
		Dz[ISD_VOUT_YAW + i * p] = kyaw * wr[i];
	}
	for (size_t x = 0; x < n; ++x) {
		C[ISD_VOUT_ACC + x * p] = A[VZ + x * n];
		C[ISD_VOUT_PITCH_ACC + x * p] = A[VT + x * n];
		C[ISD_VOUT_ROLL_ACC + x * p] = A[VP + x * n];
	}
	for (size_t k = 0; k < 4; ++k) {
		Dw[ISD_VOUT_ACC + k * p] = Bw[VZ + k * n];
		Dw[ISD_VOUT_PITCH_ACC + k * p] = Bw[VT + k * n];
		Dw[ISD_VOUT_ROLL_ACC + k * p] = Bw[VP + k * n];
	}
	for (size_t i = 0; i < 4; ++i) {
		C[ISD_VOUT_DEFL1 + i + (D1 + i) * p] = 1.0;
		C[ISD_VOUT_TYRE1 + i + (T1 + i) * p] = v->kt[i];
		C[ISD_VOUT_TYRE1 + i + (VU1 + i) * p] = v->ct[i];
		Dw[ISD_VOUT_TYRE1 + i + i * p] = -v->ct[i];
	}
	md->lag[2] = md->lag[3] = L;
	md->track[0] = 0;
	md->track[1] = 1;
	md->track[2] = 2;
	md->track[3] = 3;
	md->names = vout_names;
	md->dims = vout_dims;
out:
	free(gen);
	for (int i = 0; i < 4; ++i)
		isd_net_real_fini(&re[i]);
	if (st)
		isd_sim_model_fini(md);
	return st;
}
