/* Tests of the air spring with reservoir: parameters, static point, ISO 6358
 * flow, linearisation, and the nonlinear simulations against the linear
 * model and the closed forms of PHYSICS.md §6.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <stdarg.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/airspring.h"
#include "isd/quarter.h"
#include "isd/sim.h"
#include "tap.h"

static struct isd_diag dg;

/* A TAP comment line. */
__attribute__((format(printf, 1, 2))) static void note(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("# ", stdout);
	vprintf(fmt, ap);
	putchar('\n');
	va_end(ap);
}

/* Least-squares fit y = a sin(wt) + b cos(wt) + c over the samples with t in
 * [t0, t1]: the first harmonic as a complex amplitude a + j b... returned as
 * amplitude and phase of y = amp sin(wt + ph). */
static void sine_fit(const struct isd_run *r, size_t k, double w, double t0, double t1,
                     double *amp, double *ph)
{
	double M[3][3] = {{0}}, v[3] = {0};
	const double *y = isd_run_col(r, k);
	for (size_t i = 0; i < r->n; ++i) {
		double t = r->t[i];
		if (t < t0 || t > t1)
			continue;
		double f[3] = {sin(w * t), cos(w * t), 1.0};
		for (int a = 0; a < 3; ++a) {
			v[a] += f[a] * y[i];
			for (int b = 0; b < 3; ++b)
				M[a][b] += f[a] * f[b];
		}
	}
	/* Gaussian elimination, 3x3 */
	for (int c = 0; c < 3; ++c) {
		for (int rr = c + 1; rr < 3; ++rr) {
			double m = M[rr][c] / M[c][c];
			for (int q = c; q < 3; ++q)
				M[rr][q] -= m * M[c][q];
			v[rr] -= m * v[c];
		}
	}
	double x[3];
	for (int c = 2; c >= 0; --c) {
		double s = v[c];
		for (int q = c + 1; q < 3; ++q)
			s -= M[c][q] * x[q];
		x[c] = s / M[c][c];
	}
	*amp = hypot(x[0], x[1]);
	*ph = atan2(x[1], x[0]);
}

static void test_params(void)
{
	struct isd_airspring_params p, q;
	isd_airspring_defaults(&p);
	isd_diag_clear(&dg);
	is_int(isd_airspring_check(&p, &dg), ISD_OK, "the default set is valid");
	q = p;
	q.V1 = -1e-3;
	isd_diag_clear(&dg);
	is_int(isd_airspring_check(&q, &dg), ISD_E_ARG, "negative bellows volume rejected");
	ok(strstr(dg.msg, "V1") != NULL, "the message names V1: %s", dg.msg);
	q = p;
	q.b = 1.2;
	isd_diag_clear(&dg);
	is_int(isd_airspring_check(&q, &dg), ISD_E_ARG, "b outside (0, 1) rejected");
	ok(strstr(dg.msg, " 'b' ") != NULL, "the message names b: %s", dg.msg);
	q = p;
	q.charge = ISD_AIR_PRESSURE;
	q.p0 = -2e4;
	isd_diag_clear(&dg);
	is_int(isd_airspring_check(&q, &dg), ISD_E_ARG, "pressure below atmospheric rejected");
	ok(strstr(dg.msg, "p0") != NULL, "the message names p0: %s", dg.msg);
	struct isd_airspring_static s;
	isd_diag_clear(&dg);
	is_int(isd_airspring_static(&p, -10.0, &s, &dg), ISD_E_ARG, "negative load rejected");

	struct isd_airspring_registry rg;
	isd_airspring_registry_init(&rg);
	q = p;
	q.V2 = 3e-3;
	isd_diag_clear(&dg);
	is_int(isd_airspring_set_named(&rg, "big", &q, &dg), ISD_OK, "a named set is stored");
	struct isd_airspring_params g;
	is_int(isd_airspring_lookup(&rg, "big", &g, &dg), ISD_OK, "and found");
	is_rel(g.V2, 3e-3, 0, "with its values");
	is_int(isd_airspring_lookup(&rg, "default", &g, &dg), ISD_OK, "default is registered");
	is_rel(g.Ae, p.Ae, 0, "as the defaults");
	isd_diag_clear(&dg);
	is_int(isd_airspring_lookup(&rg, "nope", &g, &dg), ISD_E_NAME, "an unknown name");
}

