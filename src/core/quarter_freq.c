/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/quarter.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "isd/units.h"

/* p(j w) = E(u) + j w O(u) with u = -w^2, E and O the even and odd parts
 * of p each summed by Horner's rule: two independent chains of half the
 * length, one multiplication and one addition a coefficient. */
static inline void horner_jw(const struct isd_poly *p, double w, double u, double *re, double *im)
{
	int d = p->deg, de = d & ~1, dodd = d & 1 ? d : d - 1;
	double e = p->c[de], o = dodd > 0 ? p->c[dodd] : 0.0;
	for (int i = de - 2; i >= 0; i -= 2)
		e = e * u + p->c[i];
	for (int i = dodd - 2; i >= 1; i -= 2)
		o = o * u + p->c[i];
	*re = e;
	*im = w * o;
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

/* Phase increments: below this |tan| of a step atan's series is used (seven
 * terms reach double precision: the first dropped term, t^15/15, is below
 * 1e-18 of t for t <= 1/16); larger steps take a full atan2. */
#define SMALL_STEP   0.0625
/* Every ANCHOR_EVERY points the phase is taken from atan2 afresh (on the
 * branch the increments reached), so the rounding of the running sum stays
 * below ANCHOR_EVERY half-ulps of the phase. */
#define ANCHOR_EVERY 64
/* A sum of squares or products of components inside [SAFE_MIN, SAFE_MAX]
 * lost nothing to overflow, and to underflow at most 2^-1075 a term, below
 * 2^-74 of the sum; outside, the scaled routes. */
#define SAFE_MIN     0x1p-1000
#define SAFE_MAX     0x1p+1000

/* atan t for |t| <= SMALL_STEP: t (1 - u/3 + u^2/5 - ... + u^6/13), u = t^2,
 * summed by Estrin's scheme (pairs, then pairs of pairs) for a short chain
 * of dependent operations. */
static inline double atan_small(double t)
{
	double u = t * t, u2 = u * u, u4 = u2 * u2;
	double p01 = (1.0 - u * (1.0 / 3)) + u2 * (1.0 / 5 - u * (1.0 / 7));
	double p23 = (1.0 / 9 - u * (1.0 / 11)) + u2 * (1.0 / 13);
	return t * (p01 + u4 * p23);
}

/* The first phase of a response: atan2's value, moved into (-pi, pi]. */
static inline double phase_first(double p)
{
	return p <= -M_PI ? p + 2 * M_PI : p;
}

/* Output o is asked for (a row given for its magnitude or its phase). */
static inline bool wanted(double *const *mag, double *const *phase, int o)
{
	return (mag && mag[o]) || (phase && phase[o]);
}

/* Points are taken BLOCK at a time: 1/Delta at each point of a block once,
 * then each output along the block, its state in registers and its loops
 * free of dependences from point to point but for the phase's running sum. */
enum { BLOCK = 256 };

/* What one output carries from block to block. */
struct out_track {
	int o;               /* enum isd_qout */
	double *mag, *phase; /* rows to fill, either may be NULL */
	double re, im;       /* the value at the previous point (when have_z) */
	double last;         /* the unwrapped phase at the previous point */
	bool have_z;         /* re, im hold the previous point's value */
	double m0, ph0;      /* the limits at w = 0, when has_zero */
};

/* 1/Delta(j w[j]) for j < nb as ir + j ii: re/|z|^2 and -im/|z|^2, with z
 * scaled first when |z|^2 could over- or underflow (a zero gives
 * non-finite parts, caught on the outputs).  Points at w = 0 get 0. */
static void den_block(const struct isd_poly *den, const double *w, size_t nb, double *ir,
                      double *ii)
{
	for (size_t j = 0; j < nb; ++j) {
		double re, im;
		horner_jw(den, w[j], -w[j] * w[j], &re, &im);
		double d2 = re * re + im * im;
		if (!(d2 >= SAFE_MIN && d2 <= SAFE_MAX)) {
			double sc = 1.0 / fmax(fabs(re), fabs(im));
			re *= sc;
			im *= sc;
			d2 = (re * re + im * im) / sc;
		}
		double inv = w[j] == 0.0 ? 0.0 : 1.0 / d2;
		ir[j] = re * inv;
		ii[j] = -im * inv;
	}
}

/* The output's value num(j w) / Delta(j w) at each point of a block and its
 * magnitude (sqrt(re^2 + im^2), hypot only where that could over- or
 * underflow) into m.  ISD_E_NUMERIC naming the first point whose value is
 * not finite.  Points at w = 0 are left to the caller. */
static enum isd_status out_block(const struct isd_poly *num, const struct out_track *tr,
                                 const double *w, size_t nb, const double *ir, const double *ii,
                                 double *re, double *im, double *m, struct isd_diag *dg)
{
	for (size_t j = 0; j < nb; ++j) {
		double nr, ni;
		horner_jw(num, w[j], -w[j] * w[j], &nr, &ni);
		re[j] = nr * ir[j] - ni * ii[j];
		im[j] = nr * ii[j] + ni * ir[j];
	}
	for (size_t j = 0; j < nb; ++j) {
		double m2 = re[j] * re[j] + im[j] * im[j];
		if (m2 >= SAFE_MIN && m2 <= SAFE_MAX) {
			m[j] = sqrt(m2);
			continue;
		}
		m[j] = hypot(re[j], im[j]);
		if (!(m[j] <= DBL_MAX) && w[j] != 0.0)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                  "the %s gain at %g rad/s is not finite: the frequency "
			                  "is on an undamped mode, or the model's numbers "
			                  "overflow double precision there",
			                  isd_qout_name((enum isd_qout)tr->o), w[j]);
	}
	return ISD_OK;
}

