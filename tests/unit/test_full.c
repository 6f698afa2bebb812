/* Unit tests of the full car: a left/right symmetric car on one road
 * against the half car with both struts of an axle in parallel (frequency,
 * modes, RMS, time); the exact two-track delayed RMS against quadrature of
 * (1/2 pi) integral of |T_L|^2 + |T_R|^2 + 2 rho Re(T_L conj T_R) per unit
 * road velocity; a strut without static stiffness; the simulation of a
 * sine under the left wheels against the frequency response; the ISO 8608
 * track pair; a long simulation on an ISO pair; signs and errors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "model_analyses.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/full.h"
#include "isd/half.h"
#include "isd/network.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/tracks.h"
#include "struts.h"
#include "tap.h"

static struct isd_diag dg;

static struct isd_net *par2(struct isd_net *x, struct isd_net *y)
{
	struct isd_net *k[] = {x, y}, *st = NULL;
	if (isd_net_parallel(k, 2, &st, &dg))
		return NULL;
	return st;
}

#define NW 40

/* A car symmetric left/right (front struts sf, rear sr) and the half car
 * with the same body, each axle's struts in parallel, twice the tyre
 * stiffness, damping and unsprung mass. */
static void test_symmetric(struct isd_net *sf, struct isd_net *sr, double ct, const char *what)
{
	struct isd_full f = {.ms = 1380,
	                     .Ix = 440,
	                     .Iy = 2440,
	                     .a = 1.25,
	                     .b = 1.51,
	                     .track = 1.52,
	                     .mu = {40, 40, 35, 35},
	                     .kt = {2e5, 2e5, 1.8e5, 1.8e5},
	                     .ct = {ct, ct, ct, ct},
	                     .strut = {sf, sf, sr, sr}};
	struct isd_net *hf = par2(sf, sf), *hr = par2(sr, sr);
	struct isd_half h = {.ms = 1380,
	                     .Iy = 2440,
	                     .a = 1.25,
	                     .b = 1.51,
	                     .mu_f = 80,
	                     .mu_r = 70,
	                     .kt_f = 4e5,
	                     .kt_r = 3.6e5,
	                     .ct_f = 2 * ct,
	                     .ct_r = 2 * ct,
	                     .strut_f = hf,
	                     .strut_r = hr};
	double V = 22, w[NW];
	if (!hf || !hr || isd_freq_logspace(0.3, 400, NW, w, &dg)) {
		ok(0, "%s: setup: %s", what, dg.msg);
		return;
	}
	double fr[ISD_FOUT_N][NW], fi[ISD_FOUT_N][NW], hrr[ISD_HOUT_N][NW], hii[ISD_HOUT_N][NW];
	double *pfr[ISD_FOUT_N], *pfi[ISD_FOUT_N], *phr[ISD_HOUT_N], *phi[ISD_HOUT_N];
	for (int o = 0; o < ISD_FOUT_N; ++o) {
		pfr[o] = fr[o];
		pfi[o] = fi[o];
	}
	for (int o = 0; o < ISD_HOUT_N; ++o) {
		phr[o] = hrr[o];
		phi[o] = hii[o];
	}
	if (full_freq(&f, V, FIN_BOTH, w, NW, pfr, pfi, &dg) ||
	    half_freq(&h, V, w, NW, phr, phi, &dg)) {
		ok(0, "%s: responses: %s", what, dg.msg);
		return;
	}
	/* full output <- half output, factor */
	static const int map[][3] = {
	        {ISD_FOUT_ZS, ISD_HOUT_ZS, 1},        {ISD_FOUT_ACC, ISD_HOUT_ACC, 1},
	        {ISD_FOUT_PITCH, ISD_HOUT_PITCH, 1},  {ISD_FOUT_PITCH_ACC, ISD_HOUT_PITCH_ACC, 1},
	        {ISD_FOUT_DEFL1, ISD_HOUT_DEFL_F, 1}, {ISD_FOUT_DEFL2, ISD_HOUT_DEFL_F, 1},
	        {ISD_FOUT_DEFL3, ISD_HOUT_DEFL_R, 1}, {ISD_FOUT_DEFL4, ISD_HOUT_DEFL_R, 1},
	        {ISD_FOUT_TYRE1, ISD_HOUT_TYRE_F, 2}, {ISD_FOUT_TYRE2, ISD_HOUT_TYRE_F, 2},
	        {ISD_FOUT_TYRE3, ISD_HOUT_TYRE_R, 2}, {ISD_FOUT_TYRE4, ISD_HOUT_TYRE_R, 2}};
	double worst = 0, roll = 0;
	for (size_t m = 0; m < sizeof map / sizeof *map; ++m) {
		int fo = map[m][0], ho = map[m][1];
		double scale = 0;
		for (size_t i = 0; i < NW; ++i)
			scale = fmax(scale, hypot(hrr[ho][i], hii[ho][i]));
		for (size_t i = 0; i < NW; ++i) {
			double complex got = (fr[fo][i] + I * fi[fo][i]) * map[m][2];
			double complex want = hrr[ho][i] + I * hii[ho][i];
			worst = fmax(worst, cabs(got - want) / scale);
		}
	}
	/* Roll as the wheel's height, (track/2) roll, against the heave's
	 * peak over the frequencies. */
	double pk = 0, pa = 0, rz = 0, ra = 0, hw = f.track / 2;
	for (size_t i = 0; i < NW; ++i) {
		pk = fmax(pk, hypot(fr[ISD_FOUT_ZS][i], fi[ISD_FOUT_ZS][i]));
		pa = fmax(pa, hypot(fr[ISD_FOUT_ACC][i], fi[ISD_FOUT_ACC][i]));
		rz = fmax(rz, hw * hypot(fr[ISD_FOUT_ROLL][i], fi[ISD_FOUT_ROLL][i]));
		ra = fmax(ra, hw * hypot(fr[ISD_FOUT_ROLL_ACC][i], fi[ISD_FOUT_ROLL_ACC][i]));
	}
	roll = fmax(rz / pk, ra / pa);
	/* Two state-space solves of different sizes: rounding only. */
	ok(worst < 1e-9,
	   "%s: symmetric full car on one road = half car, 12 outputs at %d "
	   "frequencies (worst %.2g of each output's peak)",
	   what, NW, worst);
	ok(roll < 1e-12,
	   "%s: ... and roll, roll_acc vanish ((track/2) roll: %.2g of the peak "
	   "zs, acc)",
	   what, roll);

	/* Modes: every half-car mode is a full-car mode. */
	struct isd_mode mf[64], mh[64];
	size_t nf, nh;
	if (full_poles(&f, mf, 64, &nf, &dg) || half_poles(&h, mh, 64, &nh, &dg)) {
		ok(0, "%s: poles: %s", what, dg.msg);
		return;
	}
	int found = 0;
	for (size_t i = 0; i < nh; ++i)
		for (size_t j = 0; j < nf; ++j)
			if (fabs(mf[j].re - mh[i].re) < 1e-9 * mh[i].wn &&
			    fabs(mf[j].im - mh[i].im) < 1e-9 * mh[i].wn) {
				++found;
				break;
			}
	ok(found == (int)nh && nf > nh && nf < 2 * nh + 1,
	   "%s: the half car's %zu modes are among the full car's %zu (1e-9 of wn)", what, nh, nf);

	/* RMS with one road under both tracks (rho = 1) = the half car's. */
	struct full_rms_out fj;
	struct half_rms_out hj;
	double kappa = 5e-7;
	if (full_rms(&f, V, kappa, 1.0, &fj, &dg) || half_rms(&h, V, kappa, &hj, &dg)) {
		ok(0, "%s: rms: %s", what, dg.msg);
		return;
	}
	int nfin = 0, nok = 0;
	for (size_t m = 0; m < sizeof map / sizeof *map; ++m) {
		double got = fj.J[map[m][0]] * map[m][2], want = hj.J[map[m][1]];
		if (isfinite(want))
			++nfin;
		nok += (isinf(want) && isinf(got)) || fabs(got - want) <= 1e-8 * want;
	}
	ok(nok == 12 && nfin >= (ct > 0 ? 7 : 11),
	   "%s: rms (rho = 1) of 12 outputs = half car's (1e-8; %d finite)", what, nfin);
	ok(isfinite(fj.J[ISD_FOUT_ROLL]) && fj.J[ISD_FOUT_ROLL] < 1e-6 * fj.J[ISD_FOUT_PITCH] &&
	           fj.J[ISD_FOUT_ROLL_ACC] < 1e-6 * fj.J[ISD_FOUT_PITCH_ACC],
	   "%s: rms roll, roll_acc (rho = 1) vanish (%.2g rad, %.2g rad/s^2)", what,
	   fj.J[ISD_FOUT_ROLL], fj.J[ISD_FOUT_ROLL_ACC]);
	ok(isinf(fj.J[ISD_FOUT_ZS]) && strstr(fj.reason[ISD_FOUT_ZS], "random walk"),
	   "%s: rms zs infinite, with the reason", what);

	/* Time: a bump under both tracks, CVODE on both models: 1e-6 of the
	 * peak (two integrations at rtol 1e-8). */
	struct isd_road *r;
	struct isd_tracks tr;
	struct isd_run *rf, *rh;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 2.0, 1e-3);
	if (isd_road_bump(0.04, 0.6, 0.5, ISD_ROAD_SPACE, &r, &dg) ||
	    isd_tracks_init(&tr, r, r, &dg) || isd_sim_full(&f, &tr, V, &o, &rf, &dg) ||
	    isd_sim_half(&h, r, V, &o, &rh, &dg)) {
		ok(0, "%s: simulations: %s", what, dg.msg);
		return;
	}
	double ez = 0, pz = 0, ep = 0, pp = 0, er = 0;
	const double *zf = isd_run_col(rf, ISD_FOUT_ZS), *zh = isd_run_col(rh, ISD_HOUT_ZS);
	const double *qf = isd_run_col(rf, ISD_FOUT_PITCH), *qh = isd_run_col(rh, ISD_HOUT_PITCH);
	const double *rl = isd_run_col(rf, ISD_FOUT_ROLL);
	for (size_t i = 0; i < rf->n; ++i) {
		ez = fmax(ez, fabs(zf[i] - zh[i]));
		pz = fmax(pz, fabs(zh[i]));
		ep = fmax(ep, fabs(qf[i] - qh[i]));
		pp = fmax(pp, fabs(qh[i]));
		er = fmax(er, fabs(rl[i]));
	}
	ok(ez < 1e-6 * pz && ep < 1e-6 * pp && er < 1e-9 * pp,
	   "%s: bump on both tracks: zs, pitch = half car (%.2g, %.2g of the peaks), roll %.2g "
	   "of the pitch peak",
	   what, ez / pz, ep / pp, er / pp);
	is_str(rf->names[ISD_FOUT_ROLL_ACC], "roll_acc", "%s: run output names", what);
	isd_run_free(rf);
	isd_run_free(rh);
	isd_tracks_fini(&tr);
	isd_road_unref(r);
	isd_net_unref(hf);
	isd_net_unref(hr);
}

