/* Unit tests: the quarter car's frequency evaluation (src/core/quarter_freq.c)
 * against the code it replaced, kept frozen (ref_quarter_freq.c), against
 * the general state-space route (isd_lti_response), and where |Delta|^2
 * leaves the range of double precision.
 *
 * Tolerances against the frozen code: magnitudes 1e-12 relative, phases
 * 1e-12 rad.  Both sum the same polynomials in different backward-stable
 * orders (even and odd parts in -w^2 against complex Horner; sqrt(re^2 +
 * im^2) against hypot), so they differ by a few eps times the condition of
 * the evaluation, sum |c_i| w^i / |p(jw)|, which stays below about 1e3 on
 * these grids, next to the lightly damped zero too: some 1e-13.  The new
 * phase is a running sum of increments, each within an eps or two of the
 * true step, taken afresh from atan2 every 64 points: at most 64 half-ulps
 * of a phase of a few pi, 3e-14.  The state-space route solves (jwI - A) x
 * = B by LU, with errors that grow with that system's condition: 1e-9.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/quarter.h"
#include "ref_quarter_freq.h"
#include "tap.h"

static struct isd_diag dg;

#define MAG_RTOL   1e-12
#define PHASE_ATOL 1e-12

static struct isd_net *elem(int kind, double v)
{
	struct isd_net *n = NULL;
	enum isd_status st = kind == 0   ? isd_net_spring(v, &n, &dg)
	                     : kind == 1 ? isd_net_damper(v, &n, &dg)
	                                 : isd_net_inerter(v, &n, &dg);
	return st ? NULL : n;
}

/* parallel(spring(k), damper(c), series(spring(k1), inerter(b), damper(c1))) */
static struct isd_net *five_element(double k, double c, double k1, double b, double c1)
{
	struct isd_net *e[5] = {elem(0, k), elem(1, c), elem(0, k1), elem(2, b), elem(1, c1)};
	struct isd_net *ser = NULL, *out = NULL;
	if (e[0] && e[1] && e[2] && e[3] && e[4] && !isd_net_series(e + 2, 3, &ser, &dg)) {
		struct isd_net *top[3] = {e[0], e[1], ser};
		if (isd_net_parallel(top, 3, &out, &dg))
			out = NULL;
	}
	for (int i = 0; i < 5; ++i)
		isd_net_unref(e[i]);
	isd_net_unref(ser);
	return out;
}

/* Magnitudes and phases of all five outputs, by the new code (ref false)
 * or the frozen one, into buf (2 * ISD_QOUT_N * n): magnitudes first. */
static bool evaluate(const struct isd_quarter_tf *tf, const double *w, size_t n, bool ref,
                     double *buf)
{
	double *mag[ISD_QOUT_N], *ph[ISD_QOUT_N];
	for (int o = 0; o < ISD_QOUT_N; ++o) {
		mag[o] = buf + (size_t)o * n;
		ph[o] = buf + (size_t)(ISD_QOUT_N + o) * n;
	}
	return ref ? !ref_quarter_freq(tf, w, n, mag, ph, &dg)
	           : !isd_quarter_freq(tf, w, n, mag, ph, &dg);
}

/* The largest relative difference of magnitudes and absolute difference of
 * phases between a and b (2 * ISD_QOUT_N * n each). */
static void differences(const double *a, const double *b, size_t n, double *dm, double *dp)
{
	*dm = *dp = 0;
	for (size_t i = 0; i < ISD_QOUT_N * n; ++i) {
		double e = b[i] == 0 ? fabs(a[i]) : fabs(a[i] - b[i]) / fabs(b[i]);
		*dm = fmax(*dm, isnan(e) ? INFINITY : e);
	}
	for (size_t i = ISD_QOUT_N * n; i < 2 * ISD_QOUT_N * n; ++i)
		*dp = fmax(*dp, isnan(a[i] - b[i]) ? INFINITY : fabs(a[i] - b[i]));
}

/* The new evaluation equals the frozen one on grid w (all outputs), and
 * each output asked alone, magnitude or phase, gives the same rows as the
 * five together. */