/* The static point against the closed form of the isothermal charge
 * (constant area): x = (V1 + V2) (1 - Pd / (pa + F/Ae)) / Ae. */
static void test_static(void)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	struct isd_airspring_static s;
	isd_diag_clear(&dg);
	is_int(isd_airspring_static(&p, NAN, &s, &dg), ISD_OK, "static point at the design load");
	ok(fabs(s.xs) < 1e-12, "design load: design height (xs = %g m)", s.xs);
	is_rel(s.Ps, p.pa + p.F0 / p.Ae, 1e-14, "Ps = pa + F0/Ae");
	double F = 3600, Pd = p.pa + p.F0 / p.Ae;
	double want = (p.V1 + p.V2) * (1 - Pd / (p.pa + F / p.Ae)) / p.Ae;
	is_int(isd_airspring_static(&p, F, &s, &dg), ISD_OK, "static point under 3600 N");
	/* bisection to rounding: 1e-10 covers the conditioning of the closed form */
	is_rel(s.xs, want, 1e-10, "static compression %.6g m = closed form", s.xs);
	is_rel((s.Ps - p.pa) * s.Ae, F, 1e-13, "the force carries the load");
	p.levelled = true;
	is_int(isd_airspring_static(&p, F, &s, &dg), ISD_OK, "levelled static point");
	ok(s.xs == 0 && fabs(s.Ps - (p.pa + F / p.Ae)) <= 1e-9 * s.Ps,
	   "levelled: design height, Ps = pa + F/Ae");
}

/* ISO 6358: hand values, continuity at the regime boundaries, antisymmetry,
 * the laminar slope. */
static void test_flow(void)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	double T = p.T, pu = 5e5;
	double k = p.C * ISD_AIR_RHO0 * sqrt(ISD_AIR_T0 / T);
	is_rel(isd_airspring_flow(&p, pu, 1e5, T, T), k * pu, 1e-15, "choked flow C pu rho0");
	double r = 0.65, e = (r - p.b) / (1 - p.b);
	is_rel(isd_airspring_flow(&p, pu, r * pu, T, T), k * pu * sqrt(1 - e * e), 1e-15,
	       "subsonic ellipse");
	/* continuity: a step of 1e-14 in the ratio either side of each
	 * boundary; the flow's logarithmic slope there is at most 1/(1 - b_lam)
	 * = 1000, so a continuous law changes by about 2e-11, a jump by far
	 * more than the tolerance 1e-9 */
	const double rb[2] = {p.b, p.b_lam};
	const char *nm[2] = {"subsonic/choked", "laminar/subsonic"};
	for (int i = 0; i < 2; ++i) {
		double lo = isd_airspring_flow(&p, pu, rb[i] * pu * (1 - 1e-14), T, T);
		double hi = isd_airspring_flow(&p, pu, rb[i] * pu * (1 + 1e-14), T, T);
		is_rel(hi, lo, 1e-9, "continuous at the %s boundary", nm[i]);
	}
	double a = isd_airspring_flow(&p, 4.1e5, 3.9e5, 310, 290);
	double b = isd_airspring_flow(&p, 3.9e5, 4.1e5, 290, 310);
	ok(a == -b && a > 0, "reverse flow is antisymmetric (%g kg/s)", a);
	a = isd_airspring_flow(&p, 4.0e5, 3.9999e5, T, T);
	b = isd_airspring_flow(&p, 3.9999e5, 4.0e5, T, T);
	ok(a == -b && a > 0, "antisymmetric in the laminar region too");
	struct isd_airspring_lin lin;
	isd_diag_clear(&dg);
	is_int(isd_airspring_linearize(&p, NAN, 0.0, &lin, &dg), ISD_OK, "small-signal linearisation");
	double d = 10.0;
	is_rel(isd_airspring_flow(&p, 5e5 + d / 2, 5e5 - d / 2, T, T) / d, lin.g_lam, 1e-13,
	       "laminar slope = g_lam");
	/* describing function vs a brute-force midpoint rule (1e6 points; its
	 * error from the kinks is about 1e-9) */
	struct isd_airspring_lin l2;
	is_int(isd_airspring_linearize_at(&p, NAN, 0.02, ISD_AIR_LIN_DF, 0, &l2, &dg), ISD_OK,
	       "describing-function linearisation at 2 cm");
	double A = l2.dp, sum = 0;
	size_t N = 1000000;
	for (size_t i = 0; i < N; ++i) {
		double th = M_PI * (i + 0.5) / N;
		double x = A * sin(th);
		sum += isd_airspring_flow(&p, l2.st.Ps + x / 2, l2.st.Ps - x / 2, T, T) * sin(th);
	}
	double gdf = 2 * sum * (M_PI / N) / (M_PI * A);
	is_rel(l2.g, gdf, 1e-7, "describing function = brute-force integral");
	struct isd_airspring_lin l3;
	is_int(isd_airspring_linearize_at(&p, NAN, 0.02, ISD_AIR_LIN_SECANT, 0, &l3, &dg), ISD_OK,
	       "secant linearisation at 2 cm");
	is_rel(l3.g, isd_airspring_flow(&p, l3.st.Ps + A / 2, l3.st.Ps - A / 2, T, T) / A, 1e-15,
	       "secant = q(dp)/dp");
	ok(l3.g < l2.g && l2.g < lin.g_lam,
	   "secant %.4g < describing function %.4g < laminar %.4g (concave flow law)", l3.g, l2.g,
	   lin.g_lam);
}

