/* Unit test: a bridge's series–parallel forms (src/core/bridge_wye.c) and
 * the exact decision of a bridge through them (synthesis_exact.c).
 *  - Which bridges have a form: those with three like elements in a
 *    triangle (a, b, e or c, d, e) or a star (a, c, e or b, d, e), counted
 *    here from the canonical strings on their own.
 *  - Each form is a listed series–parallel layout (isd_layouts_enumerate_max)
 *    of at most the bridge's elements.
 *  - The values: with random bridge values, the form's network (values by
 *    isd_wye_to_sp) has the bridge's admittance, both evaluated as trees in
 *    long double (net_reference.h: the bridge by its node equations, not
 *    the transform), to 1e-12 relative over 0.1 .. 1000 rad/s; random form
 *    values mapped back (isd_wye_from_sp) are positive, give the same
 *    admittance, and map forward to themselves.
 *  - The decision: the admittance of a bridge with a form, at random
 *    values, is never excluded for that bridge, and where it is realised
 *    the values found rebuild it to 1e-9; against the admittances of the
 *    five-element series-parallel layouts (every twentieth), the bridge is
 *    excluded wherever its form is.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bridge_wye.h"
#include "isd/layouts.h"
#include "isd/synthesis.h"
#include "net_reference.h"
#include "rng.h"
#include "tap.h"

TEST_RNG(0x6a09e667f3bcc909ull)

static struct isd_diag dg;

/* Values of car scale within a decade each way. */
static void draw(const struct isd_layout *l, double *v)
{
	for (size_t k = 0; k < l->nparams; ++k) {
		enum isd_net_kind kind = isd_layout_param_kind(l, k);
		double scale = kind == ISD_NET_SPRING ? 2e4 : kind == ISD_NET_DAMPER ? 1.5e3 : 100;
		v[k] = logu(scale / 10, scale * 10);
	}
}

/* The largest relative difference of the two networks' trees. */
static double tree_diff(const struct isd_net *a, const struct isd_net *b)
{
	double worst = 0;
	for (int i = 0; i <= 40; ++i) {
		double complex s = I * pow(10.0, -1 + 4.0 * i / 40);
		double complex x = eval_tree(a, s), y = eval_tree(b, s);
		double e = cabs(x - y) / cabs(y);
		worst = e > worst || isnan(e) ? e : worst;
	}
	return worst;
}

static double built_diff(const struct isd_layout *la, const double *va, const struct isd_layout *lb,
                         const double *vb)
{
	struct isd_net *a = NULL, *b = NULL;
	double d = INFINITY;
	if (isd_layout_build(la, va, &a, &dg) == ISD_OK && isd_layout_build(lb, vb, &b, &dg) == ISD_OK)
		d = tree_diff(a, b);
	isd_diag_clear(&dg);
	isd_net_unref(a);
	isd_net_unref(b);
	return d;
}

/* Whether the single-element branches i, j, k of the five-element
 * bridge "B(x,x,x,x,x)" are alike, read from the string alone. */
static bool alike(const char *str, int i, int j, int k)
{
	char a = str[2 + 2 * i], b = str[2 + 2 * j], c = str[2 + 2 * k];
	return a == b && b == c;
}

static int by_str(const void *a, const void *b)
{
	return strcmp(((const struct isd_layout *)a)->str, ((const struct isd_layout *)b)->str);
}

