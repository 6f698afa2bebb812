/* Unit tests of time-domain simulation: CVODE and the exact method against
 * closed forms, against each other, against the frequency response, energy
 * conservation, road discontinuities, errors, and the run metrics.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "isd/matfun.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "struts.h"
#include "tap.h"

static struct isd_diag dg;

/* ---- a single degree of freedom on a moving base ----
 * m x'' = -k (x - z) - c (x' - z'): states [x, v], outputs x.  A step h of
 * the base at t0 gives (t > t0, s = t - t0, w = sqrt(k/m), zeta = c/(2 m w),
 * wd = w sqrt(1 - zeta^2)), with the damper's impulse c h/m in velocity:
 *     x = h [1 - e^(-zeta w s) (cos wd s - (zeta w / wd) sin wd s)]. */
static const double sd_m = 250, sd_k = 16000, sd_c = 1000;
static const char *const sd_names[] = {"x"};
static const struct isd_dim sd_dims[] = {ISD_DIM_LENGTH};

static void sdof_model(struct isd_sim_model *md)
{
	if (isd_sim_model_alloc(md, 2, 1, 1, &dg))
		return;
	md->A[0 + 1 * 2] = 1;
	md->A[1 + 0 * 2] = -sd_k / sd_m;
	md->A[1 + 1 * 2] = -sd_c / sd_m;
	md->Bz[1] = sd_k / sd_m;
	md->Bw[1] = sd_c / sd_m;
	md->C[0] = 1;
	md->names = sd_names;
	md->dims = sd_dims;
}

static double sdof_step(double h, double s)
{
	if (s < 0)
		return 0;
	double w = sqrt(sd_k / sd_m), z = sd_c / (2 * sd_m * w), wd = w * sqrt(1 - z * z);
	return h * (1 - exp(-z * w * s) * (cos(wd * s) - z * w / wd * sin(wd * s)));
}

static double max_err_sdof(const struct isd_run *r, double h, double t0)
{
	double e = 0;
	for (size_t i = 0; i < r->n; ++i)
		e = fmax(e, fabs(r->y[i] - sdof_step(h, r->t[i] - t0)));
	return e;
}

static void test_sdof(void)
{
	struct isd_sim_model md;
	sdof_model(&md);
	struct isd_road *road;
	double h = 0.1;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 5.0, 1e-3);
	struct isd_run *r = NULL;
	/* At t = 0 (the first sample already carries the impulse). */
	if (isd_road_step(h, 0, ISD_ROAD_TIME, &road, &dg) ||
	    isd_sim_run(&md, (const struct isd_road *const *)&road, 1, 0, &o, &r, &dg)) {
		ok(0, "sdof step: %s", dg.msg);
		return;
	}
	/* CVODE's global error at rtol 1e-8 over about six periods stays below
	 * 1e-6 of the step (error per step 1e-8, growth bounded by damping). */
	double e = max_err_sdof(r, h, 0);
	ok(e < 1e-6 * h, "sdof: CVODE step response = closed form (max error %.2g of h)", e / h);
	is_int((long)r->n, 5001, "sdof: 5001 samples from 0 to 5 s");
	isd_run_free(r);
	o.method = ISD_SIM_EXACT;
	if (isd_sim_run(&md, (const struct isd_road *const *)&road, 1, 0, &o, &r, &dg)) {
		ok(0, "sdof exact: %s", dg.msg);
		return;
	}
	e = max_err_sdof(r, h, 0);
	ok(e < 1e-12 * h, "sdof: exact method = closed form (max error %.2g of h, rounding)", e / h);
	isd_run_free(r);
	isd_road_unref(road);

	/* A step between samples, at 0.1234 s: the restart at the break makes
	 * the first sample after it (0.124 s) as accurate as any other. */
	o.method = ISD_SIM_CVODE;
	double t0 = 0.1234;
	if (isd_road_step(h, t0, ISD_ROAD_TIME, &road, &dg) ||
	    isd_sim_run(&md, (const struct isd_road *const *)&road, 1, 0, &o, &r, &dg)) {
		ok(0, "sdof late step: %s", dg.msg);
		return;
	}
	double got = r->y[124], want = sdof_step(h, 0.124 - t0);
	ok(fabs(got - want) < 1e-9 * h, "sdof: right after a step at 0.1234 s, x(0.124) = %.10g = "
	   "closed form %.10g (1e-9 of h)", got, want);
	ok(r->y[123] == 0.0, "sdof: nothing moves before the step");
	e = max_err_sdof(r, h, t0);
	ok(e < 1e-6 * h, "sdof: off-grid step, whole run (max error %.2g of h)", e / h);
	ok(r->stats.restarts == 1, "sdof: one restart, at the break");
	isd_run_free(r);
	isd_road_unref(road);
	isd_sim_model_fini(&md);
}

