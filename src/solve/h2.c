/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/h2.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/diag.h"

bool isd_pole_damped(double re, double im)
{
	double m = hypot(re, im);
	return isfinite(m) && re < -ISD_STAB_RTOL * m;
}

bool isd_pole_on_axis(double re, double im)
{
	double m = hypot(re, im);
	return isfinite(m) && fabs(re) <= ISD_STAB_RTOL * m;
}

/* Two roots count as one repeated root when closer than this relative to
 * their magnitude (roots of a double root split by about sqrt(eps)). */
#define REPEAT_RTOL 1e-6

enum isd_stab isd_stab_classify(size_t n, const double *re, const double *im, char *why,
                                size_t nwhy)
{
	isd_say(why, nwhy, "%s", "");
	for (size_t i = 0; i < n; ++i)
		if (!isfinite(re[i]) || !isfinite(im[i])) {
			isd_say(why, nwhy, "the poles could not be computed (a non-finite value)");
			return ISD_STAB_UNSTABLE;
		}
	/* Worst right-half-plane pole: the largest Re/|lambda|. */
	long worst = -1;
	double worst_ratio = 0.0;
	for (size_t i = 0; i < n; ++i) {
		double m = hypot(re[i], im[i]);
		if (m > 0 && !isd_pole_damped(re[i], im[i]) && !isd_pole_on_axis(re[i], im[i]) &&
		    re[i] / m > worst_ratio) {
			worst_ratio = re[i] / m;
			worst = (long)i;
		}
	}
	if (worst >= 0) {
		isd_say(why, nwhy, "unstable: pole at s = %.6g%+.6gj in the right half plane",
		    re[worst], fabs(im[worst]));
		return ISD_STAB_UNSTABLE;
	}
	/* Poles on the axis: repeated ones grow like t, simple ones persist. */
	long axis = -1;
	for (size_t i = 0; i < n; ++i) {
		double m = hypot(re[i], im[i]);
		if (!isd_pole_on_axis(re[i], im[i]))
			continue;
		for (size_t j = 0; j < n; ++j)
			if (j != i && hypot(re[j] - re[i], im[j] - im[i]) <= REPEAT_RTOL * m) {
				if (m == 0.0)
					isd_say(why, nwhy,
					    "unstable: repeated pole at s = 0 (drift without "
					    "restoring force)");
				else
					isd_say(why, nwhy,
					    "unstable: repeated undamped mode at %.6g rad/s "
					    "(%.6g Hz)",
					    fabs(im[i]), fabs(im[i]) / (2 * M_PI));
				return ISD_STAB_UNSTABLE;
			}
		if (axis < 0 || fabs(im[i]) < fabs(im[axis]))
			axis = (long)i;
	}
	if (axis >= 0) {
		if (im[axis] == 0.0)
			isd_say(why, nwhy, "marginally stable: pole at s = 0 (an undamped drift)");
		else
			isd_say(why, nwhy, "marginally stable: undamped mode at %.6g rad/s (%.6g Hz)",
			    fabs(im[axis]), fabs(im[axis]) / (2 * M_PI));
		return ISD_STAB_MARGINAL;
	}
	return ISD_STAB_STABLE;
}

enum isd_status isd_poly_stability(const struct isd_poly *p, enum isd_stab *out, char *why,
                                   size_t nwhy, struct isd_diag *dg)
{
	double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG];
	struct isd_poly q = *p;
	isd_poly_trim(&q, 0.0);
	enum isd_status st = isd_poly_roots(&q, re, im, dg);
	if (st)
		return st;
	*out = isd_stab_classify((size_t)q.deg, re, im, why, nwhy);
	return ISD_OK;
}

/* Åström's recursion (PHYSICS.md §3.1, transcribed from §3.4) on descending
 * coefficients a[0..n] (a[0] > 0) and b[0..n-1].  With `snap`, first-column
 * entries that are rounding noise of an exact cancellation become 0.
 * Returns the integral, or -1 when a Routh entry is not positive; *cancel
 * (if not NULL) gets the smallest ratio |a1 - alpha a3| / (|a1| + |alpha a3|)
 * met in the first column, a measure of how close to marginal the
 * recursion came. */
static double astrom_rec(int n, const long double *a_in, const long double *b_in, bool snap,
                         double *cancel)
{
	/* Extended precision (64-bit significand on x86-64): a lightly damped
	 * mode makes the first column cancel to ~1e-9 of its terms, which in
	 * double left J5 of a 1 g body 1.4e-9 from its closed form; three more
	 * digits bring that to 1e-12. */
	long double a[ISD_POLY_MAXDEG + 1], b[ISD_POLY_MAXDEG + 1];
	long double an[ISD_POLY_MAXDEG + 1], bn[ISD_POLY_MAXDEG + 1], I = 0.0L;
	for (int i = 0; i <= n; ++i)
		a[i] = a_in[i];
	for (int i = 0; i < n; ++i)
		b[i] = b_in[i];
	if (cancel)
		*cancel = 1.0;
	for (int k = n; k >= 1; --k) {
		if (!(a[0] > 0.0L) || !(a[1] > 0.0L))
			return -1.0;
		long double alpha = a[0] / a[1], beta = b[0] / a[1];
		I += beta * beta / (2.0L * alpha);
		for (int i = 0; i < k; ++i) {
			if (i % 2 == 0) {
				an[i] = a[i + 1];
			} else {
				long double t = i + 2 <= k ? alpha * a[i + 2] : 0.0L;
				long double v = a[i + 1] - t;
				long double mag = fabsl(a[i + 1]) + fabsl(t);
				if (snap && fabsl(v) <= ISD_H2_ROUTH_RTOL * mag)
					v = 0.0L;
				if (cancel && i == 1 && mag > 0)
					*cancel = fmin(*cancel, (double)(fabsl(v) / mag));
				an[i] = v;
			}
		}
		for (int i = 1; i < k; ++i)
			bn[i - 1] = i % 2 == 1 ? b[i] : b[i] - beta * a[i + 1];
		for (int i = 0; i < k; ++i)
			a[i] = an[i];
		for (int i = 0; i + 1 < k; ++i)
			b[i] = bn[i];
	}
	return (double)I;
}

