/* Unit tests of the two readings of Ls in the six-motion vehicle
 * (vehicle.h, "Two readings of Ls"): the paper's heave-pitch terms with
 * zs at R against a hand-derived heave-pitch problem; Ls = 0 makes the
 * readings one model; zs at R with a, e is the body reading with a - Ls,
 * e + Ls; the static shares and the refusal of a centre of mass outside
 * the wheelbase.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "model_analyses.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/network.h"
#include "isd/sim.h"
#include "isd/vehicle.h"
#include "tap.h"

static struct isd_diag dg;

/* The hand case: left-right symmetric, H = Ixz = 0 (no horizontal
 * coupling), pure springs, no tyre damping. */
#define MS  1000.0
#define IY  1500.0
#define LS  0.3
#define AA  1.2
#define EE  1.4
#define MUF 40.0
#define MUR 35.0
#define KF  25e3
#define KR  22e3
#define KT  200e3

/* The heave-pitch problem, derived from the energies with zs and the
 * nose-up pitch theta at R, the body's centre of mass at x = Ls (its heave
 * zs + Ls theta), zf, zr the heave of both front / both rear wheels:
 *   2T = ms (zs' + Ls theta')^2 + Iy theta'^2 + 2 muf zf'^2 + 2 mur zr'^2
 *   2V = 2 kf (zs + a theta - zf)^2 + 2 kr (zs - e theta - zr)^2
 *        + 2 kt zf^2 + 2 kt zr^2.
 * At frequency w (lambda = w^2) a front wheel's equation
 *   (kf + kt - muf lambda) zf = kf (zs + a theta)
 * leaves the body a front corner stiffness
 *   Kf(lambda) = kf (kt - muf lambda) / (kf + kt - muf lambda),
 * Kr alike, and the body's two equations (the paper's ms (zs'' - Ls
 * theta'') = FZ and its ms Ls^2 in the pitch inertia, in nose-up theta):
 *   | 2 (Kf + Kr) - lambda ms          2 (Kf a - Kr e) - lambda ms Ls      | (zs)
 *   | 2 (Kf a - Kr e) - lambda ms Ls   2 (Kf a^2 + Kr e^2)                 | (th) = 0.
 *   |                                    - lambda (Iy + ms Ls^2)           |
 * Its determinant times (kf + kt - muf lambda)(kr + kt - mur lambda) is
 * the quartic in lambda whose roots are the four pitch-plane natural
 * frequencies (body heave, body pitch, front and rear wheel hop). */
static double heave_pitch_det(double lambda)
{
	double df = KF + KT - MUF * lambda, dr = KR + KT - MUR * lambda;
	double kf = KF * (KT - MUF * lambda) / df, kr = KR * (KT - MUR * lambda) / dr;
	double zz = 2 * (kf + kr) - lambda * MS;
	double zt = 2 * (kf * AA - kr * EE) - lambda * MS * LS;
	double tt = 2 * (kf * AA * AA + kr * EE * EE) - lambda * (IY + MS * LS * LS);
	return (zz * tt - zt * zt) * df * dr;
}

/* The roots of heave_pitch_det in lambda, by a scan on a geometric grid
 * and bisection; returns how many (at most cap). */
static size_t heave_pitch_roots(double *w, size_t cap)
{
	size_t n = 0;
	double lo = 1e-2, prev = heave_pitch_det(lo);
	for (int g = 1; g <= 200000 && n < cap; ++g) {
		double hi = 1e-2 * pow(1e7, g / 200000.0), cur = heave_pitch_det(hi);
		if ((prev < 0) != (cur < 0)) {
			double a = lo, b = hi, fa = prev;
			for (int it = 0; it < 200; ++it) {
				double c = 0.5 * (a + b), fc = heave_pitch_det(c);
				if ((fc < 0) == (fa < 0)) {
					a = c;
					fa = fc;
				} else {
					b = c;
				}
			}
			w[n++] = sqrt(0.5 * (a + b));
		}
		lo = hi;
		prev = cur;
	}
	return n;
}

/* The hand case as a vehicle (struts: new references, released by
 * isd_vehicle_fini). */
static bool hand_vehicle(struct isd_vehicle *v, enum isd_zs_at at)
{
	memset(v, 0, sizeof *v);
	v->ms = MS;
	v->mu[0] = v->mu[1] = MUF;
	v->mu[2] = v->mu[3] = MUR;
	v->m = MS + 2 * MUF + 2 * MUR;
	v->Ix = 400;
	v->Iy = IY;
	v->Iz = 1600;
	v->I = 2000;
	v->Ls = LS;
	v->a = AA;
	v->e = EE;
	v->d = 0.75;
	for (int i = 0; i < 4; ++i)
		v->kt[i] = KT;
	v->zs_at = at;
	if (isd_net_spring(KF, &v->strut[0], &dg) || isd_net_spring(KR, &v->strut[2], &dg))
		return false;
	v->strut[1] = isd_net_ref(v->strut[0]);
	v->strut[3] = isd_net_ref(v->strut[2]);
	return true;
}

