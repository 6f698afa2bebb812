/* Unit test: the box decision of the coefficient equations
 * (src/core/synthesis_box.c), alone and inside the exact decision.
 *  - Never excluded where a realisation exists: every series-parallel
 *    layout of at most five elements and every five-element bridge, at
 *    random values (two draws of five elements, one of fewer), against
 *    its own admittance (isd_synth_decide, whose
 *    tools end in the boxes when two or more values stay free, and for a
 *    bridge always), and every second six-element layout with a resonator
 *    (P(I,S) or S(I,S)), where an element beside a branch that vanishes on
 *    the imaginary axis is pinned at the roots of Re or Im Q(jw) (a draw
 *    whose admittance loses a degree when common factors cancel is not
 *    asked: it is decided as that lower-degree admittance); and each
 *    bridge with a series-parallel form, the
 *    boxes called on the bridge itself with every value free, against the
 *    admittance of its form at random values (an exact equivalence, by the
 *    delta-wye transform, that the boxes do not know of).
 *  - Excluding: the boxes on the five-element bridges with no form against
 *    the admittances of the five-element series-parallel layouts (every
 *    thirteenth) exclude some, which the exact decision could not before
 *    (it did not walk a bridge).
 *  - A hand case: P(S,S(D,S)) = k1/s + c k2/(c s + k2) vanishes at
 *    infinity, so it cannot give Q = 1 + 1/s; with all three values free
 *    the boxes show it too.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <string.h>

#include "core/bridge_wye.h"
#include "core/synthesis_box.h"
#include "isd/layouts.h"
#include "isd/synthesis.h"
#include "rng.h"
#include "tap.h"

TEST_RNG(0xbb67ae8584caa73bull)

static struct isd_diag dg;

static void draw(const struct isd_layout *l, double *v, double spread)
{
	for (size_t k = 0; k < l->nparams; ++k) {
		enum isd_net_kind kind = isd_layout_param_kind(l, k);
		double scale = kind == ISD_NET_SPRING ? 2e4 : kind == ISD_NET_DAMPER ? 1.5e3 : 100;
		v[k] = scale * logu(1 / spread, spread);
	}
}

/* The verdict of the boxes on layout l, every value free, for the
 * admittance of layout m at values x, in units where the values are of
 * order one (values of order one, so no scaling). */
static enum isd_synth_verdict boxes_on(const struct isd_layout *l, const struct isd_layout *m,
                                       const double *x)
{
	struct isd_net *net = NULL;
	if (isd_layout_build(m, x, &net, &dg) != ISD_OK) {
		isd_diag_clear(&dg);
		return ISD_SYNTH_UNDECIDED;
	}
	const struct isd_rat *q = isd_net_admittance(net);
	double nm[ISD_POLY_MAXDEG + 1], dm[ISD_POLY_MAXDEG + 1];
	for (int i = 0; i <= q->num.deg; ++i)
		nm[i] = fabs(q->num.c[i]);
	for (int i = 0; i <= q->den.deg; ++i)
		dm[i] = fabs(q->den.c[i]);
	size_t param[ISD_LAYOUT_MAXNODES] = {0};
	int unknown[ISD_LAYOUT_MAXELEM];
	double v[ISD_LAYOUT_MAXELEM] = {0}, vm[ISD_LAYOUT_MAXELEM] = {0};
	for (size_t j = 0, p = 0; j < l->nnodes; ++j)
		if (l->node[j].nkids == 0)
			param[j] = p++;
	for (size_t p = 0; p < l->nparams; ++p)
		unknown[p] = (int)p;
	struct isd_box_values vals = {param, unknown, v, vm, (int)l->nparams};
	struct isd_box_poly n = {q->num.deg, q->num.c, nm}, d = {q->den.deg, q->den.c, dm};
	enum isd_synth_verdict vd = isd_box_decide(l, &vals, n, d, ISD_BOX_BUDGET, NULL);
	isd_net_unref(net);
	return vd;
}

