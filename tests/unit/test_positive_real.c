/* Unit tests of the positive-real test's last step, the sign of
 * Re Q(jw) over frequency (network.h: the log grid), with functions that
 * pass every earlier step (poles, degrees, zero frequency), so that only
 * that step can decide, and whose answer is known by hand: every earlier
 * step of isd_rat_positive_real either refuses or falls through, so a true
 * verdict here comes only after the whole grid, and a "negative real part
 * ... at ... rad/s" only from a grid point.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "isd/network.h"
#include "isd/poly.h"
#include "tap.h"

static struct isd_diag dg;

/* Q(s) = (s^2 + a s + 1)/(s^2 + c s + 4): poles in the left half plane
 * (c > 0), degrees equal with leading ratio 1, Q(0) = 1/4 > 0.  With
 * x = w^2,
 *   Re Q(jw) = E(x)/|4 - x + j c w|^2,  E(x) = (1 - x)(4 - x) + a c x
 *            = x^2 - (5 - a c) x + 4,
 * which is negative between its roots when (5 - a c)^2 > 16, i.e. a c < 1,
 * and touches zero at x = 2 when a c = 1 (E = (x - 2)^2). */
static struct isd_rat biquad(double a, double c)
{
	struct isd_rat q = {{2, {1, a, 1}}, {2, {4, c, 1}}};
	return q;
}

static void test_not_pr(void)
{
	/* a = c = 0.1: E = x^2 - 4.99 x + 4 < 0 for x in (x1, x2),
	 * x1,2 = (4.99 -/+ sqrt(4.99^2 - 16))/2 = 1.003352, 3.986648, i.e.
	 * w in (1.001675, 1.996659) rad/s; the grid runs upwards, so the
	 * first point it finds lies just above sqrt(x1) */
	double disc = sqrt(4.99 * 4.99 - 16);
	double w1 = sqrt((4.99 - disc) / 2), w2 = sqrt((4.99 + disc) / 2);
	struct isd_rat q = biquad(0.1, 0.1);
	bool pr = true;
	char why[128];
	isd_diag_clear(&dg);
	is_int(isd_rat_positive_real(&q, &pr, why, sizeof why, &dg), ISD_OK, "decided");
	ok(!pr, "(s^2 + 0.1 s + 1)/(s^2 + 0.1 s + 4) is not positive real: %s", why);
	/* only the frequency step reports a negative real part at a frequency */
	double w = NAN, qr = NAN;
	ok(sscanf(why, "negative real part %lf at %lf rad/s", &qr, &w) == 2,
	   "refused on the frequency grid: \"%s\"", why);
	ok(w > w1 && w < w2 && w < w1 * pow(10, 1.0 / ISD_PR_GRID) * 1.000001,
	   "at the first grid point inside (%.6f, %.6f) rad/s: %.6f", w1, w2, w);
	ok(qr < 0, "a negative real part reported (%g)", qr);

	/* a c = 0.99: E = x^2 - 4.01 x + 4, negative only in a narrow band,
	 * x in (1.863490, 2.146510), w in (1.365098, 1.465097) rad/s, seven
	 * grid steps wide: still found */
	q = biquad(0.99, 1);
	ok(!isd_rat_positive_real(&q, &pr, why, sizeof why, &dg) && !pr,
	   "a c = 0.99: not positive real (%s)", why);
}

static void test_pr(void)
{
	/* a = c = 1: E = (x - 2)^2 >= 0, Re Q(j sqrt 2) = 0: positive real,
	 * on the boundary (a grid point near sqrt 2 sees a real part of
	 * rounding size, within the relative tolerance) */
	struct isd_rat q = biquad(1, 1);
	bool pr = false;
	char why[128];
	isd_diag_clear(&dg);
	ok(!isd_rat_positive_real(&q, &pr, why, sizeof why, &dg) && pr,
	   "(s^2 + s + 1)/(s^2 + s + 4) is positive real (Re Q(jw) = (w^2 - 2)^2/|d|^2) %s", why);
	/* a = c = 2: E = x^2 - x + 4 > 0 (discriminant 1 - 16 < 0) */
	q = biquad(2, 2);
	ok(!isd_rat_positive_real(&q, &pr, why, sizeof why, &dg) && pr,
	   "(s^2 + 2 s + 1)/(s^2 + 2 s + 4) is positive real %s", why);

	/* a network: k || c, Q = c + k/s, one pole at s = 0 with residue k > 0
	 * (so no zero-frequency value), Re Q(jw) = c > 0: the grid decides */
	struct isd_net *k = NULL, *c = NULL, *kc = NULL;
	if (isd_net_spring(20e3, &k, &dg) || isd_net_damper(1500, &c, &dg)) {
		ok(0, "elements");
	} else {
		struct isd_net *par[2] = {k, c};
		if (isd_net_parallel(par, 2, &kc, &dg)) {
			ok(0, "parallel");
		} else {
			pr = false;
			ok(!isd_net_positive_real(kc, &pr, why, sizeof why, &dg) && pr,
			   "spring || damper is positive real %s", why);
		}
	}
	isd_net_unref(k);
	isd_net_unref(c);
	isd_net_unref(kc);
}

int main(void)
{
	test_not_pr();
	test_pr();
	return done_testing();
}