/* Stiffness limits: closed forms and numerical derivatives of the
 * nonlinear static force along the closed and the connected polytropic
 * processes; the network's admittance equals K(s)/s. */
static void test_linear(void)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	p.dAe_dh = -0.01; /* area grows under compression */
	double F = 3300;
	struct isd_airspring_lin l;
	isd_diag_clear(&dg);
	is_int(isd_airspring_linearize(&p, F, 0.0, &l, &dg), ISD_OK, "linearise with dAe/dh");
	const struct isd_airspring_static *s = &l.st;
	double kA = -(s->Ps - p.pa) * p.dAe_dh;
	is_rel(l.Kinf, p.n * s->Ps * s->Ae * s->Ae / s->V1 + kA, 1e-12, "Kinf closed form");
	is_rel(l.K0, p.n * s->Ps * s->Ae * s->Ae / (s->V1 + s->V2) + kA, 1e-12, "K0 closed form");
	is_rel(l.tau, s->V1 * s->V2 / (p.n * l.g * ISD_AIR_RG * p.T * (s->V1 + s->V2)), 1e-12,
	       "tau closed form");
	/* central differences of F(x) = (Ps (Vref/V(x))^n - pa) Ae(x), h = 1e-5 m:
	 * truncation about (h/L)^2 = 3e-9 */
	double h = 1e-5, Kd[2];
	for (int c = 0; c < 2; ++c) {
		double Fx[2];
		for (int sg = 0; sg < 2; ++sg) {
			double x = s->xs + (sg ? h : -h);
			double V = p.V1 - p.Ae * x + 0.5 * p.dAe_dh * x * x;
			double Vref = c ? s->V1 + s->V2 : s->V1, Vx = c ? V + s->V2 : V;
			Fx[sg] = (s->Ps * pow(Vref / Vx, p.n) - p.pa) * (p.Ae - p.dAe_dh * x);
		}
		Kd[c] = (Fx[1] - Fx[0]) / (2 * h);
	}
	is_rel(l.Kinf, Kd[0], 1e-7, "Kinf = dF/dx with the bellows closed");
	is_rel(l.K0, Kd[1], 1e-7, "K0 = dF/dx with the volumes connected");
	struct isd_net *net = NULL;
	is_int(isd_airspring_net(&l, &net, &dg), ISD_OK, "the network");
	const struct isd_rat *Q = isd_net_admittance(net);
	double worst = 0;
	for (int i = 0; i < 9; ++i) {
		double w = 0.1 * pow(10, 0.5 * i), qr, qi, kr, ki;
		isd_rat_eval(Q, 0, w, &qr, &qi);
		isd_airspring_stiffness(&l, w, &kr, &ki);
		double complex want = (kr + I * ki) / (I * w);
		worst = fmax(worst, cabs(qr + I * qi - want) / cabs(want));
	}
	ok(worst < 1e-10, "admittance = K(s)/s at 0.1..1000 rad/s (worst %.2g)", worst);
	is_rel(isd_net_static_stiffness(net), l.K0, 1e-12, "network static stiffness = K0");
	double kr, ki;
	isd_airspring_stiffness(&l, l.w_star, &kr, &ki);
	is_rel(ki / kr, l.tan_phi, 1e-12, "peak loss angle at w*");
	isd_net_unref(net);
	p.dAe_dh = 1.0;
	isd_diag_clear(&dg);
	is_int(isd_airspring_linearize(&p, F, 0.0, &l, &dg), ISD_E_ARG,
	       "an area slope that makes K0 negative is rejected");
}

