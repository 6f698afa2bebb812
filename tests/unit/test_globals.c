/* SPDX-License-Identifier: GPL-3.0-or-later
 * The global table's removal (clear()): an open-addressing table without
 * tombstones, so removing a name must keep every other name reachable,
 * whichever names shared its probe run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "env.h"
#include "tap.h"

enum { N = 300 };

static void name_of(int i, char *buf, size_t n) { snprintf(buf, n, "v%d", i); }

/* Every name bound holds its own number; every other is absent. */
static int consistent(const struct isd_globals *g, const bool *bound)
{
	char name[16];
	size_t count = 0;
	for (int i = 0; i < N; ++i) {
		name_of(i, name, sizeof name);
		struct isd_value *v = isd_globals_get(g, name);
		if (bound[i] != (v != NULL))
			return 0;
		if (v && (v->kind != ISD_V_NUM || v->u.q.x != i))
			return 0;
		count += bound[i];
	}
	return count == g->n;
}

int main(void)
{
	struct isd_globals g;
	bool bound[N] = {0};
	char name[16];
	isd_globals_init(&g);
	ok(!isd_globals_remove(&g, "x"), "removing from an empty table finds nothing");
	for (int i = 0; i < N; ++i) {
		name_of(i, name, sizeof name);
		bound[i] = isd_globals_set(&g, name, isd_val_num(i, ISD_DIM_NONE));
	}
	ok(consistent(&g, bound), "%d names bound", N);
	/* remove in a scattered order, checking all after each removal: with
	 * 300 names in 1024 slots many runs are longer than one */
	int bad = 0;
	for (int k = 0; k < N; k += 2) {
		int i = (k * 7) % N;
		name_of(i, name, sizeof name);
		if (isd_globals_remove(&g, name) != bound[i])
			++bad;
		bound[i] = false;
		if (!consistent(&g, bound))
			++bad;
	}
	ok(bad == 0, "after each removal every other name is found with its value (%d bad)", bad);
	ok(!isd_globals_remove(&g, "v0"), "a name removed twice is found once");
	name_of(14, name, sizeof name);
	ok(isd_globals_set(&g, name, isd_val_num(14, ISD_DIM_NONE)), "a removed name can be bound again");
	bound[14] = true;
	ok(consistent(&g, bound), "and is found");
	isd_globals_fini(&g);
	return done_testing();
}
