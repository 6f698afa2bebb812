/* families() against a published count of network configurations.
 *
 * Wang & Chen, "Passive mechanical realizations of bicubic impedances with
 * no more than five elements for inerter-based control design",
 * arXiv:2108.10482, 2021, abstract: for bicubic impedances with no pole or
 * zero on the imaginary axis or at infinity, the realisability conditions
 * as five-element series-parallel networks are covered by "22
 * series-parallel configurations" (and those as non-series-parallel
 * networks by 11 non-series-parallel configurations).
 *
 * The force-current analogy maps impedance to isd's admittance Q = 1/Z with
 * the same network, and the class (numerator and denominator of degree
 * three, no root on the imaginary axis, s = 0 included) is the same for Z
 * and 1/Z.  So: of the five-element series-parallel layouts, those whose
 * admittance at random values is in that class fall into 22 families, as
 * many as the configurations the paper presents.  The count comes from the
 * layouts and families() alone; the class is decided here from the
 * polynomials' roots.
 *
 * The bridges of five elements in the class are reported beside it: ten
 * layouts, each a family of its own and none of them a family of a
 * series-parallel layout.  The abstract's eleven non-series-parallel
 * configurations could not be matched one by one here (the paper's figures
 * were not readable), so that count is printed, not asserted.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "explore_family.h"
#include "isd/layouts.h"
#include "isd/network.h"
#include "isd/poly.h"
#include "rng.h"
#include "tap.h"

TEST_RNG(0x2108104820210823ull)

/* Whether p has a root on the imaginary axis (s = 0 included): a real part
 * below 1e-7 of the root's modulus.  The roots of these networks are
 * either structurally on the axis (a lossless part: then to rounding) or
 * well off it at random values. */
static bool root_on_axis(const struct isd_poly *p, bool *failed)
{
	double re[ISD_POLY_MAXDEG], im[ISD_POLY_MAXDEG];
	struct isd_diag dg = {0};
	if (p->deg > 0 && isd_poly_roots(p, re, im, &dg) != ISD_OK) {
		*failed = true;
		return true;
	}
	for (int i = 0; i < p->deg; ++i)
		if (fabs(re[i]) <= 1e-7 * hypot(re[i], im[i]))
			return true;
	return false;
}

/* Layout l's admittance at random values is bicubic with no pole or zero
 * on the imaginary axis or at infinity. */
static bool bicubic(const struct isd_layout *l, bool *failed)
{
	double x[ISD_LAYOUT_MAXELEM];
	for (size_t k = 0; k < l->nparams; ++k) {
		const enum isd_net_kind kind = isd_layout_param_kind(l, k);
		x[k] = logu(0.3, 3) * (kind == ISD_NET_SPRING   ? 1e5
		                       : kind == ISD_NET_DAMPER ? 3e3
		                                                : 300);
	}
	struct isd_diag dg = {0};
	struct isd_net *net = NULL;
	if (isd_layout_build(l, x, &net, &dg) != ISD_OK) {
		*failed = true;
		return false;
	}
	const struct isd_rat *q = isd_net_admittance(net);
	const bool yes = q->num.deg == 3 && q->den.deg == 3 && !root_on_axis(&q->num, failed) &&
	                 !root_on_axis(&q->den, failed);
	isd_net_unref(net);
	return yes;
}

int main(void)
{
	struct isd_diag dg = {0};
	struct isd_layout *list = NULL;
	size_t n = 0;
	if (isd_layouts_with_bridges(5, 5, 5, 5, &list, &n, &dg) != ISD_OK) {
		ok(0, "layouts: %s", dg.msg);
		return done_testing();
	}
	const struct isd_layout **sel = malloc(n * sizeof *sel);
	size_t *fam = malloc(n * sizeof *fam);
	int *deg = malloc(n * sizeof *deg);
	bool *settled = malloc(n);
	if (!sel || !fam || !deg || !settled) {
		ok(0, "out of memory");
		return done_testing();
	}
	size_t m = 0, sp = 0;
	bool failed = false;
	/* the series-parallel layouts first: the list has them before the
	 * bridges of each size */
	for (size_t i = 0; i < n; ++i)
		if (list[i].nparams == 5 && bicubic(&list[i], &failed)) {
			sel[m++] = &list[i];
			sp += !isd_layout_has_bridge(&list[i]);
		}
	ok(!failed, "the admittances and their roots");
	enum isd_status st = isd_layout_families(sel, m, fam, deg, settled, &dg);
	is_int(st, ISD_OK, "families of the %zu five-element layouts in the class: %s", m, dg.msg);
	size_t nfam = 0, unsettled = 0, fam_sp = 0, fam_bridge = 0, mixed = 0;
	for (size_t i = 0; st == ISD_OK && i < m; ++i) {
		nfam = fam[i] + 1 > nfam ? fam[i] + 1 : nfam;
		unsettled += !settled[i];
	}
	for (size_t f = 0; f < nfam; ++f) {
		bool has_sp = false, has_bridge = false;
		for (size_t i = 0; i < m; ++i)
			if (fam[i] == f) {
				has_sp |= !isd_layout_has_bridge(sel[i]);
				has_bridge |= isd_layout_has_bridge(sel[i]);
			}
		fam_sp += has_sp;
		fam_bridge += has_bridge && !has_sp;
		mixed += has_bridge && has_sp;
	}
	is_int((long)unsettled, 0, "every pair of the %zu is settled", m);
	is_int((long)fam_sp, 22,
	       "the %zu series-parallel layouts form 22 families: Wang & Chen's 22 configurations",
	       sp);
	printf("# the %zu bridges: %zu families of their own, %zu shared with series-parallel "
	       "layouts "
	       "(the abstract gives 11 non-series-parallel configurations)\n",
	       m - sp, fam_bridge, mixed);
	ok(mixed == 0 && fam_bridge > 0,
	   "no bridge in the class realises a series-parallel family");
	free(sel);
	free(fam);
	free(deg);
	free(settled);
	isd_layouts_free(list);
	return done_testing();
}