/* The default set with a linear resistance. */
static void linear_set(struct isd_airspring_params *p)
{
	isd_airspring_defaults(p);
	p->restr = ISD_AIR_LINEAR;
	p->R = 1.4e7;
}

static double max_rel_dev_mass(const struct isd_run *r, const struct isd_airspring_params *p,
                               const struct isd_airspring_static *s, long kx, bool quarter)
{
	/* m = p V / (Rg T (p/Ps)^((n-1)/n)), V1 from the compression */
	long k1 = isd_run_find(r, "p1"), k2 = isd_run_find(r, "p2");
	double ex = (p->n - 1) / p->n, m0 = s->m1 + s->m2, worst = 0;
	for (size_t i = 0; i < r->n; ++i) {
		double p1 = isd_run_col(r, (size_t)k1)[i], p2 = isd_run_col(r, (size_t)k2)[i];
		double xv = isd_run_col(r, (size_t)kx)[i];
		double x = s->xs + (quarter ? -xv : xv);
		double V1 = p->V1 - p->Ae * x + 0.5 * p->dAe_dh * x * x;
		double m1 = p1 * V1 / (ISD_AIR_RG * p->T * pow(p1 / s->Ps, ex));
		double m2 = p2 * p->V2 / (ISD_AIR_RG * p->T * pow(p2 / s->Ps, ex));
		worst = fmax(worst, fabs(m1 + m2 - m0) / m0);
	}
	return worst;
}

/* Stroke-driven air spring: the first harmonic against the linear model;
 * mass conservation; hardening. */
