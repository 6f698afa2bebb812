/* Unit tests of the half car: a decoupled half car (a = b, Iy = ms a b,
 * identical axles) against the quarter car in frequency, modes, RMS and
 * time; the exact delayed-input RMS against quadrature of
 * (1/2 pi) integral |T_f + T_r e^(-jw tau)|^2; signs and errors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "model_analyses.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/half.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "struts.h"
#include "tap.h"

static struct isd_diag dg;

/* Identical axles, a = b, Iy = ms a b: each end is a quarter car with half
 * the body mass; the rear sees the front's road tau later. */
static void test_decoupled(struct isd_net *st, double ct, const char *what)
{
	double a = 1.25, ms = 500, V = 25, L = 2 * a, tau = L / V;
	struct isd_half h = {.ms = ms, .Iy = ms * a * a, .a = a, .b = a, .mu_f = 35, .mu_r = 35,
	                     .kt_f = 150e3, .kt_r = 150e3, .ct_f = ct, .ct_r = ct,
	                     .strut_f = st, .strut_r = st};
	struct isd_quarter q = {.ms = ms / 2, .mu = 35, .kt = 150e3, .ct = ct, .strut = st};

	/* Frequency: against the quarter car's polynomial response. */
	double w[40];
	if (isd_freq_logspace(0.5, 300, 40, w, &dg)) {
		ok(0, "logspace");
		return;
	}
	struct isd_table *Hq;
	double bufr[ISD_HOUT_N][40], bufi[ISD_HOUT_N][40];
	double *re[ISD_HOUT_N], *im[ISD_HOUT_N];
	for (int o = 0; o < ISD_HOUT_N; ++o) {
		re[o] = bufr[o];
		im[o] = bufi[o];
	}
	if (isd_quarter_response(&q, w, 40, &Hq, &dg) || half_freq(&h, V, w, 40, re, im, &dg)) {
		ok(0, "%s: responses: %s", what, dg.msg);
		return;
	}
	double worst = 0;
	for (size_t i = 0; i < 40; ++i) {
		double complex d = cexp(-I * w[i] * tau);
#define QH(name)                                                                             \
	(Hq->cols[isd_table_find(Hq, name)].num[i] *                                          \
	 cexp(I * Hq->cols[isd_table_find(Hq, name "_phase")].num[i]))
		double complex zs = QH("zs"), acc = QH("acc"), defl = QH("defl"), tyre = QH("tyre");
#undef QH
		double complex want[ISD_HOUT_N] = {zs * (1 + d) / 2, zs * (1 - d) / L, acc * (1 + d) / 2,
		                                   acc * (1 - d) / L, defl, defl * d, tyre, tyre * d};
		double scale[ISD_HOUT_N] = {cabs(zs), cabs(zs) / L, cabs(acc), cabs(acc) / L,
		                            cabs(defl), cabs(defl), cabs(tyre), cabs(tyre)};
		for (int o = 0; o < ISD_HOUT_N; ++o) {
			double complex got = re[o][i] + I * im[o][i];
			worst = fmax(worst, cabs(got - want[o]) / scale[o]);
		}
	}
	isd_table_free(Hq);
	/* Two independent computations (polynomials vs a state-space solve):
	 * rounding of condition-number size only. */
	ok(worst < 1e-9, "%s: decoupled half car = quarter car with the delay, every output at 40 "
	   "frequencies (worst %.2g)", what, worst);

	/* Modes: each quarter-car mode twice. */
	struct isd_mode mq[32], mh[64];
	size_t nq, nh;
	if (isd_quarter_poles(&q, mq, 32, &nq, &dg) || half_poles(&h, mh, 64, &nh, &dg)) {
		ok(0, "%s: poles: %s", what, dg.msg);
		return;
	}
	int match = nh == 2 * nq;
	for (size_t i = 0; i < nq && match; ++i) {
		int cnt = 0;
		for (size_t j = 0; j < nh; ++j)
			cnt += fabs(mh[j].re - mq[i].re) < 1e-7 * mq[i].wn &&
			       fabs(mh[j].im - mq[i].im) < 1e-7 * mq[i].wn;
		match = cnt == 2;
	}
	ok(match, "%s: half-car modes are the quarter car's, each twice (%zu and %zu)", what, nh,
	   nq);

	/* Time: a 5 cm step at x = 0.5 m; the rear sees it tau = 0.1 s (100
	 * samples) later.  Two separate CVODE runs: 1e-6 of the peak. */
	struct isd_road *r;
	struct isd_run *rh, *rq;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 3.0, 1e-3);
	if (isd_road_step(0.05, 0.5, ISD_ROAD_SPACE, &r, &dg) ||
	    isd_sim_half(&h, r, V, &o, &rh, &dg) || isd_sim_quarter(&q, r, V, &o, &rq, &dg)) {
		ok(0, "%s: simulations: %s", what, dg.msg);
		return;
	}
	size_t n = rh->n, sh = 100;
	const double *df = isd_run_col(rh, ISD_HOUT_DEFL_F), *dr = isd_run_col(rh, ISD_HOUT_DEFL_R);
	const double *pi = isd_run_col(rh, ISD_HOUT_PITCH), *tf = isd_run_col(rh, ISD_HOUT_TYRE_F);
	const double *dq = isd_run_col(rq, ISD_QOUT_DEFL), *zq = isd_run_col(rq, ISD_QOUT_ZS);
	const double *tq = isd_run_col(rq, ISD_QOUT_TYRE);
	double pd = 0, pp = 0, pt = 0, ed = 0, er = 0, ep = 0, et = 0;
	for (size_t i = 0; i < n; ++i) {
		double zl = i >= sh ? zq[i - sh] : 0, dl = i >= sh ? dq[i - sh] : 0;
		pd = fmax(pd, fabs(dq[i]));
		pt = fmax(pt, fabs(tq[i]));
		pp = fmax(pp, fabs((zq[i] - zl) / L));
		ed = fmax(ed, fabs(df[i] - dq[i]));
		er = fmax(er, fabs(dr[i] - dl));
		ep = fmax(ep, fabs(pi[i] - (zq[i] - zl) / L));
		et = fmax(et, fabs(tf[i] - tq[i]));
	}
	ok(ed < 1e-6 * pd && er < 1e-6 * pd && ep < 1e-6 * pp && et < 1e-6 * pt,
	   "%s: step road: defl_f, defl_r (delayed), pitch and tyre_f = quarter car (errors %.2g, "
	   "%.2g, %.2g, %.2g of the peaks)", what, ed / pd, er / pd, ep / pp, et / pt);
	isd_run_free(rh);
	isd_run_free(rq);
	isd_road_unref(r);

	/* RMS under white road velocity (only without tyre damping the tyre
	 * load's RMS is finite): the front and rear deflections and tyre loads
	 * are the quarter car's J5 and J3 (Astrom's recursion there,
	 * Lyapunov here: 1e-8). */
	double kappa = 5e-7;
	struct half_rms_out hr;
	struct isd_rms qr;
	if (half_rms(&h, V, kappa, &hr, &dg) ||
	    isd_quarter_rms(&q, V, kappa, ISD_WEIGHT_NONE, &qr, &dg)) {
		ok(0, "%s: rms: %s", what, dg.msg);
		return;
	}
	is_rel(hr.J[ISD_HOUT_DEFL_F], qr.J[ISD_RMS_J5], 1e-8, "%s: rms defl_f = quarter J5", what);
	is_rel(hr.J[ISD_HOUT_DEFL_R], qr.J[ISD_RMS_J5], 1e-8, "%s: rms defl_r = quarter J5", what);
	if (ct == 0) {
		is_rel(hr.J[ISD_HOUT_TYRE_F], qr.J[ISD_RMS_J3], 1e-8, "%s: rms tyre_f = quarter J3",
		       what);
		is_rel(hr.J[ISD_HOUT_TYRE_R], qr.J[ISD_RMS_J3], 1e-8, "%s: rms tyre_r = quarter J3",
		       what);
	} else {
		ok(isinf(hr.J[ISD_HOUT_TYRE_F]) && strstr(hr.reason[ISD_HOUT_TYRE_F], "tyre damping"),
		   "%s: with tyre damping the tyre load's rms is infinite (%s)", what,
		   hr.reason[ISD_HOUT_TYRE_F]);
	}
	ok(isinf(hr.J[ISD_HOUT_ZS]) && strstr(hr.reason[ISD_HOUT_ZS], "random walk"),
	   "%s: rms of the absolute heave is infinite, with the reason", what);
}

