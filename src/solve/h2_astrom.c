/* ||num/den||_2 by Åström's recursion, with a denominator prepared once for
 * several numerators.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/h2.h"

#include <math.h>
#include <stddef.h>

#include "isd/diag.h"
#include "routh.h"

static enum isd_status bad_coefficients(struct isd_diag *dg)
{
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
	                  "H2 norm of a transfer function with a zero or non-finite "
	                  "coefficient set");
}

enum isd_status isd_h2_den_prepare(const struct isd_poly *den, struct isd_h2_den *p,
                                   struct isd_diag *dg)
{
	isd_poly_copy(&p->d, den);
	isd_poly_trim(&p->d, 0.0);
	if (!isd_poly_finite(&p->d) || isd_poly_is_zero(&p->d))
		return bad_coefficients(dg);
	/* Scale s = w0 x (w0 the geometric mean of the nonzero root magnitudes):
	 * a~_i = a_i w0^-i, b~_j = b_j w0^(-1-j), I = w0 I~.  Then make a~ monic. */
	int n = p->d.deg, lo = isd_poly_zeros_at_origin(&p->d);
	double w0 = n > lo ? pow(fabs(p->d.c[lo] / p->d.c[n]), 1.0 / (n - lo)) : 1.0;
	p->w0 = w0 > 0 && isfinite(w0) ? w0 : 1.0;
	p->certified = -1;
	p->decided = false;
	return ISD_OK;
}

bool isd_h2_den_clearly_damped(struct isd_h2_den *p)
{
	if (p->certified < 0)
		p->certified = p->d.c[0] != 0.0 && isd_stab_certify(&p->d, p->w0);
	return p->certified;
}

/* The verdict on the denominator, and its Routh rows when it is stable:
 * taken once, on the first numerator that needs them.  The certificate and
 * the rows start from the same scaled, monic coefficients: computed once. */
static enum isd_status decide(struct isd_h2_den *p, struct isd_diag *dg)
{
	if (p->decided)
		return ISD_OK;
	int n = p->d.deg;
	long double c[ISD_POLY_MAXDEG + 1]; /* c[i] = d_i w0^(i - n) / d_n */
	bool finite = isd_stab_scale_monic(&p->d, p->w0, c);
	if (p->certified < 0) /* isd_h2_den_clearly_damped, on these numbers */
		p->certified = p->d.c[0] != 0.0 && isd_stab_certify_can(&p->d, p->w0) && finite &&
		               isd_stab_certify_scaled(n, c);
	/* Stability by the one decision (isd_pole_damped), never by the
	 * recursion's pivots: their relative size mixes the damping of one mode
	 * with the spread of the others (a wheel mode of damping ratio 3e-13
	 * beside a pole at 2e13 rad/s passes with pivots of 0.1), so modes and
	 * this norm would disagree. */
	if (p->certified) {
		p->stab = ISD_STAB_STABLE;
		p->why[0] = '\0';
	} else {
		enum isd_status st =
		    isd_poly_stability_roots(&p->d, &p->stab, p->why, sizeof p->why, dg);
		if (st)
			return st;
	}
	p->routh_ok = true;
	if (p->stab == ISD_STAB_STABLE) {
		long double a[ISD_POLY_MAXDEG + 1]; /* descending: a[i] = c[n - i] */
		for (int i = 0; i <= n; ++i)
			a[i] = c[n - i];
		p->routh_ok = isd_routh_rows_alpha(n, a, p->rows, p->alpha, false, NULL);
		long double f = 1.0L / p->w0;
		for (int j = 0; j < n; ++j) {
			p->fb[j] = f;
			f /= p->w0;
		}
	}
	p->decided = true;
	return ISD_OK;
}

enum isd_status isd_h2_astrom_den(struct isd_h2_den *p, const struct isd_poly *num,
                                  double *norm, char *why, size_t nwhy, struct isd_diag *dg)
{
	if (why && nwhy)
		why[0] = '\0';
	/* num trimmed of exact-zero leading terms, read in place */
	int bdeg = num->deg;
	while (bdeg > 0 && num->c[bdeg] == 0.0)
		--bdeg;
	bool zero = true;
	for (int i = 0; i <= bdeg; ++i) {
		if (!isfinite(num->c[i]))
			return bad_coefficients(dg);
		zero = zero && num->c[i] == 0.0;
	}
	if (zero) {
		*norm = 0.0;
		return ISD_OK;
	}
	int n = p->d.deg;
	if (bdeg >= n) {
		*norm = INFINITY;
		isd_say(why, nwhy,
		    "not strictly proper: the response has a direct feedthrough, so "
		    "its RMS under white noise is infinite");
		return ISD_OK;
	}
	enum isd_status st = decide(p, dg);
	if (st)
		return st;
	if (p->stab != ISD_STAB_STABLE) {
		*norm = INFINITY;
		isd_say(why, nwhy, "%s: the RMS under white noise is infinite", p->why);
		return ISD_OK;
	}
	if (!p->routh_ok)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		                  "H2 norm: Routh's recursion fails on a denominator whose poles are "
		                  "all damped (parameters too far apart for double precision)");
	long double bb[ISD_POLY_MAXDEG + 1], a0 = p->d.c[n];
	for (int j = 0; j < n; ++j) {
		int pw = n - 1 - j;
		bb[j] = (pw <= bdeg ? num->c[pw] : 0.0) * p->fb[j] / a0;
	}
	double I = (double)isd_routh_b_pass(n, p->rows, p->alpha, bb) * p->w0;
	*norm = sqrt(I);
	if (!isfinite(*norm)) {
		*norm = INFINITY;
		isd_say(why, nwhy, "the H2 norm overflows");
	}
	return ISD_OK;
}

enum isd_status isd_h2_astrom(const struct isd_poly *num, const struct isd_poly *den, double *norm,
                              char *why, size_t nwhy, struct isd_diag *dg)
{
	isd_say(why, nwhy, "%s", "");
	struct isd_h2_den p;
	enum isd_status st = isd_h2_den_prepare(den, &p, dg);
	return st ? st : isd_h2_astrom_den(&p, num, norm, why, nwhy, dg);
}
