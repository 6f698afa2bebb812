/* Unit tests of the ISD full-vehicle paper's model: with the yaw,
 * longitudinal and lateral couplings off (Ixz = H = Ls = 0) it is the
 * full car (frequency responses, modes, runs); with them on it equals the
 * full car with the roll and pitch inertias reduced by the inertia the
 * free X, Y and psi motions take (the Schur complement of the mass
 * matrix, computed here by hand); zero-momentum kinematics of yaw, lateral
 * and longitudinal acceleration; identical left and right roads give no
 * roll and no yaw; the paper's printed data are refused; the corrected
 * set runs, with its static sag warned; the paper's roads against their
 * formulas.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "model_analyses.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/full.h"
#include "isd/network.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/tracks.h"
#include "isd/vehicle.h"
#include "tap.h"

static struct isd_diag dg;
/* Paper corner i is full.h corner full_of[i]. */
static const int full_of[4] = {0, 1, 3, 2};

/* Vehicle output o as a full-car output (-1: none). */
static int full_out(int o)
{
	if (o < ISD_VOUT_DEFL1)
		return o;
	if (o < ISD_VOUT_TYRE1)
		return ISD_FOUT_DEFL1 + full_of[o - ISD_VOUT_DEFL1];
	if (o < ISD_VOUT_YAW)
		return ISD_FOUT_TYRE1 + full_of[o - ISD_VOUT_TYRE1];
	return -1;
}

/* Zero the road columns of the inputs in mask (bit k: input k). */
static void mute(struct isd_sim_model *md, unsigned mask)
{
	for (size_t k = 0; k < md->m; ++k) {
		if (!(mask >> k & 1))
			continue;
		memset(md->Bz + k * md->n, 0, md->n * sizeof(double));
		memset(md->Bw + k * md->n, 0, md->n * sizeof(double));
		memset(md->Dz + k * md->p, 0, md->p * sizeof(double));
		memset(md->Dw + k * md->p, 0, md->p * sizeof(double));
	}
}

/* Largest |H_vehicle - H_full| over the full car's outputs and a grid of
 * frequencies, relative to the largest |H| of that output; left-only
 * roads (the right inputs muted) so that roll is excited. */
static double freq_diff(const struct isd_vehicle *v, const struct isd_full *car)
{
	struct isd_sim_model mv, mf;
	if (isd_vehicle_sim_model(v, &mv, &dg))
		return INFINITY;
	if (isd_full_sim_model(car, &mf, &dg)) {
		isd_sim_model_fini(&mv);
		return INFINITY;
	}
	mute(&mv, 1u << 1 | 1u << 2);
	mute(&mf, 1u << 1 | 1u << 3);
	double *wv = malloc(isd_sim_model_freq_work(mv.n) * sizeof *wv);
	double *wf = malloc(isd_sim_model_freq_work(mf.n) * sizeof *wf);
	double rv[ISD_VOUT_N], iv[ISD_VOUT_N], rf[ISD_FOUT_N], jf[ISD_FOUT_N];
	double dmax[ISD_FOUT_N] = {0}, hmax[ISD_FOUT_N] = {0};
	for (int g = 0; g < 200; ++g) {
		double w = 0.5 * pow(10, 2.5 * g / 199.0);
		if (!isd_sim_model_freq(&mv, 15, w, rv, iv, wv) ||
		    !isd_sim_model_freq(&mf, 15, w, rf, jf, wf))
			return INFINITY;
		for (int o = 0; o < ISD_VOUT_YAW; ++o) {
			int f = full_out(o);
			double d = hypot(rv[o] - rf[f], iv[o] - jf[f]);
			if (d > dmax[f])
				dmax[f] = d;
			if (hypot(rf[f], jf[f]) > hmax[f])
				hmax[f] = hypot(rf[f], jf[f]);
		}
	}
	double worst = 0;
	for (int f = 0; f < ISD_FOUT_N; ++f)
		if (dmax[f] / hmax[f] > worst)
			worst = dmax[f] / hmax[f];
	free(wv);
	free(wf);
	isd_sim_model_fini(&mv);
	isd_sim_model_fini(&mf);
	return worst;
}

static double peak(const struct isd_run *r, const char *name)
{
	long k = isd_run_find(r, name);
	if (k < 0)
		return NAN;
	const double *y = isd_run_col(r, (size_t)k);
	double m = 0;
	for (size_t i = 0; i < r->n; ++i)
		if (fabs(y[i]) > m)
			m = fabs(y[i]);
	return m;
}

