/* Unit tests: families of layouts (src/lang/explore_family.c).
 *
 * families() joins a layout to a family by comparing it with the family's
 * first member only.  Here every ordered pair of members of every family
 * of the 551 layouts of at most five elements is checked afresh: each
 * member realises the two random draws of each other member (exactly, or
 * by a fit verified on synthesize's dense grid), which the grouping itself
 * never tested for the pairs of later members.  And the groups of one
 * shape, run in any order (as threads finish them), give the one result.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>

#include "explore_family.h"
#include "isd/synthesis.h"
#include "tap.h"

/* The groups of the 119 layouts of at most four elements run last to
 * first and in a stride order: the families, degrees and settled flags
 * of isd_layout_families, entry for entry. */
static void test_group_order(void)
{
	struct isd_diag dg = {0};
	struct isd_layout *list = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate_max(4, 4, 4, 4, &list, &n, &dg) != ISD_OK) {
		ok(0, "layouts: %s", dg.msg);
		return;
	}
	const struct isd_layout **l = malloc(n * sizeof *l);
	size_t *fam[2] = {malloc(n * sizeof(size_t)), malloc(n * sizeof(size_t))};
	int *deg[2] = {malloc(n * sizeof(int)), malloc(n * sizeof(int))};
	bool *set[2] = {malloc(n), malloc(n)};
	for (size_t i = 0; l && i < n; ++i)
		l[i] = &list[i];
	bool okr = l && fam[0] && fam[1] && deg[0] && deg[1] && set[0] && set[1] &&
	           isd_layout_families(l, n, fam[0], deg[0], set[0], &dg) == ISD_OK;
	for (int order = 0; okr && order < 2; ++order) {
		struct isd_family_work *w = NULL;
		okr = isd_family_work_new(l, n, &w, &dg) == ISD_OK;
		size_t ng = okr ? isd_family_work_groups(w) : 0, levels = okr ? isd_family_work_levels(w) : 0;
		for (size_t level = 1; okr && level <= levels; ++level) {
			isd_family_work_level(w, level);
			for (size_t k = 0; okr && k < ng; ++k) {
				size_t g = order == 0 ? ng - 1 - k : (k * 7) % ng; /* 7 and ng coprime below */
				okr = isd_family_work_group(w, g, &dg) == ISD_OK;
			}
		}
		if (okr)
			isd_family_work_result(w, fam[1], deg[1], set[1]);
		isd_family_work_free(w);
		size_t differ = 0, nfam = 0;
		for (size_t i = 0; okr && i < n; ++i) {
			differ += fam[0][i] != fam[1][i] || deg[0][i] != deg[1][i] || set[0][i] != set[1][i];
			nfam = fam[1][i] + 1 > nfam ? fam[1][i] + 1 : nfam;
		}
		ok(okr && ng > 7 && ng % 7 != 0 && differ == 0,
		   "%s: %zu groups, %zu families, %zu of %zu entries differ from isd_layout_families",
		   order == 0 ? "groups last to first" : "groups in steps of 7", ng, nfam, differ, n);
	}
	if (!okr)
		ok(0, "families: %s", dg.msg);
	free(l);
	for (int k = 0; k < 2; ++k) {
		free(fam[k]);
		free(deg[k]);
		free(set[k]);
	}
	isd_layouts_free(list);
}

int main(void)
{
	test_group_order();
	struct isd_diag dg = {0};
	struct isd_layout *list = NULL;
	size_t n = 0;
	if (isd_layouts_enumerate_max(5, 5, 5, 5, &list, &n, &dg) != ISD_OK) {
		ok(0, "layouts: %s", dg.msg);
		return done_testing();
	}
	is_int((long long)n, 551, "551 layouts of at most five elements");
	const struct isd_layout **l = malloc(n * sizeof *l);
	size_t *fam = malloc(n * sizeof *fam);
	int *deg = malloc(n * sizeof *deg);
	bool *settled = malloc(n * sizeof *settled);
	if (!l || !fam || !deg || !settled) {
		ok(0, "out of memory");
		return done_testing();
	}
	for (size_t i = 0; i < n; ++i)
		l[i] = &list[i];
	enum isd_status st = isd_layout_families(l, n, fam, deg, settled, &dg);
	is_int(st, ISD_OK, "families of the 551: %s", dg.msg);
	/* A draw a fit does not realise is left to the rewrites that joined
	 * the pair (exact, family_rewrite.h): then it must at least not be
	 * excluded by the exact decision with the second decision's boxes. */
	size_t pairs = 0, unrealised = 0, excluded = 0;
	for (size_t i = 0; st == ISD_OK && i < n; ++i)
		for (size_t j = 0; j < n; ++j) {
			if (i == j || fam[i] != fam[j])
				continue;
			for (unsigned d = 0; d < 2; ++d) {
				bool yes = false;
				if (isd_layout_realises_draw(l[i], l[j], d, &yes, &dg) != ISD_OK || !yes) {
					++unrealised;
					printf("# %s: draw %u of %s not realised by a fit\n", l[i]->str, d,
					       l[j]->str);
					isd_diag_clear(&dg);
					if (isd_layout_excluded_from_draw(l[i], l[j], d, ISD_SYNTH_RETRY_BOXES,
					                                  &yes, &dg) != ISD_OK || yes)
						++excluded;
				}
				++pairs;
			}
		}
	ok(pairs > 500 && unrealised < pairs / 100,
	   "%zu realisations checked within families, %zu realised (the rest by rewrites)", pairs,
	   pairs - unrealised);
	is_int((long long)excluded, 0, "no member excluded from another member's draws");
	free(l);
	free(fam);
	free(deg);
	free(settled);
	isd_layouts_free(list);
	return done_testing();
}
