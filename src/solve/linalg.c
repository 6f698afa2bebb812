/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/linalg.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"

/* n*m doubles, or NULL when the size overflows or memory is short. */
static double *dalloc(size_t n, size_t m)
{
	if (m && n > SIZE_MAX / sizeof(double) / m)
		return NULL;
	size_t k = n * m;
	return calloc(k ? k : 1, sizeof(double));
}

enum isd_status isd_la_eig(size_t n, const double *A, double *wr, double *wi, struct isd_diag *dg)
{
	if (n == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "eigenvalue problem of order %zu is too large", n);
	for (size_t i = 0; i < n * n; ++i)
		if (!isfinite(A[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                  "the eigenvalues of a matrix with a non-finite entry (an "
			                  "overflow) are not defined");
	int ni = (int)n, one = 1, lwork = 8 * ni, info = 0;
	double *a = dalloc(n, n), *work = dalloc((size_t)lwork, 1), dummy = 0;
	if (!a || !work) {
		free(a);
		free(work);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for eigenvalues");
	}
	memcpy(a, A, n * n * sizeof *a);
	dgeev_("N", "N", &ni, a, &ni, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info);
	free(a);
	free(work);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER,
		                  "LAPACK dgeev did not converge (info %d)", info);
	return ISD_OK;
}

enum isd_status isd_la_solve(size_t n, double *A, double *B, size_t nrhs, struct isd_diag *dg)
{
	if (n == 0 || nrhs == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN || nrhs > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "linear system of order %zu with %zu right-hand sides is too large",
		                  n, nrhs);
	int ni = (int)n, nr = (int)nrhs, info = 0;
	int *ipiv = malloc(n * sizeof *ipiv);
	if (!ipiv)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a linear system");
	dgesv_(&ni, &nr, A, &ni, ipiv, B, &ni, &info);
	free(ipiv);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  info > 0 ? "singular matrix (pivot %d is zero)"
		                           : "bad argument %d to the linear solver", info < 0 ? -info : info);
	return ISD_OK;
}

enum isd_status isd_la_svd_left(size_t m, size_t n, double *A, double *s, double *U,
                                struct isd_diag *dg)
{
	if (m == 0 || n == 0)
		return ISD_OK;
	if (m > ISD_LA_MAXN || n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "singular value decomposition of %zu x %zu is too large", m, n);
	for (size_t i = 0; i < m * n; ++i)
		if (!isfinite(A[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "singular value decomposition of a matrix with a non-finite entry");
	int mi = (int)m, ni = (int)n, one = 1, info = 0, lwork = -1;
	double dummy = 0, query = 0;
	dgesvd_("A", "N", &mi, &ni, A, &mi, s, U, &mi, &dummy, &one, &query, &lwork, &info);
	lwork = info == 0 && query >= 1 ? (int)query : 5 * (int)(m + n);
	double *work = malloc((size_t)lwork * sizeof *work);
	if (!work)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for an SVD");
	dgesvd_("A", "N", &mi, &ni, A, &mi, s, U, &mi, &dummy, &one, work, &lwork, &info);
	free(work);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgesvd failed (info %d)", info);
	return ISD_OK;
}

enum isd_status isd_la_cholesky(size_t n, double *A, struct isd_diag *dg)
{
	if (n == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "Cholesky factorisation of order %zu is too large", n);
	for (size_t j = 0; j < n; ++j)
		for (size_t i = j; i < n; ++i)
			if (!isfinite(A[i + j * n]))
				return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
				                  "Cholesky factorisation of a matrix with a non-finite "
				                  "entry (row %zu, column %zu)",
				                  i + 1, j + 1);
	int ni = (int)n, info = 0;
	dpotrf_("L", &ni, A, &ni, &info);
	if (info > 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  "the matrix is not positive definite (its leading %d x %d minor "
		                  "is not)",
		                  info, info);
	if (info < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER,
		                  "LAPACK dpotrf rejected argument %d", -info);
	return ISD_OK;
}

enum isd_status isd_la_balance(size_t n, double *A, double *scale, struct isd_diag *dg)
{
	if (n == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "balancing of order %zu is too large",
		                  n);
	int ni = (int)n, ilo = 0, ihi = 0, info = 0;
	dgebal_("S", &ni, A, &ni, &ilo, &ihi, scale, &info);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgebal failed (info %d)",
		                  info);
	return ISD_OK;
}