/* Largest |a - b| over the samples of two outputs, relative to the peak of b. */
static double run_diff(const struct isd_run *ra, const char *na, const struct isd_run *rb,
                       const char *nb, double scale)
{
	long ka = isd_run_find(ra, na), kb = isd_run_find(rb, nb);
	if (ka < 0 || kb < 0 || ra->n != rb->n)
		return INFINITY;
	const double *ya = isd_run_col(ra, (size_t)ka), *yb = isd_run_col(rb, (size_t)kb);
	double d = 0, m = 0;
	for (size_t i = 0; i < ra->n; ++i) {
		if (fabs(ya[i] - scale * yb[i]) > d)
			d = fabs(ya[i] - scale * yb[i]);
		if (fabs(scale * yb[i]) > m)
			m = fabs(scale * yb[i]);
	}
	return m > 0 ? d / m : d;
}

static void test_refusals(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, false, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	isd_diag_clear(&dg);
	struct isd_vehicle_report rep;
	is_int(isd_vehicle_check(&v, &rep, &dg), ISD_E_ARG, "printed Table 1 refused");
	is_str(dg.msg,
	       "vehicle: the body inertia is indefinite: Ix Iz < Ixz^2 (Ix = 521 kg*m^2, "
	       "Iz = 2120 kg*m^2, Ixz = 1165 kg*m^2)",
	       "the refusal names Ix, Iz, Ixz");
	double msH = 1342 * 0.083, cpy = 1165 + msH * 0.12;
	is_rel(rep.roll_eff, 521 + msH * 0.083 - msH * msH / 1500 - cpy * cpy / 2414, 1e-12,
	       "printed data: effective roll inertia %.1f kg*m^2 (< 0: unstable roll)",
	       rep.roll_eff);
	struct isd_sim_model md;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_sim_model(&v, &md, &dg), ISD_E_ARG, "no model from the printed data");
	/* body inertia fine but the yaw coupling too strong for I */
	v.Ixz = 1000;
	v.I = 1500;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, &rep, &dg), ISD_E_ARG, "indefinite mass matrix refused");
	ok(strstr(dg.msg, "mass matrix is not positive definite") &&
	           strstr(dg.msg, "I = 1500 kg*m^2") && strstr(dg.msg, "Ixz = 1000 kg*m^2"),
	   "it names I and Ixz: %s", dg.msg);
	v.Ixz = 116.5;
	v.I = 2414;
	v.Iz = 2120;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, &rep, &dg), ISD_OK, "Ixz corrected only: accepted");
	ok(rep.nwarn >= 1 && strstr(rep.warn[0], "m = 1500 kg") && strstr(rep.warn[0], "1662 kg"),
	   "mass balance warned: %s", rep.nwarn ? rep.warn[0] : "");
	v.H = -0.1;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, NULL, &dg), ISD_E_ARG, "negative H refused");
	ok(strstr(dg.msg, "roll centre height H") != NULL, "named: %s", dg.msg);
	v.H = 0.083;
	struct isd_net *keep = v.strut[2];
	v.strut[2] = NULL;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, NULL, &dg), ISD_E_ARG, "missing strut refused");
	is_str(dg.msg, "vehicle: no strut network at corner 3 (rear-right)", "names the corner");
	v.strut[2] = keep;
	isd_vehicle_fini(&v);
}

