/* Unit tests: families of layouts (src/lang/explore_family.c).
 *
 * families() joins a layout to a family by comparing it with the family's
 * first member only.  Here every ordered pair of members of every family
 * of the 551 layouts of at most five elements is checked afresh: each
 * member realises the two random draws of each other member (exactly, or
 * by a fit verified on synthesize's dense grid), which the grouping itself
 * never tested for the pairs of later members.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>

#include "explore_family.h"
#include "tap.h"

int main(void)
{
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
	size_t pairs = 0, failed = 0;
	for (size_t i = 0; st == ISD_OK && i < n; ++i)
		for (size_t j = 0; j < n; ++j) {
			if (i == j || fam[i] != fam[j])
				continue;
			for (unsigned d = 0; d < 2; ++d) {
				bool yes = false;
				if (isd_layout_realises_draw(l[i], l[j], d, &yes, &dg) != ISD_OK || !yes) {
					if (failed++ < 5)
						printf("# %s does not realise draw %u of %s\n", l[i]->str, d, l[j]->str);
					isd_diag_clear(&dg);
				}
				++pairs;
			}
		}
	ok(pairs > 500, "%zu realisations checked within families", pairs);
	is_int((long long)failed, 0, "every member realises every other member's draws");
	free(l);
	free(fam);
	free(deg);
	free(settled);
	isd_layouts_free(list);
	return done_testing();
}
