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
 *  - a car without a damper is undamped in both, with a reason;
 *  - the certificate that spares ordinary models the roots
 *    (isd_poly_clearly_damped) never certifies what the decision would not
 *    call damped, and certifies every ordinary model.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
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

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static double unif(void)
{
	rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
	return (double)(rng_state >> 11) * 0x1.0p-53;
}
static double logu(double lo, double hi)
{
	return lo * pow(hi / lo, unif());
}

/* A polynomial from known factors: real roots -r and pairs
 * s^2 + 2 zeta w s + w^2, every frequency in [1, spread] times a random
 * scale; *zmin gets the smallest damping ratio built in (negative for a
 * right-half-plane factor). */
static void from_factors(int pairs, int reals, double spread, double zlo, bool unstable,
                         struct isd_poly *p, double *zmin)
{
	double scale = logu(1e-6, 1e6);
	isd_poly_const(p, logu(1e-3, 1e3));
	*zmin = 1.0;
	for (int i = 0; i < pairs + reals; ++i) {
		double w = scale * logu(1, spread);
		struct isd_poly f;
		if (i < pairs) {
			double z = logu(zlo, 1.0);
			if (unstable && i == 0)
				z = -z;
			*zmin = fmin(*zmin, z);
			f = (struct isd_poly){2, {w * w, 2 * z * w, 1}};
		} else {
			f = (struct isd_poly){1, {w, 1}};
		}
		if (isd_poly_mul(p, &f, p, &dg))
			return;
	}
}

/* The certificate (isd_poly_clearly_damped) is sound: over 20,000
 * polynomials of degree 2 to 12 built from factors with damping ratios down
 * to 1e-14, spreads up to 1e8 and some right-half-plane pairs, it never
 * certifies one with a factor below the decision's 1e-10, nor one whose
 * roots the decision (isd_poly_roots + isd_stab_classify) calls anything
 * but stable.  And it is useful: ordinary models (every damping ratio above
 * 1e-3, frequencies within 3 decades) are all certified, so that they never
 * need the eigenvalue problem. */
static void certificate(void)
{
	long wrong = 0, wrong_roots = 0, ordinary = 0, ordinary_cert = 0, cert = 0;
	for (int t = 0; t < 20000; ++t) {
		int pairs = 1 + (int)(unif() * 5), reals = (int)(unif() * 3);
		bool easy = t % 4 == 0;
		double spread = easy ? 1e3 : logu(1, 1e8), zmin;
		struct isd_poly p;
		from_factors(pairs, reals, spread, easy ? 1e-3 : 1e-14, !easy && t % 7 == 1, &p,
		             &zmin);
		bool c = isd_poly_clearly_damped(&p);
		cert += c;
		if (easy) {
			++ordinary;
			ordinary_cert += c;
		}
		if (!c)
			continue;
		if (!(zmin > ISD_STAB_RTOL))
			++wrong;
		double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG];
		if (isd_poly_roots(&p, re, im, &dg) ||
		    isd_stab_classify((size_t)p.deg, re, im, NULL, 0) != ISD_STAB_STABLE)
			++wrong_roots;
	}
	ok(wrong == 0, "no certificate for a factor damped below 1e-10 (%ld of %ld certified)",
	   wrong, cert);
	ok(wrong_roots == 0, "no certificate the roots contradict (%ld)", wrong_roots);
	ok(ordinary_cert == ordinary, "every ordinary model certified (%ld of %ld)", ordinary_cert,
	   ordinary);
	struct isd_poly q = {2, {100, 2 * 1e-9 * 10, 1}};
	enum isd_stab sv = ISD_STAB_UNSTABLE;
	bool certified = isd_poly_clearly_damped(&q);
	ok(!certified && isd_poly_stability(&q, &sv, NULL, 0, &dg) == ISD_OK &&
	       sv == ISD_STAB_STABLE,
	   "damping ratio 1e-9: not certified (inside the margin), stable by the roots");
	/* From explore: a mode of damping ratio 8e-6 at 0.68 rad/s beside poles
	 * at 455 rad/s; a shift of the axis by 1e-8 of the largest root would
	 * pass the slow mode, the turned sector does not. */
	q = (struct isd_poly){6, {14396810986.120911, 1021938103.5869414, 31071968294.366547,
	                          2203640583.8299165, 96455757.341426462, 4183227.9127228926, 8750}};
	ok(isd_poly_clearly_damped(&q) && isd_poly_stability_roots(&q, &sv, NULL, 0, &dg) == ISD_OK &&
	       sv == ISD_STAB_STABLE,
	   "damping ratio 8e-6 beside poles 670 times faster: certified, stable by the roots");
	q = (struct isd_poly){2, {100, 0, 1}};
	ok(!isd_poly_clearly_damped(&q), "an undamped mode is not certified");
	q = (struct isd_poly){1, {0, 1}};
	ok(!isd_poly_clearly_damped(&q), "a root at s = 0 is not certified");
}

int main(void)
{
	decision();
	certificate();
	one_gram();
	sweep();
	undamped();
	printf("1..%d\n", tap_n);
	return tap_failed != 0;
}