static void test_stroke(void)
{
	struct isd_airspring_params p;
	struct isd_sim_opts o;
	struct isd_run *r = NULL;
	struct isd_airspring_lin l;
	linear_set(&p);
	isd_diag_clear(&dg);
	if (isd_airspring_linearize(&p, NAN, 0, &l, &dg))
		return;
	/* linear resistance, 1 mm: nonlinearity of order (X/L)^2 ~ 2e-5 */
	const double fs[4] = {0.5, 1.5, 5, 20};
	double worst = 0;
	for (int i = 0; i < 4; ++i) {
		double f = fs[i], w = 2 * M_PI * f, Tp = 1 / f, dur = 10 * l.tau + 3 * Tp;
		isd_sim_opts_init(&o, dur, Tp / 200);
		o.rtol = 1e-9;
		isd_diag_clear(&dg);
		if (isd_sim_airspring_stroke(&p, NAN, 1e-3, f, &o, &r, &dg)) {
			ok(0, "stroke simulation at %g Hz: %s", f, dg.msg);
			continue;
		}
		double amp, ph, kr, ki;
		sine_fit(r, (size_t)isd_run_find(r, "force"), w, dur - 2 * Tp, dur, &amp, &ph);
		isd_airspring_stiffness(&l, w, &kr, &ki);
		worst = fmax(worst, fabs(amp / 1e-3 - hypot(kr, ki)) / hypot(kr, ki));
		isd_run_free(r);
		r = NULL;
	}
	ok(worst < 1e-3, "1 mm stroke, linear resistance: |F1|/X = |K(jw)| at 0.5..20 Hz (worst "
	   "%.2g, tolerance 1e-3)", worst);

	/* ISO 6358, 1 mm: the describing function at each frequency */
	isd_airspring_defaults(&p);
	worst = 0;
	double worst_lam = 0;
	for (int i = 0; i < 4; ++i) {
		double f = fs[i], w = 2 * M_PI * f, Tp = 1 / f, dur = 1.0 + 3 * Tp;
		isd_sim_opts_init(&o, dur, Tp / 400);
		o.rtol = 1e-9;
		isd_diag_clear(&dg);
		if (isd_sim_airspring_stroke(&p, NAN, 1e-3, f, &o, &r, &dg)) {
			ok(0, "ISO stroke simulation at %g Hz: %s", f, dg.msg);
			continue;
		}
		double amp, ph, kr, ki;
		sine_fit(r, (size_t)isd_run_find(r, "force"), w, dur - 2 * Tp, dur, &amp, &ph);
		struct isd_airspring_lin ld, l0;
		if (isd_airspring_linearize_at(&p, NAN, 1e-3, ISD_AIR_LIN_DF, w, &ld, &dg) ||
		    isd_airspring_linearize(&p, NAN, 0, &l0, &dg))
			break;
		isd_airspring_stiffness(&ld, w, &kr, &ki);
		worst = fmax(worst, fabs(amp / 1e-3 - hypot(kr, ki)) / hypot(kr, ki));
		isd_airspring_stiffness(&l0, w, &kr, &ki);
		worst_lam = fmax(worst_lam, fabs(amp / 1e-3 - hypot(kr, ki)) / hypot(kr, ki));
		isd_run_free(r);
		r = NULL;
	}
	note("ISO 6358 1 mm stroke: describing function worst %.3g, laminar worst %.3g", worst,
	     worst_lam);
	/* the describing function keeps the first harmonic of the flow for a
	 * sinusoidal drop; the drop is not quite sinusoidal (its higher
	 * harmonics are what remains): 1 % */
	ok(worst < 0.01, "1 mm stroke, ISO 6358: |F1|/X = |K(jw)| with the describing function "
	   "(worst %.2g, tolerance 1 %%)", worst);
	ok(worst_lam > 0.05, "while the small-signal (laminar) conductance misses it by %.2g: the "
	   "flow law is far from linear at 1 mm", worst_lam);

	/* mass conservation, ISO 6358, 3 cm at 2 Hz (flow choked and laminar) */
	isd_sim_opts_init(&o, 2.0, 1e-3);
	o.rtol = 1e-11;
	o.atol = 1e-12;
	isd_diag_clear(&dg);
	struct isd_airspring_static s;
	if (isd_airspring_static(&p, NAN, &s, &dg) ||
	    isd_sim_airspring_stroke(&p, NAN, 0.03, 2.0, &o, &r, &dg)) {
		ok(0, "stroke for mass conservation: %s", dg.msg);
	} else {
		double dev = max_rel_dev_mass(r, &p, &s, isd_run_find(r, "x"), false);
		ok(dev < 1e-9, "m1 + m2 constant over a 3 cm stroke (%.2g, tolerance 1e-9; see "
		   "test_quarter)", dev);
		double fmax_ = 0;
		const double *q = isd_run_col(r, (size_t)isd_run_find(r, "flow"));
		for (size_t i = 0; i < r->n; ++i)
			fmax_ = fmax(fmax_, fabs(q[i]));
		double kch = p.C * ISD_AIR_RHO0 * sqrt(ISD_AIR_T0 / p.T) * s.Ps;
		note("peak flow %.4g kg/s, choked flow at Ps %.4g kg/s", fmax_, kch);
		isd_run_free(r);
		r = NULL;
	}

	/* hardening: quasi-static (0.02 Hz, w tau = 0.01) linear resistance:
	 * the compression peak follows the connected polytropic curve */
	linear_set(&p);
	if (isd_airspring_static(&p, NAN, &s, &dg))
		return;
	double keff[2];
	const double Xs[2] = {1e-3, 0.05};
	for (int i = 0; i < 2; ++i) {
		isd_sim_opts_init(&o, 75.0, 0.005);
		o.rtol = 1e-9;
		isd_diag_clear(&dg);
		if (isd_sim_airspring_stroke(&p, NAN, Xs[i], 0.02, &o, &r, &dg)) {
			ok(0, "slow stroke: %s", dg.msg);
			return;
		}
		const double *F = isd_run_col(r, (size_t)isd_run_find(r, "force"));
		double pk = 0;
		for (size_t j = r->n / 2; j < r->n; ++j)
			pk = fmax(pk, F[j]);
		double x = s.xs + Xs[i], Vc = s.V1 + s.V2;
		double want = (s.Ps * pow(Vc / (Vc - p.Ae * Xs[i]), p.n) - p.pa) * (p.Ae - p.dAe_dh * x) -
		              s.load;
		/* the lag of the restriction changes the peak by about (w tau)^2 */
		is_rel(pk, want, 2e-3, "peak force at %g m = connected polytropic curve", Xs[i]);
		keff[i] = pk / Xs[i];
		isd_run_free(r);
		r = NULL;
	}
	ok(keff[1] > 1.05 * keff[0], "hardening: peak force / stroke %.4g N/m at 5 cm > %.4g N/m at "
	   "1 mm", keff[1], keff[0]);
	/* ISO 6358 at 1.5 Hz: the first harmonic stiffens too (choking
	 * closes the reservoir) */
	isd_airspring_defaults(&p);
	double kh[2];
	for (int i = 0; i < 2; ++i) {
		double f = 1.5, Tp = 1 / f, dur = 4 * Tp;
		isd_sim_opts_init(&o, dur, Tp / 400);
		isd_diag_clear(&dg);
		if (isd_sim_airspring_stroke(&p, NAN, Xs[i], f, &o, &r, &dg)) {
			ok(0, "ISO stroke: %s", dg.msg);
			return;
		}
		double amp, ph;
		sine_fit(r, (size_t)isd_run_find(r, "force"), 2 * M_PI * f, dur - 2 * Tp, dur, &amp, &ph);
		kh[i] = amp / Xs[i];
		isd_run_free(r);
		r = NULL;
	}
	ok(kh[1] > kh[0], "ISO 6358 at 1.5 Hz: |F1|/X %.4g N/m at 5 cm > %.4g N/m at 1 mm", kh[1],
	   kh[0]);
}