/* Largest difference of two runs over all outputs, each relative to that
 * output's peak in b. */
static double run_diff(const struct isd_run *a, const struct isd_run *b, const char **worst)
{
	double e = 0;
	for (size_t k = 0; k < a->nout; ++k) {
		double pk = 0, d = 0;
		for (size_t i = 0; i < a->n; ++i) {
			pk = fmax(pk, fabs(b->y[k * b->n + i]));
			d = fmax(d, fabs(a->y[k * a->n + i] - b->y[k * b->n + i]));
		}
		if (pk > 0 && d / pk > e) {
			e = d / pk;
			*worst = a->names[k];
		}
	}
	return e;
}

/* The coupled road of Li, Li & Shang 2021 §3.3: two sines plus the humps.
 * The paper's w1 = 7.9 and w2 = 20.3 + 10 are angular frequencies in
 * sin(w t); read as rad/s (the magnitudes of its Table 2 fit rad/s). */
static struct isd_road *coupled_road(void)
{
	double amp[] = {0.03, 0.03}, f[] = {7.9 / (2 * M_PI), 30.3 / (2 * M_PI)};
	struct isd_road *s, *h, *r = NULL;
	if (isd_road_sines(amp, f, NULL, 2, ISD_ROAD_TIME, &s, &dg) ||
	    isd_road_humps(0.015, 0.5, 0.5, 6.0, 3, 0.0, &h, &dg))
		return NULL;
	if (isd_road_add(s, h, &r, &dg))
		r = NULL;
	isd_road_unref(s);
	isd_road_unref(h);
	return r;
}

