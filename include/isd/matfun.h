/* isd — matrix functions and equations used by the time-domain and
 * half-car code: the matrix exponential, complex linear solves, and
 * Lyapunov/Sylvester equations A X + X A^T + Q = 0 sharing one Schur form.
 * Column-major, like LAPACK.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_MATFUN_H
#define ISD_ISD_MATFUN_H

#include <complex.h>
#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/status.h"

/* C = A B for n x n matrices (C must not alias A or B). */
void isd_la_matmul(size_t n, const double *A, const double *B, double *C);

/* exp(A) for the n x n matrix A into E, by scaling and squaring with the
 * diagonal Pade approximants of degree 3, 5, 7, 9 or 13 chosen by the
 * 1-norm (Higham, "The scaling and squaring method for the matrix
 * exponential revisited", SIAM J. Matrix Anal. Appl. 26(4), 2005,
 * Algorithm 2.3; backward error below the unit roundoff).  work needs
 * isd_la_expm_work(n) doubles and ipiv n ints (allocate once and reuse).
 * ISD_E_NUMERIC for a non-finite A or a singular Pade denominator. */
size_t isd_la_expm_work(size_t n);
enum isd_status isd_la_expm(size_t n, const double *A, double *E, double *work, int *ipiv,
                            struct isd_diag *dg) ISD_MUST_CHECK;

/* Solve M X = B in place (M n x n, B n x nrhs, both column-major, M
 * overwritten by its LU factors) by Gaussian elimination with partial
 * pivoting.  False when M is singular to working precision. */
bool isd_la_csolve(size_t n, double complex *M, double complex *B, size_t nrhs, int *ipiv);

/* Lyapunov and Sylvester equations A X + X A^T + Q = 0 for one stable A
 * and several Q (Bartels-Stewart: one real Schur form of the balanced A,
 * then LAPACK dtrsyl per right-hand side).  Q need not be symmetric: the
 * cross term B1 B2^T of two inputs gives the cross covariance. */
struct isd_lyap {
	size_t n;
	double *T;      /* Schur form of the balanced A */
	double *U;      /* its orthogonal Schur vectors */
	double *d;      /* balancing scale: A_bal = D^-1 A D */
	double *wr, *wi; /* eigenvalues of A */
	double *work;    /* 2 n*n scratch */
};
/* Factor A (n x n).  ISD_E_NOMEM, ISD_E_SOLVER; the eigenvalues are left
 * in wr/wi for the caller's stability test (a solve needs every real part
 * < 0).  Fini it afterwards (also after a failure). */
enum isd_status isd_lyap_init(struct isd_lyap *ly, size_t n, const double *A,
                              struct isd_diag *dg) ISD_MUST_CHECK;
/* X (n x n) from Q.  ISD_E_SOLVER when dtrsyl fails. */
enum isd_status isd_lyap_solve(struct isd_lyap *ly, const double *Q, double *X,
                               struct isd_diag *dg) ISD_MUST_CHECK;
void isd_lyap_fini(struct isd_lyap *ly);

#endif
