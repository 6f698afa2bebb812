/* Unit tests of the rigid-body assembler (body.h): the half car, full car
 * and six-motion vehicle against frozen copies of their former assemblers
 * (ref_assemblers.h) over many cars; the invariants (L A = 0, A V0 = 0,
 * L Bw = -s, L V0 nonsingular); the quarter car as a body against its
 * transfer functions (the polynomial route of quarter.h); a three-axle
 * truck built from one coordinate description; bad descriptions refused.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/body.h"
#include "isd/full.h"
#include "isd/half.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/vehicle.h"
#include "ref_assemblers.h"
#include "tap.h"

static struct isd_diag dg;

/* ---- struts ---- */

enum strut_kind {
	S_KC,  /* k || c */
	S_KCB, /* k || c || b */
	S_TWO, /* k1 || c1 in series with k2 || b || c2 (the vehicle paper's) */
	S_C,   /* a damper alone: no static stiffness */
	S_BC,  /* an inerter in series with a damper: no static stiffness */
	S_N
};
static const char *const strut_name[S_N] = {"k||c", "k||c||b", "two-stage", "c", "b-c"};

static struct isd_net *par(struct isd_net *a, struct isd_net *b, struct isd_net *c)
{
	struct isd_net *e[3] = {a, b, c}, *out = NULL;
	if (isd_net_parallel(e, c ? 3 : 2, &out, &dg))
		out = NULL;
	for (int i = 0; i < 3; ++i)
		isd_net_unref(e[i]);
	return out;
}

static struct isd_net *ser(struct isd_net *a, struct isd_net *b)
{
	struct isd_net *e[2] = {a, b}, *out = NULL;
	if (isd_net_series(e, 2, &out, &dg))
		out = NULL;
	isd_net_unref(a);
	isd_net_unref(b);
	return out;
}

static struct isd_net *K(double k)
{
	struct isd_net *n = NULL;
	return isd_net_spring(k, &n, &dg) ? NULL : n;
}
static struct isd_net *Cd(double c)
{
	struct isd_net *n = NULL;
	return isd_net_damper(c, &n, &dg) ? NULL : n;
}
static struct isd_net *B(double b)
{
	struct isd_net *n = NULL;
	return isd_net_inerter(b, &n, &dg) ? NULL : n;
}

/* Strut of a kind, its numbers scaled by f so that corners differ. */
static struct isd_net *strut(enum strut_kind kind, double f)
{
	switch (kind) {
	case S_KC: return par(K(20e3 * f), Cd(1.5e3 * f), NULL);
	case S_KCB: return par(K(22e3 * f), Cd(1.2e3 * f), B(180 * f));
	case S_TWO:
		return ser(par(K(19e3 * f), Cd(0.897e3 * f), NULL),
		           par(K(10e3 * f), B(153 * f), Cd(1.194e3 * f)));
	case S_C: return Cd(1.8e3 * f);
	case S_BC: return ser(B(250 * f), Cd(2.1e3 * f));
	default: return NULL;
	}
}

/* ---- comparison ---- */

/* Largest |a - b| over count entries relative to the largest |b|; 0 when
 * both are zero, INFINITY when b is zero and a is not. */
static double rel_diff(const double *a, const double *b, size_t count)
{
	double d = 0, big = 0;
	for (size_t i = 0; i < count; ++i) {
		d = fmax(d, fabs(a[i] - b[i]));
		big = fmax(big, fabs(b[i]));
	}
	if (d == 0)
		return 0;
	return big > 0 ? d / big : INFINITY;
}

/* The new model against the frozen one: every matrix entry to 1e-12 of
 * the matrix's largest entry (the same arithmetic: the assembler keeps
 * the former loops, so only the order of a few sums may differ; a modelling
 * error is of order one), lags exactly, tracks as want_track. */