/* The strut air(lin) || net. */
static enum isd_status strut_of(const struct isd_airspring_lin *l, struct isd_net *net,
                                struct isd_net **out)
{
	struct isd_net *air = NULL;
	enum isd_status st = isd_airspring_net(l, &air, &dg);
	if (!st)
		st = isd_net_parallel((struct isd_net *[]){air, net}, 2, out, &dg);
	isd_net_unref(air);
	return st;
}

/* The ISO 6358 default set in the same car: the linear reference is the
 * amplitude-dependent equivalent found by harmonic balance at each
 * frequency (the stroke amplitude X of the linear car gives the describing
 * function conductance at X and w, which gives the next X; 6 rounds
 * converge to far below the tolerance). */
static void iso_quarter(const struct isd_quarter_air *car0, const double *fs, int nf)
{
	struct isd_quarter_air car = *car0;
	isd_airspring_defaults(&car.air);
	double worst = 0, worst_lam = 0;
	for (int i = 0; i < nf; ++i) {
		double f = fs[i], w = 2 * M_PI * f, Tp = 1 / f, X = 1e-3, mag[ISD_QOUT_N], m0[ISD_QOUT_N];
		double *mp[ISD_QOUT_N], *mp0[ISD_QOUT_N];
		for (int q = 0; q < ISD_QOUT_N; ++q) {
			mp[q] = &mag[q];
			mp0[q] = &m0[q];
		}
		struct isd_quarter_tf tf;
		for (int it = 0; it < 7; ++it) {
			struct isd_airspring_lin l;
			struct isd_net *strut = NULL;
			if (isd_airspring_linearize_at(&car.air, car.ms * ISD_AIR_GRAVITY, it ? X : 0,
			                               ISD_AIR_LIN_DF, w, &l, &dg) ||
			    strut_of(&l, car.net, &strut)) {
				ok(0, "ISO linear car: %s", dg.msg);
				return;
			}
			struct isd_quarter lq = {.ms = car.ms, .mu = car.mu, .kt = car.kt, .ct = car.ct,
			                         .strut = strut};
			enum isd_status st = isd_quarter_tf(&lq, &tf, &dg);
			if (!st)
				st = isd_quarter_freq(&tf, &w, 1, it ? mp : mp0, NULL, &dg);
			isd_net_unref(strut);
			if (st)
				return;
			X = (it ? mag : m0)[ISD_QOUT_DEFL] * 1e-3;
		}
		struct isd_road *road = NULL;
		struct isd_run *r = NULL;
		struct isd_sim_opts o;
		double dur = 6 + 2 * Tp;
		isd_sim_opts_init(&o, dur, fmin(Tp / 100, 0.005));
		o.rtol = 1e-9;
		if (isd_road_sine(1e-3, f, ISD_ROAD_TIME, &road, &dg) ||
		    isd_sim_quarter_air(&car, road, 0, &o, &r, &dg)) {
			ok(0, "ISO quarter car at %g Hz: %s", f, dg.msg);
			isd_road_unref(road);
			continue;
		}
		const enum isd_qout outs[3] = {ISD_QOUT_ZS, ISD_QOUT_ACC, ISD_QOUT_DEFL};
		for (int q = 0; q < 3; ++q) {
			double amp, ph;
			sine_fit(r, outs[q], w, dur - 2 * Tp, dur, &amp, &ph);
			worst = fmax(worst, fabs(amp / 1e-3 - mag[outs[q]]) / mag[outs[q]]);
			worst_lam = fmax(worst_lam, fabs(amp / 1e-3 - m0[outs[q]]) / m0[outs[q]]);
		}
		isd_run_free(r);
		isd_road_unref(road);
	}
	note("ISO quarter car: describing function worst %.3g, laminar worst %.3g", worst, worst_lam);
	/* measured 0.76 %: what the first harmonic cannot hold */
	ok(worst < 0.01, "ISO 6358 car on a 1 mm sine road, 0.5..20 Hz: amplitudes = the "
	   "amplitude-dependent linear car (worst %.2g, tolerance 1 %%)", worst);
	ok(worst_lam > 0.05, "the small-signal linear car is off by %.2g", worst_lam);
}