enum isd_status isd_la_schur(size_t n, double *A, double *U, double *wr, double *wi,
                             isd_la_select_fn sel, size_t *nsel, struct isd_diag *dg)
{
	*nsel = 0;
	if (n == 0)
		return ISD_OK;
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "Schur form of order %zu is too large",
		                  n);
	/* 8n + 16: above dgees's minimum 3n, ample for its Hessenberg step. */
	int ni = (int)n, lwork = 8 * ni + 16, sdim = 0, info = 0;
	double *work = dalloc((size_t)lwork, 1);
	int *bwork = malloc(n * sizeof *bwork);
	if (!work || !bwork) {
		free(work);
		free(bwork);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a Schur form");
	}
	dgees_("V", "S", sel, &ni, A, &ni, &sdim, wr, wi, U, &ni, work, &lwork, bwork, &info);
	free(work);
	free(bwork);
	if (info != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER,
		                  "LAPACK dgees (ordered Schur form) failed (info %d)", info);
	*nsel = (size_t)sdim;
	return ISD_OK;
}

enum isd_status isd_la_schur_lyap(size_t m, const double *T, size_t ldt, double *C, double *scale,
                                  struct isd_diag *dg)
{
	*scale = 1.0;
	if (m == 0)
		return ISD_OK;
	if (m > ISD_LA_MAXN || ldt < m || ldt > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "Lyapunov equation of order %zu (leading dimension %zu) is out of "
		                  "range",
		                  m, ldt);
	int mi = (int)m, ld = (int)ldt, isgn = 1, info = 0;
	dtrsyl_("N", "T", &isgn, &mi, &mi, T, &ld, T, &ld, C, &mi, scale, &info);
	if (info < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dtrsyl failed (info %d)",
		                  info);
	return ISD_OK;
}

/* ---- state-space models ---- */

enum isd_status isd_ss_alloc(struct isd_ss *ss, size_t n, size_t p, struct isd_diag *dg)
{
	memset(ss, 0, sizeof *ss);
	if (n > ISD_LA_MAXN || p == 0 || p > ISD_LA_MAXN)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "state-space model with %zu states and %zu outputs is out of range", n, p);
	ss->A = dalloc(n, n);
	ss->B = dalloc(n, 1);
	ss->C = dalloc(p, n);
	ss->D = dalloc(p, 1);
	if (!ss->A || !ss->B || !ss->C || !ss->D) {
		isd_ss_fini(ss);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory for a model of %zu "
		                  "states",
		                  n);
	}
	ss->n = n;
	ss->p = p;
	return ISD_OK;
}

void isd_ss_fini(struct isd_ss *ss)
{
	if (!ss)
		return;
	free(ss->A);
	free(ss->B);
	free(ss->C);
	free(ss->D);
	memset(ss, 0, sizeof *ss);
}

enum isd_status isd_ss_select(const struct isd_ss *src, const size_t *rows, size_t nrows,
                              struct isd_ss *dst, struct isd_diag *dg)
{
	for (size_t i = 0; i < nrows; ++i)
		if (rows[i] >= src->p)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "model has no output %zu",
			                  rows[i]);
	enum isd_status st = isd_ss_alloc(dst, src->n, nrows, dg);
	if (st)
		return st;
	size_t n = src->n;
	memcpy(dst->A, src->A, n * n * sizeof(double));
	memcpy(dst->B, src->B, n * sizeof(double));
	for (size_t i = 0; i < nrows; ++i) {
		dst->D[i] = src->D[rows[i]];
		for (size_t j = 0; j < n; ++j)
			dst->C[i + j * nrows] = src->C[rows[i] + j * src->p];
	}
	return ISD_OK;
}

static double fro(size_t m, size_t n, const double *a, size_t lda)
{
	double s = 0;
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < m; ++i)
			s += a[i + j * lda] * a[i + j * lda];
	return sqrt(s);
}

/* Workspace of one minimal-realisation call. */
struct stair_ws {
	double *w;    /* coupling block copy, n*max(n,m) */
	double *u;    /* left singular vectors, n*n */
	double *sv;   /* singular values, n + m */
	double *tmp;  /* n*max(n, m, p) */
	double *work; /* dgesvd work */
	int lwork;
};