static void compare(const char *what, const struct isd_sim_model *md,
                    const struct isd_sim_model *ref, const unsigned *want_track)
{
	if (!ok(md->n == ref->n && md->p == ref->p && md->m == ref->m,
	        "%s: sizes %zu %zu %zu as the frozen assembler", what, md->n, md->p, md->m)) {
		printf("#   frozen %zu %zu %zu\n", ref->n, ref->p, ref->m);
		return;
	}
	size_t n = md->n, p = md->p, m = md->m;
	const double d[6] = {rel_diff(md->A, ref->A, n * n),   rel_diff(md->Bz, ref->Bz, n * m),
	                     rel_diff(md->Bw, ref->Bw, n * m), rel_diff(md->C, ref->C, p * n),
	                     rel_diff(md->Dz, ref->Dz, p * m), rel_diff(md->Dw, ref->Dw, p * m)};
	static const char *const nm[6] = {"A", "Bz", "Bw", "C", "Dz", "Dw"};
	bool same = true;
	for (int i = 0; i < 6; ++i)
		if (!(d[i] <= 1e-12)) {
			printf("#   %s differs by %g of its largest entry\n", nm[i], d[i]);
			same = false;
		}
	for (size_t k = 0; k < m; ++k) {
		if (md->lag[k] != ref->lag[k] || md->track[k] != want_track[k]) {
			printf("#   input %zu: lag %g track %u, want lag %g track %u\n", k + 1,
			       md->lag[k], md->track[k], ref->lag[k], want_track[k]);
			same = false;
		}
	}
	for (size_t o = 0; o < p; ++o)
		same = same && strcmp(md->names[o], ref->names[o]) == 0 &&
		       memcmp(&md->dims[o], &ref->dims[o], sizeof md->dims[o]) == 0;
	ok(same, "%s: A, Bz, Bw, C, Dz, Dw, lags, tracks, names as the frozen assembler", what);
}

/* ---- invariants ---- */

/* L A = 0, A V0 = 0 (each to 1e-12 of the sum of the magnitudes of its
 * terms: rounding), L Bw = -s with s the L row on the deflections, L V0
 * nonsingular (r = 1 here: its entry away from 0). */
static void check_invariants(const char *what, const struct isd_sim_model *md, const double *s)
{
	size_t n = md->n, r = md->r, m = md->m;
	if (!is_int((long)r, 1, "%s: one invariant", what))
		return;
	double worst_la = 0, worst_av = 0, worst_s = 0, lv = 0;
	for (size_t j = 0; j < n; ++j) {
		double t = 0, mag = 0;
		for (size_t x = 0; x < n; ++x) {
			t += md->L[x] * md->A[x + j * n];
			mag += fabs(md->L[x] * md->A[x + j * n]);
		}
		worst_la = fmax(worst_la, fabs(t) / (mag > 0 ? mag : 1));
		double u = 0, mg = 0;
		for (size_t x = 0; x < n; ++x) {
			u += md->A[j + x * n] * md->V0[x];
			mg += fabs(md->A[j + x * n] * md->V0[x]);
		}
		worst_av = fmax(worst_av, fabs(u) / (mg > 0 ? mg : 1));
		lv += md->L[j] * md->V0[j];
	}
	for (size_t k = 0; k < m; ++k) {
		double t = 0;
		for (size_t x = 0; x < n; ++x)
			t += md->L[x] * md->Bw[x + k * n];
		worst_s = fmax(worst_s,
		               fabs(t + s[k]) + fabs(md->L[k] - s[k]) + fabs(md->L[m + k] - s[k]));
	}
	ok(worst_la <= 1e-12, "%s: L A = 0 (worst %g of its terms)", what, worst_la);
	ok(worst_av <= 1e-12, "%s: A V0 = 0 (worst %g of its terms)", what, worst_av);
	ok(worst_s <= 1e-14, "%s: L = (s, s, 0) and L Bw = -s (off by %g)", what, worst_s);
	ok(fabs(lv) > 1e-12, "%s: L V0 = %g is nonsingular", what, lv);
}

/* ---- the three models against their frozen assemblers ---- */

static void half_cars(void)
{
	int count = 0;
	for (int sf = 0; sf < S_N; ++sf)
		for (int sr = 0; sr < S_N; ++sr)
			for (int tyre = 0; tyre < 2; ++tyre) {
				struct isd_half h = {.ms = 690,
				                     .Iy = 1222,
				                     .a = 1.3,
				                     .b = 1.5,
				                     .mu_f = 40,
				                     .mu_r = 45,
				                     .kt_f = 200e3,
				                     .kt_r = 180e3,
				                     .ct_f = tyre ? 150 : 0,
				                     .ct_r = tyre ? 90 : 0};
				h.strut_f = strut((enum strut_kind)sf, 1.0);
				h.strut_r = strut((enum strut_kind)sr, 0.8);
				struct isd_sim_model md, ref;
				char what[96];
				snprintf(what, sizeof what, "half car %s / %s%s", strut_name[sf],
				         strut_name[sr], tyre ? ", tyre damping" : "");
				if (isd_half_sim_model(&h, &md, &dg) == ISD_OK) {
					if (ref_half_sim_model(&h, &ref, &dg) == ISD_OK) {
						static const unsigned tr[2] = {0, 0};
						compare(what, &md, &ref, tr);
						ok(md.r == 0, "%s: no invariant", what);
						++count;
					}
					isd_sim_model_fini(&ref);
				}
				isd_sim_model_fini(&md);
				isd_net_unref(h.strut_f);
				isd_net_unref(h.strut_r);
			}
	is_int(count, 2 * S_N * S_N, "every half car built (%s)", dg.msg);
}