static void test_corrected(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	struct isd_vehicle_report rep;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, &rep, &dg), ISD_OK, "corrected data accepted");
	is_rel(rep.mass_sum, 1662, 1e-15, "ms + sum mu = 1662 kg");
	/* two-stage strut: k1 k2 / (k1 + k2); body share ms e / (2 (a + e)) */
	double kf = 19e3 * 10e3 / 29e3, kr = 14.7e3 * 10e3 / 24.7e3;
	double sf = 1342 * 1.252 / (2 * 2.471) * 9.80665 / kf;
	double sr = 1342 * 1.219 / (2 * 2.471) * 9.80665 / kr;
	is_rel(rep.sag[0], sf, 1e-12, "front static sag %.3f m (hand formula)", sf);
	is_rel(rep.sag[2], sr, 1e-12, "rear static sag %.3f m (hand formula)", sr);
	is_int((long)rep.nwarn, 4, "four sag warnings, no mass warning");
	ok(strstr(rep.warn[0], "static sag") != NULL, "%s", rep.warn[0]);
	double msH = 1342 * 0.083, cpy = 116.5 + msH * 0.12;
	is_rel(rep.roll_eff, 521 + msH * 0.083 - msH * msH / 1662 - cpy * cpy / 2414, 1e-12,
	       "effective roll inertia");
	/* the coupled vehicle is the full car with the reduced roll and pitch
	 * inertias (the Schur complement; X, Y, psi couple to nothing else) */
	struct isd_full car;
	isd_vehicle_to_full(&v, &car);
	car.Ix = rep.roll_eff;
	car.Iy = 2436 + msH * 0.083 - msH * msH / 1662;
	double d = freq_diff(&v, &car);
	ok(d < 1e-9, "coupled vehicle = full car with reduced inertias (%.2g, tol 1e-9)", d);

	/* modes: the paper's ISD car has no unstable mode once corrected */
	struct isd_mode m[64];
	size_t n = 0;
	isd_diag_clear(&dg);
	is_int(vehicle_poles(&v, m, 64, &n, &dg), ISD_OK, "poles");
	struct isd_mode mf[64];
	size_t nf = 0;
	is_int(full_poles(&car, mf, 64, &nf, &dg), ISD_OK, "full poles");
	is_int((long)n, (long)nf, "same number of modes as the full car");
	double worst = 0;
	bool stable = true;
	for (size_t i = 0; i < n && i < nf; ++i) {
		double e = hypot(m[i].re - mf[i].re, m[i].im - mf[i].im) / mf[i].wn;
		if (e > worst)
			worst = e;
		stable &= m[i].re < 0;
	}
	ok(worst < 1e-8, "modes equal the reduced full car's (%.2g, tol 1e-8)", worst);
	ok(stable, "every mode stable");

	/* a run on the paper's coupled road, left track only */
	struct isd_paper_road pr;
	isd_paper_road_init(&pr);
	struct isd_road *roads[4];
	double V = 70 / 3.6;
	is_int(isd_paper_roads(&pr, ISD_PAPER_COUPLED, v.a + v.e, V, roads, &dg), ISD_OK,
	       "coupled roads");
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3, 1e-3);
	struct isd_run *r = NULL;
	isd_diag_clear(&dg);
	is_int(isd_sim_vehicle_corners(&v, roads, V, &o, &r, &dg), ISD_OK, "simulate: %s", dg.msg);
	if (r) {
		ok(peak(r, "roll_acc") > 0.1, "roll excited (peak %.3g rad/s^2)",
		   peak(r, "roll_acc"));
		/* zero momentum of X, Y, psi (rows of M^-1, not the yaw formula) */
		double k = cpy / 2414, kl = msH / 1662;
		double e1 = run_diff(r, "yaw_acc", r, "roll_acc", k);
		double e2 = run_diff(r, "lat_acc", r, "roll_acc", kl);
		double e3 = run_diff(r, "lon_acc", r, "pitch_acc", kl);
		double e4 = run_diff(r, "yaw", r, "roll", k);
		ok(e1 < 1e-9 && e2 < 1e-9 && e3 < 1e-9 && e4 < 1e-9,
		   "yaw_acc, lat_acc, lon_acc, yaw from zero momentum (%.2g %.2g %.2g %.2g, tol "
		   "1e-9)",
		   e1, e2, e3, e4);
	}
	isd_run_free(r);
	for (int i = 0; i < 4; ++i)
		isd_road_unref(roads[i]);
	isd_vehicle_fini(&v);
}

