/* A frozen copy of isd_quarter_freq as it was before its evaluation was
 * rewritten for speed (src/core/quarter_freq.c: a shared 1/Delta per block,
 * Horner on the even and odd parts, sqrt for the magnitude, the phase from
 * small increments), kept verbatim but for its name, ref_quarter_freq: a
 * complex Horner evaluation per output and point, hypot, atan2 and
 * isd_phase_follow.  The reference test_quarter_freq checks the new code
 * against; do not update it with the library.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ref_quarter_freq.h"

#include <math.h>
#include <string.h>

#include "isd/units.h"

/* Complex Horner evaluation of p at j w. */
static inline void horner_jw(const struct isd_poly *p, double w, double *re, double *im)
{
	double yr = p->c[p->deg], yi = 0.0;
	for (int i = p->deg - 1; i >= 0; --i) {
		double t = -yi * w + p->c[i];
		yi = yr * w;
		yr = t;
	}
	*re = yr;
	*im = yi;
}

/* Limit of H(jw) as w -> 0+ for the normalised r: magnitude and phase of the
 * lowest-order term (j w)^z c. */
static void limit_at_zero(const struct isd_rat *r, double *mag, double *ph)
{
	int z = isd_poly_zeros_at_origin(&r->num);
	int zd = isd_poly_zeros_at_origin(&r->den);
	if (isd_poly_is_zero(&r->num)) {
		*mag = 0.0;
		*ph = 0.0;
		return;
	}
	double c = r->num.c[z] / r->den.c[zd];
	int e = z - zd;
	*mag = e > 0 ? 0.0 : e < 0 ? INFINITY : fabs(c);
	double p = e * (M_PI / 2) + (c < 0 ? M_PI : 0.0);
	p = isd_phase_follow(0.0, p);
	if (p <= -M_PI)
		p += 2 * M_PI;
	*ph = p;
}

/* Output o is asked for (a row given for its magnitude or its phase). */
static inline bool wanted(double *const *mag, double *const *phase, int o)
{
	return (mag && mag[o]) || (phase && phase[o]);
}

enum isd_status ref_quarter_freq(const struct isd_quarter_tf *tf, const double *w, size_t n,
                                 double *const mag[ISD_QOUT_N], double *const phase[ISD_QOUT_N],
                                 struct isd_diag *dg)
{
	for (size_t i = 0; i < n; ++i)
		if (!isfinite(w[i]) || w[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "frequency %zu is %g rad/s: frequencies must be finite and "
			        "not negative",
			        i + 1, w[i]);
	/* The uncancelled num/Delta at w > 0 (a common factor only matters where
	 * it vanishes, and the only exact ones sit at s = 0); the cancelled ratio's
	 * limit at w = 0. */
	const struct isd_poly *num = tf->num, *den = &tf->delta;
	double last[ISD_QOUT_N] = {0};
	for (size_t i = 0; i < n; ++i) {
		double x = w[i];
		double re[ISD_QOUT_N], im[ISD_QOUT_N], m[ISD_QOUT_N], ph[ISD_QOUT_N];
		if (x == 0.0) {
			for (int o = 0; o < ISD_QOUT_N; ++o) {
				if (!wanted(mag, phase, o))
					continue;
				struct isd_rat r = {num[o], *den};
				enum isd_status st = isd_rat_normalize(&r, dg);
				if (st)
					return st;
				limit_at_zero(&r, &m[o], &ph[o]);
			}
		} else {
			double dr, di;
			horner_jw(den, x, &dr, &di);
			double d2 = dr * dr + di * di, ir = dr / d2, ii = -di / d2;
			for (int o = 0; o < ISD_QOUT_N; ++o) {
				if (!wanted(mag, phase, o))
					continue;
				double nr, ni;
				horner_jw(&num[o], x, &nr, &ni);
				re[o] = nr * ir - ni * ii;
				im[o] = nr * ii + ni * ir;
				m[o] = hypot(re[o], im[o]);
				ph[o] = phase ? atan2(im[o], re[o]) : 0.0;
				if (!isfinite(re[o]) || !isfinite(im[o]))
					return isd_errorf(
					        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
					        "the %s gain at %g rad/s is not finite: the frequency "
					        "is on an undamped mode, or the model's numbers "
					        "overflow double precision there",
					        isd_qout_name((enum isd_qout)o), x);
			}
		}
		for (int o = 0; o < ISD_QOUT_N; ++o) {
			if (mag && mag[o])
				mag[o][i] = m[o];
			if (phase && phase[o]) {
				double p = i == 0 ? ph[o] : isd_phase_follow(last[o], ph[o]);
				if (i == 0 && p <= -M_PI)
					p += 2 * M_PI;
				phase[o][i] = p;
				last[o] = p;
			}
		}
	}
	return ISD_OK;
}

