/* Benchmark of the ISD full-vehicle paper's model (not a test): the
 * corrected Table 1 car with its two-stage ISD struts (vehicle.h)
 *   1. 10 s on the paper's coupled road (left track, 70 km/h) at a 1 ms
 *      output step, CVODE and exact, and their largest difference relative
 *      to each output's peak; target 20 ms;
 *   2. the speed sweep 30..100 km/h (71 speeds, 10 s each at 1 ms) on the
 *      coupled road, the model built once, exact and CVODE; target 1.5 s.
 * Times are the best of several repetitions (one core).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "isd/road.h"
#include "isd/sim.h"
#include "isd/vehicle.h"

static struct isd_diag dg;

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double run_diff(const struct isd_run *a, const struct isd_run *b)
{
	double e = 0;
	for (size_t k = 0; k < a->nout; ++k) {
		double pk = 0, d = 0;
		for (size_t i = 0; i < a->n; ++i) {
			double x = a->y[k * a->n + i], y = b->y[k * b->n + i];
			if (fabs(y) > pk)
				pk = fabs(y);
			if (fabs(x - y) > d)
				d = fabs(x - y);
		}
		if (pk > 0 && d / pk > e)
			e = d / pk;
	}
	return e;
}

/* One run of md on the paper's coupled road at V; its wall time, or -1. */
static double one(const struct isd_sim_model *md, const struct isd_paper_road *pr, double wb,
                  double V, enum isd_sim_method meth, double rtol, struct isd_run **keep)
{
	struct isd_road *roads[4];
	if (isd_paper_roads(pr, ISD_PAPER_COUPLED, wb, V, roads, &dg))
		return -1;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10, 1e-3);
	o.method = meth;
	o.rtol = rtol;
	o.atol = rtol * 1e-2;
	const struct isd_road *r[4] = {roads[0], roads[1], roads[2], roads[3]};
	struct isd_run *run = NULL;
	double t0 = now();
	enum isd_status st = isd_sim_run(md, r, 4, V, &o, &run, &dg);
	double t = now() - t0;
	for (int i = 0; i < 4; ++i)
		isd_road_unref(roads[i]);
	if (st)
		return -1;
	if (keep)
		*keep = run;
	else
		isd_run_free(run);
	return t;
}

int main(void)
{
	struct isd_vehicle v;
	struct isd_sim_model md;
	if (isd_vehicle_paper_data(&v, true, true, &dg) || isd_vehicle_sim_model(&v, &md, &dg)) {
		fprintf(stderr, "bench_vehicle: %s\n", dg.msg);
		return 1;
	}
	struct isd_paper_road pr;
	isd_paper_road_init(&pr);
	double wb = v.a + v.e, V = 70 / 3.6;
	double best[2] = {INFINITY, INFINITY};
	struct isd_run *rc = NULL, *re = NULL;
	for (int rep = 0; rep < 5; ++rep) {
		for (int m = 0; m < 2; ++m) {
			struct isd_run *r = NULL;
			double t = one(&md, &pr, wb, V, m ? ISD_SIM_EXACT : ISD_SIM_CVODE,
			               ISD_SIM_RTOL, &r);
			if (t < 0) {
				fprintf(stderr, "bench_vehicle: %s\n", dg.msg);
				return 1;
			}
			if (t < best[m])
				best[m] = t;
			struct isd_run **slot = m ? &re : &rc;
			isd_run_free(*slot);
			*slot = r;
		}
	}
	printf("vehicle, coupled road, 10 s at 1 ms, %zu states:\n", md.n);
	printf("  cvode  %8.2f ms  (target 20 ms, %ld steps, %ld restarts)\n", 1e3 * best[0],
	       rc->stats.steps, rc->stats.restarts);
	printf("  exact  %8.2f ms\n", 1e3 * best[1]);
	printf("  cvode vs exact: %.2g of the peak\n", run_diff(rc, re));
	/* looser CVODE tolerances: time and error */
	struct isd_run *rl = NULL;
	double tl = INFINITY;
	for (int rep = 0; rep < 5; ++rep) {
		isd_run_free(rl);
		rl = NULL;
		double t = one(&md, &pr, wb, V, ISD_SIM_CVODE, 1e-6, &rl);
		if (t < 0) {
			fprintf(stderr, "bench_vehicle: %s\n", dg.msg);
			return 1;
		}
		if (t < tl)
			tl = t;
	}
	printf("  cvode at rtol 1e-6, atol 1e-8 m: %.2f ms, %.2g of the peak, %ld steps\n",
	       1e3 * tl, run_diff(rl, re), rl->stats.steps);
	isd_run_free(rl);
	isd_run_free(rc);
	isd_run_free(re);

	/* the sweep: exact (best of 3), then CVODE (once: it is the slow one) */
	for (int m = 1; m >= 0; --m) {
		double sweep = INFINITY;
		for (int rep = 0; rep < (m ? 3 : 1); ++rep) {
			double t0 = now();
			for (int k = 0; k < 71; ++k)
				if (one(&md, &pr, wb, (30 + k) / 3.6,
				        m ? ISD_SIM_EXACT : ISD_SIM_CVODE, ISD_SIM_RTOL,
				        NULL) < 0) {
					fprintf(stderr, "bench_vehicle: %s\n", dg.msg);
					return 1;
				}
			double t = now() - t0;
			if (t < sweep)
				sweep = t;
		}
		printf("sweep 30..100 km/h, 71 speeds, coupled road, %s: %.3f s  (target 1.5 s)\n",
		       m ? "exact" : "cvode", sweep);
	}
	isd_sim_model_fini(&md);
	isd_vehicle_fini(&v);
	return 0;
}
