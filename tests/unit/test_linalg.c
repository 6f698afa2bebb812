/* Unit tests: the LAPACK wrappers (src/solve/linalg.c) against values worked
 * out by hand and against the identities each factorisation must satisfy.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <string.h>

#include "isd/linalg.h"
#include "tap.h"

/* max |(A)_ij - (B)_ij| over n x n column-major matrices */
static double maxdiff(size_t n, const double *A, const double *B)
{
	double d = 0;
	for (size_t i = 0; i < n * n; ++i)
		d = fmax(d, fabs(A[i] - B[i]));
	return d;
}

/* C = op(A) op(B), op the transpose when the flag is set. */
static void mul(size_t n, const double *A, int ta, const double *B, int tb, double *C)
{
	for (size_t i = 0; i < n; ++i)
		for (size_t j = 0; j < n; ++j) {
			double s = 0;
			for (size_t k = 0; k < n; ++k)
				s += (ta ? A[k + i * n] : A[i + k * n]) * (tb ? B[j + k * n] : B[k + j * n]);
			C[i + j * n] = s;
		}
}

static void test_cholesky(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	/* A = L L^T with L = [2 0 0; 1 3 0; -1 1 2] (by hand); the upper
	 * triangle holds 99 to show it is neither read nor written. */
	double A[9] = {4, 2, -2, 99, 10, 2, 99, 99, 6};
	const double L[9] = {2, 1, -1, 99, 3, 1, 99, 99, 2};
	ok(isd_la_cholesky(3, A, &dg) == ISD_OK, "cholesky of a positive definite 3 x 3");
	ok(maxdiff(3, A, L) < 1e-15, "cholesky factor is the hand-computed L, upper kept");

	isd_diag_clear(&dg);
	double B[4] = {1, 2, 2, 1}; /* eigenvalues 3 and -1 */
	is_int(isd_la_cholesky(2, B, &dg), ISD_E_NUMERIC, "an indefinite matrix is refused");
	ok(strstr(dg.msg, "not positive definite") && strstr(dg.msg, "leading 2 x 2"),
	   "the message names the failing minor (%s)", dg.msg);

	isd_diag_clear(&dg);
	double C[4] = {1, NAN, 0, 1};
	is_int(isd_la_cholesky(2, C, &dg), ISD_E_ARG, "a non-finite entry is refused");
	ok(strstr(dg.msg, "row 2, column 1") != NULL, "the message names the entry (%s)", dg.msg);
	ok(isd_la_cholesky(0, NULL, &dg) == ISD_OK, "order 0 is empty");
}

static void test_balance(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	const double A0[4] = {1, 1e-6, 1e6, 1};
	double A[4], d[2];
	memcpy(A, A0, sizeof A);
	ok(isd_la_balance(2, A, d, &dg) == ISD_OK, "balance a badly scaled 2 x 2");
	/* D^-1 A0 D, computed here from the returned scales */
	double want[4];
	for (int i = 0; i < 2; ++i)
		for (int j = 0; j < 2; ++j)
			want[i + 2 * j] = A0[i + 2 * j] * d[j] / d[i];
	ok(maxdiff(2, A, want) <= 1e-15 * 1e6, "result is D^-1 A D for the returned D");
	ok(fabs(A[1]) > 0.1 && fabs(A[1]) < 10 && fabs(A[2]) > 0.1 && fabs(A[2]) < 10,
	   "off-diagonal entries brought to order 1 (%g, %g)", A[1], A[2]);
	ok(A[0] == 1 && A[3] == 1, "diagonal untouched by a diagonal similarity");
}

static int pick_stable(const double *wr, const double *wi)
{
	(void)wi;
	return *wr < 0;
}

