/* isd — dense linear algebra: thin wrappers over the LAPACK routines we
 * call (column-major; sizes checked, INFO turned into a diagnostic; the
 * Fortran prototypes are private to src/solve/lapack.h), and single-input
 * state-space models.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_LINALG_H
#define ISD_ISD_LINALG_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/poly.h"
#include "isd/status.h"

/* Largest matrix order the helpers accept (far above any model we build;
 * guards the int conversions LAPACK needs and the n*n allocations). */
#define ISD_LA_MAXN 2000

/* Eigenvalues of the n x n column-major matrix A (not modified) by dgeev.
 * wr, wi need n entries.  ISD_E_ARG for a bad size, ISD_E_NOMEM, ISD_E_SOLVER
 * when the QR iteration fails. */
enum isd_status isd_la_eig(size_t n, const double *A, double *wr, double *wi,
                           struct isd_diag *dg) ISD_MUST_CHECK;

/* Solve A X = B (A n x n, B n x nrhs, column-major) by LU with partial
 * pivoting (dgesv): A is overwritten by its factors and B by X.  ISD_E_ARG
 * for a bad size, ISD_E_NUMERIC for a singular A, ISD_E_NOMEM. */
enum isd_status isd_la_solve(size_t n, double *A, double *B, size_t nrhs,
                             struct isd_diag *dg) ISD_MUST_CHECK;

/* Singular values s (min(m, n) of them, decreasing) and left singular
 * vectors U (m x m, column-major) of the m x n column-major A, which is
 * destroyed (dgesvd, jobs "A" and "N").  ISD_E_ARG for a bad size or a
 * non-finite entry, ISD_E_NOMEM, ISD_E_SOLVER when the iteration fails. */
enum isd_status isd_la_svd_left(size_t m, size_t n, double *A, double *s, double *U,
                                struct isd_diag *dg) ISD_MUST_CHECK;

/* Cholesky factor of the symmetric positive definite n x n A (its lower
 * triangle is read): A = L L^T with L overwriting the lower triangle
 * (dpotrf); the strict upper triangle is left as it was.  ISD_E_ARG for a
 * bad size or a non-finite entry, ISD_E_NUMERIC when A is not positive
 * definite (naming the first leading minor that is not). */
enum isd_status isd_la_cholesky(size_t n, double *A, struct isd_diag *dg) ISD_MUST_CHECK;

/* Balance A by diagonal similarity only (dgebal, job "S": no permutation):
 * A is overwritten by D^-1 A D and scale gets the n entries of D, so an
 * input vector b becomes D^-1 b and an output row c becomes c D.
 * ISD_E_ARG for a bad size, ISD_E_SOLVER. */
enum isd_status isd_la_balance(size_t n, double *A, double *scale,
                               struct isd_diag *dg) ISD_MUST_CHECK;

/* LAPACK's SELECT function for an ordered Schur form: nonzero when the
 * eigenvalue *wr + j *wi is to lead. */
typedef int (*isd_la_select_fn)(const double *wr, const double *wi);

/* Real Schur form A = U T U^T with the eigenvalues sel picks leading
 * (dgees): A is overwritten by the quasi-triangular T, U (n x n) gets the
 * orthogonal Schur vectors, wr, wi (n each) the eigenvalues in T's diagonal
 * order and *nsel how many sel picked.  ISD_E_ARG for a bad size,
 * ISD_E_NOMEM, ISD_E_SOLVER (the QR iteration failed, or reordering made a
 * picked eigenvalue unpicked). */
enum isd_status isd_la_schur(size_t n, double *A, double *U, double *wr, double *wi,
                             isd_la_select_fn sel, size_t *nsel,
                             struct isd_diag *dg) ISD_MUST_CHECK;

/* The Lyapunov equation T X + X T^T = scale C on a real Schur form (dtrsyl):
 * T is m x m upper quasi-triangular with leading dimension ldt >= m, C
 * (m x m, leading dimension m) is overwritten by X, and *scale (<= 1) is
 * the factor dtrsyl chose to avoid overflow.  Eigenvalues of T close to
 * opposite ones give a perturbed, still finite, solution (not an error).
 * ISD_E_ARG for a bad size, ISD_E_SOLVER. */
