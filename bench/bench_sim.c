/* Benchmark of time-domain simulation (not a test): wall time of 10 s runs
 * at a 1 ms output step, and their error against the exact solution.
 *   1. quarter car with the two-stage ISD strut of Li, Li & Shang 2021
 *      (series(parallel(k1, c1), parallel(k2, b, c2)), Table 1 front
 *      values) on the paper's coupled road (two sines + humps, §3.3) at
 *      70 km/h;
 *   2. the same car on an ISO 8608 class C road (200 harmonics,
 *      0.011..2.83 cycles/m) at 20 m/s.
 * Each case runs simulate's default (ISD_SIM_AUTO: the exact method for
 * this linear car), then CVODE at three tolerances, each as a ratio to the
 * exact method's time in the same run, with its error relative to each
 * output's peak, its steps, its restarts, its failed error and
 * convergence tests and its LU factorisations; at the default tolerance also
 * BDF for every model (opts.bdf: the integrator as it was before
 * Adams-Moulton was chosen for models the output step resolves).  The
 * time is the best of several repetitions.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"

static struct isd_diag dg;

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static struct isd_net *two_stage(void)
{
	struct isd_net *k1, *c1, *k2, *b, *c2, *s1, *s2, *st = NULL;
	if (isd_net_spring(19e3, &k1, &dg) || isd_net_damper(897, &c1, &dg) ||
	    isd_net_spring(10e3, &k2, &dg) || isd_net_inerter(153, &b, &dg) ||
	    isd_net_damper(1194, &c2, &dg))
		return NULL;
	struct isd_net *p1[] = {k1, c1}, *p2[] = {k2, b, c2};
	if (!isd_net_parallel(p1, 2, &s1, &dg) && !isd_net_parallel(p2, 3, &s2, &dg)) {
		struct isd_net *s[] = {s1, s2};
		if (isd_net_series(s, 2, &st, &dg))
			st = NULL;
		isd_net_unref(s1);
		isd_net_unref(s2);
	}
	isd_net_unref(k1);
	isd_net_unref(c1);
	isd_net_unref(k2);
	isd_net_unref(b);
	isd_net_unref(c2);
	return st;
}

/* Largest difference over all outputs relative to each output's peak. */
static double run_diff(const struct isd_run *a, const struct isd_run *b)
{
	double e = 0;
	for (size_t k = 0; k < a->nout; ++k) {
		double pk = 0, d = 0;
		for (size_t i = 0; i < a->n; ++i) {
			pk = fmax(pk, fabs(b->y[k * b->n + i]));
			d = fmax(d, fabs(a->y[k * a->n + i] - b->y[k * b->n + i]));
		}
		if (pk > 0)
			e = fmax(e, d / pk);
	}
	return e;
}

/* Best wall time of `reps` runs; *keep gets the last run. */
static int timed(const struct isd_quarter *car, const struct isd_road *road, double V,
                 const struct isd_sim_opts *o, int reps, double *best, struct isd_run **keep)
{
	*best = INFINITY;
	*keep = NULL;
	for (int r = 0; r < reps; ++r) {
		struct isd_run *run;
		double t0 = now();
		if (isd_sim_quarter(car, road, V, o, &run, &dg)) {
			fprintf(stderr, "bench_sim: %s\n", dg.msg);
			return 1;
		}
		double t = now() - t0;
		*best = fmin(*best, t);
		isd_run_free(*keep);
		*keep = run;
	}
	return 0;
}

/* CVODE at rtol, atol (bdf: BDF for every model) against the exact run ex
 * timed at te: one line. */
static void cvode_line(const struct isd_quarter *car, const struct isd_road *road, double V,
                       double rtol, double atol, bool bdf, const struct isd_run *ex, double te)
{
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10.0, 1e-3);
	o.method = ISD_SIM_CVODE;
	o.rtol = rtol;
	o.atol = atol;
	o.bdf = bdf;
	struct isd_run *cv;
	double tc;
	if (timed(car, road, V, &o, 5, &tc, &cv))
		return;
	printf("  cvode %-4s rtol %.0e, atol %.0e m: %7.2f ms = %5.1f x exact, error %.2g of "
	       "peak, steps %ld, restarts %ld, failed tests %ld, LU setups %ld\n", bdf ? "BDF" : "",
	       rtol, atol, 1e3 * tc, tc / te, run_diff(cv, ex), cv->stats.steps,
	       cv->stats.restarts, cv->stats.fails, cv->stats.setups);
	isd_run_free(cv);
}

static int bench_case(const char *name, const struct isd_quarter *car,
                      const struct isd_road *road, double V)
{
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10.0, 1e-3);
	o.method = ISD_SIM_AUTO;
	struct isd_run *ex;
	double te;
	if (timed(car, road, V, &o, 9, &te, &ex))
		return 1;
	printf("%s\n", name);
	printf("  default (method %s):            %7.2f ms, restarts %ld\n",
	       isd_sim_method_name(ex->method), 1e3 * te, ex->stats.restarts);
	cvode_line(car, road, V, ISD_SIM_RTOL, ISD_SIM_ATOL, true, ex, te);
	cvode_line(car, road, V, ISD_SIM_RTOL, ISD_SIM_ATOL, false, ex, te);
	cvode_line(car, road, V, 1e-7, 1e-9, false, ex, te);
	cvode_line(car, road, V, 1e-6, 1e-8, false, ex, te);
	isd_run_free(ex);
	return 0;
}

int main(void)
{
	struct isd_net *st = two_stage();
	if (!st) {
		fprintf(stderr, "bench_sim: %s\n", dg.msg);
		return 1;
	}
	struct isd_quarter car = {.ms = 335.5, .mu = 45, .kt = 150e3, .ct = 0, .strut = st};
	/* The coupled road: w1 = 7.9 and w2 = 20.3 + 10 rad/s, A1 = A2 = 3 cm;
	 * humps A 1.5 cm, l1 = l2 = 0.5 m, L = 6 m, three per set. */
	double amp[] = {0.03, 0.03}, f[] = {7.9 / (2 * M_PI), 30.3 / (2 * M_PI)};
	struct isd_road *s, *h, *coupled, *iso;
	if (isd_road_sines(amp, f, NULL, 2, ISD_ROAD_TIME, &s, &dg) ||
	    isd_road_humps(0.015, 0.5, 0.5, 6.0, 3, 0.0, &h, &dg) ||
	    isd_road_add(s, h, &coupled, &dg) ||
	    isd_road_iso8608("C", 1, 0.011, 2.83, 200, &iso, &dg)) {
		fprintf(stderr, "bench_sim: %s\n", dg.msg);
		return 1;
	}
	int rc = bench_case("quarter car, two-stage ISD strut, coupled road, 70 km/h, 10 s at 1 ms",
	                    &car, coupled, 70 / 3.6);
	rc |= bench_case("quarter car, two-stage ISD strut, ISO 8608 class C, 20 m/s, 10 s at 1 ms",
	                 &car, iso, 20.0);
	isd_road_unref(s);
	isd_road_unref(h);
	isd_road_unref(coupled);
	isd_road_unref(iso);
	isd_net_unref(st);
	return rc;
}
