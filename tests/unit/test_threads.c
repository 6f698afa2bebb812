/* Unit tests of what threads share: roads and networks built once and then
 * referenced, combined and dropped by many threads at once (as sweep()
 * workers do), and the Ctrl-C flag raised on one thread and read on the
 * others.  The counts must stay exact: a lost update frees a value still in
 * use (AddressSanitizer) or leaks it, and the ThreadSanitizer build reports
 * any unsynchronised access.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <pthread.h>

#include "isd/interrupt.h"
#include "isd/network.h"
#include "isd/road.h"
#include "tap.h"

enum { THREADS = 8, ROUNDS = 2000 };

static const double bump_h = 0.05, bump_len = 1.0, bump_at = 1.0, spring_k = 30e3;

struct shared {
	struct isd_road *road;
	struct isd_net *spring;
};

struct result {
	struct shared *sh;
	long wrong; /* rounds whose numbers were wrong or that failed */
};

/* One round: (road + road) * k, whose height at the bump's middle is 2 k h,
 * and series(spring, spring), whose static stiffness is k / 2. */
static bool round_ok(struct shared *sh, double k)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_road *held = isd_road_ref(sh->road), *sum = NULL, *scaled = NULL;
	bool good = isd_road_add(held, sh->road, &sum, &dg) == ISD_OK &&
	            isd_road_scale(sum, k, &scaled, &dg) == ISD_OK;
	/* at 1 m/s the middle of the bump is under the wheel at t = at + len/2 */
	good = good && fabs(isd_road_height(scaled, 1.0, bump_at + bump_len / 2) - 2 * k * bump_h) < 1e-12;
	isd_road_unref(scaled);
	isd_road_unref(sum);
	isd_road_unref(held);

	struct isd_net *kids[2] = {isd_net_ref(sh->spring), sh->spring}, *ser = NULL;
	good = good && isd_net_series(kids, 2, &ser, &dg) == ISD_OK &&
	       fabs(isd_net_static_stiffness(ser) - spring_k / 2) < 1e-9 * spring_k;
	isd_net_unref(ser);
	isd_net_unref(kids[0]);
	return good;
}

static void *worker(void *p)
{
	struct result *res = p;
	for (int i = 0; i < ROUNDS; ++i) {
		if (!round_ok(res->sh, 1.0 + i % 7))
			++res->wrong;
		/* the SIGINT flag is read by every worker while another raises it */
		(void)isd_interrupt_pending();
	}
	isd_interrupt_raise();
	return NULL;
}

static void test_shared_values(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct shared sh = {0};
	is_int(isd_road_bump(bump_h, bump_len, bump_at, ISD_ROAD_SPACE, &sh.road, &dg), ISD_OK, "bump");
	is_int(isd_net_spring(spring_k, &sh.spring, &dg), ISD_OK, "spring");
	if (!sh.road || !sh.spring)
		return;
	pthread_t tids[THREADS];
	struct result res[THREADS];
	int started = 0;
	for (int i = 0; i < THREADS; ++i) {
		res[i] = (struct result){&sh, 0};
		if (pthread_create(&tids[i], NULL, worker, &res[i]) == 0)
			++started;
	}
	is_int(started, THREADS, "%d threads started", THREADS);
	long wrong = 0;
	for (int i = 0; i < started; ++i) {
		pthread_join(tids[i], NULL);
		wrong += res[i].wrong;
	}
	is_int(wrong, 0, "%d threads x %d rounds of sums, scales and series: every one right", THREADS,
	       ROUNDS);
	/* the creator's references survived every thread's drops */
	is_rel(isd_road_height(sh.road, 1.0, bump_at + bump_len / 2), bump_h, 1e-15, "the road is intact");
	is_rel(isd_net_static_stiffness(sh.spring), spring_k, 1e-15, "the spring is intact");
	ok(isd_interrupt_pending(), "a flag raised on a worker is seen by the main thread");
	isd_interrupt_clear();
	ok(!isd_interrupt_pending(), "and cleared");
	isd_road_unref(sh.road);
	isd_net_unref(sh.spring);
}

int main(void)
{
	test_shared_values();
	return done_testing();
}