/* Largest relative distance from each w[i] to the nearest natural
 * frequency among the modes. */
static double nearest(const double *w, size_t nw, const struct isd_mode *m, size_t n)
{
	double worst = 0;
	for (size_t i = 0; i < nw; ++i) {
		double best = INFINITY;
		for (size_t j = 0; j < n; ++j)
			best = fmin(best, fabs(m[j].wn - w[i]) / w[i]);
		worst = fmax(worst, best);
	}
	return worst;
}

static void test_hand_case(void)
{
	double w[8];
	size_t nw = heave_pitch_roots(w, 8);
	is_int((long)nw, 4, "four pitch-plane roots of the hand-derived problem");
	if (nw == 4)
		printf("# hand: %.6f %.6f %.6f %.6f rad/s\n", w[0], w[1], w[2], w[3]);
	struct isd_vehicle v;
	if (!hand_vehicle(&v, ISD_ZS_AT_R)) {
		ok(0, "networks");
		return;
	}
	struct isd_mode m[64];
	size_t n = 0;
	isd_diag_clear(&dg);
	is_int(vehicle_poles(&v, m, 64, &n, &dg), ISD_OK, "poles: %s", dg.msg);
	is_int((long)n, 7, "seven modes (four pitch-plane, three roll-plane)");
	double d = nearest(w, nw, m, n);
	ok(d < 1e-9,
	   "zs at R: the four pitch-plane frequencies are the hand problem's (%.2g, tol 1e-9)", d);
	bool undamped = true;
	for (size_t j = 0; j < n; ++j)
		undamped &= fabs(m[j].re) <= 1e-9 * m[j].wn;
	ok(undamped, "no damping: every pole on the imaginary axis");
	/* the body reading leaves out ms Ls and ms Ls^2: it must differ */
	v.zs_at = ISD_ZS_AT_BODY;
	is_int(vehicle_poles(&v, m, 64, &n, &dg), ISD_OK, "poles, zs at the body");
	d = nearest(w, 2, m, n);
	ok(d > 1e-3, "zs at the body: heave and pitch differ from the R problem (%.2g)", d);
	isd_vehicle_fini(&v);
}

static bool same(const double *x, const double *y, size_t n)
{
	for (size_t i = 0; i < n; ++i)
		if (x[i] != y[i])
			return false;
	return true;
}

/* With Ls = 0 the readings are one model, to the last bit. */
static void test_ls_zero(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	v.Ls = 0;
	struct isd_sim_model mb, mr;
	v.zs_at = ISD_ZS_AT_BODY;
	bool built = !isd_vehicle_sim_model(&v, &mb, &dg);
	v.zs_at = ISD_ZS_AT_R;
	built = !isd_vehicle_sim_model(&v, &mr, &dg) && built;
	ok(built, "both models");
	if (built) {
		size_t n = mb.n, p = mb.p, k = mb.m;
		ok(mr.n == n && mr.p == p && mr.m == k && same(mb.A, mr.A, n * n) &&
		           same(mb.Bz, mr.Bz, n * k) && same(mb.Bw, mr.Bw, n * k) &&
		           same(mb.C, mr.C, p * n) && same(mb.Dz, mr.Dz, p * k) &&
		           same(mb.Dw, mr.Dw, p * k),
		   "Ls = 0: zs at R and at the body give identical matrices");
	}
	isd_sim_model_fini(&mb);
	isd_sim_model_fini(&mr);
	isd_vehicle_fini(&v);
}

/* Zero the road columns of the right corners (inputs 1 and 2): a road
 * under the left wheels only, so that roll is excited. */
static void left_only(struct isd_sim_model *md)
{
	for (size_t k = 1; k <= 2; ++k) {
		memset(md->Bz + k * md->n, 0, md->n * sizeof(double));
		memset(md->Bw + k * md->n, 0, md->n * sizeof(double));
		memset(md->Dz + k * md->p, 0, md->p * sizeof(double));
		memset(md->Dw + k * md->p, 0, md->p * sizeof(double));
	}
}

/* zs at R with a, e is the body reading with a - Ls, e + Ls, its zs
 * moved by Ls theta: the same modes, the same outputs but zs and acc,
 * and zs_R = zs_body - Ls pitch (the paper's data: H, Ixz, the ISD
 * struts, Ls = 0.12 m). */