static void full_car(const struct isd_full *car, const char *what)
{
	struct isd_sim_model md, ref;
	if (!ok(isd_full_sim_model(car, &md, &dg) == ISD_OK, "%s: built (%s)", what, dg.msg))
		return;
	if (ref_full_sim_model(car, &ref, &dg) == ISD_OK) {
		static const unsigned tr[4] = {0, 1, 0, 1};
		static const double warp[4] = {1, -1, -1, 1};
		compare(what, &md, &ref, tr);
		check_invariants(what, &md, warp);
	}
	isd_sim_model_fini(&ref);
	isd_sim_model_fini(&md);
}

static void full_cars(void)
{
	for (int s0 = 0; s0 < S_N; ++s0)
		for (int tyre = 0; tyre < 2; ++tyre) {
			struct isd_full car = {.ms = 1450,
			                       .Ix = 460,
			                       .Iy = 2160,
			                       .a = 1.05,
			                       .b = 1.62,
			                       .track = 1.52,
			                       .mu = {40, 42, 35, 37},
			                       .kt = {190e3, 195e3, 170e3, 175e3}};
			for (int i = 0; i < 4; ++i) {
				car.ct[i] = tyre ? 100 + 20 * i : 0;
				/* every kind at every corner as s0 runs */
				car.strut[i] =
				        strut((enum strut_kind)((s0 + i) % S_N), 1.0 - 0.1 * i);
			}
			char what[96];
			snprintf(what, sizeof what, "full car from %s%s", strut_name[s0],
			         tyre ? ", tyre damping" : "");
			full_car(&car, what);
			for (int i = 0; i < 4; ++i)
				isd_net_unref(car.strut[i]);
		}
}

/* The vehicle with Ls = 0: its mass matrix is its own (vehicle.c), and
 * what it makes of the paper's Ls terms is a modelling matter outside the
 * assembler; H and Ixz keep the couplings to X, Y and yaw. */
static void vehicle(const struct isd_vehicle *v, const char *what)
{
	struct isd_sim_model md, ref;
	if (!ok(isd_vehicle_sim_model(v, &md, &dg) == ISD_OK, "%s: built (%s)", what, dg.msg))
		return;
	if (ref_vehicle_sim_model(v, &ref, &dg) == ISD_OK) {
		/* corners 1, 4 on the left track, 2, 3 on the right (the frozen
		 * model gave each corner its own) */
		static const unsigned tr[4] = {0, 1, 1, 0};
		static const double warp[4] = {1, -1, 1, -1};
		compare(what, &md, &ref, tr);
		check_invariants(what, &md, warp);
	}
	isd_sim_model_fini(&ref);
	isd_sim_model_fini(&md);
}

static void vehicles(void)
{
	for (int isd = 0; isd < 2; ++isd) {
		struct isd_vehicle v;
		if (isd_vehicle_paper_data(&v, true, isd, &dg))
			continue;
		v.Ls = 0;
		vehicle(&v, isd ? "paper vehicle, ISD struts" : "paper vehicle, passive struts");
		isd_vehicle_fini(&v);
	}
	for (int s0 = 0; s0 < S_N; ++s0) {
		struct isd_vehicle v;
		if (isd_vehicle_paper_data(&v, true, false, &dg))
			continue;
		isd_vehicle_fini(&v);
		v.Ls = 0;
		v.H = 0.11;
		v.mu[0] = 85;
		v.mu[3] = 75;
		for (int i = 0; i < 4; ++i) {
			v.ct[i] = s0 % 2 ? 80 + 10 * i : 0;
			v.strut[i] = strut((enum strut_kind)((s0 + i) % S_N), 1.0 + 0.05 * i);
		}
		char what[96];
		snprintf(what, sizeof what, "vehicle from %s%s", strut_name[s0],
		         s0 % 2 ? ", tyre damping" : "");
		vehicle(&v, what);
		for (int i = 0; i < 4; ++i)
			isd_net_unref(v.strut[i]);
	}
}

