/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/quarter.h"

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

enum isd_status isd_quarter_freq(const struct isd_quarter_tf *tf, const double *w, size_t n,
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

enum isd_status isd_quarter_response(const struct isd_quarter *car, const double *w, size_t n,
                                     struct isd_table **out, struct isd_diag *dg)
{
	return isd_quarter_response_of(car, w, n, NULL, out, dg);
}

enum isd_status isd_quarter_response_of(const struct isd_quarter *car, const double *w, size_t n,
                                        const bool want[ISD_QOUT_N], struct isd_table **out,
                                        struct isd_diag *dg)
{
	*out = NULL;
	struct isd_quarter_tf tf;
	enum isd_status st = isd_quarter_tf(car, &tf, dg);
	if (st)
		return st;
	if (n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "a response needs at least one "
		                  "frequency");
	struct isd_table *t = isd_table_new(n);
	if (!t)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory for a response table");
	const struct isd_dim rad_s = isd_dim_make(0, 0, -1, 1, 0);
	const struct isd_dim dims[ISD_QOUT_N] = {ISD_DIM_NONE, ISD_DIM_NONE,
	                                         isd_dim_make(0, 0, -2, 0, 0), ISD_DIM_NONE,
	                                         isd_dim_make(1, 0, -2, 0, 0)};
	double *cw = isd_table_add_num(t, "w", rad_s, NULL, 1.0);
	double *cf = isd_table_add_num(t, "f", rad_s, "Hz", 2.0 * M_PI);
	double *mag[ISD_QOUT_N] = {NULL}, *ph[ISD_QOUT_N] = {NULL};
	bool okc = cw && cf;
	char name[32];
	for (int o = 0; o < ISD_QOUT_N && okc; ++o) {
		if (want && !want[o])
			continue;
		mag[o] = isd_table_add_num(t, isd_qout_name((enum isd_qout)o), dims[o], NULL, 1.0);
		snprintf(name, sizeof name, "%s_phase", isd_qout_name((enum isd_qout)o));
		ph[o] = isd_table_add_num(t, name, isd_dim_make(0, 0, 0, 1, 0), "deg",
		                          M_PI / 180.0);
		okc = mag[o] && ph[o];
	}
	/* the gains per unit road velocity of the outputs asked for */
	const enum isd_qout vo[3] = {ISD_QOUT_ACC, ISD_QOUT_DEFL, ISD_QOUT_TYRE};
	static const char *const vname[3] = {"acc_v", "defl_v", "tyre_v"};
	const struct isd_dim vdim[3] = {isd_dim_make(0, 0, -1, 0, 0), isd_dim_make(0, 0, 1, 0, 0),
	                                isd_dim_make(1, 0, -1, 0, 0)};
	double *vc[3] = {NULL, NULL, NULL};
	for (int k = 0; k < 3 && okc; ++k)
		if (mag[vo[k]])
			okc = (vc[k] = isd_table_add_num(t, vname[k], vdim[k], NULL, 1.0)) != NULL;
	if (!okc) {
		isd_table_free(t);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory for a response table");
	}
	if ((st = isd_quarter_freq(&tf, w, n, mag, ph, dg))) {
		isd_table_free(t);
		return st;
	}
	for (size_t i = 0; i < n; ++i) {
		cw[i] = w[i];
		cf[i] = w[i];
		for (int k = 0; k < 3; ++k) {
			if (!vc[k])
				continue;
			if (w[i] > 0) {
				vc[k][i] = mag[vo[k]][i] / w[i];
				continue;
			}
			/* Per unit road velocity at w = 0: the limit of the cancelled ratio. */
			struct isd_rat r;
			double m, p;
			if ((st = isd_quarter_tf_out(&tf, vo[k], ISD_ROAD_VEL, &r, dg))) {
				isd_table_free(t);
				return st;
			}
			limit_at_zero(&r, &m, &p);
			vc[k][i] = m;
		}
	}
	*out = t;
	return ISD_OK;
}
