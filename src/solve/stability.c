/* The one stability decision (isd_pole_damped) and what applies it to
 * poles and polynomials: the verdict in words, a certificate without the
 * roots, the Routh-Hurwitz cross-check.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/h2.h"

#include <math.h>
#include <stddef.h>

#include "isd/diag.h"
#include "routh.h"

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

bool isd_poly_clearly_damped(const struct isd_poly *p)
{
	struct isd_poly d;
	isd_poly_copy(&d, p);
	isd_poly_trim(&d, 0.0);
	int n = d.deg;
	if (n < 1 || d.c[0] == 0.0 || !isfinite(d.c[0]) || !isfinite(d.c[n]))
		return false; /* a root at s = 0 is never damped */
	return isd_stab_certify(&d, pow(fabs(d.c[0] / d.c[n]), 1.0 / n));
}

/* The checks isd_stab_certify makes before it scales p. */
bool isd_stab_certify_can(const struct isd_poly *p, double w0)
{
	int n = p->deg;
	return n >= 1 && p->c[0] != 0.0 && isfinite(p->c[0]) && isfinite(p->c[n]) && w0 > 0 &&
	       isfinite(w0);
}

bool isd_stab_scale_monic(const struct isd_poly *p, double w0, long double *c)
{
	int n = p->deg;
	bool finite = true;
	long double f = 1.0L;
	for (int i = n; i >= 0; --i) { /* ascending, c[i] = d_i w0^(i - n) / d_n */
		c[i] = p->c[i] * f / p->c[n];
		finite = finite && isfinite((double)c[i]);
		f /= w0;
	}
	return finite;
}

bool isd_stab_certify(const struct isd_poly *p, double w0)
{
	/* Scale s = w0 x so that the roots' geometric mean is 1, make monic. */
	long double c[ISD_POLY_MAXDEG + 1];
	return isd_stab_certify_can(p, w0) && isd_stab_scale_monic(p, w0, c) &&
	       isd_stab_certify_scaled(p->deg, c);
}

bool isd_stab_certify_scaled(int n, const long double *c)
{
	/* Rotate by theta (sin theta = ISD_STAB_CERT_RTOL): every root has a
	 * damping ratio above sin theta exactly when g(s) = p(e^(j theta) s) has
	 * every root in the open left half plane (p is real, so the conjugate
	 * roots, turned the other way, move further left).  On the axis,
	 * h(w) = (j)^-n e^(-j n theta) g(j w) = U(w) + j V(w) with U of degree n
	 * (leading coefficient 1) and V of degree n - 1, real:
	 *   U_k + j V_k = c_k (e^(-j(pi/2 + theta)))^(n - k).
	 * g is Hurwitz when the Sturm chain U, V, -rem(U, V), ... has n + 1
	 * members, each one degree lower, with leading coefficients alternating
	 * +, -, +, ... (the Cauchy index of V/U is -n: Hermite-Biehler); for
	 * theta = 0 it is Routh's array.  Descending coefficients below. */
	long double u[ISD_POLY_MAXDEG + 1], v[ISD_POLY_MAXDEG + 1];
	long double st = ISD_STAB_CERT_RTOL, ct = sqrtl(1.0L - st * st);
	long double er = 1.0L, ei = 0.0L; /* e^(-j m (pi/2 + theta)), m = n - k */
	for (int m = 0; m <= n; ++m) {
		u[m] = c[n - m] * er;
		v[m] = c[n - m] * ei;
		/* times e^(-j(pi/2 + theta)) = -j (ct - j st) = -st - j ct */
		long double r = -er * st + ei * ct, im = -er * ct - ei * st;
		er = r;
		ei = im;
	}
	v[0] = 0.0L; /* exactly: m = 0 has no imaginary part */
	long double *a = u, *b = v + 1; /* degrees n and n - 1 */
	long double sign = 1.0L;        /* the sign a's leading coefficient must have */
	for (int m = n; m >= 1; --m) {
		if (!(sign * a[0] > 0.0L) || !(-sign * b[0] > 0.0L))
			return false;
		/* a - (alpha w + beta) b, of degree m - 2 after both steps */
		long double alpha = a[0] / b[0];
		long double t1 = a[1] - (m >= 2 ? alpha * b[1] : 0.0L);
		long double beta = t1 / b[0];
		for (int i = 0; i + 2 <= m; ++i) {
			long double ab = i + 2 <= m - 1 ? alpha * b[i + 2] : 0.0L;
			long double bb = beta * b[i + 1];
			long double r = a[i + 2] - ab - bb;
			if (i == 0 && fabsl(r) < ISD_H2_SUSPECT_RTOL * (fabsl(a[2]) + fabsl(ab) + fabsl(bb)))
				return false; /* a cancellation that rounding could have signed */
			a[i] = -r; /* the next member: -rem, over a's storage */
		}
		long double *t = a;
		a = b;
		b = t;
		sign = -sign;
	}
	return true;
}

enum isd_status isd_poly_stability_roots(const struct isd_poly *p, enum isd_stab *out,
                                         char *why, size_t nwhy, struct isd_diag *dg)
{
	double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG];
	struct isd_poly q;
	isd_poly_copy(&q, p);
	isd_poly_trim(&q, 0.0);
	enum isd_status st = isd_poly_roots(&q, re, im, dg);
	if (st)
		return st;
	*out = isd_stab_classify((size_t)q.deg, re, im, why, nwhy);
	return ISD_OK;
}

enum isd_status isd_poly_stability(const struct isd_poly *p, enum isd_stab *out, char *why,
                                   size_t nwhy, struct isd_diag *dg)
{
	if (isd_poly_clearly_damped(p)) {
		isd_say(why, nwhy, "%s", "");
		*out = ISD_STAB_STABLE;
		return ISD_OK;
	}
	return isd_poly_stability_roots(p, out, why, nwhy, dg);
}

bool isd_poly_hurwitz(const struct isd_poly *p)
{
	struct isd_poly d;
	isd_poly_copy(&d, p);
	isd_poly_trim(&d, 0.0);
	if (!isd_poly_finite(&d) || isd_poly_is_zero(&d))
		return false;
	int n = d.deg;
	if (n == 0)
		return true;
	long double a[ISD_POLY_MAXDEG + 1];
	double cancel;
	double sg = d.c[n] > 0 ? 1.0 : -1.0;
	for (int i = 0; i <= n; ++i)
		a[i] = sg * d.c[n - i];
	if (!isd_routh_rows(n, a, NULL, true, &cancel))
		return false;
	if (cancel >= ISD_H2_SUSPECT_RTOL)
		return true;
	/* Passed only through heavy cancellation: let the roots decide. */
	enum isd_stab sv;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	return isd_poly_stability(&d, &sv, NULL, 0, &dg) == ISD_OK && sv == ISD_STAB_STABLE;
}