static double peak(const struct isd_run *r, const char *name)
{
	long k = isd_run_find(r, name);
	if (k < 0)
		return NAN;
	const double *y = isd_run_col(r, (size_t)k);
	double m = 0;
	for (size_t i = 0; i < r->n; ++i)
		m = fmax(m, fabs(y[i]));
	return m;
}

/* The vehicle's model reads the left road at corners 1, 4 and the right
 * one at 2, 3; simulating by corners gives each corner its own: a road
 * under corner 3 alone must load tyre 3 most. */
static void vehicle_corner_roads(void)
{
	struct isd_vehicle v;
	if (isd_vehicle_paper_data(&v, true, true, &dg))
		return;
	struct isd_road *roads[4] = {NULL};
	const double amp = 0.01, f = 2, ph = 0;
	bool made = true;
	for (int i = 0; i < 4; ++i)
		made = made &&
		       (i == 2 ? isd_road_sines(&amp, &f, &ph, 1, ISD_ROAD_TIME, &roads[i], &dg)
		               : isd_road_step(0, 0, ISD_ROAD_SPACE, &roads[i], &dg)) == ISD_OK;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 2, 1e-2);
	struct isd_run *r = NULL;
	if (ok(made && isd_sim_vehicle_corners(&v, roads, 15, &o, &r, &dg) == ISD_OK,
	       "vehicle simulated on a road under corner 3 alone (%s)", dg.msg)) {
		double t2 = peak(r, "tyre2"), t3 = peak(r, "tyre3");
		ok(t3 > 100 && t3 > 2 * t2,
		   "corner 3 reads its own road: tyre3 peak %g N, tyre2 %g N", t3, t2);
	}
	isd_run_free(r);
	for (int i = 0; i < 4; ++i)
		isd_road_unref(roads[i]);
	isd_vehicle_fini(&v);
}

/* A strut without static stiffness carries the warp: V0 is the unit
 * vector on the first such strut's deflection. */
static void soft_warp(void)
{
	struct isd_full car = {.ms = 1450,
	                       .Ix = 460,
	                       .Iy = 2160,
	                       .a = 1.05,
	                       .b = 1.62,
	                       .track = 1.52,
	                       .mu = {40, 40, 35, 35},
	                       .kt = {190e3, 190e3, 170e3, 170e3}};
	const enum strut_kind kinds[4] = {S_KC, S_C, S_TWO, S_BC};
	for (int i = 0; i < 4; ++i)
		car.strut[i] = strut(kinds[i], 1.0);
	struct isd_sim_model md;
	if (ok(isd_full_sim_model(&car, &md, &dg) == ISD_OK && md.r == 1,
	       "full car with soft struts: one invariant")) {
		double e1[64] = {0};
		e1[1] = 1; /* the deflection of corner 2 */
		ok(md.n <= 64 && rel_diff(md.V0, e1, md.n) == 0,
		   "its equilibrium is the deflection of the first strut without static "
		   "stiffness");
	}
	isd_sim_model_fini(&md);
	for (int i = 0; i < 4; ++i)
		isd_net_unref(car.strut[i]);
}

/* A heave-only platform on three corners, the first without static
 * stiffness: two invariants, each with an equilibrium of its own (the soft
 * strut's deflection for one, a static equilibrium of the two stiff ones
 * for the other), L V0 nonsingular. */
static const char *const plat_names[1] = {"acc"};
static const struct isd_dim plat_dims[1] = {{{0, 2, -4, 0, 0}}};
static const struct isd_body_out plat_out[1] = {{ISD_BODY_ACC, 0, {0}}};