/* Values of order one. */
static void draw_unit(const struct isd_layout *l, double *v)
{
	for (size_t k = 0; k < l->nparams; ++k)
		v[k] = logu(0.3, 3);
}

/* Draws tried, those excluded for the layout's own admittance, and their
 * layouts. */
struct own {
	size_t tried, excluded, cancelled;
	char bad[400];
};

/* One draw of l decided against its own admittance with `boxes` boxes. */
static void own_admittance(const struct isd_layout *l, long boxes, struct own *o)
{
	double x[ISD_LAYOUT_MAXELEM], found[ISD_LAYOUT_MAXELEM];
	draw(l, x, 10);
	struct isd_net *net = NULL;
	if (isd_layout_build(l, x, &net, &dg) != ISD_OK) {
		isd_diag_clear(&dg);
		return;
	}
	/* A draw with a pole and a zero within rounding of each other is
	 * decided as the admittance with them cancelled, of lower degree, which
	 * the layout need not realise: not asked here. */
	struct isd_rat q;
	isd_rat_copy(&q, isd_net_admittance(net));
	int before = q.num.deg + q.den.deg;
	if (isd_rat_normalize(&q, &dg) != ISD_OK || q.num.deg + q.den.deg < before) {
		isd_diag_clear(&dg);
		++o->cancelled;
		isd_net_unref(net);
		return;
	}
	enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
	if (isd_synth_decide_boxes(l, isd_net_admittance(net), boxes, &vd, found, NULL, &dg) != ISD_OK)
		isd_diag_clear(&dg);
	++o->tried;
	if (vd == ISD_SYNTH_EXCLUDED) {
		++o->excluded;
		const size_t used = strlen(o->bad);
		if (used + 60 < sizeof o->bad)
			snprintf(o->bad + used, sizeof o->bad - used, " %s", l->str);
	}
	isd_net_unref(net);
}