/* (1/2 pi) integral over all w of |T_L|^2 + |T_R|^2 + 2 rho Re(T_L
 * conj(T_R)) per unit road velocity (T per unit displacement over w^2),
 * 8-point Gauss-Legendre on panels of 0.25, 1 and 5 rad/s up to 2e4 rad/s
 * (resolving every mode and the delay's period 2 pi/tau), plus the tail
 * c/(pi W) with c the mean of w^2 |T|^2 over the last delay period
 * (exact for a 1/w^2 decay, the tyre loads'; the others decay faster). */
static void quadrature(const struct isd_full *f, double V, double rho, double var[ISD_FOUT_N])
{
	static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
	                             -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
	                             0.7966664774136267,  0.9602898564975363};
	static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
	                             0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
	                             0.2223810344533745, 0.1012285362903763};
	double tau = (f->a + f->b) / V, Wmax = 2e4;
	const double edges[] = {0, 200, 2000, Wmax}, width[] = {0.25, 1, 5};
	size_t nw = 0;
	for (int seg = 0; seg < 3; ++seg)
		nw += 8 * (size_t)lround((edges[seg + 1] - edges[seg]) / width[seg]);
	size_t ntot = nw + 16;
	double *w = malloc(ntot * sizeof *w), *wt = malloc(ntot * sizeof *wt);
	double *buf = malloc(4 * ISD_FOUT_N * ntot * sizeof *buf);
	size_t k = 0;
	for (int seg = 0; seg < 3; ++seg)
		for (long pnl = 0; pnl < lround((edges[seg + 1] - edges[seg]) / width[seg]); ++pnl)
			for (int g = 0; g < 8; ++g) {
				w[k] = edges[seg] + width[seg] * ((double)pnl + 0.5 * (1 + gx[g]));
				wt[k++] = 0.5 * width[seg] * gw[g] / M_PI;
			}
	for (int j = 0; j < 16; ++j) {
		w[k] = Wmax - 2 * M_PI / tau * j / 16.0;
		wt[k++] = -1; /* tail sample */
	}
	double *lr[ISD_FOUT_N], *li[ISD_FOUT_N], *rr[ISD_FOUT_N], *ri[ISD_FOUT_N];
	for (int o = 0; o < ISD_FOUT_N; ++o) {
		lr[o] = buf + (size_t)(4 * o) * ntot;
		li[o] = lr[o] + ntot;
		rr[o] = li[o] + ntot;
		ri[o] = rr[o] + ntot;
	}
	if (full_freq(f, V, FIN_LEFT, w, ntot, lr, li, &dg) ||
	    full_freq(f, V, FIN_RIGHT, w, ntot, rr, ri, &dg)) {
		for (int o = 0; o < ISD_FOUT_N; ++o)
			var[o] = NAN;
	} else {
		for (int o = 0; o < ISD_FOUT_N; ++o) {
			double sum = 0, tail = 0;
			for (size_t i = 0; i < ntot; ++i) {
				double s = lr[o][i] * lr[o][i] + li[o][i] * li[o][i] +
				           rr[o][i] * rr[o][i] + ri[o][i] * ri[o][i] +
				           2 * rho * (lr[o][i] * rr[o][i] + li[o][i] * ri[o][i]);
				if (wt[i] > 0)
					sum += wt[i] * s / (w[i] * w[i]);
				else
					tail += s / 16.0;
			}
			var[o] = sum + tail / (M_PI * Wmax);
		}
	}
	free(w);
	free(wt);
	free(buf);
}