static void test_quarter_exact(void)
{
	struct isd_net *st = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	if (!st) {
		ok(0, "two-stage strut: %s", dg.msg);
		return;
	}
	struct isd_quarter car = {.ms = 335.5, .mu = 45, .kt = 150e3, .ct = 0, .strut = st};
	struct isd_road *step, *cr = coupled_road();
	struct isd_run *a = NULL, *b = NULL;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3.0, 1e-3);
	if (!cr || isd_road_step(0.1, 0, ISD_ROAD_TIME, &step, &dg)) {
		ok(0, "roads: %s", dg.msg);
		return;
	}
	/* Exact method against a direct exponential: x~(t) = [exp(M t)]_{1:n, n+1}
	 * with M = [[A, G h], [0, 0]], independently of the stepping. */
	struct isd_sim_model md;
	if (isd_quarter_sim_model(&car, &md, &dg)) {
		ok(0, "quarter model: %s", dg.msg);
		return;
	}
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, step, 0, &o, &b, &dg)) {
		ok(0, "exact step: %s", dg.msg);
		return;
	}
	size_t n = md.n, N = n + 1;
	double *M = calloc(N * N, sizeof *M), *E = malloc(N * N * sizeof *E);
	double *wk = malloc(isd_la_expm_work(N) * sizeof *wk);
	int *piv = malloc(N * sizeof *piv);
	double worst = 0;
	const double ts[] = {0.25, 1.7, 2.999};
	for (int q = 0; q < 3; ++q) {
		for (size_t j = 0; j < n; ++j)
			for (size_t i = 0; i < n; ++i)
				M[i + j * N] = md.A[i + j * n] * ts[q];
		for (size_t i = 0; i < n; ++i) {
			double g = 0;
			for (size_t j = 0; j < n; ++j)
				g += md.A[i + j * n] * md.Bw[j];
			M[i + n * N] = g * 0.1 * ts[q];
		}
		if (isd_la_expm(N, M, E, wk, piv, &dg))
			break;
		/* zs = x_zs = x~_zs + Bw_zs h (Bw_zs = 0 without ct) */
		double zs = E[1 + n * N];
		size_t i = (size_t)llround(ts[q] / 1e-3);
		worst = fmax(worst, fabs(b->y[i] - zs) / 0.1);
	}
	ok(worst < 1e-11, "quarter (two-stage ISD): exact method = exp of the augmented matrix at "
	   "3 times (error %.2g of the step)", worst);
	free(M);
	free(E);
	free(wk);
	free(piv);
	isd_sim_model_fini(&md);

	/* CVODE against the exact solution, relative to each output's peak:
	 * 1e-6 as the issue asks (rtol 1e-8 leaves room for the global error). */
	o.method = ISD_SIM_CVODE;
	if (isd_sim_quarter(&car, step, 0, &o, &a, &dg)) {
		ok(0, "cvode step: %s", dg.msg);
		return;
	}
	const char *wn = "";
	double e = run_diff(a, b, &wn);
	ok(e < 1e-6, "quarter (two-stage ISD), 10 cm step: CVODE = exact to %.2g of the peak "
	   "(worst output %s)", e, wn);
	isd_run_free(a);
	isd_run_free(b);
	a = b = NULL;

	/* The coupled road at 70 km/h: sines and hump edges. */
	double V = 70 / 3.6;
	if (isd_sim_quarter(&car, cr, V, &o, &a, &dg)) {
		ok(0, "cvode coupled: %s", dg.msg);
		return;
	}
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, cr, V, &o, &b, &dg)) {
		ok(0, "exact coupled: %s", dg.msg);
		return;
	}
	e = run_diff(a, b, &wn);
	ok(e < 1e-6, "quarter (two-stage ISD), coupled road: CVODE = exact to %.2g of the peak "
	   "(worst %s; %ld restarts)", e, wn, a->stats.restarts);
	long nb = (long)isd_road_breaks(cr, V, 1e-9, 3.0 - 1e-9, NULL, 0);
	ok(nb > 30 && a->stats.restarts == nb, "coupled road: restarted at each of the %ld hump "
	   "edges in 3 s (%ld)", nb, a->stats.restarts);
	isd_run_free(a);
	isd_run_free(b);
	a = b = NULL;

	/* Tyre damping: a step is an impulse of road velocity.  Right after a
	 * step between samples CVODE matches the exact method. */
	car.ct = 300;
	isd_road_unref(step);
	if (isd_road_step(0.1, 0.1234, ISD_ROAD_TIME, &step, &dg) ||
	    isd_sim_quarter(&car, step, 0, &o, &b, &dg)) {
		ok(0, "exact with ct: %s", dg.msg);
		return;
	}
	o.method = ISD_SIM_CVODE;
	if (isd_sim_quarter(&car, step, 0, &o, &a, &dg)) {
		ok(0, "cvode with ct: %s", dg.msg);
		return;
	}
	e = run_diff(a, b, &wn);
	ok(e < 1e-6, "quarter with ct > 0, step at 0.1234 s: CVODE = exact to %.2g of the peak "
	   "(worst %s)", e, wn);
	long kt = isd_run_find(a, "tyre"), kz = isd_run_find(a, "zs");
	ok(kt >= 0 && kz >= 0 &&
	   fabs(a->y[kz * a->n + 124] - b->y[kz * b->n + 124]) < 1e-9 * 0.1,
	   "ct > 0: body displacement right after the step within 1e-9 of the step");
	ok(a->y[kz * a->n + 123] == 0.0, "ct > 0: nothing moves before the step");
	isd_run_free(a);
	isd_run_free(b);
	isd_road_unref(step);

	/* A step on a sample (0.2 s): that sample is taken after the jump, by
	 * both methods alike (the tyre load drops by about kt h at once). */
	if (isd_road_step(0.1, 0.2, ISD_ROAD_TIME, &step, &dg) ||
	    isd_sim_quarter(&car, step, 0, &o, &a, &dg)) {
		ok(0, "cvode on-grid step: %s", dg.msg);
		return;
	}
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, step, 0, &o, &b, &dg)) {
		ok(0, "exact on-grid step: %s", dg.msg);
		return;
	}
	const double *ta = isd_run_col(a, (size_t)kt), *tb = isd_run_col(b, (size_t)kt);
	ok(ta[199] == 0 && ta[200] < -0.9 * 150e3 * 0.1 && fabs(ta[200] - tb[200]) < 1e-6 * 15e3,
	   "step on a sample: the sample is after the jump in both methods (tyre %.6g and %.6g N)",
	   ta[200], tb[200]);
	o.method = ISD_SIM_CVODE;
	isd_run_free(a);
	isd_run_free(b);
	isd_road_unref(step);
	isd_road_unref(cr);
	isd_net_unref(st);
}

/* method = ISD_SIM_AUTO: the exact method for a linear model (the same
 * samples, bit for bit), and CVODE where a road frequency meets an
 * undamped mode, which the exact method cannot take: the undamped single
 * degree of freedom driven at its natural frequency w = sqrt(k/m) = 8
 * rad/s by z = a sin(w t) grows as x = (a/2) (sin w t - w t cos w t). */