int main(void)
{
	isd_diag_clear(&dg);
	struct isd_layout *br = NULL, *sp = NULL;
	size_t nbr = 0, nsp = 0;
	if (isd_layouts_bridges(6, 6, 6, 6, &br, &nbr, &dg) != ISD_OK ||
	    isd_layouts_enumerate_max(6, 6, 6, 6, &sp, &nsp, &dg) != ISD_OK) {
		ok(0, "the layouts: %s", dg.msg);
		return done_testing();
	}
	qsort(sp, nsp, sizeof *sp, by_str);
	size_t flagged = 0;
	for (size_t i = 0; i < nbr; ++i)
		flagged += isd_layout_has_bridge(&br[i]);
	for (size_t i = 0; i < nsp; ++i)
		flagged += !isd_layout_has_bridge(&sp[i]);
	is_int((long)flagged, (long)(nbr + nsp),
	       "isd_layout_has_bridge: every bridge layout, no series-parallel one");
	size_t with5 = 0, expect5 = 0, with6 = 0, forms = 0, unlisted = 0, larger = 0;
	double worst = 0, worst_back = 0, worst_round = 0;
	size_t negative = 0;
	char bad[512] = "";
	for (size_t i = 0; i < nbr; ++i) {
		const struct isd_layout *l = &br[i];
		struct isd_wye w[ISD_WYE_FORMS];
		size_t nf = isd_wye_forms(l, w);
		if (l->nparams == 5) {
			with5 += nf > 0;
			expect5 += alike(l->str, 0, 1, 4) || alike(l->str, 2, 3, 4) ||
			           alike(l->str, 0, 2, 4) || alike(l->str, 1, 3, 4);
		} else {
			with6 += nf > 0;
		}
		for (size_t f = 0; f < nf; ++f) {
			++forms;
			const struct isd_layout *s = &w[f].sp;
			struct isd_layout key;
			memcpy(key.str, s->str, sizeof key.str);
			const struct isd_layout *hit = bsearch(&key, sp, nsp, sizeof *sp, by_str);
			if (!hit || hit->nparams != s->nparams || hit->springs != s->springs ||
			    hit->dampers != s->dampers) {
				++unlisted;
				if (strlen(bad) + 60 < sizeof bad)
					snprintf(bad + strlen(bad), sizeof bad - strlen(bad), " %s->%s", l->str,
					         s->str);
			}
			larger += s->nparams > l->nparams;
			for (int d = 0; d < 3; ++d) {
				double v[ISD_LAYOUT_MAXELEM], x[ISD_LAYOUT_MAXELEM], y[ISD_LAYOUT_MAXELEM];
				double back[ISD_LAYOUT_MAXELEM];
				draw(l, v);
				isd_wye_to_sp(&w[f], v, x);
				double e = built_diff(s, x, l, v);
				worst = e > worst || isnan(e) ? e : worst;
				/* and back from random form values */
				draw(s, y);
				isd_wye_from_sp(&w[f], y, back);
				for (size_t k = 0; k < l->nparams; ++k)
					negative += !(back[k] > 0 && isfinite(back[k]));
				e = built_diff(l, back, s, y);
				worst_back = e > worst_back || isnan(e) ? e : worst_back;
				isd_wye_to_sp(&w[f], back, x);
				for (size_t k = 0; k < s->nparams; ++k) {
					double r = fabs(x[k] - y[k]) / y[k];
					worst_round = r > worst_round || isnan(r) ? r : worst_round;
				}
			}
		}
	}
	is_int((long)with5, (long)expect5,
	       "five-element bridges with a series-parallel form: those with a like triangle or star");
	ok(with5 > 0 && with5 < ISD_LAYOUT_BRIDGES_5, "%zu of the %d five-element bridges", with5,
	   ISD_LAYOUT_BRIDGES_5);
	ok(with6 > 0, "%zu of the %d six-element bridges, %zu forms in all", with6,
	   ISD_LAYOUT_BRIDGES_6, forms);
	is_int((long)unlisted, 0, "every form is a listed series-parallel layout:%s", bad);
	is_int((long)larger, 0, "no form has more elements than its bridge");
	ok(worst <= 1e-12, "the forms' admittances are the bridges' (worst %.3g)", worst);
	is_int((long)negative, 0, "form values map back to positive bridge values");
	ok(worst_back <= 1e-12, "with the same admittance (worst %.3g)", worst_back);
	ok(worst_round <= 1e-13, "and forward to themselves (worst %.3g)", worst_round);

	/* a hand case: B(D,S,I,S,S) has the star b, d, e of three springs at
	 * q, so it is P(S, S(P(D,S), P(I,S))): springs 1-2, 1-p, 2-p */
	struct isd_layout *hand = NULL;
	for (size_t i = 0; i < nbr; ++i)
		if (!strcmp(br[i].str, "B(D,S,I,S,S)"))
			hand = &br[i];
	struct isd_wye w[ISD_WYE_FORMS];
	size_t nf = hand ? isd_wye_forms(hand, w) : 0;
	ok(nf == 1 && !strcmp(w[0].sp.str, "P(S,S(P(D,S),P(I,S)))"),
	   "B(D,S,I,S,S) is P(S,S(P(D,S),P(I,S))): %s", nf ? w[0].sp.str : "no form");
	if (nf == 1) {
		/* b = 1, d = 2, e = 3 (N/m): star sum 6, so 1-2 = b d / 6,
		 * 1-p = b e / 6, 2-p = d e / 6 */
		double v[5] = {10, 1, 20, 2, 3}, x[5];
		isd_wye_to_sp(&w[0], v, x);
		/* the form's values in its order: S, D, S, I, S */
		ok(fabs(x[0] - 2.0 / 6) < 1e-15 && x[1] == 10 && fabs(x[2] - 3.0 / 6) < 1e-15 &&
		       x[3] == 20 && fabs(x[4] - 6.0 / 6) < 1e-15,
		   "its values by hand: %g %g %g %g %g", x[0], x[1], x[2], x[3], x[4]);
	}

	/* the exact decision through the forms: never excluded for the
	 * bridge's own admittance, realised with values that rebuild it */
	size_t tried = 0, realised = 0, excluded = 0;
	double worst_real = 0;
	for (size_t i = 0; i < nbr; ++i) {
		const struct isd_layout *l = &br[i];
		if (isd_wye_forms(l, w) == 0)
			continue;
		for (int d = 0; d < 2; ++d) {
			double v[ISD_LAYOUT_MAXELEM], found[ISD_LAYOUT_MAXELEM];
			draw(l, v);
			struct isd_net *net = NULL;
			if (isd_layout_build(l, v, &net, &dg) != ISD_OK) {
				isd_diag_clear(&dg);
				continue;
			}
			enum isd_synth_verdict vd = ISD_SYNTH_UNDECIDED;
			++tried;
			if (isd_synth_decide(l, isd_net_admittance(net), &vd, found, NULL, &dg) != ISD_OK)
				isd_diag_clear(&dg);
			excluded += vd == ISD_SYNTH_EXCLUDED;
			if (vd == ISD_SYNTH_REALISED) {
				++realised;
				struct isd_net *again = NULL;
				double e = INFINITY;
				if (isd_layout_build(l, found, &again, &dg) == ISD_OK)
					e = tree_diff(again, net);
				isd_diag_clear(&dg);
				worst_real = e > worst_real || isnan(e) ? e : worst_real;
				isd_net_unref(again);
			}
			isd_net_unref(net);
		}
	}
	is_int((long)excluded, 0, "no bridge is excluded for its own admittance (%zu draws)", tried);
	ok(worst_real <= 1e-9, "%zu realised exactly, with values that rebuild it (worst %.3g)",
	   realised, worst_real);
	/* and against the admittances of the series-parallel layouts of five
	 * elements (every twentieth), where the decision of the form excludes, the
	 * bridge is excluded too (and where it does not, the boxes on the
	 * bridge itself may) */
	size_t against = 0, same = 0, apart = 0;
	for (size_t i = 0; i < nbr; ++i) {
		const struct isd_layout *l = &br[i];
		size_t nfl = l->nparams == 5 ? isd_wye_forms(l, w) : 0;
		for (size_t j = i % 20; j < nsp && nfl; j += 20) {
			if (sp[j].nparams != 5)
				continue;
			double v[ISD_LAYOUT_MAXELEM], found[ISD_LAYOUT_MAXELEM];
			draw(&sp[j], v);
			struct isd_net *net = NULL;
			if (isd_layout_build(&sp[j], v, &net, &dg) != ISD_OK) {
				isd_diag_clear(&dg);
				continue;
			}
			enum isd_synth_verdict vb = ISD_SYNTH_UNDECIDED, vf = ISD_SYNTH_UNDECIDED;
			if (isd_synth_decide(l, isd_net_admittance(net), &vb, found, NULL, &dg) != ISD_OK ||
			    isd_synth_decide(&w[0].sp, isd_net_admittance(net), &vf, found, NULL, &dg) !=
			        ISD_OK)
				isd_diag_clear(&dg);
			++against;
			apart += vb == ISD_SYNTH_EXCLUDED;
			same += vf != ISD_SYNTH_EXCLUDED || vb == ISD_SYNTH_EXCLUDED;
			isd_net_unref(net);
		}
	}
	ok(apart > 0 && same == against,
	   "against %zu series-parallel admittances, %zu excluded, each where its form is", against,
	   apart);
	isd_layouts_free(br);
	isd_layouts_free(sp);
	return done_testing();
}