/* (1/2 pi) integral over all w of |T(jw)|^2 per unit road velocity, by
 * 8-point Gauss-Legendre on panels of 0.25, 1 and 5 rad/s up to 2e4 rad/s
 * (the panels resolve every mode and the delay's period 2 pi/tau, 51 rad/s
 * here), plus the tail c/(pi W) with c the mean of w^2 |T|^2 over the last
 * delay period (exact for a 1/w^2 decay, the tyre loads'; the others decay
 * faster and their tails are below 1e-9). */
static void quadrature(const struct isd_half *h, double V, double var[ISD_HOUT_N])
{
	static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
	                             -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
	                             0.7966664774136267,  0.9602898564975363};
	static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
	                             0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
	                             0.2223810344533745, 0.1012285362903763};
	struct isd_sim_model md;
	if (isd_half_sim_model(h, &md, &dg))
		return;
	double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
	double tau = (h->a + h->b) / V, Wmax = 2e4;
	double sum[ISD_HOUT_N] = {0}, tail[ISD_HOUT_N] = {0};
	const double edges[] = {0, 200, 2000, Wmax}, width[] = {0.25, 1, 5};
	for (int seg = 0; seg < 3; ++seg) {
		for (double w0 = edges[seg]; w0 < edges[seg + 1] - 1e-9; w0 += width[seg]) {
			for (int g = 0; g < 8; ++g) {
				double w = w0 + 0.5 * width[seg] * (1 + gx[g]);
				double r[ISD_HOUT_N], q[ISD_HOUT_N];
				isd_sim_model_freq(&md, V, w, r, q, work);
				for (int o = 0; o < ISD_HOUT_N; ++o)
					sum[o] += 0.5 * width[seg] * gw[g] * (r[o] * r[o] + q[o] * q[o]) / (w * w);
			}
		}
	}
	for (int k = 0; k < 16; ++k) {
		double w = Wmax - 2 * M_PI / tau * k / 16.0, r[ISD_HOUT_N], q[ISD_HOUT_N];
		isd_sim_model_freq(&md, V, w, r, q, work);
		for (int o = 0; o < ISD_HOUT_N; ++o)
			tail[o] += (r[o] * r[o] + q[o] * q[o]) / 16.0;
	}
	for (int o = 0; o < ISD_HOUT_N; ++o)
		var[o] = sum[o] / M_PI + tail[o] / (M_PI * Wmax);
	free(work);
	isd_sim_model_fini(&md);
}