/* An asymmetric car (every corner different) on two tracks. */
static void test_rms_quadrature(void)
{
	struct isd_net *s1 = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	struct isd_net *s2 = strut_two_stage(21e3, 950, 11e3, 120, 1100, &dg);
	struct isd_net *s3 = strut_conventional(16e3, 1300, &dg),
	               *s4 = strut_two_stage(14.7e3, 769, 10e3, 136, 1068, &dg);
	struct isd_full f = {.ms = 1380,
	                     .Ix = 440,
	                     .Iy = 2440,
	                     .a = 1.25,
	                     .b = 1.51,
	                     .track = 1.52,
	                     .mu = {40, 42, 35, 37},
	                     .kt = {2e5, 1.9e5, 1.8e5, 1.7e5},
	                     .strut = {s1, s2, s3, s4}};
	double V = 20, kappa = 5e-7, scale = 2 * M_PI * sqrt(V * kappa);
	const double rhos[] = {0, 0.4};
	for (int q = 0; q < 2; ++q) {
		struct full_rms_out fj;
		double var[ISD_FOUT_N];
		if (!s1 || !s2 || !s3 || !s4 || full_rms(&f, V, kappa, rhos[q], &fj, &dg)) {
			ok(0, "rms: %s", dg.msg);
			return;
		}
		quadrature(&f, V, rhos[q], var);
		int nok = 0;
		double worst = 0;
		for (int o = ISD_FOUT_ACC; o < ISD_FOUT_N; ++o) {
			if (o == ISD_FOUT_ROLL)
				continue;
			double want = scale * sqrt(var[o]), e = fabs(fj.J[o] - want) / want;
			worst = fmax(worst, isfinite(e) ? e : INFINITY);
			nok += e <= 1e-6;
		}
		/* Two independent methods (Lyapunov/expm vs quadrature of the
		 * delayed responses): quadrature error well below 1e-6. */
		ok(nok == 12,
		   "asymmetric car, rho = %g: exact rms of 12 outputs = quadrature (1e-6; "
		   "worst %.2g)",
		   rhos[q], worst);
		ok(isinf(fj.J[ISD_FOUT_ROLL]) && strstr(fj.reason[ISD_FOUT_ROLL], "cross slope") &&
		           isinf(fj.J[ISD_FOUT_ZS]),
		   "rho = %g: roll and zs infinite (%s)", rhos[q], fj.reason[ISD_FOUT_ROLL]);
	}
	/* Linearity of the coherence: var(rho) = var(0) + rho (var(1) - var(0)). */
	struct full_rms_out j0, j1, jh;
	if (full_rms(&f, V, kappa, 0, &j0, &dg) || full_rms(&f, V, kappa, 1, &j1, &dg) ||
	    full_rms(&f, V, kappa, 0.5, &jh, &dg)) {
		ok(0, "rms rho: %s", dg.msg);
		return;
	}
	double v0 = j0.J[ISD_FOUT_PITCH_ACC], v1 = j1.J[ISD_FOUT_PITCH_ACC];
	is_rel(jh.J[ISD_FOUT_PITCH_ACC], sqrt(0.5 * (v0 * v0 + v1 * v1)), 1e-10,
	       "rms pitch_acc at rho = 0.5 = the mean of the variances at 0 and 1");

	/* A rear-right strut without static stiffness (damper || inerter):
	 * the other three corners hold the body, so every deflection stays
	 * finite; a second one on the rear axle lets the body pitch freely. */
	struct isd_net *c, *b, *db;
	if (isd_net_damper(1500, &c, &dg) || isd_net_inerter(100, &b, &dg) || !(db = par2(c, b))) {
		ok(0, "damper || inerter");
		return;
	}
	f.strut[3] = db;
	struct full_rms_out fj;
	double var[ISD_FOUT_N];
	if (full_rms(&f, V, kappa, 0, &fj, &dg)) {
		ok(0, "rms without static stiffness: %s", dg.msg);
		return;
	}
	quadrature(&f, V, 0, var);
	is_rel(fj.J[ISD_FOUT_DEFL4], scale * sqrt(var[ISD_FOUT_DEFL4]), 1e-6,
	       "rear-right strut without static stiffness: rms defl4 finite = quadrature");
	is_rel(fj.J[ISD_FOUT_ACC], scale * sqrt(var[ISD_FOUT_ACC]), 1e-6, "... and acc");
	is_rel(fj.J[ISD_FOUT_PITCH], scale * sqrt(var[ISD_FOUT_PITCH]), 1e-6, "... and pitch");
	struct isd_mode m[64];
	size_t nm;
	if (full_poles(&f, m, 64, &nm, &dg)) {
		ok(0, "poles: %s", dg.msg);
		return;
	}
	int zero = 0;
	for (size_t i = 0; i < nm; ++i)
		zero += m[i].wn < 1e-9;
	ok(zero == 0, "modes leave out the drift and the warp (%zu modes, none at 0)", nm);
	f.strut[2] = db;
	if (full_rms(&f, V, kappa, 0, &fj, &dg)) {
		ok(0, "rms, two without static stiffness: %s", dg.msg);
		return;
	}
	ok(isinf(fj.J[ISD_FOUT_DEFL4]) && strstr(fj.reason[ISD_FOUT_DEFL4], "drift") &&
	           isfinite(fj.J[ISD_FOUT_ACC]),
	   "both rear struts without static stiffness: defl4 drifts (%s), acc finite",
	   fj.reason[ISD_FOUT_DEFL4]);
	isd_net_unref(c);
	isd_net_unref(b);
	isd_net_unref(db);
	isd_net_unref(s1);
	isd_net_unref(s2);
	isd_net_unref(s3);
	isd_net_unref(s4);
}

