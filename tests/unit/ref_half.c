/* A frozen copy of the half car assembler as it was before the rigid-body
 * assembler (src/core/body.c) replaced it, kept verbatim (only renamed
 * ref_half_sim_model, with the tables and helpers it uses) as an independent
 * reference for test_body (ref_assemblers.h).  Do not update it with the
 * library: it is the reference the new assembler is checked against.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ref_assemblers.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"

static const char *const hout_names[ISD_HOUT_N] = {"zs",     "pitch",  "acc",    "pitch_acc",
                                                   "defl_f", "defl_r", "tyre_f", "tyre_r"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim hout_dims[ISD_HOUT_N] = {
	{{0, 2, 0, 0, 0}},  {{0, 0, 0, 2, 0}}, {{0, 2, -4, 0, 0}}, {{0, 0, -4, 2, 0}},
	{{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}}, {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}};

enum { DF, DR, TF, TR, VZ, VT, VUF, VUR, XQ };

/* PHYSICS.md §7 in the coordinates of half.h: the mass matrix with the
 * struts' inertances, inverted by LAPACK, times the generalised forces of
 * the strut forces (without inertance) and the tyre loads. */
enum isd_status ref_half_sim_model(const struct isd_half *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_half_check(car, dg);
	if (st)
		return st;
	struct isd_net_real re[2];
	memset(re, 0, sizeof re);
	double *gen = NULL;
	if ((st = isd_net_realize(car->strut_f, &re[0], dg)) ||
	    (st = isd_net_realize(car->strut_r, &re[1], dg)))
		goto out;
	size_t nq[2] = {re[0].sp.n, re[1].sp.n}, q0[2] = {XQ, XQ + re[0].sp.n};
	size_t n = XQ + nq[0] + nq[1], p = ISD_HOUT_N;
	if ((st = isd_sim_model_alloc(md, n, p, 2, dg)))
		goto out;
	double a = car->a, b = car->b, L = a + b;
	const double dv[2][4] = {{1, a, -1, 0}, {1, -b, 0, -1}};
	const double k0[2] = {re[0].k0, re[1].k0}, c0[2] = {re[0].c0, re[1].c0},
	             bi[2] = {re[0].b_inf, re[1].b_inf};
	const double kt[2] = {car->kt_f, car->kt_r}, ct[2] = {car->ct_f, car->ct_r};

	/* M = diag(ms, Iy, mu_f, mu_r) + sum b_i d_i d_i^T, inverted. */
	double Mm[16] = {0}, Mi[16] = {0};
	Mm[0] = car->ms;
	Mm[5] = car->Iy;
	Mm[10] = car->mu_f;
	Mm[15] = car->mu_r;
	for (int i = 0; i < 2; ++i)
		for (int r = 0; r < 4; ++r)
			for (int c = 0; c < 4; ++c)
				Mm[r + 4 * c] += bi[i] * dv[i][r] * dv[i][c];
	for (int r = 0; r < 4; ++r)
		Mi[r + 4 * r] = 1.0;
	int four = 4, ipiv[4], info = 0;
	dgesv_(&four, &four, Mm, &four, ipiv, Mi, &four, &info);
	if (info != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC, "half car: singular mass matrix");
		goto out;
	}
	/* gen[c][x]: generalised force c per unit state x; genw[c][k] per unit
	 * road velocity k. */
	gen = calloc(4 * n, sizeof *gen);
	if (!gen) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "half car: out of memory");
		goto out;
	}
	double genw[4][2] = {{0}};
	double *A = md->A, *Bw = md->Bw, *C = md->C;
	for (int i = 0; i < 2; ++i) {
		size_t di = (size_t)(DF + i), ti = (size_t)(TF + i), vui = (size_t)(VUF + i);
		for (int c = 0; c < 4; ++c) {
			/* strut force G_i = k0 d_i + c0 d_i' + C_q q_i, d_i' = d_i . v */
			gen[c * n + di] -= dv[i][c] * k0[i];
			for (int cc = 0; cc < 4; ++cc)
				gen[c * n + VZ + (size_t)cc] -= dv[i][c] * c0[i] * dv[i][cc];
			for (size_t j = 0; j < nq[i]; ++j)
				gen[c * n + q0[i] + j] -= dv[i][c] * re[i].sp.C[j];
		}
		/* tyre load P_i = kt delta_i + ct (zui' - w_i) on wheel row 2 + i */
		gen[(size_t)(2 + i) * n + ti] -= kt[i];
		gen[(size_t)(2 + i) * n + vui] -= ct[i];
		genw[2 + i][i] += ct[i];
		/* kinematics */
		for (int c = 0; c < 4; ++c)
			A[di + (VZ + (size_t)c) * n] = dv[i][c];
		A[ti + vui * n] = 1.0;
		Bw[ti + (size_t)i * n] = -1.0;
		/* strut states q' = A_q q + B_q d_i' */
		for (size_t r = 0; r < nq[i]; ++r) {
			for (size_t s = 0; s < nq[i]; ++s)
				A[q0[i] + r + (q0[i] + s) * n] = re[i].sp.A[r + s * nq[i]];
			for (int c = 0; c < 4; ++c)
				A[q0[i] + r + (VZ + (size_t)c) * n] += re[i].sp.B[r] * dv[i][c];
		}
	}
	for (int r = 0; r < 4; ++r) {
		for (size_t x = 0; x < n; ++x) {
			double s = 0;
			for (int c = 0; c < 4; ++c)
				s += Mi[r + 4 * c] * gen[(size_t)c * n + x];
			A[VZ + (size_t)r + x * n] = s;
		}
		for (int k = 0; k < 2; ++k) {
			double s = 0;
			for (int c = 0; c < 4; ++c)
				s += Mi[r + 4 * c] * genw[c][k];
			Bw[VZ + (size_t)r + (size_t)k * n] = s;
		}
	}
	/* Outputs.  z_bi = d_i + delta_i + z_ri. */
	double *Dz = md->Dz, *Dw = md->Dw;
	C[ISD_HOUT_ZS + DF * p] = C[ISD_HOUT_ZS + TF * p] = b / L;
	C[ISD_HOUT_ZS + DR * p] = C[ISD_HOUT_ZS + TR * p] = a / L;
	Dz[ISD_HOUT_ZS + 0 * p] = b / L;
	Dz[ISD_HOUT_ZS + 1 * p] = a / L;
	C[ISD_HOUT_PITCH + DF * p] = C[ISD_HOUT_PITCH + TF * p] = 1 / L;
	C[ISD_HOUT_PITCH + DR * p] = C[ISD_HOUT_PITCH + TR * p] = -1 / L;
	Dz[ISD_HOUT_PITCH + 0 * p] = 1 / L;
	Dz[ISD_HOUT_PITCH + 1 * p] = -1 / L;
	for (size_t x = 0; x < n; ++x) {
		C[ISD_HOUT_ACC + x * p] = A[VZ + x * n];
		C[ISD_HOUT_PITCH_ACC + x * p] = A[VT + x * n];
	}
	for (size_t k = 0; k < 2; ++k) {
		Dw[ISD_HOUT_ACC + k * p] = Bw[VZ + k * n];
		Dw[ISD_HOUT_PITCH_ACC + k * p] = Bw[VT + k * n];
	}
	C[ISD_HOUT_DEFL_F + DF * p] = 1.0;
	C[ISD_HOUT_DEFL_R + DR * p] = 1.0;
	C[ISD_HOUT_TYRE_F + TF * p] = kt[0];
	C[ISD_HOUT_TYRE_F + VUF * p] = ct[0];
	Dw[ISD_HOUT_TYRE_F + 0 * p] = -ct[0];
	C[ISD_HOUT_TYRE_R + TR * p] = kt[1];
	C[ISD_HOUT_TYRE_R + VUR * p] = ct[1];
	Dw[ISD_HOUT_TYRE_R + 1 * p] = -ct[1];
	md->lag[1] = L;
	md->names = hout_names;
	md->dims = hout_dims;
out:
	free(gen);
	isd_net_real_fini(&re[0]);
	isd_net_real_fini(&re[1]);
	if (st)
		isd_sim_model_fini(md);
	return st;
}