static void test_rms_quadrature(void)
{
	/* Li, Li & Shang 2021, Table 1: the front and rear two-stage struts,
	 * half of the body. */
	struct isd_net *sf = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	struct isd_net *sr = strut_two_stage(14.7e3, 769, 10e3, 136, 1068, &dg);
	struct isd_half h = {.ms = 671, .Iy = 1218, .a = 1.219, .b = 1.252, .mu_f = 45, .mu_r = 35,
	                     .kt_f = 150e3, .kt_r = 150e3, .ct_f = 0, .ct_r = 0,
	                     .strut_f = sf, .strut_r = sr};
	double V = 20, kappa = 5e-7, scale = 2 * M_PI * sqrt(V * kappa);
	struct half_rms_out hr;
	if (!sf || !sr || half_rms(&h, V, kappa, &hr, &dg)) {
		ok(0, "rms: %s", dg.msg);
		return;
	}
	double var[ISD_HOUT_N];
	quadrature(&h, V, var);
	for (int o = ISD_HOUT_PITCH; o < ISD_HOUT_N; ++o)
		is_rel(hr.J[o], scale * sqrt(var[o]), 1e-6,
		       "two-stage ISD half car: exact delayed rms of %s = quadrature (1e-6)",
		       isd_hout_name((enum isd_hout)o));
	ok(isinf(hr.J[ISD_HOUT_ZS]), "rms of zs is infinite");

	/* The delay matters: at a speed where the wheelbase is half a
	 * wavelength of the pitch mode the answer differs from the one at
	 * another speed, and both match quadrature. */
	double V2 = 7.3;
	struct half_rms_out h2;
	if (half_rms(&h, V2, kappa, &h2, &dg)) {
		ok(0, "rms 2: %s", dg.msg);
		return;
	}
	quadrature(&h, V2, var);
	is_rel(h2.J[ISD_HOUT_PITCH_ACC], 2 * M_PI * sqrt(V2 * kappa) * sqrt(var[ISD_HOUT_PITCH_ACC]),
	       1e-6, "at 7.3 m/s: rms pitch_acc = quadrature");
	is_rel(h2.J[ISD_HOUT_ACC], 2 * M_PI * sqrt(V2 * kappa) * sqrt(var[ISD_HOUT_ACC]), 1e-6,
	       "at 7.3 m/s: rms acc = quadrature");

	/* Tyre damping with an inerter across the strut (a high-frequency
	 * inertance): acceleration gets a feedthrough of road velocity,
	 * infinite with a reason.  (The two-stage strut has none: its first
	 * stage's damper is in series with the inerter.) */
	struct isd_net *k, *c, *b, *pf;
	if (isd_net_spring(20e3, &k, &dg) || isd_net_damper(1500, &c, &dg) ||
	    isd_net_inerter(100, &b, &dg))
		return;
	struct isd_net *kcb[] = {k, c, b};
	if (isd_net_parallel(kcb, 3, &pf, &dg))
		return;
	h.strut_f = pf;
	h.ct_f = 200;
	isd_net_unref(k);
	isd_net_unref(c);
	isd_net_unref(b);
	if (half_rms(&h, V, kappa, &hr, &dg)) {
		ok(0, "rms 3: %s", dg.msg);
		return;
	}
	ok(isinf(hr.J[ISD_HOUT_ACC]) && isinf(hr.J[ISD_HOUT_TYRE_F]) && isfinite(hr.J[ISD_HOUT_DEFL_F]),
	   "ct_f > 0 with an inerter: acc and tyre_f infinite, defl_f finite (%s)",
	   hr.reason[ISD_HOUT_ACC]);
	isd_net_unref(pf);
	isd_net_unref(sf);
	isd_net_unref(sr);
}