static void platform(void)
{
	struct isd_body b = {.who = "platform",
	                     .k = 1,
	                     .N = 3,
	                     .p = 1,
	                     .out = plat_out,
	                     .names = plat_names,
	                     .dims = plat_dims};
	b.M[0] = 500;
	for (int i = 0; i < 3; ++i)
		b.corner[i] = (struct isd_body_corner){
		        .J = {1}, .mu = 30, .kt = 1e5, .strut = strut(i == 0 ? S_C : S_KC, 1.0)};
	struct isd_sim_model md;
	dg = (struct isd_diag){0};
	if (ok(isd_body_sim_model(&b, &md, &dg) == ISD_OK && md.r == 2,
	       "platform on three corners: two invariants (%s)", dg.msg)) {
		size_t n = md.n, r = md.r;
		double worst = 0, lv[4] = {0}, scale = 1;
		for (size_t c = 0; c < r; ++c)
			for (size_t j = 0; j < n; ++j) {
				double t = 0, mag = 0;
				for (size_t x = 0; x < n; ++x) {
					t += md.A[j + x * n] * md.V0[x + c * n];
					mag += fabs(md.A[j + x * n] * md.V0[x + c * n]);
				}
				worst = fmax(worst, fabs(t) / (mag > 0 ? mag : 1));
				for (size_t a = 0; a < r; ++a)
					lv[a + 2 * c] += md.L[a + j * r] * md.V0[j + c * n];
			}
		for (int i = 0; i < 4; ++i)
			scale = fmax(scale, fabs(lv[i]));
		double det = lv[0] * lv[3] - lv[1] * lv[2];
		ok(worst <= 1e-12, "platform: A V0 = 0 (worst %g of its terms)", worst);
		ok(fabs(det) > 1e-6 * scale * scale, "platform: L V0 nonsingular (det %g)", det);
	}
	isd_sim_model_fini(&md);
	for (int i = 0; i < 3; ++i)
		isd_net_unref((struct isd_net *)b.corner[i].strut);
}

/* ---- the quarter car as a body ---- */

/* Largest |H_body - H_tf| relative to |H_tf| at each frequency, over a log
 * grid 0.1..1000 rad/s and the four outputs. */
static double quarter_diff(const struct isd_quarter *car)
{
	struct isd_quarter_tf tf;
	struct isd_sim_model md;
	if (isd_quarter_tf(car, &tf, &dg))
		return INFINITY;
	if (isd_quarter_body_model(car, &md, &dg))
		return INFINITY;
	enum { NW = 161 };
	double w[NW], mag[ISD_QOUT_N][NW], ph[ISD_QOUT_N][NW];
	for (int i = 0; i < NW; ++i)
		w[i] = 0.1 * pow(10, 4.0 * i / (NW - 1));
	double *const mp[ISD_QOUT_N] = {mag[0], mag[1], mag[2], mag[3], mag[4]};
	double *const pp[ISD_QOUT_N] = {ph[0], ph[1], ph[2], ph[3], ph[4]};
	double worst = INFINITY;
	double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
	if (work && isd_quarter_freq(&tf, w, NW, mp, pp, &dg) == ISD_OK) {
		static const int qo[ISD_QBOUT_N] = {ISD_QOUT_ZS, ISD_QOUT_ACC, ISD_QOUT_DEFL,
		                                    ISD_QOUT_TYRE};
		worst = 0;
		for (int i = 0; i < NW && worst < INFINITY; ++i) {
			double re[ISD_QBOUT_N], im[ISD_QBOUT_N];
			if (!isd_sim_model_freq(&md, 20, w[i], re, im, work)) {
				worst = INFINITY;
				break;
			}
			for (int o = 0; o < ISD_QBOUT_N; ++o) {
				double m = mag[qo[o]][i], a = ph[qo[o]][i];
				double dr = re[o] - m * cos(a), di = im[o] - m * sin(a);
				worst = fmax(worst, hypot(dr, di) / m);
			}
		}
	}
	free(work);
	isd_sim_model_fini(&md);
	return worst;
}

static void quarter_cars(void)
{
	const enum strut_kind kinds[4] = {S_KC, S_KCB, S_TWO, S_KCB};
	const double ct[4] = {0, 0, 300, 450};
	for (int j = 0; j < 4; ++j) {
		struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 160e3, .ct = ct[j]};
		car.strut = strut(kinds[j], 1.0);
		double d = quarter_diff(&car);
		ok(d <= 1e-9,
		   "quarter car as a body, %s%s: response as the transfer functions "
		   "(worst %g relative)",
		   strut_name[kinds[j]], ct[j] > 0 ? ", tyre damping" : "", d);
		isd_net_unref(car.strut);
	}
}

/* ---- a three-axle truck, one coordinate description ---- */

