/* isd — explore(): a layout's sub-layouts, the seeds of its search.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_EXPLORE_SEEDS_H
#define ISD_LANG_EXPLORE_SEEDS_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/layouts.h"

struct candidate;

/* Layout l without its element `removed` (a parameter index), reduced to
 * the canonical form of isd/layouts.h: *str gets its canonical string,
 * *nsub its parameters, and for each, mask[j] the parameters of l it
 * stands for (more than one when same-kind elements merged) and
 * series[j] whether they merged in series.  The removed element goes to
 * *bound: +1 when it sat in a series group (removed by making it rigid:
 * its upper bound), -1 in a parallel one (open: its lower bound).  False
 * when l is a lone element or elements merged twice over (no seed). */
bool isd_explore_sub_layout(const struct isd_layout *l, size_t removed, char *str, size_t nstr,
                            unsigned *mask, bool *series, size_t *nsub, int *bound);

/* The finished candidate of the layout whose canonical string is str,
 * NULL when there is none (not in the list, or not finished yet). */
typedef const struct candidate *isd_explore_find_fn(const char *str, void *ud);

/* The seeds of layout l: for each element whose removal leaves a layout
 * (isd_explore_sub_layout) that find() answers with a finite optimum,
 * that optimum mapped onto l's parameters (a merged value shared out:
 * c times it in series, a c-th in parallel, c the number merged) with the
 * removed element on the bound that removes it, clamped to the ranges.
 * seeds gets nparams values a seed (room for ISD_LAYOUT_MAXELEM seeds);
 * returns their number. */
size_t isd_explore_seeds(const struct isd_layout *l, isd_explore_find_fn *find, void *ud,
                         double *seeds);

#endif