/* A strut without static stiffness (inerter || damper at the rear): its
 * deflection drifts, the other outputs stay finite and match quadrature. */
static void test_drift(void)
{
	struct isd_net *sf = strut_conventional(20e3, 1500, &dg), *c, *b, *sr;
	if (isd_net_damper(1500, &c, &dg) || isd_net_inerter(100, &b, &dg))
		return;
	struct isd_net *p[] = {c, b};
	if (isd_net_parallel(p, 2, &sr, &dg))
		return;
	/* The body is held statically by the front spring and the rear tyre
	 * through the rear strut's damper only. */
	struct isd_half h = {.ms = 600, .Iy = 1100, .a = 1.2, .b = 1.3, .mu_f = 40, .mu_r = 40,
	                     .kt_f = 150e3, .kt_r = 150e3, .strut_f = sf, .strut_r = sr};
	struct half_rms_out hr;
	if (half_rms(&h, 20, 5e-7, &hr, &dg)) {
		ok(0, "drift rms: %s", dg.msg);
		return;
	}
	ok(isinf(hr.J[ISD_HOUT_DEFL_R]) && strstr(hr.reason[ISD_HOUT_DEFL_R], "drift"),
	   "rear strut without static stiffness: defl_r infinite (%s)", hr.reason[ISD_HOUT_DEFL_R]);
	ok(isinf(hr.J[ISD_HOUT_PITCH]), "...and the pitch, which sees that deflection");
	double var[ISD_HOUT_N];
	quadrature(&h, 20, var);
	is_rel(hr.J[ISD_HOUT_ACC], 2 * M_PI * sqrt(20 * 5e-7) * sqrt(var[ISD_HOUT_ACC]), 1e-6,
	       "...while acc stays finite and = quadrature");
	struct isd_mode m[32];
	size_t n;
	if (half_poles(&h, m, 32, &n, &dg)) {
		ok(0, "poles: %s", dg.msg);
		return;
	}
	int zero = 0;
	for (size_t i = 0; i < n; ++i)
		zero += m[i].wn < 1e-9;
	ok(zero == 0, "modes leave out the drift (%zu modes, none at 0)", n);
	isd_net_unref(sf);
	isd_net_unref(sr);
	isd_net_unref(c);
	isd_net_unref(b);
}