/* Inputs: left only excites roll, with the right sign quasi-statically;
 * both = left + right and anti = left - right (linearity); a sine under
 * the left wheels simulated against the response. */
static void test_inputs_sim(void)
{
	struct isd_net *sf = strut_conventional(25e3, 1800, &dg),
	               *sr = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	struct isd_full f = {.ms = 1200,
	                     .Ix = 400,
	                     .Iy = 2000,
	                     .a = 1.1,
	                     .b = 1.5,
	                     .track = 1.5,
	                     .mu = {40, 40, 38, 38},
	                     .kt = {2e5, 2e5, 2e5, 2e5},
	                     .ct = {0, 0, 100, 100},
	                     .strut = {sf, sf, sr, sr}};
	double w[3] = {1e-3, 8, 60};
	double R[4][ISD_FOUT_N][3], Q[4][ISD_FOUT_N][3];
	for (int in = 0; in < 4; ++in) {
		double *re[ISD_FOUT_N], *im[ISD_FOUT_N];
		for (int o = 0; o < ISD_FOUT_N; ++o) {
			re[o] = R[in][o];
			im[o] = Q[in][o];
		}
		if (full_freq(&f, 15, (enum full_input)in, w, 3, re, im, &dg)) {
			ok(0, "freq %s: %s", full_input_name((enum full_input)in), dg.msg);
			return;
		}
	}
	ok(fabs(R[FIN_LEFT][ISD_FOUT_ROLL][0] - 1 / f.track) < 1e-5 / f.track &&
	           fabs(R[FIN_LEFT][ISD_FOUT_ZS][0] - 0.5) < 1e-5 &&
	           fabs(R[FIN_LEFT][ISD_FOUT_PITCH][0]) < 1e-5,
	   "quasi-static, left track raised: roll = 1/track (left up, right down: positive), zs = "
	   "1/2, pitch 0 (%.6g rad/m, %.6g)",
	   R[FIN_LEFT][ISD_FOUT_ROLL][0], R[FIN_LEFT][ISD_FOUT_ZS][0]);
	double roll8 =
	        hypot(R[FIN_LEFT][ISD_FOUT_ROLL_ACC][1], Q[FIN_LEFT][ISD_FOUT_ROLL_ACC][1]);
	ok(roll8 > 1, "left only excites roll_acc at 8 rad/s (%.3g rad/(m s^2))", roll8);
	/* Separate solves per input: rounding of the solve's condition
	 * (about 1/w near the warp null vector at 1e-3 rad/s), relative to
	 * each output's largest response. */
	double lin = 0;
	for (int o = 0; o < ISD_FOUT_N; ++o) {
		double sc = 0, e = 0;
		for (int i = 0; i < 3; ++i) {
			double complex l = R[1][o][i] + I * Q[1][o][i],
			               r = R[2][o][i] + I * Q[2][o][i];
			double complex b = R[0][o][i] + I * Q[0][o][i],
			               a = R[3][o][i] + I * Q[3][o][i];
			sc = fmax(sc, cabs(l) + cabs(r));
			e = fmax(e, fmax(cabs(b - l - r), cabs(a - l + r)));
		}
		lin = fmax(lin, e / sc);
	}
	ok(lin < 1e-9, "both = left + right and anti = left - right for every output (%.2g)", lin);
	double mir = fabs(R[1][ISD_FOUT_ROLL][1] + R[2][ISD_FOUT_ROLL][1]) +
	             fabs(R[1][ISD_FOUT_DEFL1][1] - R[2][ISD_FOUT_DEFL2][1]);
	ok(mir < 1e-9 * fabs(R[1][ISD_FOUT_ROLL][1]) + 1e-12,
	   "mirror symmetry: roll(right) = -roll(left), defl2(right) = defl1(left)");

	/* A 3 m wavelength sine under the left wheels at
	 * 15 m/s (5 Hz, 31.4 rad/s), right track flat: after 8 s the roll and
	 * defl3 (rear left, delayed) oscillate at the response's magnitude.
	 * The sampled peak of a sinusoid is low by at most (w dt)^2/8 = 1.2e-4
	 * at dt = 1e-3; the transient has decayed below 1e-6 by then. */
	struct isd_road *sl, *flat;
	struct isd_tracks tr;
	struct isd_run *run;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 10.0, 1e-3);
	double amp = 0.01, V = 15, wl = 3.0, ws = 2 * M_PI * V / wl;
	if (isd_road_sine_wavelength(amp, wl, &sl, &dg) || isd_road_scale(sl, 0.0, &flat, &dg) ||
	    isd_tracks_init(&tr, sl, flat, &dg) || isd_sim_full(&f, &tr, V, &o, &run, &dg)) {
		ok(0, "sine simulation: %s", dg.msg);
		return;
	}
	double wv = ws, re[ISD_FOUT_N], im[ISD_FOUT_N], *pre[ISD_FOUT_N], *pim[ISD_FOUT_N];
	for (int k = 0; k < ISD_FOUT_N; ++k) {
		pre[k] = &re[k];
		pim[k] = &im[k];
	}
	if (full_freq(&f, V, FIN_LEFT, &wv, 1, pre, pim, &dg)) {
		ok(0, "freq: %s", dg.msg);
		return;
	}
	const int outs[] = {ISD_FOUT_ROLL, ISD_FOUT_DEFL3, ISD_FOUT_PITCH_ACC, ISD_FOUT_TYRE2};
	double worst = 0;
	for (int k = 0; k < 4; ++k) {
		double pk, at;
		if (isd_run_peak(run, (size_t)outs[k], 8.0, 10.0, &pk, &at, NULL, &dg)) {
			ok(0, "peak");
			return;
		}
		double want = amp * hypot(re[outs[k]], im[outs[k]]);
		worst = fmax(worst, fabs(pk - want) / want);
	}
	ok(worst < 3e-4,
	   "sine under the left wheels: simulated amplitudes of roll, defl3, "
	   "pitch_acc, tyre2 = |response| (worst %.2g)",
	   worst);
	isd_run_free(run);
	isd_tracks_fini(&tr);
	isd_road_unref(sl);
	isd_road_unref(flat);
	isd_net_unref(sf);
	isd_net_unref(sr);
}