static void test_auto(void)
{
	struct isd_sim_model md;
	sdof_model(&md);
	struct isd_road *step = NULL, *sine = NULL;
	struct isd_run *a = NULL, *b = NULL;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3.0, 1e-3);
	double amp = 0.01, w = sqrt(sd_k / sd_m), f = w / (2 * M_PI);
	if (isd_road_step(0.1, 0.1234, ISD_ROAD_TIME, &step, &dg) ||
	    isd_road_sine(amp, f, ISD_ROAD_TIME, &sine, &dg)) {
		ok(0, "roads: %s", dg.msg);
		goto out;
	}
	o.method = ISD_SIM_AUTO;
	if (isd_sim_run(&md, (const struct isd_road *const *)&step, 1, 0, &o, &a, &dg)) {
		ok(0, "auto: %s", dg.msg);
		goto out;
	}
	o.method = ISD_SIM_EXACT;
	if (isd_sim_run(&md, (const struct isd_road *const *)&step, 1, 0, &o, &b, &dg)) {
		ok(0, "exact: %s", dg.msg);
		goto out;
	}
	ok(a->method == ISD_SIM_EXACT && b->method == ISD_SIM_EXACT,
	   "auto on a linear model runs the exact method (%s)", isd_sim_method_name(a->method));
	ok(memcmp(a->y, b->y, a->n * a->nout * sizeof *a->y) == 0,
	   "auto and exact give the same samples, bit for bit");
	isd_run_free(a);
	isd_run_free(b);
	a = b = NULL;
	o.method = ISD_SIM_CVODE;
	if (isd_sim_run(&md, (const struct isd_road *const *)&step, 1, 0, &o, &a, &dg)) {
		ok(0, "cvode: %s", dg.msg);
		goto out;
	}
	ok(a->method == ISD_SIM_CVODE, "cvode runs CVODE (%s)", isd_sim_method_name(a->method));
	isd_run_free(a);
	a = NULL;

	/* undamped, at resonance */
	md.A[1 + 1 * 2] = 0;
	md.Bw[1] = 0;
	o.method = ISD_SIM_EXACT;
	isd_diag_clear(&dg);
	is_int(isd_sim_run(&md, (const struct isd_road *const *)&sine, 1, 0, &o, &a, &dg),
	       ISD_E_NUMERIC, "exact at resonance: no steady state");
	ok(strstr(dg.msg, "undamped mode") != NULL, "naming the undamped mode: %s", dg.msg);
	isd_diag_clear(&dg);
	o.method = ISD_SIM_AUTO;
	if (isd_sim_run(&md, (const struct isd_road *const *)&sine, 1, 0, &o, &a, &dg)) {
		ok(0, "auto at resonance: %s", dg.msg);
		goto out;
	}
	ok(a->method == ISD_SIM_CVODE && dg.code == ISD_OK,
	   "auto at resonance falls back to CVODE (%s), no error left behind",
	   isd_sim_method_name(a->method));
	double e = 0, peak = 0;
	for (size_t i = 0; i < a->n; ++i) {
		double t = a->t[i], x = 0.5 * amp * (sin(w * t) - w * t * cos(w * t));
		e = fmax(e, fabs(a->y[i] - x));
		peak = fmax(peak, fabs(x));
	}
	ok(e < 1e-6 * peak, "resonance: CVODE = closed form (a/2)(sin wt - wt cos wt) to %.2g of "
	   "the peak", e / peak);
out:
	isd_run_free(a);
	isd_run_free(b);
	isd_road_unref(step);
	isd_road_unref(sine);
	isd_sim_model_fini(&md);
}

/* CVODE's multistep method: Adams-Moulton for a model whose fastest mode
 * the output step resolves, BDF for a stiff one or with opts.bdf; each
 * agrees with the exact method, and on the coupled road Adams takes fewer
 * steps than BDF at the same tolerance (why it is chosen). */