static const char *const truck_names[2] = {"acc", "defl2"};
static const struct isd_dim truck_dims[2] = {{{0, 2, -4, 0, 0}}, {{0, 2, 0, 0, 0}}};
static const struct isd_body_out truck_out[2] = {{ISD_BODY_ACC, 0, {0}}, {ISD_BODY_DEFL, 1, {0}}};

static void truck(void)
{
	const double a = 2.6, L1 = 3.8, L2 = 5.1;
	struct isd_body b = {.who = "truck",
	                     .k = 2,
	                     .e = 0,
	                     .N = 3,
	                     .p = 2,
	                     .out = truck_out,
	                     .names = truck_names,
	                     .dims = truck_dims};
	b.M[0] = 9000;
	b.M[3] = 42000;
	const double x[3] = {a, a - L1, a - L2}, lag[3] = {0, L1, L2};
	for (int i = 0; i < 3; ++i)
		b.corner[i] = (struct isd_body_corner){.J = {1, x[i]},
		                                       .mu = 400 + 50 * i,
		                                       .kt = 1.2e6,
		                                       .ct = 0,
		                                       .lag = lag[i],
		                                       .strut = strut(i == 1 ? S_KCB : S_KC, 8.0)};
	struct isd_sim_model md;
	dg = (struct isd_diag){0};
	if (ok(isd_body_sim_model(&b, &md, &dg) == ISD_OK, "truck built (%s)", dg.msg)) {
		/* J^T s = 0: s proportional to (L2 - L1, -L2, L1), first entry positive */
		double s[3] = {L2 - L1, -L2, L1};
		for (int i = 0; i < 3; ++i)
			s[i] /= L2;
		check_invariants("truck", &md, s);
		ok(md.lag[1] == L1 && md.lag[2] == L2, "truck: lags 0, L1, L2");
		double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
		bool finite = work != NULL;
		for (int i = 0; i < 100 && finite; ++i) {
			double re[2], im[2], w = 0.1 * pow(10, 3.0 * i / 99);
			finite = isd_sim_model_freq(&md, 15, w, re, im, work);
		}
		ok(finite, "truck: finite response from 0.1 to 100 rad/s");
		free(work);
	}
	isd_sim_model_fini(&md);
	for (int i = 0; i < 3; ++i)
		isd_net_unref((struct isd_net *)b.corner[i].strut);
}

/* ---- bad descriptions ---- */

static void refused(void)
{
	struct isd_net *k = strut(S_KC, 1.0);
	struct isd_body b = {.who = "test body",
	                     .k = 2,
	                     .N = 2,
	                     .p = 2,
	                     .out = truck_out,
	                     .names = truck_names,
	                     .dims = truck_dims};
	b.M[0] = 100;
	b.M[3] = 50;
	for (int i = 0; i < 2; ++i)
		b.corner[i] =
		        (struct isd_body_corner){.J = {1, 0}, .mu = 30, .kt = 1e5, .strut = k};
	struct isd_sim_model md;
	dg = (struct isd_diag){0};
	is_int(isd_body_sim_model(&b, &md, &dg), ISD_E_ARG,
	       "a body coordinate no corner moves is refused: %s", dg.msg);
	ok(md.n == 0 && md.A == NULL, "and the model is empty");
	b.corner[1].J[1] = -1;
	static const struct isd_body_out bad[2] = {{ISD_BODY_ACC, 0, {0}}, {ISD_BODY_DEFL, 2, {0}}};
	b.out = bad;
	dg = (struct isd_diag){0};
	is_int(isd_body_sim_model(&b, &md, &dg), ISD_E_ARG,
	       "an output of a corner that is not there is refused: %s", dg.msg);
	b.out = truck_out;
	b.corner[0].mu = NAN;
	dg = (struct isd_diag){0};
	is_int(isd_body_sim_model(&b, &md, &dg), ISD_E_ARG, "a nan unsprung mass is refused: %s",
	       dg.msg);
	b.corner[0].mu = 30;
	dg = (struct isd_diag){0};
	is_int(isd_body_sim_model(&b, &md, &dg), ISD_OK, "the mended body is built");
	is_int((long)md.r, 0, "two corners on two coordinates: no invariant");
	isd_sim_model_fini(&md);
	dg = (struct isd_diag){0};
	isd_net_unref(k);
}

int main(void)
{
	half_cars();
	full_cars();
	vehicles();
	vehicle_corner_roads();
	soft_warp();
	platform();
	quarter_cars();
	truck();
	refused();
	return done_testing();
}