/* The ISO 8608 pair: rho = 1 shares the road, rho = 0 is the second
 * seed, and a partial rho is exactly rho zL + sqrt(1 - rho^2) zI. */
static void test_tracks(void)
{
	struct isd_tracks t1, t0, th;
	struct isd_road *zl, *zi;
	double gd = 256e-6, rho = 0.6;
	uint64_t seed = 7;
	if (isd_tracks_iso8608(gd, seed, 0.011, 2.83, 100, 1.0, &t1, &dg) ||
	    isd_tracks_iso8608(gd, seed, 0.011, 2.83, 100, 0.0, &t0, &dg) ||
	    isd_tracks_iso8608(gd, seed, 0.011, 2.83, 100, rho, &th, &dg) ||
	    isd_road_iso8608_gd(gd, seed, 0.011, 2.83, 100, &zl, &dg) ||
	    isd_road_iso8608_gd(gd, seed ^ ISD_TRACKS_SEED_MIX, 0.011, 2.83, 100, &zi, &dg)) {
		ok(0, "tracks: %s", dg.msg);
		return;
	}
	ok(t1.left == t1.right, "rho = 1: one road under both tracks");
	double e0 = 0, eh = 0, sz = 0;
	for (int i = 0; i < 500; ++i) {
		double x = 0.37 * i, l = isd_road_height(zl, 1, x), m = isd_road_height(zi, 1, x);
		sz = fmax(sz, fabs(l));
		e0 = fmax(e0, fabs(isd_road_height(t0.left, 1, x) - l) +
		                      fabs(isd_road_height(t0.right, 1, x) - m));
		eh = fmax(eh, fabs(isd_road_height(th.left, 1, x) - l) +
		                      fabs(isd_road_height(th.right, 1, x) - rho * l -
		                           sqrt(1 - rho * rho) * m));
	}
	ok(e0 <= 1e-12 * sz && eh <= 1e-12 * sz,
	   "rho = 0: the seed and the mixed seed; rho = 0.6: 0.6 zL + 0.8 zI (%.2g, %.2g of %.3g "
	   "m)",
	   e0, eh, sz);
	struct isd_tracks bad;
	isd_diag_clear(&dg);
	is_int(isd_tracks_iso8608(gd, seed, 0.011, 2.83, 100, 1.5, &bad, &dg), ISD_E_ARG,
	       "rho = 1.5 rejected");
	ok(strstr(dg.msg, "rho") != NULL, "... naming rho (%s)", dg.msg);
	isd_diag_clear(&dg);
	is_int(isd_tracks_init(&bad, zl, NULL, &dg), ISD_E_ARG, "a pair needs both roads");
	isd_tracks_fini(&bad);
	isd_tracks_fini(&t1);
	isd_tracks_fini(&t0);
	isd_tracks_fini(&th);
	isd_road_unref(zl);
	isd_road_unref(zi);
}