static void test_lmm(void)
{
	struct isd_net *st = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg), *k = NULL,
	               *kb = NULL, *c = NULL, *bush = NULL, *stiff = NULL;
	struct isd_road *cr = coupled_road(), *step = NULL;
	struct isd_run *a = NULL, *b = NULL, *x = NULL;
	const char *wn = "";
	if (!st || !cr || isd_road_step(0.05, 0.1234, ISD_ROAD_TIME, &step, &dg) ||
	    isd_net_spring(60e3, &k, &dg) || isd_net_spring(5e6, &kb, &dg) ||
	    isd_net_damper(2e3, &c, &dg)) {
		ok(0, "setup: %s", dg.msg);
		goto out;
	}
	struct isd_net *sc[] = {kb, c};
	if (isd_net_series(sc, 2, &bush, &dg)) {
		ok(0, "bushing: %s", dg.msg);
		goto out;
	}
	struct isd_net *pk[] = {k, bush};
	if (isd_net_parallel(pk, 2, &stiff, &dg)) {
		ok(0, "stiff strut: %s", dg.msg);
		goto out;
	}
	struct isd_quarter car = {.ms = 335.5, .mu = 45, .kt = 150e3, .ct = 0, .strut = st};
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3.0, 1e-3);
	double V = 70 / 3.6;
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, cr, V, &o, &x, &dg)) {
		ok(0, "exact: %s", dg.msg);
		goto out;
	}
	o.method = ISD_SIM_CVODE;
	if (isd_sim_quarter(&car, cr, V, &o, &a, &dg)) {
		ok(0, "adams: %s", dg.msg);
		goto out;
	}
	o.bdf = true;
	if (isd_sim_quarter(&car, cr, V, &o, &b, &dg)) {
		ok(0, "bdf: %s", dg.msg);
		goto out;
	}
	double ea = run_diff(a, x, &wn), eb = run_diff(b, x, &wn);
	ok(ea < 1e-6 && eb < 1e-6, "coupled road: Adams and BDF = exact to %.2g and %.2g of the peak",
	   ea, eb);
	ok(a->stats.steps < b->stats.steps, "coupled road: Adams in fewer steps than BDF (%ld, %ld)",
	   a->stats.steps, b->stats.steps);
	isd_run_free(a);
	isd_run_free(b);
	isd_run_free(x);
	a = b = x = NULL;

	/* a stiff bushing (k/c = 2500 1/s, beyond 1/dt): BDF, still exact */
	car.strut = stiff;
	o.bdf = false;
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, step, 0, &o, &x, &dg)) {
		ok(0, "stiff exact: %s", dg.msg);
		goto out;
	}
	o.method = ISD_SIM_CVODE;
	if (isd_sim_quarter(&car, step, 0, &o, &a, &dg)) {
		ok(0, "stiff cvode: %s", dg.msg);
		goto out;
	}
	o.bdf = true;
	if (isd_sim_quarter(&car, step, 0, &o, &b, &dg)) {
		ok(0, "stiff bdf: %s", dg.msg);
		goto out;
	}
	ea = run_diff(a, x, &wn);
	ok(ea < 1e-6, "stiff bushing, step: CVODE = exact to %.2g of the peak (worst %s)", ea, wn);
	ok(a->stats.steps == b->stats.steps && memcmp(a->y, b->y, a->n * a->nout * sizeof *a->y) == 0,
	   "stiff bushing: BDF chosen (the same run as opts.bdf, %ld steps)", a->stats.steps);
out:
	isd_run_free(a);
	isd_run_free(b);
	isd_run_free(x);
	isd_road_unref(cr);
	isd_road_unref(step);
	isd_net_unref(st);
	isd_net_unref(k);
	isd_net_unref(kb);
	isd_net_unref(c);
	isd_net_unref(bush);
	isd_net_unref(stiff);
}

static void test_sine_with(bool full, enum isd_sim_method method, const char *what)
{
	struct isd_net *st = strut_conventional(20e3, 1500, &dg);
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = st};
	double f = 1.25, w = 2 * M_PI * f, amp = 0.01;
	struct isd_road *r;
	struct isd_run *run;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 28.0, 1e-3);
	o.full_rhs = full;
	o.method = method;
	struct isd_table *H = NULL;
	if (isd_road_sine(amp, f, ISD_ROAD_TIME, &r, &dg) || isd_sim_quarter(&car, r, 0, &o, &run, &dg) ||
	    isd_quarter_response(&car, &w, 1, &H, &dg)) {
		ok(0, "sine: %s", dg.msg);
		return;
	}
	const char *outs[] = {"zs", "zu", "acc", "defl", "tyre"};
	size_t i0 = 20000, np = 8000; /* 10 periods of 800 samples */
	for (int q = 0; q < 5; ++q) {
		long k = isd_run_find(run, outs[q]);
		const double *y = isd_run_col(run, (size_t)k);
		double s = 0, c = 0;
		for (size_t i = i0; i < i0 + np; ++i) {
			double t = run->t[i];
			s += y[i] * sin(w * t);
			c += y[i] * cos(w * t);
		}
		double a = 2 * hypot(s, c) / (double)np / amp;
		long hc = isd_table_find(H, outs[q]);
		double want = H->cols[hc].num[0];
		is_rel(a, want, 1e-4, "%s, sine 1.25 Hz: steady-state %s amplitude = |H(jw)|", what,
		       outs[q]);
		/* phase: y = |H| sin(wt + phi) = |H| (cos phi sin wt + sin phi cos wt) */
		char pn[32];
		snprintf(pn, sizeof pn, "%s_phase", outs[q]);
		double ph = atan2(c, s), wp = H->cols[isd_table_find(H, pn)].num[0];
		double d = remainder(ph - wp, 2 * M_PI);
		ok(fabs(d) < 1e-4, "%s, sine 1.25 Hz: %s phase = arg H(jw) (diff %.2g rad)", what,
		   outs[q], d);
	}
	isd_table_free(H);
	isd_run_free(run);
	isd_road_unref(r);
	isd_net_unref(st);
}

