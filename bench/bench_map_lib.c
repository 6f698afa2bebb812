/* Benchmark: bench_map.sh's workload through the library alone, the
 * baseline the language's figure is divided by.  J1 of the quarter car
 * quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m),
 * series(spring(10 kN/m), inerter(b), damper(1 kN*s/m)))) on Smith and
 * Wang's road (25 m/s, kappa 5e-7), the strut built again for each of
 * b = 1 kg .. 10000 kg, as the language's map does.  Prints the best of
 * RUNS passes (default 5) in evaluations per second; not a test.
 *     bench_map_lib [RUNS]
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "strut5.h"
#include "isd/quarter.h"

enum { POINTS = 10000 };

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The strut of bench_map.sh for inertance b. (bench/strut5.h) */
static enum isd_status build(double b, struct isd_net **out, struct isd_diag *dg)
{
	static const struct strut5 v = {60e3, 2e3, 10e3, 1e3};
	return strut5_build(&v, b, out, dg);
}

/* One pass over the points: its time in seconds, the sum of J1 in *sum. */
static int pass(double *secs, double *sum)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	*sum = 0;
	double t0 = now();
	for (int i = 1; i <= POINTS; ++i) {
		struct isd_net *net;
		struct isd_rms r;
		if (build((double)i, &net, &dg)) {
			fprintf(stderr, "bench_map_lib: %s\n", dg.msg);
			return 1;
		}
		struct isd_quarter car = {250, 35, 150e3, 0, net};
		enum isd_status st = isd_quarter_check(&car, &dg);
		if (st == ISD_OK)
			st = isd_quarter_rms(&car, 25, 5e-7, ISD_WEIGHT_NONE, &r, &dg);
		isd_net_unref(net);
		if (st != ISD_OK) {
			fprintf(stderr, "bench_map_lib: %s\n", dg.msg);
			return 1;
		}
		*sum += r.J[ISD_RMS_J1];
	}
	*secs = now() - t0;
	return 0;
}

int main(int argc, char **argv)
{
	int runs = argc > 1 ? atoi(argv[1]) : 5;
	if (runs < 1)
		runs = 5;
	double best = 0, sum = 0;
	for (int k = 0; k < runs; ++k) {
		double t;
		if (pass(&t, &sum))
			return 1;
		if (k == 0 || t < best)
			best = t;
	}
	printf("library, J1 of 10000 b  %.4f s   (%.0f evaluations/s, mean J1 %.6g m/s^2)\n", best,
	       POINTS / best, sum / POINTS);
	return 0;
}