/* A long simulation on an independent ISO 8608 pair (class C mean, 300
 * harmonics each over 0.005..10 cycles/m, 0.1..200 Hz at 20 m/s, so the
 * band holds every mode) against the exact RMS with kappa = Gd(n0) n0^2/2
 * and rho = 0 (PHYSICS.md §4.2).  The RMS of one realisation differs from
 * the expectation: the random left/right phase differences at each
 * harmonic (about 1/sqrt(number of harmonics in a mode's band), some 5-10
 * % per output) and the leakage between harmonics over 95 s; seeds 1-4
 * gave errors up to 15 %, seed 1 up to 6 %.  Tolerance 20 %: it catches a
 * missing factor sqrt 2, a wrong track or delay, not fine errors (the
 * quadrature test does those). */
static void test_iso_sim(void)
{
	struct isd_net *s = strut_conventional(25e3, 1800, &dg);
	struct isd_full f = {.ms = 1380,
	                     .Ix = 440,
	                     .Iy = 2440,
	                     .a = 1.25,
	                     .b = 1.51,
	                     .track = 1.52,
	                     .mu = {40, 42, 35, 37},
	                     .kt = {2e5, 1.9e5, 1.8e5, 1.7e5},
	                     .strut = {s, s, s, s}};
	double gd = 256e-6, kappa = gd * ISD_ISO8608_N0 * ISD_ISO8608_N0 / 2, V = 20;
	struct isd_tracks tr;
	struct full_rms_out fj;
	struct isd_run *run;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 100, 2e-3);
	if (!s || isd_tracks_iso8608(gd, 1, 0.005, 10, 300, 0.0, &tr, &dg) ||
	    full_rms(&f, V, kappa, 0, &fj, &dg) || isd_sim_full(&f, &tr, V, &o, &run, &dg)) {
		ok(0, "iso simulation: %s", dg.msg);
		return;
	}
	const int outs[] = {ISD_FOUT_ACC,   ISD_FOUT_PITCH_ACC, ISD_FOUT_ROLL_ACC,
	                    ISD_FOUT_DEFL1, ISD_FOUT_TYRE3,     ISD_FOUT_PITCH};
	double worst = 0;
	for (int k = 0; k < 6; ++k) {
		double r;
		if (isd_run_rms(run, (size_t)outs[k], 5, NAN, &r, &dg)) {
			ok(0, "run rms");
			return;
		}
		worst = fmax(worst, fabs(r / fj.J[outs[k]] - 1));
	}
	ok(worst < 0.2,
	   "100 s on an independent ISO pair: rms of acc, pitch_acc, roll_acc, defl1, "
	   "tyre3, pitch within 20 %% of the exact two-track rms (worst %.3f)",
	   worst);
	isd_run_free(run);
	isd_tracks_fini(&tr);
	isd_net_unref(s);
}