static void test_schur(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	/* upper triangular: eigenvalues -1, 3, -2 on the diagonal */
	const double A0[9] = {-1, 0, 0, 2, 3, 0, 0, 1, -2};
	double T[9], U[9], wr[3], wi[3], W[9], R[9];
	size_t k = 9;
	memcpy(T, A0, sizeof T);
	ok(isd_la_schur(3, T, U, wr, wi, pick_stable, &k, &dg) == ISD_OK, "ordered Schur form");
	is_int((long)k, 2, "two eigenvalues picked");
	ok(wr[0] < 0 && wr[1] < 0 && fabs(wr[2] - 3) < 1e-14 && wi[0] == 0 && wi[1] == 0 &&
	           wi[2] == 0,
	   "picked ones lead (%g, %g, %g)", wr[0], wr[1], wr[2]);
	ok(fabs(wr[0] + wr[1] + 3) < 1e-14 && fabs(wr[0] * wr[1] - 2) < 1e-14,
	   "the picked pair is {-1, -2}");
	mul(3, U, 1, U, 0, W);
	const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
	ok(maxdiff(3, W, I3) < 1e-14, "U is orthogonal");
	mul(3, U, 0, T, 0, W);
	mul(3, W, 0, U, 1, R);
	ok(maxdiff(3, R, A0) < 1e-14, "U T U^T = A");
	ok(T[1] == 0 && T[2] == 0 && T[5] == 0, "T is triangular (real eigenvalues)");
}

static void test_schur_lyap(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	/* T is the leading 2 x 2 block of a 3 x 3 array (ldt 3). */
	const double T3[9] = {-1, 0, 77, 1, -2, 77, 77, 77, 77};
	const double T[4] = {-1, 0, 1, -2};
	const double C[4] = {-1, 0, 0, -1};
	double X[4], scale = 0;
	memcpy(X, C, sizeof X);
	ok(isd_la_schur_lyap(2, T3, 3, X, &scale, &dg) == ISD_OK, "Lyapunov on a Schur block");
	ok(scale > 0 && scale <= 1, "scale in (0, 1] (%g)", scale);
	double TX[4], XT[4], res[4];
	mul(2, T, 0, X, 0, TX);
	mul(2, X, 0, T, 1, XT);
	for (int i = 0; i < 4; ++i)
		res[i] = TX[i] + XT[i] - scale * C[i];
	const double zero[4] = {0, 0, 0, 0};
	ok(maxdiff(2, res, zero) < 1e-15, "T X + X T^T = scale C");
	/* by hand: x22 = 1/4, x12 = 1/12, x11 = 1/2 + x12 = 7/12 */
	ok(fabs(X[0] - 7.0 / 12) < 1e-15 && fabs(X[2] - 1.0 / 12) < 1e-15 &&
	           fabs(X[3] - 0.25) < 1e-15,
	   "X is the hand-computed solution");
	is_int(isd_la_schur_lyap(2, T3, 1, X, &scale, &dg), ISD_E_ARG,
	       "a leading dimension below the order is refused");
}

/* A = [3 0; 4 5; 0 0] (column-major): A^T A = [25 20; 20 25], so the
 * singular values are sqrt(45) and sqrt(5); the third left singular
 * vector spans A's left null space, e3 up to sign. */
static void test_svd_left(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	double A[6] = {3, 4, 0, 0, 5, 0}, s[2], U[9];
	ok(isd_la_svd_left(3, 2, A, s, U, &dg) == ISD_OK, "svd of a 3 x 2");
	ok(fabs(s[0] - sqrt(45.0)) < 1e-14 && fabs(s[1] - sqrt(5.0)) < 1e-14,
	   "its singular values by hand: %.17g %.17g", s[0], s[1]);
	ok(fabs(U[6]) < 1e-15 && fabs(U[7]) < 1e-15 && fabs(fabs(U[8]) - 1) < 1e-15,
	   "the last left singular vector is the null space's");
	double B[2] = {1, NAN};
	is_int(isd_la_svd_left(2, 1, B, s, U, &dg), ISD_E_ARG, "a non-finite entry is refused");
}

int main(void)
{
	test_svd_left();
	test_cholesky();
	test_balance();
	test_schur();
	test_schur_lyap();
	return done_testing();
}