int main(void)
{
	isd_diag_clear(&dg);
	struct isd_layout *sp = NULL, *br = NULL;
	size_t nsp = 0, nbr = 0;
	if (isd_layouts_enumerate_max(5, 5, 5, 5, &sp, &nsp, &dg) != ISD_OK ||
	    isd_layouts_bridges(5, 5, 5, 5, &br, &nbr, &dg) != ISD_OK) {
		ok(0, "the layouts: %s", dg.msg);
		return done_testing();
	}
	/* own admittances */
	struct own all = {0}, deep = {0};
	for (size_t i = 0; i < nsp + nbr; ++i) {
		const struct isd_layout *l = i < nsp ? &sp[i] : &br[i - nsp];
		for (int k = 0; k < (l->nparams == 5 ? 2 : 1); ++k)
			own_admittance(l, ISD_SYNTH_BOXES, &all);
	}
	is_int((long)all.excluded, 0, "no layout of at most five elements excluded for its own admittance "
	       "(%zu draws):%s", all.tried, all.bad);

	/* six elements with a resonator, P(I,S) or S(I,S), where a damper
	 * (or a spring or an inerter) beside a branch that vanishes on the
	 * imaginary axis is pinned at each root of Re or Im Q(jw): every
	 * second such layout, one draw each */
	struct isd_layout *six = NULL;
	size_t nsix = 0;
	struct own res = {0};
	if (isd_layouts_enumerate_max(6, 6, 6, 6, &six, &nsix, &dg) != ISD_OK) {
		ok(0, "the six-element layouts: %s", dg.msg);
		isd_diag_clear(&dg);
	}
	for (size_t i = 0, with = 0; i < nsix; ++i)
		if (six[i].nparams == 6 &&
		    (strstr(six[i].str, "P(I,S)") || strstr(six[i].str, "S(I,S)")) &&
		    with++ % 2 == 0)
			own_admittance(&six[i], ISD_SYNTH_BOXES, &res);
	is_int((long)res.excluded, 0,
	       "nor a six-element layout with a resonator (%zu draws, %zu of them lower in degree "
	       "once common factors cancel, not decided):%s",
	       res.tried, res.cancelled, res.bad);
	isd_layouts_free(six);

	/* the same with the second decision's budget, which splits boxes
	 * further (synthesize and families use it where nothing else settles
	 * a case): every bridge and every fourth five-element series-parallel
	 * layout, one draw each */
	for (size_t i = 0; i < nsp + nbr; ++i) {
		const struct isd_layout *l = i < nsp ? &sp[i] : &br[i - nsp];
		if (l->nparams == 5 && (i >= nsp || i % 4 == 0))
			own_admittance(l, ISD_SYNTH_RETRY_BOXES, &deep);
	}
	is_int((long)deep.excluded, 0, "nor with %ld boxes (%zu five-element draws):%s",
	       (long)ISD_SYNTH_RETRY_BOXES, deep.tried, deep.bad);

	/* the boxes on a bridge against the admittance of its form */
	size_t pairs = 0, wrong = 0;
	for (size_t i = 0; i < nbr; ++i) {
		struct isd_wye w[ISD_WYE_FORMS];
		size_t nf = isd_wye_forms(&br[i], w);
		for (size_t f = 0; f < nf; ++f) {
			double x[ISD_LAYOUT_MAXELEM];
			draw_unit(&w[f].sp, x);
			++pairs;
			wrong += boxes_on(&br[i], &w[f].sp, x) == ISD_SYNTH_EXCLUDED;
		}
	}
	ok(pairs > 0 && wrong == 0,
	   "the boxes never exclude a bridge for its series-parallel form's admittance (%zu pairs, "
	   "%zu excluded)",
	   pairs, wrong);

	/* and they exclude: bridges with no form against five-element
	 * series-parallel admittances (every thirteenth) */
	size_t against = 0, apart = 0;
	for (size_t i = 0; i < nbr; ++i) {
		struct isd_wye w[ISD_WYE_FORMS];
		if (isd_wye_forms(&br[i], w) > 0)
			continue;
		for (size_t j = i % 13; j < nsp; j += 13) {
			if (sp[j].nparams != 5)
				continue;
			double x[ISD_LAYOUT_MAXELEM];
			draw_unit(&sp[j], x);
			++against;
			apart += boxes_on(&br[i], &sp[j], x) == ISD_SYNTH_EXCLUDED;
		}
	}
	ok(apart > 0, "the boxes exclude %zu of %zu bridge and series-parallel pairs", apart, against);

	/* by hand: P(S,S(D,S)) cannot give 1 + 1/s = (s + 1)/s */
	struct isd_layout *hand = NULL;
	for (size_t i = 0; i < nsp; ++i)
		if (!strcmp(sp[i].str, "P(S,S(D,S))"))
			hand = &sp[i];
	if (hand) {
		double nc[2] = {1, 1}, nmag[2] = {1, 1}, dc[2] = {0, 1}, dmag[2] = {0, 1};
		size_t param[ISD_LAYOUT_MAXNODES] = {0};
		int unknown[3] = {0, 1, 2};
		double v[3] = {0}, vm[3] = {0};
		for (size_t j = 0, p = 0; j < hand->nnodes; ++j)
			if (hand->node[j].nkids == 0)
				param[j] = p++;
		struct isd_box_values vals = {param, unknown, v, vm, 3};
		struct isd_box_poly n = {1, nc, nmag}, d = {1, dc, dmag};
		const char *why = NULL;
		enum isd_synth_verdict vd = isd_box_decide(hand, &vals, n, d, ISD_BOX_BUDGET, &why);
		ok(vd == ISD_SYNTH_EXCLUDED && why, "P(S,S(D,S)) is excluded for 1 + 1/s: %s",
		   why ? why : "undecided");
	} else {
		ok(0, "P(S,S(D,S)) is listed");
	}
	isd_layouts_free(sp);
	isd_layouts_free(br);
	return done_testing();
}