/* rows k.. of M (nrow x ncol, leading dim ld) <- U^T rows k.. */
static void rows_ut(double *M, size_t ld, size_t ncol, size_t k, size_t nr, const double *u,
                    double *tmp)
{
	for (size_t j = 0; j < ncol; ++j) {
		for (size_t i = 0; i < nr; ++i) {
			double s = 0;
			for (size_t l = 0; l < nr; ++l)
				s += u[l + i * nr] * M[k + l + j * ld];
			tmp[i] = s;
		}
		for (size_t i = 0; i < nr; ++i)
			M[k + i + j * ld] = tmp[i];
	}
}

/* columns k.. of M (nrow x ., leading dim ld) <- columns k.. U */
static void cols_u(double *M, size_t ld, size_t nrow, size_t k, size_t nr, const double *u,
                   double *tmp)
{
	for (size_t i = 0; i < nrow; ++i) {
		for (size_t j = 0; j < nr; ++j) {
			double s = 0;
			for (size_t l = 0; l < nr; ++l)
				s += M[i + (k + l) * ld] * u[l + j * nr];
			tmp[j] = s;
		}
		for (size_t j = 0; j < nr; ++j)
			M[i + (k + j) * ld] = tmp[j];
	}
}

/* Controllability staircase of (A n x n, B n x m, C p x n): orthogonal
 * U with U^T B, U^T A U in block Hessenberg form; the leading returned
 * number of states is the controllable part.  Ranks from SVDs of the
 * coupling blocks with threshold tol.  Returns -1 if dgesvd fails. */
static long staircase(size_t n, size_t m, double *A, double *B, size_t p, double *C, double tol,
                      struct stair_ws *ws)
{
	size_t k = 0, prev = 0, width = m;
	bool first = true;
	while (k < n) {
		size_t nr = n - k, nc = width;
		for (size_t j = 0; j < nc; ++j)
			for (size_t i = 0; i < nr; ++i)
				ws->w[i + j * nr] =
				        first ? B[k + i + j * n] : A[k + i + (prev + j) * n];
		int inr = (int)nr, inc = (int)nc, one = 1, info = 0;
		double dummy = 0;
		dgesvd_("A", "N", &inr, &inc, ws->w, &inr, ws->sv, ws->u, &inr, &dummy, &one,
		        ws->work, &ws->lwork, &info);
		if (info != 0)
			return -1;
		size_t kmin = nr < nc ? nr : nc, r = 0;
		while (r < kmin && ws->sv[r] > tol)
			++r;
		rows_ut(A, n, n, k, nr, ws->u, ws->tmp);
		cols_u(A, n, n, k, nr, ws->u, ws->tmp);
		rows_ut(B, n, m, k, nr, ws->u, ws->tmp);
		cols_u(C, p, p, k, nr, ws->u, ws->tmp);
		/* The block below rank r is negligible by the rank decision. */
		for (size_t j = 0; j < nc; ++j)
			for (size_t i = k + r; i < n; ++i) {
				if (first)
					B[i + j * n] = 0.0;
				else
					A[i + (prev + j) * n] = 0.0;
			}
		if (r == 0)
			break;
		first = false;
		prev = k;
		k += r;
		width = r;
	}
	return (long)k;
}

/* Keep the leading k states of (A, B, C) in place (n -> k). */
static void truncate_states(size_t n, size_t k, size_t m, size_t p, double *A, double *B, double *C)
{
	for (size_t j = 0; j < k; ++j)
		for (size_t i = 0; i < k; ++i)
			A[i + j * k] = A[i + j * n];
	for (size_t j = 0; j < m; ++j)
		for (size_t i = 0; i < k; ++i)
			B[i + j * k] = B[i + j * n];
	(void)C; /* C keeps its leading dimension p; columns 0..k-1 stay in place */
	(void)p;
}

static void transpose(size_t m, size_t n, const double *a, size_t lda, double *b, size_t ldb)
{
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < m; ++i)
			b[j + i * ldb] = a[i + j * lda];
}

/* Observability of the controllable part (k1 states, A k1 x k1, B k1 x 1, C
 * p x k1 with leading dimension p, all in place): the staircase of the dual
 * (A^T, C^T, B^T) at the relative tolerance rtol, then back, keeping the
 * *k2 observable states.  At is k1 x k1 scratch. */
