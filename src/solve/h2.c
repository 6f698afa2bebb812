/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/h2.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/diag.h"

/* Schur orderings (isd_la_schur): strictly stable (leading block) or not. */
static int sel_stable(const double *wr, const double *wi)
{
	return isd_pole_damped(*wr, *wi);
}
static int sel_unstable(const double *wr, const double *wi)
{
	return !sel_stable(wr, wi);
}

static double norm2(size_t n, const double *v)
{
	double s = 0;
	for (size_t i = 0; i < n; ++i)
		s += v[i] * v[i];
	return sqrt(s);
}

/* f = U^T bs and g = cs U: input and output in the Schur basis U (n x n). */
static void project(size_t n, const double *u, const double *bs, const double *cs, double *f,
                    double *g)
{
	for (size_t j = 0; j < n; ++j) {
		double sf = 0, sg = 0;
		for (size_t i = 0; i < n; ++i) {
			sf += u[i + j * n] * bs[i];
			sg += cs[i] * u[i + j * n];
		}
		f[j] = sf;
		g[j] = sg;
	}
}

/* The H2 norm on the diagonal block [lo, lo + m) of the real Schur form in a
 * (leading dimension n): solve T X + X T^T = -f f^T there (isd_la_schur_lyap, X into x,
 * m x m) and take *norm = sqrt(g X g^T).  A slightly negative quadratic form
 * (rounding) counts as 0; a clearly negative one is an ill-conditioned model,
 * ISD_E_NUMERIC.  ISD_E_SOLVER if LAPACK fails. */
static enum isd_status block_norm(size_t n, double *a, size_t lo, size_t m, const double *f,
                                  const double *g, double *x, double *norm, struct isd_diag *dg)
{
	/* T X + X T^T = -f f^T on the block, T quasi-triangular. */
	double *t = a + lo + lo * n;
	for (size_t j = 0; j < m; ++j)
		for (size_t i = 0; i < m; ++i)
			x[i + j * m] = -f[lo + i] * f[lo + j];
	double scale = 1.0;
	enum isd_status st = isd_la_schur_lyap(m, t, n, x, &scale, dg);
	if (st)
		return st;
	double s = 0, xm = 0, gm = 0;
	for (size_t j = 0; j < m; ++j) {
		double tt = 0;
		for (size_t i = 0; i < m; ++i) {
			tt += g[lo + i] * x[i + j * m];
			xm = fmax(xm, fabs(x[i + j * m]));
		}
		s += tt * g[lo + j];
		gm += g[lo + j] * g[lo + j];
	}
	s /= scale;
	if (s < 0) {
		if (-s > 1e-10 * gm * xm / scale) {
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			        "Lyapunov solution is not positive (ill-conditioned model)");
		}
		s = 0;
	}
	*norm = sqrt(s);
	return ISD_OK;
}

enum isd_status isd_h2_lyapunov(size_t n, const double *A, const double *B, const double *C,
                                double D, double *norm, char *why, size_t nwhy, struct isd_diag *dg)
{
	isd_say(why, nwhy, "%s", "");
	if (n > ISD_LA_MAXN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "Lyapunov equation of order %zu is "
		                  "too large",
		                  n);
	if (!isfinite(D))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "non-finite feedthrough");
	if (D != 0.0) {
		*norm = INFINITY;
		isd_say(why, nwhy,
		    "not strictly proper: the response has a direct feedthrough, so "
		    "its RMS under white noise is infinite");
		return ISD_OK;
	}
	if (n == 0) {
		*norm = 0.0;
		return ISD_OK;
	}
	for (size_t i = 0; i < n * n; ++i)
		if (!isfinite(A[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "non-finite entry in A");
	double *a = malloc(n * n * sizeof *a), *a0 = malloc(n * n * sizeof *a0);
	double *u = malloc(n * n * sizeof *u), *x = malloc(n * n * sizeof *x);
	double *v = malloc(7 * n * sizeof *v);
	enum isd_status st = ISD_OK;
	if (!a || !a0 || !u || !x || !v) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                "out of memory for a Lyapunov "
		                "equation");
		goto out;
	}
	double *dsc = v, *wr = v + n, *wi = v + 2 * n, *f = v + 3 * n, *g = v + 4 * n,
	       *bs = v + 5 * n, *cs = v + 6 * n;
	memcpy(a0, A, n * n * sizeof *a0);
	if ((st = isd_la_balance(n, a0, dsc, dg)))
		goto out;
	for (size_t i = 0; i < n; ++i) {
		bs[i] = B[i] / dsc[i];
		cs[i] = C[i] * dsc[i];
	}
	/* Stable eigenvalues first; f = U^T B, g = C U. */
	size_t k = 0;
	memcpy(a, a0, n * n * sizeof *a);
	if ((st = isd_la_schur(n, a, u, wr, wi, sel_stable, &k, dg)))
		goto out;
	project(n, u, bs, cs, f, g);
	size_t lo = 0, m = (size_t)k; /* the block [lo, lo + m) to solve on */
	if (m < n) {
		/* Poles on or right of the axis: harmless only if the road cannot
		 * excite them (trailing block of f negligible) or the output cannot
		 * see them (with them leading, leading block of g negligible). */
		char tmp[192];
		isd_stab_classify(n, wr, wi, tmp, sizeof tmp);
		double fn = norm2(n, f), gn = norm2(n, g);
		if (!(norm2(n - m, f + m) <= ISD_H2_DEFLATE_RTOL * fn)) {
			memcpy(a, a0, n * n * sizeof *a);
			if ((st = isd_la_schur(n, a, u, wr, wi, sel_unstable, &k, dg)))
				goto out;
			project(n, u, bs, cs, f, g);
			if (norm2((size_t)k, g) <= ISD_H2_DEFLATE_RTOL * gn) {
				lo = (size_t)k;
				m = n - (size_t)k;
			} else {
				*norm = INFINITY;
				isd_say(why, nwhy, "%s: the RMS under white noise is infinite", tmp);
				goto out;
			}
		}
	}
	if (m == 0) {
		*norm = 0.0;
		goto out;
	}
	st = block_norm(n, a, lo, m, f, g, x, norm, dg);
out:
	free(a);
	free(a0);
	free(u);
	free(x);
	free(v);
	return st;
}

enum isd_status isd_h2_ss(const struct isd_ss *ss, size_t out, double *norm, char *why, size_t nwhy,
                          struct isd_diag *dg)
{
	if (out >= ss->p)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "model has no output %zu", out);
	struct isd_ss one;
	enum isd_status st = isd_ss_select(ss, &out, 1, &one, dg);
	if (!st)
		st = isd_h2_lyapunov(one.n, one.A, one.B, one.C, one.D[0], norm, why, nwhy, dg);
	isd_ss_fini(&one);
	return st;
}