/* The nonlinear quarter car on a 1 mm sine road against the linear
 * frequency response of the same car with the linearised strut. */
static void test_quarter(void)
{
	struct isd_quarter_air car = {.ms = 3000 / ISD_AIR_GRAVITY, .mu = 40, .kt = 2e5, .ct = 200};
	linear_set(&car.air);
	struct isd_net *b = NULL, *k = NULL, *c = NULL, *ser = NULL, *net = NULL, *strut = NULL;
	isd_diag_clear(&dg);
	if (isd_net_inerter(15, &b, &dg) || isd_net_spring(2e4, &k, &dg) ||
	    isd_net_damper(1000, &c, &dg) || isd_net_series((struct isd_net *[]){k, c}, 2, &ser, &dg) ||
	    isd_net_parallel((struct isd_net *[]){b, ser}, 2, &net, &dg)) {
		ok(0, "network: %s", dg.msg);
		return;
	}
	car.net = net;
	is_int(isd_quarter_air_strut(&car, NAN, &strut, &dg), ISD_OK, "linear strut of the car");
	struct isd_quarter lq = {.ms = car.ms, .mu = car.mu, .kt = car.kt, .ct = car.ct, .strut = strut};
	struct isd_quarter_tf tf;
	struct isd_mode modes[ISD_POLY_MAXDEG];
	size_t nm = 0;
	if (isd_quarter_tf(&lq, &tf, &dg) || isd_quarter_poles(&lq, modes, ISD_POLY_MAXDEG, &nm, &dg)) {
		ok(0, "linear car: %s", dg.msg);
		goto out;
	}
	double sig = INFINITY;
	for (size_t i = 0; i < nm; ++i)
		sig = fmin(sig, -modes[i].re);
	/* transients decay by e^-14 ~ 1e-6 before the fit window */
	double settle = 14 / sig;
	note("slowest decay rate %.3g 1/s: settle %.3g s", sig, settle);
	const double fs[6] = {0.5, 1, 2, 5, 10, 20};
	const enum isd_qout outs[3] = {ISD_QOUT_ZS, ISD_QOUT_ACC, ISD_QOUT_DEFL};
	double worst = 0, dev = 0;
	for (int i = 0; i < 6; ++i) {
		double f = fs[i], w = 2 * M_PI * f, Tp = 1 / f, dur = settle + 2 * Tp;
		struct isd_road *road = NULL;
		struct isd_run *r = NULL;
		struct isd_sim_opts o;
		isd_sim_opts_init(&o, dur, fmin(Tp / 100, 0.005));
		o.rtol = 1e-9;
		double mag[ISD_QOUT_N], *mp[ISD_QOUT_N];
		for (int q = 0; q < ISD_QOUT_N; ++q)
			mp[q] = &mag[q];
		if (isd_road_sine(1e-3, f, ISD_ROAD_TIME, &road, &dg) ||
		    isd_quarter_freq(&tf, &w, 1, mp, NULL, &dg) ||
		    isd_sim_quarter_air(&car, road, 0, &o, &r, &dg)) {
			ok(0, "quarter car at %g Hz: %s", f, dg.msg);
			isd_road_unref(road);
			continue;
		}
		for (int q = 0; q < 3; ++q) {
			double amp, ph;
			sine_fit(r, outs[q], w, dur - 2 * Tp, dur, &amp, &ph);
			double e = fabs(amp / 1e-3 - mag[outs[q]]) / mag[outs[q]];
			worst = fmax(worst, e);
		}
		struct isd_airspring_static s;
		if (!isd_airspring_static(&car.air, car.ms * ISD_AIR_GRAVITY, &s, &dg))
			dev = fmax(dev, max_rel_dev_mass(r, &car.air, &s, ISD_QOUT_DEFL, true));
		isd_run_free(r);
		isd_road_unref(road);
	}
	ok(worst < 0.01, "1 mm sine road, 0.5..20 Hz: nonlinear zs, acc, defl amplitudes = linear "
	   "response (worst %.2g, tolerance 1 %%)", worst);
	/* masses are the states (sim_air.c): BDF keeps their sum to rounding,
	 * so 1e-9 is loose; the test checks that the reported pressures follow
	 * the same polytropic law and bellows volume */
	ok(dev < 1e-9, "quarter car: m1 + m2 constant (%.2g, tolerance 1e-9)", dev);

	iso_quarter(&car, fs, 6);

	/* a step: the run carries the right names and ends at rest */
	struct isd_road *step = NULL;
	struct isd_run *r = NULL;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 8.0, 0.01);
	if (isd_road_step(0.02, 0.5, ISD_ROAD_TIME, &step, &dg) ||
	    isd_sim_quarter_air(&car, step, 0, &o, &r, &dg)) {
		ok(0, "step: %s", dg.msg);
	} else {
		long kz = isd_run_find(r, "zs"), kf = isd_run_find(r, "flow");
		ok(kz >= 0 && kf >= 0 && r->nout == 8, "outputs zs .. flow");
		is_rel(isd_run_col(r, (size_t)kz)[r->n - 1], 0.02, 1e-3, "the body ends on the step");
		ok(r->stats.restarts == 1, "one restart at the step (%ld)", r->stats.restarts);
	}
	isd_run_free(r);
	r = NULL;
	/* failures: CVODE's flag name; the exact method is linear only */
	o.max_steps = 3;
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter_air(&car, step, 0, &o, &r, &dg), ISD_E_SOLVER,
	       "too few steps: a solver error");
	ok(strstr(dg.msg, "CV_TOO_MUCH_WORK") != NULL, "naming the flag: %s", dg.msg);
	o.max_steps = 0;
	o.method = ISD_SIM_EXACT;
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter_air(&car, step, 0, &o, &r, &dg), ISD_E_ARG, "the exact method is refused");
	ok(r == NULL, "no run on failure");
	/* auto: the nonlinear model takes CVODE, and the run says so */
	o.method = ISD_SIM_AUTO;
	isd_diag_clear(&dg);
	if (isd_sim_quarter_air(&car, step, 0, &o, &r, &dg))
		ok(0, "auto: %s", dg.msg);
	else
		ok(r->method == ISD_SIM_CVODE && r->stats.restarts == 1,
		   "auto runs CVODE for the air spring (method %s, %ld restarts)",
		   isd_sim_method_name(r->method), r->stats.restarts);
	isd_run_free(r);
	isd_road_unref(step);
out:
	isd_net_unref(strut);
	isd_net_unref(net);
	isd_net_unref(ser);
	isd_net_unref(c);
	isd_net_unref(k);
	isd_net_unref(b);
}

int main(void)
{
	test_params();
	test_static();
	test_flow();
	test_linear();
	test_stroke();
	test_quarter();
	return done_testing();
}
