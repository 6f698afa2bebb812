/* Unit tests: explore's memo of evaluated points (src/lang/explore_memo.c).
 *
 * The memo may only save time: every layout's search must end exactly
 * where it ends when every point is analysed afresh (the same optimum, the
 * same measures, the same evaluation count, bit for bit), while a good
 * share of the evaluations is answered from memory.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "explore.h"
#include "explore_memo.h"
#include "isd/network.h"
#include "tap.h"

static void table(void)
{
	struct explore_memo m;
	isd_explore_memo_init(&m, 2, 10);
	ok(m.slot != NULL && m.cap >= 20, "room for the points asked for (%zu slots)", m.cap);
	double x[2] = {0.1 + 0.2, 7.0}, J[ISD_RMS_N] = {1, 2, 3, NAN}, got[ISD_RMS_N] = {0};
	ok(!isd_explore_memo_find(&m, x, got), "an empty memo knows nothing");
	isd_explore_memo_put(&m, x, J);
	ok(isd_explore_memo_find(&m, x, got) && got[0] == 1 && got[2] == 3,
	   "a point put is found with its measures");
	double y[2] = {0.3, 7.0};
	ok(!isd_explore_memo_find(&m, y, got), "0.3 is not 0.1 + 0.2: points match bit for bit");
	is_int(m.hits, 1, "one answer given from memory");
	/* fill it: past half full it stops taking points and still answers */
	for (int i = 0; i < 1000; ++i) {
		double z[2] = {i, -i};
		isd_explore_memo_put(&m, z, J);
	}
	ok(2 * m.used <= m.cap, "never more than half full (%zu of %zu)", m.used, m.cap);
	ok(isd_explore_memo_find(&m, x, got), "the first point is still there");
	size_t probes_ok = 1;
	for (int i = 990; i < 1000; ++i) {
		double z[2] = {i, -i};
		probes_ok &= !isd_explore_memo_find(&m, z, got);
	}
	ok(probes_ok, "points refused when full are not found");
	isd_explore_memo_fini(&m);
	ok(m.slot == NULL && !isd_explore_memo_find(&m, x, got), "a released memo knows nothing");
}

static bool same_candidate(const struct candidate *a, const struct candidate *b, size_t np)
{
	return memcmp(a->x, b->x, np * sizeof *a->x) == 0 && memcmp(a->J, b->J, sizeof a->J) == 0 &&
	       memcmp(&a->f, &b->f, sizeof a->f) == 0 && a->feasible == b->feasible &&
	       a->evals == b->evals && a->lower == b->lower && a->upper == b->upper &&
	       a->capped == b->capped && a->uncertain == b->uncertain && a->done == b->done;
}

/* Whether a layout's result is what its two searches' ends say: its
 * evaluations are theirs, and when both ended feasible its objective is
 * the lower end and it is uncertain exactly when the ends are more than
 * EXPLORE_CONFIRM_REL apart.  *both: both ended feasible. */
static bool ends_consistent(const struct candidate *cd, bool *both)
{
	*both = cd->search_feasible[0] && cd->search_feasible[1];
	if (cd->evals != cd->search_evals[0] + cd->search_evals[1])
		return false;
	if (!*both)
		return true;
	double f0 = cd->search_f[0], f1 = cd->search_f[1];
	bool apart = fabs(f0 - f1) > EXPLORE_CONFIRM_REL * fmax(fabs(f0), fabs(f1));
	return cd->f == fmin(f0, f1) && cd->uncertain == apart;
}

/* Every third layout of the (2,1,1) budget of examples/explore.isd, with
 * its limits (J3, J5 of the optimal conventional strut), searched with the
 * memo and without. */
static void searches(void)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_layout *v = NULL;
	size_t n = 0;
	if (!ok(isd_layouts_enumerate(2, 1, 1, &v, &n, &dg) == ISD_OK && n == 39,
	        "the 39 layouts of the (2,1,1) budget"))
		return;
	struct isd_net *strut = NULL;
	if (!ok(isd_net_spring(60e3, &strut, &dg) == ISD_OK, "a static spring"))
		return;
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = strut};
	struct explore e = {.car = &car, .V = 25, .kappa = 5e-7, .ks = 60e3, .maxeval = 600,
	                    .method = "global", .objective = ISD_RMS_J1,
	                    .limit_of = {ISD_RMS_J3, ISD_RMS_J5}, .limit = {508.066, 5.18535e-3},
	                    .nlimits = 2};
	pthread_mutex_init(&e.lock, NULL);
	size_t nsame = 0, ntried = 0, nconsistent = 0, nboth = 0;
	long evals = 0, reused = 0;
	for (size_t i = 0; i < n; i += 3) {
		struct candidate with = {.layout = &v[i]}, without = {.layout = &v[i]};
		e.no_memo = false;
		isd_explore_solve(&e, &with);
		e.no_memo = true;
		isd_explore_solve(&e, &without);
		++ntried;
		bool same = same_candidate(&with, &without, isd_layout_nparams(&v[i]));
		nsame += same;
		if (!same)
			printf("# %s: J1 %.17g with the memo, %.17g without\n", v[i].str, with.J[0],
			     without.J[0]);
		bool both = false;
		nconsistent += ends_consistent(&with, &both);
		nboth += both;
		evals += with.evals;
		reused += with.reused;
		if (without.reused != 0)
			printf("# %s: %ld reused without a memo\n", v[i].str, without.reused);
	}
	ok(e.err == ISD_OK, "no search failed");
	is_int((long)nsame, (long)ntried, "every layout ends bit for bit where it ends without the memo");
	is_int((long)nconsistent, (long)ntried,
	       "each result is the lower of its two searches' ends, uncertain when they differ");
	ok(nboth >= ntried / 2, "most layouts' two searches both end feasible (%zu of %zu)", nboth,
	   ntried);
	ok(reused > evals / 10 && reused < evals,
	   "a good share of the evaluations is answered from memory (%ld of %ld)", reused, evals);
	pthread_mutex_destroy(&e.lock);
	isd_net_unref(strut);
	isd_layouts_free(v);
}

int main(void)
{
	table();
	searches();
	return done_testing();
}
