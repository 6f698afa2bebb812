/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "body_invariants.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "isd/linalg.h"

/* Pivots below this (rows scaled to a largest entry of 1) are zero: far
 * above the rounding of a few eliminations, far below any real geometry. */
#define NULL_TOL 1e-10

/* Largest entry 1 and the first non-zero one positive; entries that are
 * rounding of the elimination (below NULL_TOL) set to zero so that the
 * support of s is exact. */
static void normalise(double *s, size_t N)
{
	double big = 0, sign = 0;
	for (size_t i = 0; i < N; ++i)
		if (fabs(s[i]) > big)
			big = fabs(s[i]);
	for (size_t i = 0; i < N; ++i) {
		s[i] /= big;
		if (fabs(s[i]) < NULL_TOL)
			s[i] = 0;
		else if (sign == 0)
			sign = s[i] > 0 ? 1 : -1;
	}
	for (size_t i = 0; i < N; ++i)
		s[i] *= sign;
}

/* A basis of the null space of J^T by Gauss-Jordan elimination with
 * partial pivoting of R = J^T (k x N), each row first scaled to a largest
 * entry of 1 so that one tolerance fits coordinates of different units (a
 * heave row of ones, a pitch row in metres).  One vector per column
 * without a pivot, 1 there and 0 on the other free columns, so distinct
 * vectors have distinct free corners.  The columns of struts with static
 * stiffness are eliminated first: a vector whose free corner has static
 * stiffness then has only such corners in its support (it depends on
 * earlier columns alone), and one whose free corner has none owns that
 * corner, so every vector has a static equilibrium of its own (body.h).
 * Returns the rank of J. */
static size_t null_space(const struct isd_body *b, const double *k0, double s[][ISD_SIM_MAXIN],
                         size_t *ns)
{
	size_t k = b->k, N = b->N, rank = 0, piv[ISD_BODY_MAXQ];
	double R[ISD_BODY_MAXQ][ISD_SIM_MAXIN];
	bool pivot[ISD_SIM_MAXIN] = {false};
	for (size_t j = 0; j < k; ++j) {
		double big = 0;
		for (size_t i = 0; i < N; ++i) {
			R[j][i] = b->corner[i].J[j];
			big = fmax(big, fabs(R[j][i]));
		}
		for (size_t i = 0; i < N && big > 0; ++i)
			R[j][i] /= big;
	}
	size_t order[ISD_SIM_MAXIN], no = 0;
	for (int soft = 0; soft < 2; ++soft)
		for (size_t i = 0; i < N; ++i)
			if (!(k0[i] > 0) == (bool)soft)
				order[no++] = i;
	for (size_t oc = 0; oc < N && rank < k; ++oc) {
		size_t c = order[oc], best = rank;
		for (size_t r = rank + 1; r < k; ++r)
			if (fabs(R[r][c]) > fabs(R[best][c]))
				best = r;
		if (!(fabs(R[best][c]) > NULL_TOL)) {
			/* dependent on the earlier columns: exactly, so that later
			 * pivots do not enter its vector */
			for (size_t r = rank; r < k; ++r)
				R[r][c] = 0;
			continue;
		}
		for (size_t i = 0; i < N; ++i) {
			double t = R[best][i];
			R[best][i] = R[rank][i];
			R[rank][i] = t;
		}
		double pv = R[rank][c];
		for (size_t i = 0; i < N; ++i)
			R[rank][i] /= pv;
		for (size_t r = 0; r < k; ++r) {
			double f = R[r][c];
			for (size_t i = 0; i < N && r != rank && f != 0; ++i)
				R[r][i] -= f * R[rank][i];
		}
		piv[rank++] = c;
		pivot[c] = true;
	}
	*ns = 0;
	for (size_t f = 0; f < N; ++f) {
		if (pivot[f])
			continue;
		double *v = s[(*ns)++];
		memset(v, 0, ISD_SIM_MAXIN * sizeof *v);
		v[f] = 1;
		for (size_t r = 0; r < rank; ++r)
			v[piv[r]] = -R[r][f];
		normalise(v, N);
	}
	return rank;
}

/* Column q of V0 for invariant s (body.h); false when s's support has only
 * struts without static stiffness that other columns use. */
static bool equilibrium(const struct isd_body *b, const double *s, const double *k0, bool *used,
                        double *col)
{
	size_t N = b->N, soft = N;
	bool stiff = true;
	for (size_t i = 0; i < N; ++i)
		if (s[i] != 0 && !(k0[i] > 0)) {
			stiff = false;
			if (!used[i] && soft == N)
				soft = i;
		}
	if (!stiff) {
		if (soft == N)
			return false;
		col[soft] = 1.0;
		used[soft] = true;
		return true;
	}
	/* each strut's static force balances its tyre's, and the forces form
	 * the pattern s, which leaves the body unloaded: k0 d = kt delta = s */
	for (size_t i = 0; i < N; ++i)
		if (s[i] != 0) {
			col[i] = s[i] / k0[i];
			col[N + i] = s[i] / b->corner[i].kt;
		}
	return true;
}

enum isd_status isd_body_invariants(const struct isd_body *b, const char *who, const double *k0,
                                    struct isd_sim_model *md, struct isd_diag *dg)
{
	double s[ISD_SIM_MAXIN][ISD_SIM_MAXIN];
	size_t r, rank = null_space(b, k0, s, &r), N = b->N, n = md->n;
	if (rank < b->k)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "%s: the corners do not hold every body coordinate (their "
		                  "kinematic rows have rank %zu, the body %zu coordinates)",
		                  who, rank, b->k);
	if (r == 0)
		return ISD_OK;
	enum isd_status st = isd_sim_model_invariants(md, r, dg);
	if (st)
		return st;
	bool used[ISD_SIM_MAXIN] = {false};
	for (size_t q = 0; q < r; ++q) {
		for (size_t i = 0; i < N; ++i)
			md->L[q + i * r] = md->L[q + (N + i) * r] = s[q][i];
		if (!equilibrium(b, s[q], k0, used, md->V0 + q * n))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                  "%s: invariant %zu has no static equilibrium of its own",
			                  who, q + 1);
	}
	double LV[ISD_SIM_MAXIN * ISD_SIM_MAXIN], one[ISD_SIM_MAXIN];
	for (size_t c = 0; c < r; ++c) {
		one[c] = 1.0;
		for (size_t a = 0; a < r; ++a) {
			double t = 0;
			for (size_t x = 0; x < 2 * N; ++x)
				t += md->L[a + x * r] * md->V0[x + c * n];
			LV[a + c * r] = t;
		}
	}
	if (isd_la_solve(r, LV, one, 1, NULL))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  "%s: the invariants' static equilibria are not independent "
		                  "(L V0 is singular)",
		                  who);
	return ISD_OK;
}