static enum isd_status observable_part(size_t k1, size_t p, double *A, double *B, double *C,
                                       double *At, double rtol, struct stair_ws *ws,
                                       size_t *k2out, struct isd_diag *dg)
{
	double *Ct = dalloc(1, k1);
	double *Bd = dalloc(k1, p);
	if (!Ct || !Bd) {
		free(Ct);
		free(Bd);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory reducing a model");
	}
	transpose(k1, k1, A, k1, At, k1);
	transpose(p, k1, C, p, Bd, k1);
	for (size_t i = 0; i < k1; ++i)
		Ct[i] = B[i];
	double nc2 = 0;
	for (size_t k = 0; k < p; ++k)
		nc2 += fro(1, k1, C + k, p) * fro(1, k1, C + k, p);
	double tol2 = rtol * sqrt(fro(k1, k1, At, k1) * fro(k1, k1, At, k1) + nc2);
	long ko = staircase(k1, p, At, Bd, 1, Ct, tol2, ws);
	if (ko < 0) {
		free(Ct);
		free(Bd);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgesvd failed");
	}
	size_t k2 = (size_t)ko;
	/* Back from the dual, keeping k2 states. */
	transpose(k1, k1, At, k1, A, k1);
	for (size_t j = 0; j < k2; ++j)
		for (size_t i = 0; i < k2; ++i)
			A[i + j * k2] = A[i + j * k1];
	for (size_t i = 0; i < k2; ++i)
		B[i] = Ct[i];
	for (size_t j = 0; j < k2; ++j)
		for (size_t k = 0; k < p; ++k)
			C[k + j * p] = Bd[j + k * k1];
	free(Ct);
	free(Bd);
	*k2out = k2;
	return ISD_OK;
}

enum isd_status isd_ss_minreal(struct isd_ss *ss, double rtol, struct isd_diag *dg)
{
	size_t n = ss->n, p = ss->p, big = n > p ? n : p;
	if (n == 0)
		return ISD_OK;
	struct stair_ws ws = {0};
	double *A = dalloc(n, n), *B = dalloc(n, big), *C = dalloc(big, n);
	double *dsc = dalloc(n, 1), *rsc = dalloc(p, 1), *At = dalloc(n, n);
	ws.w = dalloc(n, big + 1);
	ws.u = dalloc(n, n);
	ws.sv = dalloc(n + big + 1, 1);
	ws.tmp = dalloc(big + 1, 1);
	ws.lwork = (int)(5 * (n + big) + 64);
	ws.work = dalloc((size_t)ws.lwork, 1);
	enum isd_status st = ISD_OK;
	if (!A || !B || !C || !dsc || !rsc || !At || !ws.w || !ws.u || !ws.sv || !ws.tmp ||
	    !ws.work) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory reducing a model");
		goto out;
	}
	memcpy(A, ss->A, n * n * sizeof *A);
	memcpy(B, ss->B, n * sizeof *B);
	memcpy(C, ss->C, p * n * sizeof *C);

	/* Balance A by a diagonal similarity (dgebal, scaling only), then scale B
	 * and each output row to the size of A so that one threshold serves all
	 * rank decisions. */
	int ni = (int)n, ilo = 0, ihi = 0, info = 0;
	dgebal_("S", &ni, A, &ni, &ilo, &ihi, dsc, &info);
	if (info != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgebal failed (info %d)",
		                info);
		goto out;
	}
	for (size_t i = 0; i < n; ++i) {
		B[i] /= dsc[i];
		for (size_t k = 0; k < p; ++k)
			C[k + i * p] *= dsc[i];
	}
	double na = fro(n, n, A, n);
	if (!(na > 0))
		na = 1.0;
	double nb = fro(n, 1, B, n), bsc = nb > 0 ? na / nb : 1.0;
	for (size_t i = 0; i < n; ++i)
		B[i] *= bsc;
	for (size_t k = 0; k < p; ++k) {
		double r = fro(1, n, C + k, p);
		rsc[k] = r > 0 ? na / r : 1.0;
		for (size_t i = 0; i < n; ++i)
			C[k + i * p] *= rsc[k];
	}

	double tol = rtol * sqrt(na * na + fro(n, 1, B, n) * fro(n, 1, B, n));
	long kc = staircase(n, 1, A, B, p, C, tol, &ws);
	if (kc < 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_SOLVER, "LAPACK dgesvd failed");
		goto out;
	}
	size_t k1 = (size_t)kc;
	truncate_states(n, k1, 1, p, A, B, C);

	/* Observability: the staircase of the dual (A^T, C^T, B^T). */
	size_t k2 = k1;
	if (k1 > 0 && (st = observable_part(k1, p, A, B, C, At, rtol, &ws, &k2, dg)))
		goto out;
	if (k2 == n)
		goto out; /* already minimal: keep the caller's coordinates */

	for (size_t i = 0; i < k2; ++i)
		B[i] /= bsc;
	for (size_t k = 0; k < p; ++k)
		for (size_t i = 0; i < k2; ++i)
			C[k + i * p] /= rsc[k];
	memcpy(ss->A, A, k2 * k2 * sizeof *A);
	memcpy(ss->B, B, k2 * sizeof *B);
	memcpy(ss->C, C, p * k2 * sizeof *C);
	ss->n = k2;
