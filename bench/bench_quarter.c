/* Benchmark: quarter-car J evaluations and frequency responses through the
 * library, the way the language calls them (the strut network is rebuilt
 * for every J), each against a baseline measured in the same run: the
 * plain-C Åström floor (floor_astrom.c) for J; for the response one output
 * against five, and the quarter car's rational route against the general
 * state-space one.  Each figure is the best per-call CPU time of this
 * thread over repeated batches, which a busy machine disturbs least.  Prints; not a test.
 *     bench_quarter [seconds per measurement, default 1]
 * Targets (issue 14): J <= 0.8 us; response of one output over 2,000 points
 * <= 0.05 ms, of all five with phases <= 0.2 ms.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "floor_astrom.h"
#include "strut5.h"
#include "isd/quarter.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One measured call: returns 0, or -1 on failure (message on stderr). */
typedef int (*call_fn)(void *ctx, long i);

/* The best CPU time per call [s] over batches of at least 5 ms (the clock
 * read once a batch: reading this thread's CPU clock costs a system call),
 * for secs in all; call i gets its index (to vary its argument).  -1 on
 * failure. */
static double best_per_call(call_fn fn, void *ctx, double secs)
{
	double best = INFINITY, t0 = now(), t = t0;
	long i = 0, reps = 1;
	while (t - t0 < secs || !isfinite(best)) {
		double b0 = t;
		for (long r = 0; r < reps; ++r)
			if (fn(ctx, i++))
				return -1;
		t = now();
		if (t - b0 < 5e-3)
			reps *= 2;
		else
			best = fmin(best, (t - b0) / (double)reps);
	}
	return best;
}

/* parallel(spring(k), damper(c), series(spring(k1), inerter(b), damper(c1))) (bench/strut5.h) */
static enum isd_status build(double b, struct isd_net **out, struct isd_diag *dg)
{
	static const struct strut5 v = {40e3, 1500, 12e3, 800};
	return strut5_build(&v, b, out, dg);
}

static double inerter_of(long i)
{
	return 5.0 + (double)(i % 1000) * 0.1;
}

struct rms_ctx {
	struct isd_diag dg;
	double sum[3]; /* J1, J3, J5 summed, to keep the calls alive */
};

static int call_library_j(void *ctx, long i)
{
	struct rms_ctx *c = ctx;
	struct isd_net *net;
	struct isd_rms r;
	if (build(inerter_of(i), &net, &c->dg)) {
		fprintf(stderr, "bench_quarter: %s\n", c->dg.msg);
		return -1;
	}
	struct isd_quarter car = {250, 35, 150e3, 0, net};
	enum isd_status st = isd_quarter_rms(&car, 25, 5e-7, ISD_WEIGHT_NONE, &r, &c->dg);
	isd_net_unref(net);
	if (st) {
		fprintf(stderr, "bench_quarter: %s\n", c->dg.msg);
		return -1;
	}
	for (int m = 0; m < 3; ++m)
		c->sum[m] += r.J[m];
	return 0;
}

static int call_floor_j(void *ctx, long i)
{
	struct rms_ctx *c = ctx;
	double J[3];
	if (floor_astrom_j(inerter_of(i), 25, 5e-7, J)) {
		fprintf(stderr, "bench_quarter: the floor's recursion failed\n");
		return -1;
	}
	for (int m = 0; m < 3; ++m)
		c->sum[m] += J[m];
	return 0;
}

/* The largest relative difference of the library's J1, J3, J5 from the
 * floor's over the inerters the loop sweeps (each a check of the other). */
static double j_agreement(struct isd_diag *dg)
{
	double worst = 0;
	for (long i = 0; i < 1000; i += 37) {
		struct isd_net *net;
		struct isd_rms r;
		double J[3];
		if (build(inerter_of(i), &net, dg))
			return INFINITY;
		struct isd_quarter car = {250, 35, 150e3, 0, net};
		enum isd_status st = isd_quarter_rms(&car, 25, 5e-7, ISD_WEIGHT_NONE, &r, dg);
		isd_net_unref(net);
		if (st || floor_astrom_j(inerter_of(i), 25, 5e-7, J))
			return INFINITY;
		for (int m = 0; m < 3; ++m)
			worst = fmax(worst, fabs(r.J[m] - J[m]) / J[m]);
	}
	return worst;
}

enum { NP = 2000 };

struct resp_ctx {
	struct isd_diag dg;
	struct isd_quarter car;
	struct isd_quarter_tf tf;
	struct isd_sim_model md;
	double w[NP];
	double *mag[ISD_QOUT_N], *ph[ISD_QOUT_N];   /* rows for the raw route */
	double *mag1[ISD_QOUT_N], *ph1[ISD_QOUT_N]; /* zs only */
	bool want_zs[ISD_QOUT_N];
};

static int fail(struct resp_ctx *c)
{
	fprintf(stderr, "bench_quarter: %s\n", c->dg.msg);
	return -1;
}

