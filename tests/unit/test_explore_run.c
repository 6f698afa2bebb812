/* Unit tests: explore's default seeded search through isd_explore_run
 * (rounds of increasing size on this process's threads) over the (2,1,1)
 * budget with the limits of examples/explore.isd.  Independent checks:
 * each layout's measures, recomputed at its reported values through the
 * Lyapunov equations of the physical model (not Astrom's recursion the
 * search used), equal the reported ones to 1e-9 and meet the limits when
 * the layout is feasible; and a layout contains its sub-layouts (an element
 * open on its lower bound), so no layout may end above the optimum of a
 * sub-layout without one of its parallel elements by more than that
 * bound's own effect, unless the sub-layout's optimum is out of the
 * layout's reach (a merged value whose shares leave their ranges).  Then the same over the budget of two springs, two
 * dampers and an inerter with its nine bridge layouts (an opened branch
 * of a bridge is an element on its lower bound too).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explore.h"
#include "explore_seeds.h"
#include "isd/network.h"
#include "tap.h"

/* The limits of examples/explore.isd: J3 and J5 of the optimal
 * conventional strut. */
static const double J3_LIMIT = 508.066, J5_LIMIT = 5.18535e-3, KS = 60e3;

static const struct candidate *find(const struct explore *e, const char *str)
{
	for (size_t i = 0; i < e->n; ++i)
		if (strcmp(e->cand[i].layout->str, str) == 0)
			return &e->cand[i];
	return NULL;
}

/* The measures of cd's layout at its reported values, through Lyapunov. */
static bool recompute(const struct explore *e, const struct candidate *cd, struct isd_rms *r)
{
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_net *net = NULL, *ks = NULL, *strut = NULL;
	bool good = isd_layout_build(cd->layout, cd->x, &net, &dg) == ISD_OK &&
	            isd_net_spring(KS, &ks, &dg) == ISD_OK;
	struct isd_net *kids[2] = {ks, net};
	good = good && isd_net_parallel(kids, 2, &strut, &dg) == ISD_OK;
	if (good) {
		struct isd_quarter car = *e->car;
		car.strut = strut;
		good = isd_quarter_rms_lyapunov(&car, e->V, e->kappa, ISD_WEIGHT_NONE, r, &dg) ==
		       ISD_OK;
	}
	isd_net_unref(net);
	isd_net_unref(ks);
	isd_net_unref(strut);
	return good;
}

static void measures_recomputed(const struct explore *e)
{
	size_t checked = 0, bad = 0, infeasible_claim = 0;
	for (size_t i = 0; i < e->n; ++i) {
		const struct candidate *cd = &e->cand[i];
		struct isd_rms r;
		if (!cd->feasible || !recompute(e, cd, &r))
			continue;
		++checked;
		for (int k = 0; k < 3; ++k)
			if (!(fabs(r.J[k] - cd->J[k]) <= 1e-9 * fabs(cd->J[k])))
				++bad;
		if (fabs(cd->f - cd->J[ISD_RMS_J1]) > 1e-12 * cd->f)
			++bad;
		if (r.J[ISD_RMS_J3] > J3_LIMIT * (1 + 1e-6) || r.J[ISD_RMS_J5] > J5_LIMIT * (1 + 1e-6))
			++infeasible_claim;
	}
	ok(checked > 30, "%zu feasible layouts recomputed", checked);
	is_int((long)bad, 0, "J1, J3, J5 recomputed by Lyapunov equal the reported ones to 1e-9");
	is_int((long)infeasible_claim, 0, "every feasible layout meets J3 and J5 within 1e-6");
}

/* Whether the layout can take the sub-layout's optimum: a value that
 * stands for c merged elements is shared out as c times it in series, a
 * c-th of it in parallel, and each share must lie in its element's range
 * (two springs in series cannot make a spring of 1000 kN/m, the upper
 * bound, within the range). */
static bool reachable(const struct isd_layout *l, const struct candidate *sub,
                      const unsigned *mask, const bool *series, size_t nsub)
{
	for (size_t j = 0; j < nsub; ++j) {
		int c = __builtin_popcount(mask[j]);
		double lo, hi, share = series[j] ? sub->x[j] * c : sub->x[j] / c;
		for (size_t p = 0; p < isd_layout_nparams(l); ++p)
			if (mask[j] >> p & 1) {
				isd_explore_bounds(isd_layout_param_kind(l, p), &lo, &hi);
				if (share > hi * (1 + 1e-12) || share < lo * (1 - 1e-12))
					return false;
			}
	}
	return true;
}