static void test_equivalent(void)
{
	struct isd_vehicle vr, vb;
	if (isd_vehicle_paper_data(&vr, true, true, &dg) ||
	    isd_vehicle_paper_data(&vb, true, true, &dg)) {
		ok(0, "paper data");
		return;
	}
	vr.zs_at = ISD_ZS_AT_R;
	vb.a = vr.a - vr.Ls;
	vb.e = vr.e + vr.Ls;
	struct isd_mode mr[64], mb[64];
	size_t nr = 0, nb = 0;
	bool good = !vehicle_poles(&vr, mr, 64, &nr, &dg) &&
	            !vehicle_poles(&vb, mb, 64, &nb, &dg) && nr == nb;
	double worst = good ? 0 : INFINITY;
	for (size_t i = 0; good && i < nr; ++i)
		worst = fmax(worst, hypot(mr[i].re - mb[i].re, mr[i].im - mb[i].im) / mb[i].wn);
	ok(worst < 1e-9, "the same modes as the body reading with a - Ls, e + Ls (%.2g, tol 1e-9)",
	   worst);

	struct isd_sim_model sr, sb;
	if (isd_vehicle_sim_model(&vr, &sr, &dg) || isd_vehicle_sim_model(&vb, &sb, &dg)) {
		ok(0, "models");
		isd_vehicle_fini(&vr);
		isd_vehicle_fini(&vb);
		return;
	}
	left_only(&sr);
	left_only(&sb);
	double *wr = malloc(isd_sim_model_freq_work(sr.n) * sizeof *wr);
	double *wb = malloc(isd_sim_model_freq_work(sb.n) * sizeof *wb);
	/* per output: largest difference over the grid against its largest
	 * gain (zs, acc against R's expected value) */
	double rr[ISD_VOUT_N], ir[ISD_VOUT_N], rb[ISD_VOUT_N], ib[ISD_VOUT_N];
	double dmax[ISD_VOUT_N] = {0}, hmax[ISD_VOUT_N] = {0};
	bool computed = wr && wb;
	for (int g = 0; g < 60 && computed; ++g) {
		double w = 0.5 * pow(10, 2.5 * g / 59.0);
		computed = isd_sim_model_freq(&sr, 15, w, rr, ir, wr) &&
		           isd_sim_model_freq(&sb, 15, w, rb, ib, wb);
		for (int o = 0; o < ISD_VOUT_N && computed; ++o) {
			double er = rb[o], ei = ib[o];
			if (o == ISD_VOUT_ZS || o == ISD_VOUT_ACC) {
				int t = o == ISD_VOUT_ZS ? ISD_VOUT_PITCH : ISD_VOUT_PITCH_ACC;
				er -= vr.Ls * rb[t];
				ei -= vr.Ls * ib[t];
			}
			dmax[o] = fmax(dmax[o], hypot(rr[o] - er, ir[o] - ei));
			hmax[o] = fmax(hmax[o], hypot(er, ei));
		}
	}
	double derr = computed ? 0 : INFINITY, dzs = derr, dacc = derr;
	for (int o = 0; o < ISD_VOUT_N && computed; ++o) {
		double e = dmax[o] / hmax[o];
		if (o == ISD_VOUT_ZS)
			dzs = e;
		else if (o == ISD_VOUT_ACC)
			dacc = e;
		else
			derr = fmax(derr, e);
	}
	ok(derr < 1e-8,
	   "pitch, roll, deflections, tyre loads, yaw, lat/lon acc equal (%.2g, tol 1e-8)", derr);
	ok(dzs < 1e-8 && dacc < 1e-8,
	   "zs and acc are R's: the body's minus Ls pitch (%.2g %.2g, tol 1e-8)", dzs, dacc);
	free(wr);
	free(wb);
	isd_sim_model_fini(&sr);
	isd_sim_model_fini(&sb);
	isd_vehicle_fini(&vr);
	isd_vehicle_fini(&vb);
}

static void test_check(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, false, &dg)) {
		ok(0, "paper data");
		return;
	}
	v.zs_at = ISD_ZS_AT_R;
	struct isd_vehicle_report rep;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, &rep, &dg), ISD_OK, "zs at R accepted");
	/* the body's centre of mass a - Ls behind the front axle: the front
	 * share ms (e + Ls) / (2 (a + e)) on a passive strut of 19 kN/m */
	double sf = 1342 * (1.252 + 0.12) / (2 * 2.471) * 9.80665 / 19e3;
	double sr = 1342 * (1.219 - 0.12) / (2 * 2.471) * 9.80665 / 14.7e3;
	is_rel(rep.sag[0], sf, 1e-12, "front sag with the centre of mass Ls ahead of R (%.3f m)",
	       sf);
	is_rel(rep.sag[3], sr, 1e-12, "rear sag (%.3f m)", sr);
	v.Ls = 1.3;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, NULL, &dg), ISD_E_ARG,
	       "centre of mass ahead of the front axle");
	is_str(dg.msg,
	       "vehicle: with zs at R the body's centre of mass, Ls ahead of R, must lie between "
	       "the axles: Ls must be between -e and a (got Ls = 1.3 m, a = 1.219 m, e = 1.252 m)",
	       "the refusal names Ls, a, e");
	v.zs_at = ISD_ZS_AT_BODY;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, NULL, &dg), ISD_OK,
	       "zs at the body: Ls is a horizontal offset only, any finite value");
	v.zs_at = (enum isd_zs_at)7;
	isd_diag_clear(&dg);
	is_int(isd_vehicle_check(&v, NULL, &dg), ISD_E_ARG, "unknown zs_at refused");
	is_str(isd_zs_at_name(ISD_ZS_AT_R), "R", "name of the R reading");
	isd_vehicle_fini(&v);
}

int main(void)
{
	test_hand_case();
	test_ls_zero();
	test_equivalent();
	test_check();
	return done_testing();
}