static int call_raw_zs(void *ctx, long i)
{
	(void)i;
	struct resp_ctx *c = ctx;
	return isd_quarter_freq(&c->tf, c->w, NP, c->mag1, c->ph1, &c->dg) ? fail(c) : 0;
}

static int call_raw_all(void *ctx, long i)
{
	(void)i;
	struct resp_ctx *c = ctx;
	return isd_quarter_freq(&c->tf, c->w, NP, c->mag, c->ph, &c->dg) ? fail(c) : 0;
}

static int call_table_zs(void *ctx, long i)
{
	(void)i;
	struct resp_ctx *c = ctx;
	struct isd_table *t;
	if (isd_quarter_response_of(&c->car, c->w, NP, c->want_zs, &t, &c->dg))
		return fail(c);
	isd_table_free(t);
	return 0;
}

static int call_table_all(void *ctx, long i)
{
	(void)i;
	struct resp_ctx *c = ctx;
	struct isd_table *t;
	if (isd_quarter_response(&c->car, c->w, NP, &t, &c->dg))
		return fail(c);
	isd_table_free(t);
	return 0;
}

static int call_general_zs(void *ctx, long i)
{
	(void)i;
	struct resp_ctx *c = ctx;
	struct isd_table *t;
	if (isd_lti_response(&c->md, 25, NULL, c->w, NP, c->want_zs, &t, &c->dg))
		return fail(c);
	isd_table_free(t);
	return 0;
}

static int bench_rms(double secs)
{
	struct rms_ctx lib = {0}, flo = {0};
	isd_diag_clear(&lib.dg);
	double tl = best_per_call(call_library_j, &lib, secs);
	double tf = best_per_call(call_floor_j, &flo, secs);
	if (tl < 0 || tf < 0)
		return 1;
	double agree = j_agreement(&lib.dg);
	printf("J1/J3/J5 (net rebuilt each time): library J: %.3g us, floor %.3g us, ratio %.3g "
	       "(target 0.8 us; J agree with the floor to %.1e)\n",
	       tl * 1e6, tf * 1e6, tl / tf, agree);
	return agree < 1e-9 ? 0 : 1;
}

static int bench_response(double secs)
{
	static struct resp_ctx c; /* large: not on the stack */
	isd_diag_clear(&c.dg);
	struct isd_net *net;
	double *buf = malloc(2 * ISD_QOUT_N * NP * sizeof *buf);
	if (!buf || build(50, &net, &c.dg))
		return 1;
	c.car = (struct isd_quarter){250, 35, 150e3, 200, net};
	int status = 1;
	if (isd_quarter_tf(&c.car, &c.tf, &c.dg) || isd_freq_logspace(0.1, 1000, NP, c.w, &c.dg) ||
	    isd_quarter_sim_model(&c.car, &c.md, &c.dg))
		goto out;
	for (int o = 0; o < ISD_QOUT_N; ++o) {
		c.mag[o] = buf + (size_t)o * NP;
		c.ph[o] = buf + (size_t)(ISD_QOUT_N + o) * NP;
	}
	c.mag1[ISD_QOUT_ZS] = c.mag[ISD_QOUT_ZS];
	c.ph1[ISD_QOUT_ZS] = c.ph[ISD_QOUT_ZS];
	c.want_zs[ISD_QOUT_ZS] = true;
	double one = best_per_call(call_raw_zs, &c, secs);
	double five = best_per_call(call_raw_all, &c, secs);
	double tab1 = best_per_call(call_table_zs, &c, secs);
	double tab5 = best_per_call(call_table_all, &c, secs);
	double gen1 = best_per_call(call_general_zs, &c, secs);
	if (one < 0 || five < 0 || tab1 < 0 || tab5 < 0 || gen1 < 0)
		goto out;
	printf("response of zs, %d points, magnitude + phase: %.3g ms (target 0.05 ms)\n", NP,
	       one * 1e3);
	printf("response of all 5 outputs with phases: %.3g ms (target 0.2 ms); "
	       "one output / five: ratio %.3g\n",
	       five * 1e3, one / five);
	printf("response table of zs (allocated per call): %.3g ms; general route "
	       "(isd_lti_response, state space): %.3g ms; fast / general: ratio %.3g\n",
	       tab1 * 1e3, gen1 * 1e3, tab1 / gen1);
	printf("response table of all 5 (15 columns): %.3g ms; zs alone / all 5: ratio %.3g\n",
	       tab5 * 1e3, tab1 / tab5);
	status = 0;
out:
	if (status && c.dg.msg[0])
		fprintf(stderr, "bench_quarter: %s\n", c.dg.msg);
	isd_sim_model_fini(&c.md);
	isd_net_unref(net);
	free(buf);
	return status;
}

int main(int argc, char **argv)
{
	double secs = argc > 1 ? atof(argv[1]) : 1.0;
	if (!(secs > 0))
		secs = 1.0;
	int status = bench_rms(secs);
	return bench_response(secs) || status;
}
