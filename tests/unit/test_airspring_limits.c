/* SPDX-License-Identifier: GPL-3.0-or-later
 * The air spring's physical limits (bump and rebound stops, largest gauge
 * pressure): checked parameters, linearize and the stroke model refusing
 * an amplitude past a stop, and the nonlinear quarter car stopping at the
 * time a limit is reached, that time checked against the crossing of the
 * same run without the limit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/airspring.h"
#include "isd/sim.h"
#include "tap.h"

static struct isd_diag dg;

/* The default spring's quarter car: the body carries the design load. */
static struct isd_quarter_air car_default(void)
{
	struct isd_quarter_air car = {.ms = 3000 / ISD_AIR_GRAVITY, .mu = 35, .kt = 150e3, .ct = 0};
	isd_airspring_defaults(&car.air);
	return car;
}

static void test_params(void)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	is_int(isd_airspring_check(&p, &dg), ISD_OK, "the default set passes");
	ok(p.bump == 0.12 && p.rebound == 0.1 && p.p_max == 16e5,
	   "defaults: bump 12 cm, rebound 10 cm, p_max 16 bar gauge");
	/* the closed bellows at full bump stays below p_max (the default's reason) */
	double Pd = p.pa + p.F0 / p.Ae, V = p.V1 - p.Ae * p.bump;
	ok(Pd * pow(p.V1 / V, p.n) - p.pa < p.p_max,
	   "full bump with the bellows closed: %.4g bar "
	   "gauge < p_max",
	   (Pd * pow(p.V1 / V, p.n) - p.pa) / 1e5);
	struct {
		double *field, value;
		const char *want;
	} bad[] = {
	        {&p.bump, 0, "airspring: 'bump' (largest compression) must be positive (got 0 m)"},
	        {&p.bump, 0.3, "airspring: 'bump' = 0.3 m leaves no bellows volume"},
	        {&p.rebound, -1,
	         "airspring: 'rebound' (largest extension) must be positive (got -1 m)"},
	        {&p.p_max, 4e5,
	         "airspring: 'p_max' (largest gauge pressure) must be above the design "
	         "pressure 468750 Pa gauge (got 400000 Pa)"},
	        {&p.dAe_dh, 0.06, "airspring: 'dAe_dh' = 0.06 m^2/m gives an effective area"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
		isd_airspring_defaults(&p);
		*bad[i].field = bad[i].value;
		isd_diag_clear(&dg);
		is_int(isd_airspring_check(&p, &dg), ISD_E_ARG, "refused: %s", bad[i].want);
		ok(strncmp(dg.msg, bad[i].want, strlen(bad[i].want)) == 0, "message: %s", dg.msg);
	}
}

static void test_linearize(void)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	struct isd_airspring_lin l;
	/* the amplitude swings both ways: the nearer stop, rebound 10 cm, limits it */
	is_int(isd_airspring_linearize(&p, NAN, 0.099, &l, &dg), ISD_OK,
	       "9.9 cm amplitude: inside the stops");
	isd_diag_clear(&dg);
	is_int(isd_airspring_linearize(&p, NAN, 0.11, &l, &dg), ISD_E_ARG,
	       "11 cm: past the rebound stop");
	ok(strstr(dg.msg, "passes the rebound stop at -0.1 m (airspring rebound = 0.1 m)") != NULL,
	   "%s", dg.msg);
	p.rebound = 0.2;
	isd_diag_clear(&dg);
	is_int(isd_airspring_linearize(&p, NAN, 0.13, &l, &dg), ISD_E_ARG,
	       "13 cm: past the bump stop");
	ok(strstr(dg.msg, "passes the bump stop at 0.12 m (airspring bump = 0.12 m)") != NULL, "%s",
	   dg.msg);
	/* a static point past a stop: twice the design load on the default spring */
	isd_airspring_defaults(&p);
	isd_diag_clear(&dg);
	is_int(isd_airspring_static(&p, 6000, &l.st, &dg), ISD_E_ARG, "twice the design load");
	ok(strstr(dg.msg, "past the bump stop at 0.12 m") != NULL, "%s", dg.msg);
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 1.0, 0.01);
	struct isd_run *r = NULL;
	isd_diag_clear(&dg);
	is_int(isd_sim_airspring_stroke(&p, NAN, 0.13, 1.0, &o, &r, &dg), ISD_E_ARG,
	       "stroke model: 13 cm refused");
	ok(r == NULL && strstr(dg.msg, "bump stop") != NULL, "%s", dg.msg);
}

/* The time in "at t = ... s" of a limit message, NAN when absent. */
static double msg_time(const char *msg)
{
	const char *p = strstr(msg, "at t = ");
	double t;
	return p && sscanf(p, "at t = %lf", &t) == 1 ? t : NAN;
}

/* The first time the compression from the design height xs - defl of run
 * r reaches x, by linear interpolation between samples; NAN if never. */
static double crossing(const struct isd_run *r, double xs, double x)
{
	long k = isd_run_find(r, "defl");
	if (k < 0)
		return NAN;
	const double *d = isd_run_col(r, (size_t)k);
	for (size_t i = 1; i < r->n; ++i) {
		double a = xs - d[i - 1], b = xs - d[i];
		if (a < x && b >= x)
			return r->t[i - 1] + (r->t[i] - r->t[i - 1]) * (x - a) / (b - a);
	}
	return NAN;
}

