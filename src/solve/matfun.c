/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/matfun.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"
#include "lapack.h"

void isd_la_matmul(size_t n, const double *A, const double *B, double *C)
{
	int ni = (int)n;
	const double one = 1.0, zero = 0.0;
	dgemm_("N", "N", &ni, &ni, &ni, &one, A, &ni, B, &ni, &zero, C, &ni);
}

size_t isd_la_expm_work(size_t n) { return 6 * n * n; }

static double norm1(size_t n, const double *A)
{
	double m = 0;
	for (size_t j = 0; j < n; ++j) {
		double s = 0;
		for (size_t i = 0; i < n; ++i)
			s += fabs(A[i + j * n]);
		m = fmax(m, s);
	}
	return m;
}

/* Higham 2005, Table 2.3 (theta_m) and the Pade coefficients b_j of
 * r_m(x) = p_m(x) / p_m(-x). */
static const double theta[5] = {1.495585217958292e-2, 2.539398330063230e-1,
                                9.504178996162932e-1, 2.097847961257068e0,
                                5.371920351148152e0};
static const double b3[] = {120, 60, 12, 1};
static const double b5[] = {30240, 15120, 3360, 420, 30, 1};
static const double b7[] = {17297280, 8648640, 1995840, 277200, 25200, 1512, 56, 1};
static const double b9[] = {17643225600., 8821612800., 2075673600., 302702400., 30270240.,
                            2162160., 110880., 3960., 90., 1.};
static const double b13[] = {64764752532480000., 32382376266240000., 7771770303897600.,
                             1187353796428800., 129060195264000., 10559470521600.,
                             670442572800., 33522128640., 1323241920., 40840800., 960960.,
                             16380., 182., 1.};

/* U and V of the [m/m] approximant, r = (V - U)^-1 (V + U), for m <= 9:
 * U = A sum b_{2k+1} A^{2k}, V = sum b_{2k} A^{2k}. */
static void pade_low(size_t n, const double *A, int m, const double *b, double *U, double *V,
                     double *P, double *Q, double *T)
{
	size_t nn = n * n;
	/* P = A^2, Q runs over the even powers. */
	isd_la_matmul(n, A, A, P);
	memset(T, 0, nn * sizeof *T);
	memset(V, 0, nn * sizeof *V);
	for (size_t i = 0; i < n; ++i) {
		T[i + i * n] = b[1];
		V[i + i * n] = b[0];
	}
	memcpy(Q, P, nn * sizeof *Q);
	for (int k = 1; 2 * k <= m; ++k) {
		for (size_t i = 0; i < nn; ++i) {
			T[i] += b[2 * k + 1] * Q[i];
			V[i] += b[2 * k] * Q[i];
		}
		if (2 * (k + 1) <= m) {
			isd_la_matmul(n, Q, P, U);
			memcpy(Q, U, nn * sizeof *Q);
		}
	}
	isd_la_matmul(n, A, T, U);
}

/* The [13/13] approximant with three products for the even powers. */
static void pade13(size_t n, const double *A, double *U, double *V, double *A2, double *A4,
                   double *A6, double *T)
{
	size_t nn = n * n;
	const double *b = b13;
	isd_la_matmul(n, A, A, A2);
	isd_la_matmul(n, A2, A2, A4);
	isd_la_matmul(n, A2, A4, A6);
	/* U = A [A6 (b13 A6 + b11 A4 + b9 A2) + b7 A6 + b5 A4 + b3 A2 + b1 I] */
	for (size_t i = 0; i < nn; ++i)
		T[i] = b[13] * A6[i] + b[11] * A4[i] + b[9] * A2[i];
	isd_la_matmul(n, A6, T, V);
	for (size_t i = 0; i < nn; ++i)
		V[i] += b[7] * A6[i] + b[5] * A4[i] + b[3] * A2[i];
	for (size_t i = 0; i < n; ++i)
		V[i + i * n] += b[1];
	isd_la_matmul(n, A, V, U);
	/* V = A6 (b12 A6 + b10 A4 + b8 A2) + b6 A6 + b4 A4 + b2 A2 + b0 I */
	for (size_t i = 0; i < nn; ++i)
		T[i] = b[12] * A6[i] + b[10] * A4[i] + b[8] * A2[i];
	isd_la_matmul(n, A6, T, V);
	for (size_t i = 0; i < nn; ++i)
		V[i] += b[6] * A6[i] + b[4] * A4[i] + b[2] * A2[i];
	for (size_t i = 0; i < n; ++i)
		V[i + i * n] += b[0];
}