/* Returns the number of pairs whose layout is a bridge. */
static size_t no_worse_than_sub_layouts(const struct explore *e)
{
	size_t pairs = 0, worse = 0, unreachable = 0, bridge_pairs = 0;
	double most = 0;
	for (size_t i = 0; i < e->n; ++i) {
		const struct candidate *cd = &e->cand[i];
		for (size_t r = 0; r < isd_layout_nparams(cd->layout); ++r) {
			char str[ISD_LAYOUT_MAXSTR];
			unsigned mask[ISD_LAYOUT_MAXELEM];
			bool series[ISD_LAYOUT_MAXELEM];
			size_t nsub;
			int bound;
			/* only an element of a parallel group: its lower bound (10 N/m,
			 * 1 N*s/m, 0.01 kg) all but removes it, while the upper bounds
			 * that stand for rigid are not (S(D,S) with its spring at
			 * 1000 kN/m is 3 % above D) */
			if (!isd_explore_sub_layout(cd->layout, r, str, sizeof str, mask, series, &nsub,
			                            &bound) ||
			    bound > 0)
				continue;
			const struct candidate *sub = find(e, str);
			if (!sub || !sub->feasible || !reachable(cd->layout, sub, mask, series, nsub)) {
				unreachable += sub && sub->feasible;
				continue;
			}
			++pairs;
			bridge_pairs += strchr(cd->layout->str, 'B') != NULL;
			/* the lower bounds are not quite absent: 1e-3 of slack */
			double rel = (cd->f - sub->f) / sub->f;
			most = fmax(most, rel);
			if (!cd->feasible || rel > 1e-3) {
				++worse;
				printf("# %s %.6g (feasible %d) above %s %.6g\n", cd->layout->str, cd->f,
				     cd->feasible, sub->layout->str, sub->f);
			}
		}
	}
	ok(pairs > 30,
	   "%zu layout and sub-layout pairs (an element of a parallel group removed; %zu more "
	   "whose optimum the layout's ranges cannot take)",
	   pairs, unreachable);
	is_int((long)worse, 0, "no layout ends above a sub-layout's optimum (by %.3g at most)", most);
	return bridge_pairs;
}

/* explore over the layouts v[0 .. n) and the checks above; the number
 * of sub-layout pairs of bridges checked. */
static size_t run_and_check(struct isd_layout *v, size_t n, struct isd_quarter *car)
{
	struct explore e = {.car = car, .V = 25, .kappa = 5e-7, .ks = KS, .maxeval = 2000,
	                    .method = "seeded", .seeded = true, .objective = ISD_RMS_J1,
	                    .limit_of = {ISD_RMS_J3, ISD_RMS_J5}, .limit = {J3_LIMIT, J5_LIMIT},
	                    .nlimits = 2, .nranks = 1};
	e.cand = calloc(n, sizeof *e.cand);
	for (size_t i = 0; e.cand && i < n; ++i)
		e.cand[i].layout = &v[i];
	e.n = e.cand ? n : 0;
	bool other_failed = false;
	ok(e.cand && isd_explore_run(&e, &other_failed) && e.err == ISD_OK, "explore of %zu layouts",
	   n);
	size_t done = 0;
	for (size_t i = 0; i < e.n; ++i)
		done += e.cand[i].done;
	is_int((long)done, (long)n, "every layout solved");
	measures_recomputed(&e);
	size_t bridge_pairs = no_worse_than_sub_layouts(&e);
	free(e.cand);
	return bridge_pairs;
}

int main(void)
{
	struct isd_layout *v = NULL;
	size_t n = 0;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_net *spring = NULL;
	if (isd_layouts_enumerate(2, 1, 1, &v, &n, &dg) != ISD_OK ||
	    isd_net_spring(KS, &spring, &dg) != ISD_OK) {
		ok(0, "setup: %s", dg.msg);
		return done_testing();
	}
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = spring};
	run_and_check(v, n, &car);
	isd_layouts_free(v);
	/* with the bridges of two springs, two dampers and an inerter: a
	 * bridge is no worse than the network an opened branch leaves */
	if (isd_layouts_with_bridges(2, 2, 1, 5, &v, &n, &dg) == ISD_OK) {
		size_t bridges = 0;
		for (size_t i = 0; i < n; ++i)
			bridges += v[i].str[0] == 'B';
		is_int((long)bridges, 9, "the nine bridges of the budget among its %zu layouts", n);
		size_t bp = run_and_check(v, n, &car);
		ok(bp >= 9, "%zu of the pairs are a bridge and its opened branch", bp);
		isd_layouts_free(v);
	} else {
		ok(0, "the (2,2,1) layouts with bridges: %s", dg.msg);
	}
	isd_net_unref(spring);
	return done_testing();
}
