/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/h2.h"
#include "isd/quarter.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/units.h"

/* The roots of Delta without the factors no road input reaches (the
 * coefficient-scaled companion matrix, balanced by dgeev): the poles of
 * every response, with an error of a few rounding units of each pole's own
 * magnitude.  The eigenvalues of the state-space model lose the slow poles
 * of a car whose poles span many decades (a 1e-10 kg body put a pole at
 * s = 0 and damped the wheel mode by 23 %), so modes and the RMS measures
 * would not agree. */
enum isd_status isd_quarter_poles(const struct isd_quarter *car, struct isd_mode *v, size_t cap,
                                  size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_poly G;
	enum isd_status st = isd_quarter_pole_poly(car, &G, dg);
	if (st)
		return st;
	isd_poly_trim(&G, 0.0);
	double wr[ISD_POLY_MAXDEG + 1], wi[ISD_POLY_MAXDEG + 1];
	if ((st = isd_poly_roots(&G, wr, wi, dg)))
		return st;
	size_t ns = (size_t)G.deg;
	for (size_t i = 0; i < ns; ++i)
		if (!isfinite(wr[i]) || !isfinite(wi[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                  "modes: the poles of this car overflow (parameters too "
			                  "far apart for double precision)");
	return isd_modes_from_eig(wr, wi, ns, ns, v, cap, n, dg);
}

enum isd_status isd_quarter_modes(const struct isd_quarter *car, struct isd_table **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	struct isd_mode v[ISD_POLY_MAXDEG + 8];
	size_t n;
	enum isd_status st = isd_quarter_poles(car, v, sizeof v / sizeof *v, &n, dg);
	if (st)
		return st;
	return isd_modes_table(v, n, out, dg);
}

/* |N(jw)|^2 as a polynomial in x = w^2: E(x)^2 + x O(x)^2 with
 * N(jw) = E(w^2) + j w O(w^2). */
static enum isd_status mag2_poly(const struct isd_poly *N, struct isd_poly *P, struct isd_diag *dg)
{
	struct isd_poly E, O, t;
	isd_poly_const(&E, 0.0);
	isd_poly_const(&O, 0.0);
	E.deg = N->deg / 2;
	O.deg = N->deg >= 1 ? (N->deg - 1) / 2 : 0;
	for (int i = 0; i <= E.deg; ++i)
		E.c[i] = 0.0;
	for (int i = 0; i <= O.deg; ++i)
		O.c[i] = 0.0;
	for (int k = 0; k <= N->deg; ++k) {
		double sg = ((k / 2) % 2) ? -1.0 : 1.0;
		if (k % 2 == 0)
			E.c[k / 2] = sg * N->c[k];
		else
			O.c[k / 2] = sg * N->c[k];
	}
	isd_poly_trim(&E, 0.0);
	isd_poly_trim(&O, 0.0);
	enum isd_status st;
	if ((st = isd_poly_mul(&E, &E, P, dg)) || (st = isd_poly_mul(&O, &O, &t, dg)) ||
	    (st = isd_poly_shift(&t, 1, &t, dg)))
		return st;
	isd_poly_add(P, &t, P);
	return ISD_OK;
}

/* d/dx of P/R up to the positive factor R^2. */
static double slope(const struct isd_poly *P, const struct isd_poly *dP, const struct isd_poly *R,
                    const struct isd_poly *dR, double x)
{
	return isd_poly_eval_real(dP, x) * isd_poly_eval_real(R, x) -
	       isd_poly_eval_real(P, x) * isd_poly_eval_real(dR, x);
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

enum isd_status isd_quarter_peaks(const struct isd_quarter *car, enum isd_qout o,
                                  struct isd_peak *v, size_t cap, size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_quarter_tf tf;
	struct isd_rat r;
	struct isd_mode modes[ISD_POLY_MAXDEG + 8];
	size_t nm;
	enum isd_status st;
	if ((st = isd_quarter_tf(car, &tf, dg)) ||
	    (st = isd_quarter_tf_out(&tf, o, ISD_ROAD_DISP, &r, dg)) ||
	    (st = isd_quarter_poles(car, modes, sizeof modes / sizeof *modes, &nm, dg)))
		return st;
	struct isd_poly P, R, dP, dR;
	if ((st = mag2_poly(&r.num, &P, dg)) || (st = mag2_poly(&r.den, &R, dg)))
		return st;
	isd_poly_deriv(&P, &dP);
	isd_poly_deriv(&R, &dR);

	/* Extra grid points: the damped and natural frequencies of the poles. */
	double extra[2 * (ISD_POLY_MAXDEG + 8)], wmin = INFINITY, wmax = 0;
	size_t ne = 0;
	for (size_t i = 0; i < nm; ++i) {
		if (modes[i].wn > 0) {
			wmin = fmin(wmin, modes[i].wn);
			wmax = fmax(wmax, modes[i].wn);
			extra[ne++] = modes[i].wn;
		}
		if (modes[i].im > 0)
			extra[ne++] = modes[i].im;
	}
	if (!(wmax > 0))
		return ISD_OK;
	qsort(extra, ne, sizeof *extra, cmp_double);
	double lo = log10(wmin) - 3, hi = log10(wmax) + 3;
	size_t ng = (size_t)ceil((hi - lo) * ISD_PEAK_GRID) + 1, ie = 0;

	/* Walk the merged grid; a + to - change of the slope brackets a maximum. */
	double xa = 0, ga = 0;
	bool have = false;
	for (size_t i = 0; i < ng || ie < ne;) {
		double wg = i < ng ? pow(10.0, lo + (hi - lo) * (double)i / (double)(ng - 1))
		                   : INFINITY;
		double w;
		if (ie < ne && extra[ie] <= wg)
			w = extra[ie++];
		else {
			w = wg;
			++i;
		}
		double x = w * w, g = slope(&P, &dP, &R, &dR, x);
		if (g == 0.0 || !isfinite(g))
			continue;
		if (have && ga > 0 && g < 0) {
			double a = xa, b = x;
			for (int it = 0; it < 200 && b - a > 2 * ISD_PEAK_RTOL * a; ++it) {
				double m = sqrt(a * b);
				if (!(m > a && m < b))
					break;
				if (slope(&P, &dP, &R, &dR, m) > 0)
					a = m;
				else
					b = m;
			}
			double xm = sqrt(a * b);
			if (*n == cap)
				return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
				                  "room for %zu peaks, need more", cap);
			double hr, hi;
			v[*n].w = sqrt(xm);
			isd_rat_eval(&r, 0.0, v[*n].w, &hr, &hi);
			v[*n].gain = isfinite(hr) && isfinite(hi) ? hypot(hr, hi) : INFINITY;
			++*n;
		}
		xa = x;
		ga = g;
		have = true;
	}
	return ISD_OK;
}

enum isd_status isd_quarter_peaks_table(const struct isd_quarter *car, enum isd_qout o,
                                        struct isd_table **out, struct isd_diag *dg)
{
	*out = NULL;
	struct isd_peak v[4 * (ISD_POLY_MAXDEG + 8)];
	size_t n;
	enum isd_status st = isd_quarter_peaks(car, o, v, sizeof v / sizeof *v, &n, dg);
	if (st)
		return st;
	const struct isd_dim dims[ISD_QOUT_N] = {ISD_DIM_NONE, ISD_DIM_NONE,
	                                         isd_dim_make(0, 0, -2, 0, 0), ISD_DIM_NONE,
	                                         isd_dim_make(1, 0, -2, 0, 0)};
	return isd_peaks_table(v, n, dims[o], out, dg);
}