enum isd_status isd_la_expm(size_t n, const double *A, double *E, double *work, int *ipiv,
                            struct isd_diag *dg)
{
	if (n == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "matrix exponential of order %zu is "
		                  "too large", n);
	size_t nn = n * n;
	for (size_t i = 0; i < nn; ++i)
		if (!isfinite(A[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                  "matrix exponential of a non-finite matrix");
	double *U = work, *V = work + nn, *P = work + 2 * nn, *Q = work + 3 * nn,
	       *T = work + 4 * nn, *As = work + 5 * nn;
	double nrm = norm1(n, A);
	int s = 0;
	const double *M = A;
	if (nrm <= theta[0])
		pade_low(n, A, 3, b3, U, V, P, Q, T);
	else if (nrm <= theta[1])
		pade_low(n, A, 5, b5, U, V, P, Q, T);
	else if (nrm <= theta[2])
		pade_low(n, A, 7, b7, U, V, P, Q, T);
	else if (nrm <= theta[3])
		pade_low(n, A, 9, b9, U, V, P, Q, T);
	else {
		if (nrm > theta[4])
			s = (int)ceil(log2(nrm / theta[4]));
		double sc = ldexp(1.0, -s);
		for (size_t i = 0; i < nn; ++i)
			As[i] = A[i] * sc;
		M = As;
		pade13(n, M, U, V, P, Q, T, E);
	}
	/* (V - U) E = (V + U) */
	for (size_t i = 0; i < nn; ++i) {
		double u = U[i], v = V[i];
		P[i] = v - u;
		E[i] = v + u;
	}
	int ni = (int)n, info = 0;
	dgesv_(&ni, &ni, P, &ni, ipiv, E, &ni, &info);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  "matrix exponential: singular Pade denominator (info %d)", info);
	for (int k = 0; k < s; ++k) {
		isd_la_matmul(n, E, E, T);
		memcpy(E, T, nn * sizeof *E);
	}
	return ISD_OK;
}

bool isd_la_csolve(size_t n, double complex *M, double complex *B, size_t nrhs, int *ipiv)
{
	(void)ipiv;
	double scale = 0;
	for (size_t i = 0; i < n * n; ++i)
		scale = fmax(scale, cabs(M[i]));
	if (!(scale > 0) || !isfinite(scale))
		return n == 0;
	for (size_t k = 0; k < n; ++k) {
		size_t p = k;
		double best = cabs(M[k + k * n]);
		for (size_t i = k + 1; i < n; ++i) {
			double a = cabs(M[i + k * n]);
			if (a > best) {
				best = a;
				p = i;
			}
		}
		if (!(best > 1e-300) || best < 1e-15 * scale)
			return false;
		if (p != k) {
			for (size_t j = 0; j < n; ++j) {
				double complex t = M[k + j * n];
				M[k + j * n] = M[p + j * n];
				M[p + j * n] = t;
			}
			for (size_t j = 0; j < nrhs; ++j) {
				double complex t = B[k + j * n];
				B[k + j * n] = B[p + j * n];
				B[p + j * n] = t;
			}
		}
		double complex piv = M[k + k * n];
		for (size_t i = k + 1; i < n; ++i) {
			double complex f = M[i + k * n] / piv;
			if (f == 0)
				continue;
			for (size_t j = k + 1; j < n; ++j)
				M[i + j * n] -= f * M[k + j * n];
			for (size_t j = 0; j < nrhs; ++j)
				B[i + j * n] -= f * B[k + j * n];
		}
	}
	for (size_t j = 0; j < nrhs; ++j) {
		double complex *b = B + j * n;
		for (size_t k = n; k-- > 0;) {
			double complex s = b[k];
			for (size_t i = k + 1; i < n; ++i)
				s -= M[k + i * n] * b[i];
			b[k] = s / M[k + k * n];
		}
	}
	return true;
}

enum isd_status isd_lyap_init(struct isd_lyap *ly, size_t n, const double *A,
                              struct isd_diag *dg)
{
	memset(ly, 0, sizeof *ly);
	if (n == 0 || n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "Lyapunov equation of order %zu", n);
	ly->n = n;
	size_t nn = n * n;
	ly->T = malloc(nn * sizeof *ly->T);
	ly->U = malloc(nn * sizeof *ly->U);
	ly->work = malloc(2 * nn * sizeof *ly->work);
	ly->d = malloc(3 * n * sizeof *ly->d);
	int ni = (int)n, lwork = 8 * ni + 16, ilo = 0, ihi = 0, info = 0, sdim = 0;
	double *wk = malloc((size_t)lwork * sizeof *wk);
	int *bwork = malloc(n * sizeof *bwork);
	enum isd_status st = ISD_OK;
	if (!ly->T || !ly->U || !ly->work || !ly->d || !wk || !bwork) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a Lyapunov "
		                "equation");
		goto out;
	}
	ly->wr = ly->d + n;
	ly->wi = ly->d + 2 * n;
	for (size_t i = 0; i < nn; ++i)
		if (!isfinite(A[i])) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC, "non-finite entry in A");
			goto out;
		}
	memcpy(ly->T, A, nn * sizeof *A);
	dgebal_("S", &ni, ly->T, &ni, &ilo, &ihi, ly->d, &info);
	if (info != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgebal failed (info %d)",
		                info);
		goto out;
	}
	dgees_("V", "N", NULL, &ni, ly->T, &ni, &sdim, ly->wr, ly->wi, ly->U, &ni, wk, &lwork,
	       bwork, &info);
	if (info != 0)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER,
		                "LAPACK dgees (Schur form) failed (info %d)", info);
