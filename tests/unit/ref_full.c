/* A frozen copy of the full car assembler as it was before the rigid-body
 * assembler (src/core/body.c) replaced it, kept verbatim (only renamed
 * ref_full_sim_model, with the tables and helpers it uses) as an independent
 * reference for test_body (ref_assemblers.h).  Do not update it with the
 * library: it is the reference the new assembler is checked against.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ref_assemblers.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"

static const char *const fout_names[ISD_FOUT_N] = {
        "zs",    "acc",   "pitch", "roll",  "pitch_acc", "roll_acc", "defl1",
        "defl2", "defl3", "defl4", "tyre1", "tyre2",     "tyre3",    "tyre4"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim fout_dims[ISD_FOUT_N] = {
        {{0, 2, 0, 0, 0}},  {{0, 2, -4, 0, 0}}, {{0, 0, 0, 2, 0}},  {{0, 0, 0, 2, 0}},
        {{0, 0, -4, 2, 0}}, {{0, 0, -4, 2, 0}}, {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},
        {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},  {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}},
        {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}};

/* State layout of full.h. */
enum { D1 = 0, T1 = 4, VZ = 8, VT = 9, VP = 10, VU1 = 11, XQ = 15 };
#define NG 7 /* generalised coordinates zs, theta, phi, zu1..zu4 */

/* full.h's equations in its coordinates: the mass matrix with the
 * struts' inertances, inverted by LAPACK, times the generalised forces of
 * the strut forces (without inertance) and the tyre loads. */
enum isd_status ref_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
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