/* Ixz = H = Ls = 0: the full car exactly. */
static void test_frozen(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	v.Ixz = v.H = v.Ls = 0;
	v.ct[0] = 100; /* distinct corners: catches a permutation error */
	v.mu[3] = 75;
	v.kt[2] = 160e3;
	struct isd_full car;
	isd_vehicle_to_full(&v, &car);
	double d = freq_diff(&v, &car);
	ok(d < 1e-9, "frozen vehicle = full car, frequency responses (%.2g, tol 1e-9)", d);

	struct isd_road *sl = NULL, *sr = NULL;
	struct isd_tracks tr = {0};
	if (isd_road_sine(0.02, 1.3, ISD_ROAD_TIME, &sl, &dg) ||
	    isd_road_humps(0.015, 0.5, 0.5, 6, 3, 2, &sr, &dg) ||
	    isd_tracks_init(&tr, sl, sr, &dg)) {
		ok(0, "roads");
		return;
	}
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 4, 1e-3);
	struct isd_run *rv = NULL, *rf = NULL;
	double V = 12;
	is_int(isd_sim_vehicle(&v, &tr, V, &o, &rv, &dg), ISD_OK, "vehicle run");
	is_int(isd_sim_full(&car, &tr, V, &o, &rf, &dg), ISD_OK, "full run");
	if (rv && rf) {
		double worst = 0;
		for (int k = 0; k < ISD_VOUT_YAW; ++k) {
			double e = run_diff(rv, isd_vout_name((enum isd_vout)k), rf,
			                    isd_fout_name((enum isd_fout)full_out(k)), 1.0);
			if (e > worst)
				worst = e;
		}
		ok(worst < 1e-6, "frozen runs equal (CVODE, %.2g of the peak, tol 1e-6)", worst);
		ok(peak(rv, "roll") > 1e-3 && peak(rv, "yaw") == 0 && peak(rv, "yaw_acc") == 0,
		   "roll but no yaw without coupling");
	}
	isd_run_free(rv);
	isd_run_free(rf);
	isd_tracks_fini(&tr);
	isd_road_unref(sl);
	isd_road_unref(sr);

	struct isd_mode m[64], mf[64];
	size_t n = 0, nf = 0;
	if (!vehicle_poles(&v, m, 64, &n, &dg) && !full_poles(&car, mf, 64, &nf, &dg)) {
		double worst = n == nf ? 0 : INFINITY;
		for (size_t i = 0; i < n && i < nf; ++i) {
			double e = hypot(m[i].re - mf[i].re, m[i].im - mf[i].im) / mf[i].wn;
			if (e > worst)
				worst = e;
		}
		ok(worst < 1e-8, "frozen modes = full modes (%.2g, tol 1e-8)", worst);
	} else {
		ok(0, "poles: %s", dg.msg);
	}
	/* struts without static stiffness at the rear (spring in series with
	 * a damper, parallel to an inerter): their deflections are pure
	 * integrators and carry the warp */
	struct isd_net *k = NULL, *c = NULL, *b = NULL, *kc = NULL, *mx = NULL;
	bool built = !isd_net_spring(20e3, &k, &dg) && !isd_net_damper(1500, &c, &dg) &&
	             !isd_net_inerter(100, &b, &dg);
	struct isd_net *ser[2] = {k, c};
	built = built && !isd_net_series(ser, 2, &kc, &dg);
	struct isd_net *par[2] = {kc, b};
	built = built && !isd_net_parallel(par, 2, &mx, &dg);
	if (!built) {
		ok(0, "networks");
	} else {
		struct isd_net *r2 = v.strut[2], *r3 = v.strut[3];
		v.strut[2] = v.strut[3] = mx;
		isd_vehicle_to_full(&v, &car);
		bool good = !vehicle_poles(&v, m, 64, &n, &dg) &&
		            !full_poles(&car, mf, 64, &nf, &dg) && n == nf;
		double worst = good ? 0 : INFINITY;
		for (size_t i = 0; good && i < n; ++i) {
			double e = hypot(m[i].re - mf[i].re, m[i].im - mf[i].im) / mf[i].wn;
			if (e > worst)
				worst = e;
		}
		ok(worst < 1e-8,
		   "no static stiffness at the rear: modes = full (%zu, %.2g, tol 1e-8)", n, worst);
		struct isd_vehicle_report rep;
		ok(!isd_vehicle_check(&v, &rep, &dg) && isinf(rep.sag[2]) &&
		           strstr(rep.warn[rep.nwarn - 1], "no static stiffness"),
		   "sag infinite and warned");
		v.strut[2] = r2;
		v.strut[3] = r3;
	}
	isd_net_unref(k);
	isd_net_unref(c);
	isd_net_unref(b);
	isd_net_unref(kc);
	isd_net_unref(mx);
	isd_vehicle_fini(&v);
}