out:
	free(wk);
	free(bwork);
	return st;
}

/* Balanced: A_b = D^-1 A D, so X = D X_b D with A_b X_b + X_b A_b^T +
 * D^-1 Q D^-1 = 0; Schur: A_b = U T U^T, X_b = U Y U^T with
 * T Y + Y T^T = -U^T Q_b U. */
enum isd_status isd_lyap_solve(struct isd_lyap *ly, const double *Q, double *X,
                               struct isd_diag *dg)
{
	size_t n = ly->n, nn = n * n;
	double *Y = ly->work, *W = ly->work + nn;
	int ni = (int)n, isgn = 1, info = 0;
	const double one = 1.0, zero = 0.0, mone = -1.0;
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < n; ++i)
			X[i + j * n] = Q[i + j * n] / (ly->d[i] * ly->d[j]);
	/* Y = -U^T Qb U */
	dgemm_("T", "N", &ni, &ni, &ni, &mone, ly->U, &ni, X, &ni, &zero, W, &ni);
	dgemm_("N", "N", &ni, &ni, &ni, &one, W, &ni, ly->U, &ni, &zero, Y, &ni);
	double scale = 1.0;
	dtrsyl_("N", "T", &isgn, &ni, &ni, ly->T, &ni, ly->T, &ni, Y, &ni, &scale, &info);
	if (info < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dtrsyl failed (info %d)",
		                  info);
	/* X_b = U Y U^T / scale, then undo the balancing. */
	dgemm_("N", "N", &ni, &ni, &ni, &one, ly->U, &ni, Y, &ni, &zero, W, &ni);
	dgemm_("N", "T", &ni, &ni, &ni, &one, W, &ni, ly->U, &ni, &zero, X, &ni);
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < n; ++i)
			X[i + j * n] *= ly->d[i] * ly->d[j] / scale;
	return ISD_OK;
}

void isd_lyap_fini(struct isd_lyap *ly)
{
	free(ly->T);
	free(ly->U);
	free(ly->work);
	free(ly->d);
	memset(ly, 0, sizeof *ly);
}