enum isd_status isd_la_schur_lyap(size_t m, const double *T, size_t ldt, double *C, double *scale,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

/* A linear model with one input u and p outputs:
 *     x' = A x + B u,   y = C x + D u.
 * All arrays column-major and owned: A n*n, B n, C p*n (leading dimension p),
 * D p.  n may be 0 (a pure gain). */
struct isd_ss {
	size_t n;  /* states */
	size_t p;  /* outputs */
	double *A; /* n*n */
	double *B; /* n */
	double *C; /* p*n, element (i, j) at C[i + j*p] */
	double *D; /* p */
};

/* Allocate a zero model; on failure ss is left empty (safe to fini).
 * ISD_E_ARG when n > ISD_LA_MAXN or p is 0, ISD_E_NOMEM. */
enum isd_status isd_ss_alloc(struct isd_ss *ss, size_t n, size_t p,
                             struct isd_diag *dg) ISD_MUST_CHECK;
/* Free the arrays and zero the struct (NULL-safe, idempotent). */
void isd_ss_fini(struct isd_ss *ss);
/* dst = outputs rows[0..nrows) of src (a new model; dst must be empty). */
enum isd_status isd_ss_select(const struct isd_ss *src, const size_t *rows, size_t nrows,
                              struct isd_ss *dst, struct isd_diag *dg) ISD_MUST_CHECK;

/* Reduce ss in place to a minimal realisation of the same transfer
 * function: the controllable part, then of that the observable part, each
 * found by an orthogonal staircase (block Hessenberg) reduction whose rank
 * decisions are SVDs of the coupling blocks, after diagonal balancing.  A
 * singular value counts as zero when it is below rtol times the norm of the
 * balanced [A B] (resp. [A; C]); ISD_SS_RANK_RTOL = 1e-10 sits well above
 * rounding (1e-16 times the small orders involved) and below any coupling a
 * physical parameter produces.  The state coordinates change when states
 * are removed; a model that is already minimal is returned unchanged.
 * ISD_E_NOMEM, ISD_E_SOLVER. */
#define ISD_SS_RANK_RTOL 1e-10
enum isd_status isd_ss_minreal(struct isd_ss *ss, double rtol, struct isd_diag *dg) ISD_MUST_CHECK;

/* The peak gain (H-infinity norm) of a one-output model ss (p = 1) that
 * is stable and minimal: sup over w >= 0 of |C (jw I - A)^-1 B + D|, by
 * SLICOT AB13DD (Bruinsma & Steinbuch's iteration on the Hamiltonian
 * matrix, certified by its imaginary-axis eigenvalues: the true norm is at
 * most (1 + rtol) times *gain, which is the gain at *w).  *w = INFINITY
 * when the peak is at infinite frequency (the D term).  0 < rtol < 1.
 * *gain = INFINITY when AB13DD finds a pole on the imaginary axis.
 * ISD_E_ARG for a bad size or rtol, ISD_E_NOMEM, ISD_E_SOLVER (no
 * convergence: INFO 2-4; the caller may retry with a larger rtol). */
enum isd_status isd_ss_linf(const struct isd_ss *ss, double rtol, double *gain, double *w,
                            struct isd_diag *dg) ISD_MUST_CHECK;

/* Realise a proper rational function (deg num <= deg den) as a one-output
 * model in controller form, with the variable scaled (s = w0 x) and the
 * states scaled so that the companion entries are of order one.
 * ISD_E_NUMERIC when r is improper, ISD_E_ARG on bad input. */
enum isd_status isd_ss_from_rat(const struct isd_rat *r, struct isd_ss *ss,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* The same for p outputs nums[0..p) over one denominator (controllable by
 * construction; minimal when den and the numerators have no common root). */
enum isd_status isd_ss_from_tf(const struct isd_poly *den, const struct isd_poly *nums, size_t p,
                               struct isd_ss *ss, struct isd_diag *dg) ISD_MUST_CHECK;

/* out = second(first(u)): the cascade of a one-output model `first` into
 * the input of `second`.  out must be empty. */
enum isd_status isd_ss_series(const struct isd_ss *first, const struct isd_ss *second,
                              struct isd_ss *out, struct isd_diag *dg) ISD_MUST_CHECK;

/* Frequency response H(jw) = C (jw I - A)^-1 B + D of every output into
 * re[0..p), im[0..p) by complex Gaussian elimination with partial
 * pivoting.  work needs isd_ss_freq_work(n) doubles (allocate it once per
 * sweep).  Returns false when jw I - A is singular to working precision. */
size_t isd_ss_freq_work(size_t n);
bool isd_ss_freq(const struct isd_ss *ss, double w, double *re, double *im, double *work);

#endif