out:
	free(A);
	free(B);
	free(C);
	free(dsc);
	free(rsc);
	free(At);
	free(ws.w);
	free(ws.u);
	free(ws.sv);
	free(ws.tmp);
	free(ws.work);
	return st;
}

enum isd_status isd_ss_from_tf(const struct isd_poly *den, const struct isd_poly *nums, size_t p,
                               struct isd_ss *ss, struct isd_diag *dg)
{
	memset(ss, 0, sizeof *ss);
	double ld = isd_poly_lead(den);
	if (isd_poly_is_zero(den) || ld == 0.0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "transfer function has a zero "
		                  "denominator");
	for (size_t k = 0; k < p; ++k)
		if (!isd_poly_is_zero(&nums[k]) && nums[k].deg > den->deg)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			        "transfer function is improper (numerator degree %d above "
			        "denominator degree %d): it has no state-space form",
			        nums[k].deg, den->deg);
	size_t m = (size_t)den->deg;
	enum isd_status st = isd_ss_alloc(ss, m, p, dg);
	if (st)
		return st;
	/* Variable scale: geometric mean of the root magnitudes. */
	int lo = isd_poly_zeros_at_origin(den);
	double w0 = (int)m > lo ? pow(fabs(den->c[lo] / ld), 1.0 / (double)((int)m - lo)) : 1.0;
	if (!(w0 > 0) || !isfinite(w0))
		w0 = 1.0;
	/* Controller form x_i' = x_{i+1} (i < m-1), x_{m-1}' = -sum a_j x_j + u, with
	 * a_j = den_j / ld, y_k = sum num_kj x_j / ld, transformed by T = diag(w0^i):
	 * superdiagonal w0, last row -a_j w0^(j-m+1), B = e_m, C_kj = num_kj w0^(j-m+1). */
	for (size_t i = 0; i + 1 < m; ++i)
		ss->A[i + (i + 1) * m] = w0;
	for (size_t j = 0; j < m; ++j)
		ss->A[(m - 1) + j * m] = -(den->c[j] / ld) * pow(w0, (double)j - (double)m + 1.0);
	if (m > 0)
		ss->B[m - 1] = 1.0;
	for (size_t k = 0; k < p; ++k) {
		/* Direct term, then the strictly proper rest over the monic denominator. */
		struct isd_poly num = nums[k];
		double dterm = 0.0;
		if (!isd_poly_is_zero(&num) && num.deg == den->deg) {
			dterm = num.c[num.deg] / ld;
			for (int i = 0; i < den->deg; ++i)
				num.c[i] -= dterm * den->c[i];
			num.c[num.deg] = 0.0;
			num.deg = den->deg > 0 ? den->deg - 1 : 0;
		}
		ss->D[k] = dterm;
		for (size_t j = 0; j < m; ++j)
			ss->C[k + j * p] = (j <= (size_t)num.deg ? num.c[j] / ld : 0.0) *
			                   pow(w0, (double)j - (double)m + 1.0);
	}
	return ISD_OK;
}

enum isd_status isd_ss_from_rat(const struct isd_rat *r, struct isd_ss *ss, struct isd_diag *dg)
{
	return isd_ss_from_tf(&r->den, &r->num, 1, ss, dg);
}