static void test_errors(void)
{
	struct isd_net *st = strut_conventional(20e3, 1500, &dg);
	struct isd_full f = {.ms = 1200,
	                     .Ix = 400,
	                     .Iy = 2000,
	                     .a = 1.1,
	                     .b = 1.5,
	                     .track = 1.5,
	                     .mu = {40, 40, 38, 38},
	                     .kt = {2e5, 2e5, 2e5, 2e5},
	                     .strut = {st, st, st, st}};
	isd_diag_clear(&dg);
	is_int(isd_full_check(&f, &dg), ISD_OK, "a good car passes");
	f.Ix = -1;
	isd_diag_clear(&dg);
	is_int(isd_full_check(&f, &dg), ISD_E_ARG, "negative roll inertia rejected");
	ok(strstr(dg.msg, "Ix") != NULL, "message names Ix (%s)", dg.msg);
	f.Ix = 400;
	f.track = 0;
	isd_diag_clear(&dg);
	is_int(isd_full_check(&f, &dg), ISD_E_ARG, "zero track rejected");
	ok(strstr(dg.msg, "track") != NULL, "message names the track (%s)", dg.msg);
	f.track = 1.5;
	f.mu[2] = NAN;
	isd_diag_clear(&dg);
	is_int(isd_full_check(&f, &dg), ISD_E_ARG, "NaN unsprung mass rejected");
	ok(strstr(dg.msg, "mu[3]") && strstr(dg.msg, "rear-left"), "message names mu[3] (%s)",
	   dg.msg);
	f.mu[2] = 38;
	f.strut[1] = NULL;
	isd_diag_clear(&dg);
	is_int(isd_full_check(&f, &dg), ISD_E_ARG, "missing strut rejected");
	ok(strstr(dg.msg, "corner 2") != NULL, "message names corner 2 (%s)", dg.msg);
	f.strut[1] = st;
	struct full_rms_out j;
	isd_diag_clear(&dg);
	is_int(full_rms(&f, 20, 5e-7, 2.0, &j, &dg), ISD_E_ARG, "rms: rho = 2 rejected");
	isd_diag_clear(&dg);
	is_int(full_rms(&f, 0, 5e-7, 0, &j, &dg), ISD_E_ARG, "rms: speed 0 rejected");
	struct isd_tracks none = {0};
	struct isd_run *run;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 1, 1e-3);
	isd_diag_clear(&dg);
	is_int(isd_sim_full(&f, &none, 20, &o, &run, &dg), ISD_E_ARG, "simulate without tracks");
	struct isd_table *t;
	double ws[] = {1, 10, 100};
	if (full_modes(&f, &t, &dg)) {
		ok(0, "modes: %s", dg.msg);
		return;
	}
	ok(t->nrow == 7 && strcmp(t->cols[0].str[0], "oscillatory") == 0,
	   "modes table: heave, pitch, roll and four wheel-hop modes (%zu rows)", t->nrow);
	isd_table_free(t);
	if (full_response(&f, 20, FIN_LEFT, ws, 3, &t, &dg)) {
		ok(0, "response: %s", dg.msg);
		return;
	}
	ok(t->nrow == 3 && isd_table_find(t, "roll_acc_phase") >= 0 && t->ncol == 2 + 28,
	   "response table: w, f, magnitude and phase of 14 outputs");
	isd_table_free(t);
	isd_net_unref(st);
}

int main(void)
{
	struct isd_net *c = strut_conventional(20e3, 1500, &dg), *c2 = strut_conventional(17e3, 1300, &dg);
	struct isd_net *s = strut_two_stage(19e3, 897, 10e3, 153, 1194, &dg);
	test_symmetric(c, c2, 0, "k||c");
	test_symmetric(s, c2, 0, "two-stage ISD front");
	test_symmetric(s, s, 120, "two-stage ISD, ct > 0");
	test_rms_quadrature();
	test_inputs_sim();
	test_tracks();
	test_iso_sim();
	test_errors();
	isd_net_unref(c);
	isd_net_unref(c2);
	isd_net_unref(s);
	return done_testing();
}