static void same_as_before(const char *what, const struct isd_quarter *car, const double *w,
                           size_t n)
{
	struct isd_quarter_tf tf;
	double *a = malloc(2 * ISD_QOUT_N * n * sizeof *a),
	       *b = malloc(2 * ISD_QOUT_N * n * sizeof *b);
	double *row = malloc(n * sizeof *row);
	if (!ok(a && b && row && car->strut && !isd_quarter_tf(car, &tf, &dg), "%s: model", what))
		goto out;
	if (!ok(evaluate(&tf, w, n, false, a) && evaluate(&tf, w, n, true, b),
	        "%s: both evaluations run", what))
		goto out;
	double dm, dp;
	differences(a, b, n, &dm, &dp);
	ok(dm <= MAG_RTOL, "%s: magnitudes as before (largest relative difference %.2g)", what, dm);
	ok(dp <= PHASE_ATOL, "%s: unwrapped phases as before (largest difference %.2g rad)", what,
	   dp);
	bool alone = true;
	for (int o = 0; o < ISD_QOUT_N && alone; ++o) {
		double *mag[ISD_QOUT_N] = {NULL}, *ph[ISD_QOUT_N] = {NULL};
		mag[o] = row;
		alone = !isd_quarter_freq(&tf, w, n, mag, NULL, &dg) &&
		        !memcmp(row, a + (size_t)o * n, n * sizeof *row);
		mag[o] = NULL;
		ph[o] = row;
		alone = alone && !isd_quarter_freq(&tf, w, n, mag, ph, &dg) &&
		        !memcmp(row, a + (size_t)(ISD_QOUT_N + o) * n, n * sizeof *row);
	}
	ok(alone, "%s: each output alone, magnitude or phase, gives the rows of all five", what);
out:
	free(a);
	free(b);
	free(row);
}

static void test_against_frozen(void)
{
	enum { NP = 2000 };
	static double w[NP], r[NP];
	struct isd_quarter car = {250, 35, 150e3, 200, five_element(40e3, 1500, 12e3, 50, 800)};
	if (!ok(!isd_freq_logspace(0.1, 1000, NP, w, &dg), "log grid"))
		return;
	/* The grid's ends: w = 0 (the limits) first, 1000 rad/s last. */
	w[0] = 0.0;
	same_as_before("bench car, 0 and 0.1 to 1000 rad/s", &car, w, NP);
	for (size_t i = 0; i < NP; ++i)
		r[i] = w[NP - 1 - i];
	same_as_before("bench car, the grid descending", &car, r, NP);
	/* w = 0 inside the grid, in the second block, and last */
	r[0] = 0.3;
	r[300] = 0.0;
	r[NP - 1] = 0.0;
	same_as_before("bench car, w = 0 inside and last", &car, r, NP);
	same_as_before("bench car, one point", &car, (const double[]){0.5}, 1);
	isd_net_unref(car.strut);

	/* A lightly damped zero of the deflection's numerator: Kd = b c1 s^2 +
	 * k1 b s + k1 c1 has roots at w0 = sqrt(k1/b) = 15.49 rad/s with damping
	 * ratio sqrt(k1 b) / (2 c1) = 0.0039, where defl's phase turns by +pi
	 * over about 0.12 rad/s: in two steps of the log grid (atan2), and in
	 * steps of at most 0.025 rad on a fine linear grid 3 rad/s wide (the
	 * series), with a resonance at 17 rad/s in it. */
	car = (struct isd_quarter){250, 35, 150e3, 0, five_element(40e3, 1500, 12e3, 50, 1e5)};
	same_as_before("lightly damped zero, log grid", &car, w, NP);
	double w0 = sqrt(12e3 / 50);
	for (size_t i = 0; i < NP; ++i)
		r[i] = w0 - 1.5 + 3.0 * (double)i / (NP - 1);
	same_as_before("lightly damped zero, fine grid", &car, r, NP);
	struct isd_quarter_tf tf;
	static double turn[NP];
	double *ph[ISD_QOUT_N] = {NULL};
	ph[ISD_QOUT_DEFL] = turn;
	if (ok(!isd_quarter_tf(&car, &tf, &dg) && !isd_quarter_freq(&tf, r, NP, NULL, ph, &dg),
	       "defl phase on the fine grid")) {
		/* from w0 - 0.3 to w0 + 0.3 rad/s (5 sigma each side) */
		size_t lo = (size_t)((1.5 - 0.3) / 3.0 * (NP - 1)), hi = NP - 1 - lo;
		double d = turn[hi] - turn[lo];
		ok(d > 0.75 * M_PI && d < 1.1 * M_PI,
		   "the fine grid crosses the zero: defl's phase turns by %.4g rad within 0.3 "
		   "rad/s of it (2 atan 5 = 0.87 pi, less the resonance next to it)",
		   d);
	}
	isd_net_unref(car.strut);
}