static void test_signs_errors(void)
{
	struct isd_net *st = strut_conventional(20e3, 1500, &dg);
	struct isd_half h = {.ms = 600, .Iy = 1100, .a = 1.2, .b = 1.3, .mu_f = 40, .mu_r = 40,
	                     .kt_f = 150e3, .kt_r = 150e3, .strut_f = st, .strut_r = st};
	/* At low frequency the body follows the road: zs -> 1, pitch -> 0. */
	double w = 1e-3, r[ISD_HOUT_N], q[ISD_HOUT_N], *re[ISD_HOUT_N], *im[ISD_HOUT_N];
	for (int o = 0; o < ISD_HOUT_N; ++o) {
		re[o] = &r[o];
		im[o] = &q[o];
	}
	if (half_freq(&h, 20, &w, 1, re, im, &dg)) {
		ok(0, "freq: %s", dg.msg);
		return;
	}
	ok(fabs(r[ISD_HOUT_ZS] - 1) < 1e-6 && fabs(r[ISD_HOUT_PITCH]) < 1e-4 &&
	   fabs(r[ISD_HOUT_DEFL_F]) < 1e-6, "quasi-static: the body follows the road");
	/* A bump under the front wheel first lifts the nose: pitch > 0. */
	struct isd_road *bump;
	struct isd_run *run;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 0.2, 1e-3);
	if (isd_road_bump(0.05, 0.5, 1.0, ISD_ROAD_SPACE, &bump, &dg) ||
	    isd_sim_half(&h, bump, 10, &o, &run, &dg)) {
		ok(0, "bump: %s", dg.msg);
		return;
	}
	double pk, at, val;
	if (isd_run_peak(run, ISD_HOUT_PITCH, 0, 0.2, &pk, &at, &val, &dg)) {
		ok(0, "peak");
		return;
	}
	ok(val > 0 && at > 0.1 && at < 0.2, "front bump lifts the nose first (pitch %.3g rad at "
	   "%.3g s)", val, at);
	is_str(run->names[ISD_HOUT_PITCH_ACC], "pitch_acc", "run output names");
	isd_run_free(run);
	isd_road_unref(bump);
	struct isd_table *t;
	if (half_modes(&h, &t, &dg)) {
		ok(0, "modes");
		return;
	}
	ok(t->nrow == 4 && strcmp(t->cols[0].str[0], "oscillatory") == 0,
	   "modes table: heave, pitch and two wheel-hop modes");
	isd_table_free(t);
	double ws[] = {1, 10, 100};
	if (half_response(&h, 20, ws, 3, &t, &dg)) {
		ok(0, "response");
		return;
	}
	ok(t->nrow == 3 && isd_table_find(t, "pitch_acc_phase") >= 0 && t->ncol == 2 + 16,
	   "response table: w, f, magnitude and phase of 8 outputs");
	isd_table_free(t);
	h.Iy = -1;
	isd_diag_clear(&dg);
	is_int(isd_half_check(&h, &dg), ISD_E_ARG, "negative inertia rejected");
	ok(strstr(dg.msg, "Iy") != NULL, "message names Iy (%s)", dg.msg);
	h.Iy = 1100;
	struct half_rms_out hr;
	isd_diag_clear(&dg);
	is_int(half_rms(&h, 0, 5e-7, &hr, &dg), ISD_E_ARG, "speed 0 rejected");
	isd_net_unref(st);
}

int main(void)
{
	struct isd_net *c = strut_conventional(20e3, 1500, &dg);
	struct isd_net *s = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	test_decoupled(c, 0, "k||c");
	test_decoupled(s, 0, "two-stage ISD");
	test_decoupled(s, 150, "two-stage ISD, ct > 0");
	test_rms_quadrature();
	test_drift();
	test_signs_errors();
	isd_net_unref(c);
	isd_net_unref(s);
	return done_testing();
}