/* Steady state under a sine = |H(jw)| (isd_quarter_response) to 1e-4: the
 * amplitude by projection on sin and cos over ten whole periods (trapezoid
 * on a periodic signal, exact to rounding), after 20 s in which the
 * transient decays by e^-60.  Once with CVODE integrating the whole road
 * (full_rhs), once with the sinusoid through its steady state (the
 * default), once by the exact method. */
static void test_sine(void)
{
	for (int q = 0; q < 3; ++q)
		test_sine_with(q == 0, q == 2 ? ISD_SIM_EXACT : ISD_SIM_CVODE,
		               q == 0 ? "CVODE, full rhs" : q == 1 ? "CVODE" : "exact");
}

/* Undamped car (spring || inerter strut, no tyre damping) after a step of
 * the road: kinetic + potential energy stays at its initial kt h^2 / 2.
 * Outputs are all states: [zr, zs, zs', zu, zu']. */
static void test_energy(void)
{
	double ks = 30e3, bi = 40, ms = 250, mu = 35, kt = 150e3, h = 0.05;
	struct isd_net *k, *b, *st;
	if (isd_net_spring(ks, &k, &dg) || isd_net_inerter(bi, &b, &dg)) {
		ok(0, "nets");
		return;
	}
	struct isd_net *p[] = {k, b};
	if (isd_net_parallel(p, 2, &st, &dg)) {
		ok(0, "net");
		return;
	}
	struct isd_quarter car = {.ms = ms, .mu = mu, .kt = kt, .ct = 0, .strut = st};
	struct isd_sim_model md;
	if (isd_quarter_sim_model(&car, &md, &dg) || md.n != 5) {
		ok(0, "model: %s (n %zu)", dg.msg, md.n);
		return;
	}
	static const char *const names[] = {"zr", "zs", "vs", "zu", "vu"};
	static const struct isd_dim dims[] = {ISD_DIM_LENGTH, ISD_DIM_LENGTH, ISD_DIM_SPEED,
	                                      ISD_DIM_LENGTH, ISD_DIM_SPEED};
	struct isd_sim_model me;
	if (isd_sim_model_alloc(&me, 5, 5, 1, &dg))
		return;
	memcpy(me.A, md.A, 25 * sizeof *me.A);
	memcpy(me.Bw, md.Bw, 5 * sizeof *me.Bw);
	for (int i = 0; i < 5; ++i)
		me.C[i + i * 5] = 1;
	me.names = names;
	me.dims = dims;
	struct isd_road *r;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10.0, 1e-3);
	/* Undamped modes keep every local error: BDF's small dissipation per
	 * step adds up linearly over the 10 s (about 15 body and 110 wheel
	 * periods, 3e4 steps), and at the defaults (1e-8, 1e-10) the energy
	 * drifts by 2e-6.  rtol 1e-11, atol 1e-12 keep it near 1e-7. */
	o.rtol = 1e-11;
	o.atol = 1e-12;
	struct isd_run *run[2] = {NULL, NULL};
	if (isd_road_step(h, 0, ISD_ROAD_TIME, &r, &dg))
		return;
	for (int q = 0; q < 2; ++q) {
		o.method = q ? ISD_SIM_EXACT : ISD_SIM_CVODE;
		if (isd_sim_run(&me, (const struct isd_road *const *)&r, 1, 0, &o, &run[q], &dg)) {
			ok(0, "energy run: %s", dg.msg);
			return;
		}
		const struct isd_run *u = run[q];
		size_t n = u->n;
		double E0 = 0.5 * kt * h * h, worst = 0;
		for (size_t i = 0; i < n; ++i) {
			double zr = u->y[i], zs = u->y[n + i], vs = u->y[2 * n + i], zu = u->y[3 * n + i],
			       vu = u->y[4 * n + i];
			double E = 0.5 * ms * vs * vs + 0.5 * mu * vu * vu + 0.5 * bi * (vs - vu) * (vs - vu) +
			           0.5 * ks * (zs - zu) * (zs - zu) + 0.5 * kt * (zu - zr) * (zu - zr);
			worst = fmax(worst, fabs(E / E0 - 1));
		}
		/* The exact method keeps the energy to rounding. */
		ok(worst < (q ? 1e-10 : 1e-6), "undamped quarter car, %s: energy constant to %.2g",
		   q ? "exact" : "CVODE", worst);
	}
	const char *wn = "";
	double e = run_diff(run[0], run[1], &wn);
	ok(e < 1e-6, "undamped: CVODE = exact to %.2g of the peak (worst %s)", e, wn);
	isd_run_free(run[0]);
	isd_run_free(run[1]);
	isd_road_unref(r);
	isd_sim_model_fini(&me);
	isd_sim_model_fini(&md);
	isd_net_unref(st);
	isd_net_unref(k);
	isd_net_unref(b);
}