/* The same outputs through the state-space route of any linear model. */
static void test_against_general(void)
{
	enum { NP = 500 };
	static double w[NP];
	struct isd_quarter car = {250, 35, 150e3, 200, five_element(40e3, 1500, 12e3, 50, 800)};
	struct isd_sim_model md;
	memset(&md, 0, sizeof md);
	struct isd_table *fast = NULL, *gen = NULL;
	if (!ok(car.strut && !isd_freq_logspace(0.1, 1000, NP, w, &dg) &&
	                !isd_quarter_sim_model(&car, &md, &dg) &&
	                !isd_quarter_response(&car, w, NP, &fast, &dg) &&
	                !isd_lti_response(&md, 25, NULL, w, NP, NULL, &gen, &dg),
	        "both routes run"))
		goto out;
	double dm = 0, dp = 0;
	bool found = true;
	for (int o = 0; o < ISD_QOUT_N && found; ++o) {
		char name[32];
		snprintf(name, sizeof name, "%s_phase", isd_qout_name((enum isd_qout)o));
		long fm = isd_table_find(fast, isd_qout_name((enum isd_qout)o));
		long gm = isd_table_find(gen, isd_qout_name((enum isd_qout)o));
		long fp = isd_table_find(fast, name), gp = isd_table_find(gen, name);
		found = fm >= 0 && gm >= 0 && fp >= 0 && gp >= 0;
		for (size_t i = 0; i < NP && found; ++i) {
			double a = fast->cols[fm].num[i], b = gen->cols[gm].num[i];
			dm = fmax(dm, fabs(a - b) / fabs(b));
			dp = fmax(dp, fabs(fast->cols[fp].num[i] - gen->cols[gp].num[i]));
		}
	}
	ok(found && dm < 1e-9 && dp < 1e-9,
	   "the five outputs as the state-space route gives them (magnitudes %.2g relative, "
	   "phases %.2g rad)",
	   dm, dp);
out:
	isd_table_free(fast);
	isd_table_free(gen);
	isd_sim_model_fini(&md);
	isd_net_unref(car.strut);
}

/* Where |Delta(jw)|^2 overflows (w = 1e30 rad/s: |Delta| ~ 1e189) each
 * output is its asymptote lead(num)/lead(Delta) (jw)^(deg num - deg Delta),
 * whose relative error there is some 1e-27; where it underflows (1e-200
 * rad/s on a strut without static stiffness, |Delta| ~ 1e-192) zs and zu
 * are their limits 1 with phase 0.  Both are numbers the reciprocal of
 * |Delta|^2 alone cannot give. */
static void test_extremes(void)
{
	struct isd_quarter car = {250, 35, 150e3, 200, five_element(40e3, 1500, 12e3, 50, 800)};
	struct isd_quarter_tf tf;
	double mag[ISD_QOUT_N], ph[ISD_QOUT_N];
	double *mr[ISD_QOUT_N], *pr[ISD_QOUT_N];
	for (int o = 0; o < ISD_QOUT_N; ++o) {
		mr[o] = &mag[o];
		pr[o] = &ph[o];
	}
	const double big = 1e30;
	if (ok(car.strut && !isd_quarter_tf(&car, &tf, &dg) &&
	               !isd_quarter_freq(&tf, &big, 1, mr, pr, &dg),
	       "response at 1e30 rad/s")) {
		double em = 0, ep = 0;
		for (int o = 0; o < ISD_QOUT_N; ++o) {
			const struct isd_poly *p = &tf.num[o];
			int e = p->deg - tf.delta.deg;
			double c = p->c[p->deg] / tf.delta.c[tf.delta.deg];
			double m = fabs(c) * pow(big, e);
			double a = e * M_PI / 2 + (c < 0 ? M_PI : 0) - ph[o];
			em = fmax(em, fabs(mag[o] - m) / m);
			ep = fmax(ep, fabs(a - 2 * M_PI * nearbyint(a / (2 * M_PI))));
		}
		ok(em < 1e-12 && ep < 1e-12,
		   "|Delta|^2 overflowing: every output on its asymptote (%.2g relative, %.2g rad)",
		   em, ep);
	}
	isd_net_unref(car.strut);
	struct isd_net *e[2] = {elem(1, 1500), elem(2, 50)};
	car.ct = 0;
	car.strut = NULL;
	if (e[0] && e[1] && isd_net_parallel(e, 2, &car.strut, &dg))
		car.strut = NULL;
	isd_net_unref(e[0]);
	isd_net_unref(e[1]);
	const double tiny = 1e-200;
	if (ok(car.strut && !isd_quarter_tf(&car, &tf, &dg) &&
	               !isd_quarter_freq(&tf, &tiny, 1, mr, pr, &dg),
	       "response at 1e-200 rad/s without static stiffness (%s)", dg.msg))
		ok(fabs(mag[ISD_QOUT_ZS] - 1) < 1e-12 && fabs(mag[ISD_QOUT_ZU] - 1) < 1e-12 &&
		           fabs(ph[ISD_QOUT_ZS]) < 1e-12 && fabs(ph[ISD_QOUT_ZU]) < 1e-12,
		   "|Delta|^2 underflowing: zs %.17g, zu %.17g, phases %.2g, %.2g (1 and 0)",
		   mag[ISD_QOUT_ZS], mag[ISD_QOUT_ZU], ph[ISD_QOUT_ZS], ph[ISD_QOUT_ZU]);
	isd_net_unref(car.strut);
}

int main(void)
{
	isd_diag_clear(&dg);
	test_against_frozen();
	test_against_general();
	test_extremes();
	return done_testing();
}