enum isd_status isd_ss_series(const struct isd_ss *first, const struct isd_ss *second,
                              struct isd_ss *out, struct isd_diag *dg)
{
	if (first->p != 1)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "a cascade needs a one-output first model (got %zu outputs)",
		                  first->p);
	size_t n1 = first->n, n2 = second->n, n = n1 + n2, p = second->p;
	enum isd_status st = isd_ss_alloc(out, n, p, dg);
	if (st)
		return st;
	/* x = [x1; x2]: x1' = A1 x1 + B1 u, x2' = A2 x2 + B2 (C1 x1 + D1 u),
	 * y = C2 x2 + D2 (C1 x1 + D1 u). */
	for (size_t j = 0; j < n1; ++j)
		for (size_t i = 0; i < n1; ++i)
			out->A[i + j * n] = first->A[i + j * n1];
	for (size_t j = 0; j < n2; ++j)
		for (size_t i = 0; i < n2; ++i)
			out->A[n1 + i + (n1 + j) * n] = second->A[i + j * n2];
	for (size_t j = 0; j < n1; ++j)
		for (size_t i = 0; i < n2; ++i)
			out->A[n1 + i + j * n] = second->B[i] * first->C[j];
	for (size_t i = 0; i < n1; ++i)
		out->B[i] = first->B[i];
	for (size_t i = 0; i < n2; ++i)
		out->B[n1 + i] = second->B[i] * first->D[0];
	for (size_t k = 0; k < p; ++k) {
		for (size_t j = 0; j < n1; ++j)
			out->C[k + j * p] = second->D[k] * first->C[j];
		for (size_t j = 0; j < n2; ++j)
			out->C[k + (n1 + j) * p] = second->C[k + j * p];
		out->D[k] = second->D[k] * first->D[0];
	}
	return ISD_OK;
}

size_t isd_ss_freq_work(size_t n)
{
	return 2 * n * n + 2 * n + 1;
}

bool isd_ss_freq(const struct isd_ss *ss, double w, double *re, double *im, double *work)
{
	size_t n = ss->n, p = ss->p;
	double *mr = work, *mi = work + n * n, *xr = work + 2 * n * n, *xi = xr + n;
	/* M = jw I - A, x = B; row-major elimination on column-major storage. */
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < n; ++i) {
			mr[i + j * n] = -ss->A[i + j * n];
			mi[i + j * n] = i == j ? w : 0.0;
		}
	for (size_t i = 0; i < n; ++i) {
		xr[i] = ss->B[i];
		xi[i] = 0.0;
	}
	for (size_t k = 0; k < n; ++k) {
		size_t piv = k;
		double best = hypot(mr[k + k * n], mi[k + k * n]);
		for (size_t i = k + 1; i < n; ++i) {
			double v = hypot(mr[i + k * n], mi[i + k * n]);
			if (v > best) {
				best = v;
				piv = i;
			}
		}
		if (!(best > 0))
			return false;
		if (piv != k) {
			for (size_t j = 0; j < n; ++j) {
				double t = mr[k + j * n];
				mr[k + j * n] = mr[piv + j * n];
				mr[piv + j * n] = t;
				t = mi[k + j * n];
				mi[k + j * n] = mi[piv + j * n];
				mi[piv + j * n] = t;
			}
			double t = xr[k];
			xr[k] = xr[piv];
			xr[piv] = t;
			t = xi[k];
			xi[k] = xi[piv];
			xi[piv] = t;
		}
		double pr = mr[k + k * n], pi = mi[k + k * n], d = pr * pr + pi * pi;
		for (size_t i = k + 1; i < n; ++i) {
			double ar = mr[i + k * n], ai = mi[i + k * n];
			double fr = (ar * pr + ai * pi) / d, fi = (ai * pr - ar * pi) / d;
			for (size_t j = k; j < n; ++j) {
				double br = mr[k + j * n], bi = mi[k + j * n];
				mr[i + j * n] -= fr * br - fi * bi;
				mi[i + j * n] -= fr * bi + fi * br;
			}
			xr[i] -= fr * xr[k] - fi * xi[k];
			xi[i] -= fr * xi[k] + fi * xr[k];
		}
	}
	for (size_t kk = n; kk-- > 0;) {
		double sr = xr[kk], si = xi[kk];
		for (size_t j = kk + 1; j < n; ++j) {
			sr -= mr[kk + j * n] * xr[j] - mi[kk + j * n] * xi[j];
			si -= mr[kk + j * n] * xi[j] + mi[kk + j * n] * xr[j];
		}
		double pr = mr[kk + kk * n], pi = mi[kk + kk * n], d = pr * pr + pi * pi;
		xr[kk] = (sr * pr + si * pi) / d;
		xi[kk] = (si * pr - sr * pi) / d;
	}
	for (size_t k = 0; k < p; ++k) {
		double sr = ss->D[k], si = 0.0;
		for (size_t j = 0; j < n; ++j) {
			sr += ss->C[k + j * p] * xr[j];
			si += ss->C[k + j * p] * xi[j];
		}
		re[k] = sr;
		im[k] = si;
	}
	return true;
}