/* The unwrapped phases of a block starting at point i0, each followed on
 * from the one before: last + arg(z conj z_prev), the principal value of
 * the increment, which is the branch isd_phase_follow(last, atan2(im, re))
 * picks (the one within pi of last).  A small increment costs a division
 * and atan's series; a large one, a product out of the safe range, the
 * first point, a point after w = 0, and every ANCHOR_EVERY-th point take
 * atan2.  At w = 0, the limit's phase. */
static void phase_block(struct out_track *tr, size_t i0, const double *w, size_t nb,
                        const double *re, const double *im)
{
	double last = tr->last, pr = tr->re, pim = tr->im;
	bool have_z = tr->have_z;
	double *ph = tr->phase + i0;
	for (size_t j = 0; j < nb; ++j) {
		size_t i = i0 + j;
		if (w[j] == 0.0) {
			last = ph[j] =
			        i == 0 ? phase_first(tr->ph0) : isd_phase_follow(last, tr->ph0);
			have_z = false;
			continue;
		}
		double a = re[j] * pr + im[j] * pim, b = im[j] * pr - re[j] * pim;
		if (have_z && i % ANCHOR_EVERY != 0 && a >= SAFE_MIN && a <= SAFE_MAX &&
		    fabs(b) <= SMALL_STEP * a)
			last += atan_small(b / a);
		else if (i > 0)
			last = isd_phase_follow(last, atan2(im[j], re[j]));
		else
			last = phase_first(atan2(im[j], re[j]));
		ph[j] = last;
		pr = re[j];
		pim = im[j];
		have_z = true;
	}
	tr->last = last;
	tr->re = pr;
	tr->im = pim;
	tr->have_z = have_z;
}

/* The limits at w = 0 of every tracked output (the normalised ratios). */
static enum isd_status limits_at_zero(const struct isd_quarter_tf *tf, struct out_track *tr,
                                      int nout, struct isd_diag *dg)
{
	for (int k = 0; k < nout; ++k) {
		struct isd_rat r = {tf->num[tr[k].o], tf->delta};
		enum isd_status st = isd_rat_normalize(&r, dg);
		if (st)
			return st;
		limit_at_zero(&r, &tr[k].m0, &tr[k].ph0);
	}
	return ISD_OK;
}

enum isd_status isd_quarter_freq(const struct isd_quarter_tf *tf, const double *w, size_t n,
                                 double *const mag[ISD_QOUT_N], double *const phase[ISD_QOUT_N],
                                 struct isd_diag *dg)
{
	bool has_zero = false;
	for (size_t i = 0; i < n; ++i) {
		if (!isfinite(w[i]) || w[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "frequency %zu is %g rad/s: frequencies must be finite and "
			        "not negative",
			        i + 1, w[i]);
		has_zero |= w[i] == 0.0;
	}
	struct out_track tr[ISD_QOUT_N];
	int nout = 0;
	for (int o = 0; o < ISD_QOUT_N; ++o)
		if (wanted(mag, phase, o))
			tr[nout++] = (struct out_track){.o = o,
			                                .mag = mag ? mag[o] : NULL,
			                                .phase = phase ? phase[o] : NULL};
	enum isd_status st;
	if (has_zero && (st = limits_at_zero(tf, tr, nout, dg)))
		return st;
	/* The uncancelled num/Delta at w > 0 (a common factor only matters where
	 * it vanishes, and the only exact ones sit at s = 0); the cancelled
	 * ratio's limit at w = 0. */
	double ir[BLOCK], ii[BLOCK], re[BLOCK], im[BLOCK], m[BLOCK];
	for (size_t i0 = 0; i0 < n; i0 += BLOCK) {
		size_t nb = n - i0 < BLOCK ? n - i0 : BLOCK;
		const double *wb = w + i0;
		den_block(&tf->delta, wb, nb, ir, ii);
		for (int k = 0; k < nout; ++k) {
			st = out_block(&tf->num[tr[k].o], &tr[k], wb, nb, ir, ii, re, im, m, dg);
			if (st)
				return st;
			for (size_t j = 0; has_zero && j < nb; ++j)
				if (wb[j] == 0.0)
					m[j] = tr[k].m0;
			if (tr[k].mag)
				memcpy(tr[k].mag + i0, m, nb * sizeof *m);
			if (tr[k].phase)
				phase_block(&tr[k], i0, wb, nb, re, im);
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
