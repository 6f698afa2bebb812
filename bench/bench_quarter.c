/* Benchmark: quarter-car RMS evaluations and frequency-response points per
 * second through the library, the way the language calls it (the strut
 * network is rebuilt for every evaluation).  Prints results; not a test.
 *     bench_quarter [seconds per measurement, default 1]
 * Targets: >= 200000 rms evaluations/s and >= 5 million response points/s
 * on one core.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "isd/quarter.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* parallel(spring(k), damper(c), series(spring(k1), inerter(b), damper(c1))) */
static enum isd_status build(double b, struct isd_net **out, struct isd_diag *dg)
{
	struct isd_net *e[6] = {NULL}, *ser = NULL;
	enum isd_status st;
	*out = NULL;
	if ((st = isd_net_spring(40e3, &e[0], dg)) || (st = isd_net_damper(1500, &e[1], dg)) ||
	    (st = isd_net_spring(12e3, &e[2], dg)) || (st = isd_net_inerter(b, &e[3], dg)) ||
	    (st = isd_net_damper(800, &e[4], dg)) || (st = isd_net_series(e + 2, 3, &ser, dg)))
		goto out;
	e[5] = ser;
	struct isd_net *top[3] = {e[0], e[1], ser};
	st = isd_net_parallel(top, 3, out, dg);
out:
	for (int i = 0; i < 6; ++i)
		isd_net_unref(e[i]);
	return st;
}

int main(int argc, char **argv)
{
	double secs = argc > 1 ? atof(argv[1]) : 1.0;
	if (!(secs > 0))
		secs = 1.0;
	struct isd_diag dg;
	isd_diag_clear(&dg);

	/* RMS: J1, J3, J5 (isd_quarter_rms computes all three) with b swept. */
	long n = 0;
	double sum = 0, t0 = now(), t = t0;
	while (t - t0 < secs) {
		for (int i = 0; i < 1000; ++i, ++n) {
			struct isd_net *net;
			struct isd_rms r;
			double b = 5.0 + (double)(n % 1000) * 0.1;
			if (build(b, &net, &dg)) {
				fprintf(stderr, "bench_quarter: %s\n", dg.msg);
				return 1;
			}
			struct isd_quarter car = {250, 35, 150e3, 0, net};
			if (isd_quarter_rms(&car, 25, 5e-7, ISD_WEIGHT_NONE, &r, &dg)) {
				fprintf(stderr, "bench_quarter: %s\n", dg.msg);
				return 1;
			}
			sum += r.J[ISD_RMS_J1];
			isd_net_unref(net);
		}
		t = now();
	}
	printf("rms (J1, J3, J5; net rebuilt each time): %.0f evaluations/s (target 200000), "
	       "mean J1 %.6g m/s^2\n",
	       (double)n / (t - t0), sum / (double)n);

	/* Frequency response: raw magnitudes and unwrapped phases of all five
	 * outputs, then the full table (15 columns). */
	struct isd_net *net;
	if (build(50, &net, &dg))
		return 1;
	struct isd_quarter car = {250, 35, 150e3, 200, net};
	struct isd_quarter_tf tf;
	enum { NP = 100000 };
	double *w = malloc(NP * sizeof *w), *buf = malloc(2 * ISD_QOUT_N * NP * sizeof *buf);
	if (!w || !buf || isd_quarter_tf(&car, &tf, &dg) ||
	    isd_freq_logspace(0.1, 1000, NP, w, &dg))
		return 1;
	double *mag[ISD_QOUT_N], *ph[ISD_QOUT_N];
	for (int o = 0; o < ISD_QOUT_N; ++o) {
		mag[o] = buf + (size_t)o * NP;
		ph[o] = buf + (size_t)(ISD_QOUT_N + o) * NP;
	}
	long pts = 0;
	t0 = now();
	t = t0;
	while (t - t0 < secs) {
		if (isd_quarter_freq(&tf, w, NP, mag, ph, &dg))
			return 1;
		pts += NP;
		t = now();
	}
	printf("response, 5 outputs, magnitude + phase: %.3g points/s (target 5e6)\n",
	       (double)pts / (t - t0));
	pts = 0;
	t0 = now();
	t = t0;
	while (t - t0 < secs) {
		struct isd_table *tab;
		if (isd_quarter_response(&car, w, NP, &tab, &dg)) {
			fprintf(stderr, "bench_quarter: %s\n", dg.msg);
			return 1;
		}
		isd_table_free(tab);
		pts += NP;
		t = now();
	}
	double all_rate = (double)pts / (t - t0);
	printf("response table (15 columns, allocated per call): %.3g points/s\n", all_rate);
	/* outputs = "zs": the same table with one output, measured in this run */
	const bool want[ISD_QOUT_N] = {[ISD_QOUT_ZS] = true};
	pts = 0;
	t0 = now();
	t = t0;
	while (t - t0 < secs) {
		struct isd_table *tab;
		if (isd_quarter_response_of(&car, w, NP, want, &tab, &dg)) {
			fprintf(stderr, "bench_quarter: %s\n", dg.msg);
			return 1;
		}
		isd_table_free(tab);
		pts += NP;
		t = now();
	}
	printf("response table of zs alone (4 columns): %.3g points/s, %.2f times the 15 columns\n",
	       (double)pts / (t - t0), (double)pts / (t - t0) / all_rate);
	free(w);
	free(buf);
	isd_net_unref(net);
	return 0;
}