static void test_quarter(void)
{
	struct isd_quarter_air car = car_default();
	struct isd_road *step = NULL;
	struct isd_run *r = NULL;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 2.0, 1e-3);
	if (isd_road_step(0.5, 0.0, ISD_ROAD_TIME, &step, &dg)) {
		ok(0, "step: %s", dg.msg);
		return;
	}
	/* the case: a 50 cm step stops at the bump stop */
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter_air(&car, step, 0, &o, &r, &dg), ISD_E_NUMERIC,
	       "50 cm step: stopped");
	ok(r == NULL, "no run");
	ok(strstr(dg.msg, "compression from the design height reaches 0.12 m, its bump stop "
	                  "(airspring bump = 0.12 m)") != NULL,
	   "names quantity, value, limit: %s", dg.msg);
	double t_stop = msg_time(dg.msg);
	/* the same car with the stop out of the way (and room in pressure),
	 * sampled finely: its compression crosses 12 cm at the stop time.  The
	 * root is found to CVODE's root tolerance and the crossing by linear
	 * interpolation of 10 us samples (the compression rate is about
	 * 10 m/s there, its curvature small over a sample): 2 us. */
	car.air.bump = 0.2;
	car.air.p_max = 1e8;
	struct isd_sim_opts fine;
	isd_sim_opts_init(&fine, 0.0125, 1e-5);
	fine.rtol = o.rtol;
	fine.atol = o.atol;
	isd_diag_clear(&dg);
	struct isd_airspring_static s;
	if (isd_sim_quarter_air(&car, step, 0, &fine, &r, &dg) ||
	    isd_airspring_static(&car.air, car.ms * ISD_AIR_GRAVITY, &s, &dg)) {
		ok(0, "unlimited run: %s", dg.msg);
	} else {
		double tc = crossing(r, s.xs, 0.12);
		ok(isfinite(t_stop) && fabs(t_stop - tc) < 2e-6,
		   "stop time %.9g s = crossing of the unlimited run %.9g s (tolerance 2 us)",
		   t_stop, tc);
	}
	isd_run_free(r);
	r = NULL;
	isd_road_unref(step);

	/* a 5 cm step still runs, and keeps the checks of the 2 cm one
	 * (test_airspring.c, the same car: linear resistance 1.4e7 Pa s/kg,
	 * tyre damping 200 N s/m): the body ends on the step */
	car = car_default();
	car.ct = 200;
	car.air.restr = ISD_AIR_LINEAR;
	car.air.R = 1.4e7;
	isd_sim_opts_init(&o, 8.0, 0.01);
	if (isd_road_step(0.05, 0.5, ISD_ROAD_TIME, &step, &dg) ||
	    isd_sim_quarter_air(&car, step, 0, &o, &r, &dg)) {
		ok(0, "5 cm step: %s", dg.msg);
	} else {
		long kz = isd_run_find(r, "zs"), kp = isd_run_find(r, "p1");
		is_rel(isd_run_col(r, (size_t)kz)[r->n - 1], 0.05, 1e-3,
		       "5 cm step: the body ends on the step");
		double pmax = 0;
		for (size_t i = 0; i < r->n; ++i)
			pmax = fmax(pmax, isd_run_col(r, (size_t)kp)[i]);
		ok(pmax - car.air.pa < car.air.p_max && pmax > car.air.pa + 3000 / car.air.Ae,
		   "peak p1 %.4g bar gauge, above the charge and below p_max",
		   (pmax - car.air.pa) / 1e5);
	}
	isd_run_free(r);
	r = NULL;
	/* the pressure limit: 6 bar gauge is reached in the same 5 cm step */
	car.air.p_max = 6e5;
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter_air(&car, step, 0, &o, &r, &dg), ISD_E_NUMERIC,
	       "p_max 6 bar: stopped");
	ok(strstr(dg.msg,
	          "bellows gauge pressure p1 reaches 600000 Pa, its limit (airspring p_max = "
	          "600000 Pa)") != NULL,
	   "%s", dg.msg);
	ok(msg_time(dg.msg) > 0.5, "after the step at 0.5 s (%g s)", msg_time(dg.msg));
	isd_road_unref(step);

	/* rebound: a 50 cm drop */
	car = car_default();
	isd_sim_opts_init(&o, 2.0, 1e-3);
	if (isd_road_step(-0.5, 0.0, ISD_ROAD_TIME, &step, &dg)) {
		ok(0, "drop: %s", dg.msg);
		return;
	}
	isd_diag_clear(&dg);
	is_int(isd_sim_quarter_air(&car, step, 0, &o, &r, &dg), ISD_E_NUMERIC,
	       "50 cm drop: stopped");
	ok(strstr(dg.msg, "extension from the design height reaches 0.1 m, its rebound stop "
	                  "(airspring rebound = 0.1 m)") != NULL,
	   "%s", dg.msg);
	isd_road_unref(step);
}

int main(void)
{
	test_params();
	test_linearize();
	test_quarter();
	return done_testing();
}
