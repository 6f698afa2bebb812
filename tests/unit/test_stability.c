/* Unit tests: the one stability decision (isd_pole_damped, src/solve/h2.c)
 * as modes and the RMS measures of the quarter car use it:
 *  - a 1 g body on a parallel spring-damper is stable (the wheel mode's
 *    damping ratio is 3.9e-10, from the damper through the tiny body) and J5
 *    equals the closed form 2 pi sqrt(V kappa) sqrt((ms + mu)/(2 c))
 *    (PHYSICS.md §2) to 1e-9 relative: Åström's recursion loses about
 *    log10(1/cancellation) = 9 digits of 16 at that damping, and measured
 *    errors are 3e-12;
 *  - over ms from 1e-12 kg to 1e6 kg and a range of strut and tyre
 *    stiffnesses, modes call every mode damped exactly when J1, J3 and J5
 *    are all finite;
 *  - a car without a damper is undamped in both, with a reason.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <string.h>

#include "isd/h2.h"
#include "isd/quarter.h"
#include "tap.h"

static struct isd_diag dg;

static const double V = 25, KAPPA = 5e-7;

static struct isd_net *strut(double k, double c)
{
	struct isd_net *s = NULL, *d = NULL, *p = NULL;
	if (isd_net_spring(k, &s, &dg) || (c > 0 && isd_net_damper(c, &d, &dg)))
		return NULL;
	if (!d)
		return s;
	struct isd_net *kids[2] = {s, d};
	if (isd_net_parallel(kids, 2, &p, &dg))
		p = NULL;
	isd_net_unref(s);
	isd_net_unref(d);
	return p;
}

/* Every mode damped by the decision modes show. */
static int all_damped(const struct isd_quarter *car, int *err)
{
	struct isd_mode v[ISD_POLY_MAXDEG + 8];
	size_t n = 0;
	if (isd_quarter_poles(car, v, sizeof v / sizeof *v, &n, &dg)) {
		*err = 1;
		return 0;
	}
	for (size_t i = 0; i < n; ++i)
		if (!v[i].damped)
			return 0;
	return 1;
}

static void one_gram(void)
{
	struct isd_net *s = strut(60e3, 2e3);
	struct isd_quarter car = {1e-3, 35, 150e3, 0, s};
	struct isd_rms r;
	int err = 0;
	if (!s || isd_quarter_rms(&car, V, KAPPA, ISD_WEIGHT_NONE, &r, &dg)) {
		ok(0, "1 g body: %s", dg.msg);
		return;
	}
	double want = 2 * M_PI * sqrt(V * KAPPA) * sqrt((1e-3 + 35) / (2 * 2e3));
	ok(fabs(r.J[ISD_RMS_J5] / want - 1) < 1e-9,
	   "1 g body: J5 = %.10g m, closed form %.10g m (2.078 mm), 1e-9 relative (%s)",
	   r.J[ISD_RMS_J5], want, r.reason[ISD_RMS_J5]);
	ok(isfinite(r.J[ISD_RMS_J1]) && isfinite(r.J[ISD_RMS_J3]), "1 g body: J1 %g, J3 %g finite",
	   r.J[ISD_RMS_J1], r.J[ISD_RMS_J3]);
	ok(all_damped(&car, &err) && !err, "1 g body: modes call every mode damped");
	isd_net_unref(s);
}

static void sweep(void)
{
	static const double ks[] = {1e2, 1e4, 6e4, 1e6};
	static const double kts[] = {1e4, 150e3, 1e7};
	size_t cases = 0, disagree = 0, errors = 0, finite = 0;
	char first[256] = "";
	for (size_t a = 0; a < sizeof ks / sizeof *ks; ++a)
		for (size_t b = 0; b < sizeof kts / sizeof *kts; ++b) {
			struct isd_net *s = strut(ks[a], 2e3);
			for (int e = -24; e <= 12 && s; ++e) {
				double ms = pow(10.0, e / 2.0);
				struct isd_quarter car = {ms, 35, kts[b], 0, s};
				struct isd_rms r;
				int err = 0;
				++cases;
				if (isd_quarter_rms(&car, V, KAPPA, ISD_WEIGHT_NONE, &r, &dg)) {
					++errors;
					continue;
				}
				int damped = all_damped(&car, &err);
				errors += (size_t)err;
				int fin = isfinite(r.J[0]) && isfinite(r.J[1]) && isfinite(r.J[2]);
				finite += (size_t)fin;
				if (!err && damped != fin && disagree++ == 0)
					snprintf(first, sizeof first,
					         "ms %g kg, k %g N/m, kt %g N/m: modes %s, J = %g %g %g",
					         ms, ks[a], kts[b], damped ? "damped" : "undamped",
					         r.J[0], r.J[1], r.J[2]);
			}
			isd_net_unref(s);
		}
	ok(disagree == 0 && errors == 0,
	   "ms 1e-12..1e6 kg x strut and tyre stiffness: modes' damped flag and rms' "
	   "finiteness agree in all %zu cases (%zu finite; %zu disagree, %zu errors) %s",
	   cases, finite, disagree, errors, first);
	ok(finite > cases / 2 && finite < cases,
	   "the sweep holds both verdicts (%zu of %zu finite)", finite, cases);
}

static void undamped(void)
{
	struct isd_net *s = strut(60e3, 0);
	struct isd_quarter car = {250, 35, 150e3, 0, s};
	struct isd_rms r;
	int err = 0;
	if (!s || isd_quarter_rms(&car, V, KAPPA, ISD_WEIGHT_NONE, &r, &dg)) {
		ok(0, "no damper: %s", dg.msg);
		return;
	}
	ok(isinf(r.J[0]) && isinf(r.J[1]) && isinf(r.J[2]) && strstr(r.reason[0], "undamped") &&
	           strstr(r.reason[2], "undamped"),
	   "no damper: J1, J3, J5 infinite with a reason (%s)", r.reason[0]);
	ok(!all_damped(&car, &err) && !err, "no damper: modes call a mode undamped");
	isd_net_unref(s);
}

static void decision(void)
{
	ok(isd_pole_damped(-1, 10) && !isd_pole_damped(0, 10) && !isd_pole_damped(1e-3, 10),
	   "a pole left of the axis is damped, on or right of it not");
	ok(isd_pole_damped(-5e-9, 10) && !isd_pole_damped(-5e-10, 10),
	   "the decision is on the damping ratio: 5e-10 damped, 5e-11 not");
	ok(isd_pole_damped(-5e-9 * 1e12, 10 * 1e12) == isd_pole_damped(-5e-9, 10) &&
	           isd_pole_damped(-5e-11 * 1e-12, 10 * 1e-12) == isd_pole_damped(-5e-11, 10),
	   "scaling time (every pole by 1e12 or 1e-12) leaves the decision unchanged");
	ok(!isd_pole_damped(0, 0) && isd_pole_damped(-1e-300, 0), "s = 0 is not damped, a real stable pole is");
}

int main(void)
{
	decision();
	one_gram();
	sweep();
	undamped();
	printf("1..%d\n", tap_n);
	return tap_failed != 0;
}