static bool poly_finite(const struct isd_poly *p)
{
	for (int i = 0; i <= p->deg; ++i)
		if (!isfinite(p->c[i]))
			return false;
	return true;
}

bool isd_poly_hurwitz(const struct isd_poly *p)
{
	struct isd_poly d = *p;
	isd_poly_trim(&d, 0.0);
	if (!poly_finite(&d) || isd_poly_is_zero(&d))
		return false;
	int n = d.deg;
	if (n == 0)
		return true;
	long double a[ISD_POLY_MAXDEG + 1], b[ISD_POLY_MAXDEG + 1] = {0};
	double cancel = 1.0;
	double sg = d.c[n] > 0 ? 1.0 : -1.0;
	for (int i = 0; i <= n; ++i)
		a[i] = sg * d.c[n - i];
	if (astrom_rec(n, a, b, true, &cancel) < 0)
		return false;
	if (cancel >= ISD_H2_SUSPECT_RTOL)
		return true;
	/* Passed only through heavy cancellation: let the roots decide. */
	enum isd_stab sv;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	return isd_poly_stability(&d, &sv, NULL, 0, &dg) == ISD_OK && sv == ISD_STAB_STABLE;
}

enum isd_status isd_h2_astrom(const struct isd_poly *num, const struct isd_poly *den, double *norm,
                              char *why, size_t nwhy, struct isd_diag *dg)
{
	isd_say(why, nwhy, "%s", "");
	struct isd_poly d = *den, b = *num;
	isd_poly_trim(&d, 0.0);
	isd_poly_trim(&b, 0.0);
	if (!poly_finite(&d) || !poly_finite(&b) || isd_poly_is_zero(&d))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "H2 norm of a transfer function with a zero or non-finite "
		                  "coefficient set");
	if (isd_poly_is_zero(&b)) {
		*norm = 0.0;
		return ISD_OK;
	}
	int n = d.deg;
	if (b.deg >= n) {
		*norm = INFINITY;
		isd_say(why, nwhy,
		    "not strictly proper: the response has a direct feedthrough, so "
		    "its RMS under white noise is infinite");
		return ISD_OK;
	}
	/* Scale s = w0 x (w0 the geometric mean of the nonzero root magnitudes):
	 * a~_i = a_i w0^-i, b~_j = b_j w0^(-1-j), I = w0 I~.  Then make a~ monic. */
	int lo = isd_poly_zeros_at_origin(&d);
	double w0 = n > lo ? pow(fabs(d.c[lo] / d.c[n]), 1.0 / (n - lo)) : 1.0;
	if (!(w0 > 0) || !isfinite(w0))
		w0 = 1.0;
	long double a[ISD_POLY_MAXDEG + 1], bb[ISD_POLY_MAXDEG + 1];
	long double f = 1.0L, a0 = d.c[n];
	for (int i = 0; i <= n; ++i) {
		a[i] = d.c[n - i] * f / a0;
		f /= w0;
	}
	f = 1.0L / w0;
	for (int j = 0; j < n; ++j) {
		int pw = n - 1 - j;
		bb[j] = (pw <= b.deg ? b.c[pw] : 0.0) * f / a0;
		f /= w0;
	}
	/* Stability by the one decision (isd_pole_damped) on the roots of den,
	 * never by the recursion's pivots: their relative size mixes the damping
	 * of one mode with the spread of the others (a wheel mode of damping
	 * ratio 3e-13 beside a pole at 2e13 rad/s passes with pivots of 0.1),
	 * so modes and this norm would disagree. */
	enum isd_stab sv;
	char tmp[192];
	enum isd_status st = isd_poly_stability(&d, &sv, tmp, sizeof tmp, dg);
	if (st)
		return st;
	if (sv != ISD_STAB_STABLE) {
		*norm = INFINITY;
		isd_say(why, nwhy, "%s: the RMS under white noise is infinite", tmp);
		return ISD_OK;
	}
	double I = astrom_rec(n, a, bb, false, NULL);
	if (!(I >= 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  "H2 norm: Routh's recursion fails on a denominator whose poles are "
		                  "all damped (parameters too far apart for double precision)");
	I *= w0;
	*norm = sqrt(I);
	if (!isfinite(*norm)) {
		*norm = INFINITY;
		isd_say(why, nwhy, "the H2 norm overflows");
	}
	return ISD_OK;
}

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