/* The AISD paper's step response: a 10 cm step, the body's maximum
 * displacement (peak) and the damping duration (settling within +-1 cm of
 * the step), both by CVODE and the exact method. */
static void test_step_response(void)
{
	struct isd_net *st = strut_conventional(20e3, 800, &dg);
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = st};
	struct isd_road *r;
	struct isd_run *a, *b;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10.0, 1e-3);
	if (isd_road_step(0.1, 0, ISD_ROAD_TIME, &r, &dg) || isd_sim_quarter(&car, r, 0, &o, &a, &dg)) {
		ok(0, "step response: %s", dg.msg);
		return;
	}
	o.method = ISD_SIM_EXACT;
	if (isd_sim_quarter(&car, r, 0, &o, &b, &dg)) {
		ok(0, "step response (exact): %s", dg.msg);
		return;
	}
	size_t kz = (size_t)isd_run_find(a, "zs");
	double pa, ta, pb, tb, sa, sb;
	bool okd;
	if (isd_run_peak(a, kz, NAN, NAN, &pa, &ta, NULL, &dg) ||
	    isd_run_peak(b, kz, NAN, NAN, &pb, &tb, NULL, &dg) ||
	    isd_run_settling(a, kz, 0.01, 0.1, &sa, &okd, &dg) ||
	    isd_run_settling(b, kz, 0.01, 0.1, &sb, NULL, &dg)) {
		ok(0, "metrics: %s", dg.msg);
		return;
	}
	ok(pa > 0.1 && pa < 0.2, "step response: overshoot, peak %.5g m at %.4g s", pa, ta);
	is_rel(pa, pb, 1e-7, "step response: peak by CVODE = exact");
	ok(ta == tb, "step response: same peak time");
	ok(okd && sa > 0.5 && sa < 10, "step response: settles within +-1 cm at %.4g s", sa);
	is_rel(sa, sb, 1e-6, "step response: damping duration by CVODE = exact");
	isd_run_free(a);
	isd_run_free(b);
	isd_road_unref(r);
	isd_net_unref(st);
}

static void test_errors(void)
{
	struct isd_net *st = strut_conventional(20e3, 1500, &dg);
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = st};
	struct isd_road *r, *sp;
	struct isd_run *run = NULL;
	struct isd_sim_opts o;
	if (isd_road_step(0.1, 0, ISD_ROAD_TIME, &r, &dg) ||
	    isd_road_sine_wavelength(0.01, 5, &sp, &dg))
		return;
	isd_sim_opts_init(&o, 1.0, 0);
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter(&car, r, 0, &o, &run, &dg), ISD_E_ARG, "dt = 0 rejected");
	ok(strstr(dg.msg, "dt") != NULL, "dt message (%s)", dg.msg);
	isd_sim_opts_init(&o, 1.0, 1e-3);
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter(&car, sp, 0, &o, &run, &dg), ISD_E_ARG,
	       "a road in space needs a speed");
	ok(strstr(dg.msg, "speed") != NULL, "speed message (%s)", dg.msg);
	o.rtol = 0;
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter(&car, r, 0, &o, &run, &dg), ISD_E_ARG, "rtol 0 rejected");
	isd_sim_opts_init(&o, 1.0, 0.5);
	o.max_steps = 3;
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter(&car, r, 0, &o, &run, &dg), ISD_E_SOLVER,
	       "too few steps: a solver error");
	ok(strstr(dg.msg, "CV_TOO_MUCH_WORK") && strstr(dg.msg, "CVode") &&
	   strstr(dg.msg, "at t = "), "solver message has the flag, the call and the time (%s)",
	   dg.msg);
	isd_sim_opts_init(&o, 1.0, 1e-3);
	isd_interrupt_raise();
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter(&car, r, 0, &o, &run, &dg), ISD_E_INTERRUPT, "interrupt");
	isd_interrupt_clear();
	ok(run == NULL, "no run after a failure");
	isd_road_unref(r);
	isd_road_unref(sp);
	isd_net_unref(st);
}