static void test_symmetric(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	struct isd_paper_road pr;
	isd_paper_road_init(&pr);
	pr.side = ISD_PSIDE_BOTH;
	struct isd_road *roads[4];
	double V = 80 / 3.6;
	if (isd_paper_roads(&pr, ISD_PAPER_COUPLED, v.a + v.e, V, roads, &dg)) {
		ok(0, "roads");
		return;
	}
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3, 1e-3);
	struct isd_run *r = NULL;
	is_int(isd_sim_vehicle_corners(&v, roads, V, &o, &r, &dg), ISD_OK, "symmetric run");
	if (r) {
		double zs = peak(r, "zs"), acc = peak(r, "acc");
		ok(zs > 1e-3, "heave excited (%.3g m)", zs);
		ok(peak(r, "roll") * v.d <= 1e-12 * zs && peak(r, "yaw") * v.d <= 1e-12 * zs,
		   "no roll, no yaw (%.2g, %.2g rad; tol 1e-12 of heave / d)", peak(r, "roll"),
		   peak(r, "yaw"));
		ok(peak(r, "roll_acc") * v.d <= 1e-12 * acc &&
		           peak(r, "yaw_acc") * v.d <= 1e-12 * acc &&
		           peak(r, "lat_acc") <= 1e-12 * acc,
		   "no roll, yaw or lateral acceleration (tol 1e-12 of heave acceleration)");
	}
	isd_run_free(r);
	for (int i = 0; i < 4; ++i)
		isd_road_unref(roads[i]);
	isd_vehicle_fini(&v);
}

static void test_roads(void)
{
	struct isd_paper_road pr;
	isd_paper_road_init(&pr);
	struct isd_road *r[4];
	double wb = 2.471, V = 65 / 3.6, tau = wb / V, t = 0.737;
	is_int(isd_paper_roads(&pr, ISD_PAPER_PERIODIC, wb, V, r, &dg), ISD_OK, "periodic");
	double want = 0.03 * sin(7.9 * t) + 0.03 * sin(30.3 * t);
	is_rel(isd_road_height(r[0], V, t), want, 1e-12, "front left: A1 sin w1 t + A2 sin w2 t");
	is_rel(isd_road_height(r[3], V, t), want, 1e-12,
	       "rear left road is the front's (the model delays it)");
	is_int(isd_road_height(r[1], V, t) == 0 && isd_road_height(r[2], V, t) == 0, 1,
	       "right track flat by default");
	for (int i = 0; i < 4; ++i)
		isd_road_unref(r[i]);
	pr.phase = true;
	pr.hz = true;
	pr.side = ISD_PSIDE_SHIFT;
	pr.shift = 0.4;
	is_int(isd_paper_roads(&pr, ISD_PAPER_PERIODIC, wb, V, r, &dg), ISD_OK, "literal periodic");
	double w1 = 2 * M_PI * 7.9, w2 = 2 * M_PI * 30.3;
	/* the model reads rear road (t - tau): the literal A sin(w t + dt), dt = tau */
	is_rel(isd_road_height(r[3], V, t - tau),
	       0.03 * sin(w1 * t + tau) + 0.03 * sin(w2 * t + tau), 1e-9,
	       "literal rear: phase (a + e)/v added, Hz");
	double ts = t - 0.4 / V;
	is_rel(isd_road_height(r[1], V, t), 0.03 * sin(w1 * ts) + 0.03 * sin(w2 * ts), 1e-9,
	       "shifted right track");
	for (int i = 0; i < 4; ++i)
		isd_road_unref(r[i]);
	isd_paper_road_init(&pr);
	is_int(isd_paper_roads(&pr, ISD_PAPER_COUPLED, wb, V, r, &dg), ISD_OK, "coupled");
	/* x = V t = 0.2 m: on the first hump */
	double tc = 0.2 / V;
	is_rel(isd_road_height(r[0], V, tc), 0.015 + 0.03 * sin(7.9 * tc) + 0.03 * sin(30.3 * tc),
	       1e-12, "coupled = humps + periodic on a hump");
	double tg = 0.7 / V; /* in the gap between humps */
	is_rel(isd_road_height(r[0], V, tg), 0.03 * sin(7.9 * tg) + 0.03 * sin(30.3 * tg), 1e-12,
	       "coupled = periodic between humps");
	for (int i = 0; i < 4; ++i)
		isd_road_unref(r[i]);
	isd_diag_clear(&dg);
	is_int(isd_paper_roads(&pr, ISD_PAPER_HUMPS, wb, 0, r, &dg), ISD_E_ARG, "speed 0 refused");
	ok(r[0] == NULL, "no roads on failure");
}

int main(void)
{
	test_refusals();
	test_corrected();
	test_frozen();
	test_symmetric();
	test_roads();
	return done_testing();
}