static void test_metrics(void)
{
	/* y0 = sin(2 pi t) on [0, 3] (rms 1/sqrt 2 over whole periods, exact for
	 * the trapezoid), y1 = e^-t (settling into 0.1 at ln 10). */
	struct isd_run *r = isd_run_new(2, 3001, 1e-3), *b = isd_run_new(2, 3001, 1e-3);
	static const struct isd_dim d = ISD_DIM_LENGTH;
	r->names[0] = strdup("a");
	r->names[1] = strdup("e");
	b->names[0] = strdup("e");
	b->names[1] = strdup("a");
	for (int k = 0; k < 2; ++k)
		r->dims[k] = b->dims[k] = d;
	for (size_t i = 0; i < r->n; ++i) {
		double t = r->t[i];
		r->y[i] = sin(2 * M_PI * t);
		r->y[r->n + i] = exp(-t);
		b->y[r->n + i] = 0.5 * sin(2 * M_PI * t);
		b->y[i] = 0.25 * exp(-t);
	}
	double v, at, val;
	is_int(isd_run_rms(r, 0, NAN, NAN, &v, &dg), ISD_OK, "rms");
	is_rel(v, 1 / sqrt(2), 1e-12, "rms of a sine over whole periods");
	is_int(isd_run_rms(r, 0, 0.25, 0.75, &v, &dg), ISD_OK, "rms over a window");
	is_rel(v, 1 / sqrt(2), 1e-6, "rms of a sine over half a period (trapezoid error dt^2)");
	is_int(isd_run_rms(r, 1, 0.5, 1.5, &v, &dg), ISD_OK, "metric call");
	/* integral of e^-2t from 0.5 to 1.5 is (e^-1 - e^-3)/2 */
	is_rel(v, sqrt((exp(-1) - exp(-3)) / 2), 1e-6, "rms of e^-t on [0.5, 1.5]");
	is_int(isd_run_rms(r, 1, 0.2004, 0.2004, &v, &dg), ISD_OK, "metric call");
	is_rel(v, exp(-0.2004), 1e-6, "rms over a zero-length window is |y| there");
	is_int(isd_run_peak(r, 0, NAN, NAN, &v, &at, &val, &dg), ISD_OK, "peak");
	ok(v == 1.0 && fabs(at - 0.25) < 1e-12 && val == 1.0, "peak of a sine: 1 at 0.25 s");
	is_int(isd_run_peak(r, 0, 0.6, 1.0, &v, &at, &val, &dg), ISD_OK, "metric call");
	ok(v == 1.0 && fabs(at - 0.75) < 1e-12 && val == -1.0, "peak is of |y|, value signed");
	bool settled;
	is_int(isd_run_settling(r, 1, 0.1, 0.0, &v, &settled, &dg), ISD_OK, "settling");
	is_rel(v, log(10.0), 1e-6, "settling of e^-t into +-0.1 at ln 10 (interpolated)");
	ok(settled, "settled");
	is_int(isd_run_settling(r, 0, 0.1, 0.5, &v, &settled, &dg), ISD_OK, "metric call");
	ok(!settled && v == 3.0, "a sine around 0 does not settle at 0.5: the last sample is "
	   "outside the band");
	isd_diag_clear(&dg);
	is_int(isd_run_settling(r, 1, 0, 0, &v, NULL, &dg), ISD_E_ARG, "band 0 rejected");
	isd_diag_clear(&dg);
	is_int(isd_run_rms(r, 5, NAN, NAN, &v, &dg), ISD_E_ARG, "no such output");
	isd_diag_clear(&dg);
	is_int(isd_run_rms(r, 0, 1.5, 0.5, &v, &dg), ISD_E_ARG, "window reversed");
	struct isd_table *t;
	is_int(isd_run_compare(r, b, NAN, NAN, &t, &dg), ISD_OK, "compare");
	if (t) {
		long c = isd_table_find(t, "rms_decrease"), p = isd_table_find(t, "peak_decrease");
		ok(t->nrow == 2 && t->ncol == 8, "compare: 2 rows, 8 columns");
		is_str(t->cols[0].str[0], "a", "compare: first row is output a");
		is_str(t->cols[1].str[0], "m", "compare: unit column");
		is_rel(t->cols[c].num[0], 0.5, 1e-12, "compare: rms decrease of a is 50 %%");
		is_rel(t->cols[c].num[1], 0.75, 1e-12, "compare: rms decrease of e is 75 %%");
		is_rel(t->cols[p].num[0], 0.5, 1e-12, "compare: peak decrease 50 %%");
		is_str(t->cols[c].unit, "%", "compare: decrease shown in %%");
		isd_table_free(t);
	}
	is_int(isd_run_summary(r, &t, &dg), ISD_OK, "summary");
	if (t) {
		ok(t->nrow == 2 && isd_table_find(t, "peak_t") >= 0, "summary: rms, peak, peak_t");
		isd_table_free(t);
	}
	isd_run_free(r);
	isd_run_free(b);
}

int main(void)
{
	test_sdof();
	test_quarter_exact();
	test_auto();
	test_lmm();
	test_sine();
	test_energy();
	test_step_response();
	test_errors();
	test_metrics();
	return done_testing();
}
