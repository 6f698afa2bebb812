/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/full.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/body.h"
#include "isd/h2.h"
#include "isd/linalg.h"
#include "isd/matfun.h"
#include "isd/units.h"

static const char *const fout_names[ISD_FOUT_N] = {
        "zs",    "acc",   "pitch", "roll",  "pitch_acc", "roll_acc", "defl1",
        "defl2", "defl3", "defl4", "tyre1", "tyre2",     "tyre3",    "tyre4"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim fout_dims[ISD_FOUT_N] = {
        {{0, 2, 0, 0, 0}},  {{0, 2, -4, 0, 0}}, {{0, 0, 0, 2, 0}},  {{0, 0, 0, 2, 0}},
        {{0, 0, -4, 2, 0}}, {{0, 0, -4, 2, 0}}, {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},
        {{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}},  {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}},
        {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}};
static const char *const corner_names[4] = {"front-left", "front-right", "rear-left", "rear-right"};
/* The warp pattern: sum s_i z_bi = 0 for a rigid body. */
static const double warp[4] = {1, -1, -1, 1};

const char *isd_fout_name(enum isd_fout o)
{
	return (unsigned)o < ISD_FOUT_N ? fout_names[o] : "?";
}

const char *isd_full_input_name(enum isd_full_input in)
{
	static const char *const names[] = {"both", "left", "right", "anti"};
	return (unsigned)in <= ISD_FIN_ANTI ? names[in] : "?";
}

__attribute__((format(printf, 3, 4))) static void say(char *why, size_t n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(why, n, fmt, ap);
	va_end(ap);
}

enum isd_status isd_full_check(const struct isd_full *car, struct isd_diag *dg)
{
	static const char *const what[] = {"body mass ms",     "roll inertia Ix",
	                                   "pitch inertia Iy", "front distance a",
	                                   "rear distance b",  "track"};
	static const char *const unit[] = {"kg", "kg*m^2", "kg*m^2", "m", "m", "m"};
	const double v[] = {car->ms, car->Ix, car->Iy, car->a, car->b, car->track};
	for (int i = 0; i < 6; ++i)
		if (!isfinite(v[i]) || !(v[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "full car: %s must be positive and finite (got %g %s)",
			                  what[i], v[i], unit[i]);
	for (int i = 0; i < 4; ++i) {
		if (!isfinite(car->mu[i]) || !(car->mu[i] > 0))
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: unsprung mass mu[%d] (%s) must be positive and finite "
			        "(got %g kg)",
			        i + 1, corner_names[i], car->mu[i]);
		if (!isfinite(car->kt[i]) || !(car->kt[i] > 0))
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: tyre stiffness kt[%d] (%s) must be positive and finite "
			        "(got %g N/m)",
			        i + 1, corner_names[i], car->kt[i]);
		if (!isfinite(car->ct[i]) || car->ct[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: tyre damping ct[%d] (%s) must be zero or positive and "
			        "finite (got %g N*s/m)",
			        i + 1, corner_names[i], car->ct[i]);
		if (!car->strut[i])
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "full car: no strut network at corner %d (%s)", i + 1,
			                  corner_names[i]);
	}
	for (int i = 0; i < 6; ++i)
		if (isd_param_range("full car", what[i], v[i], unit[i], dg))
			return ISD_E_ARG;
	for (int i = 0; i < 4; ++i)
		if (isd_param_range("full car", "unsprung mass mu", car->mu[i], "kg", dg) ||
		    isd_param_range("full car", "tyre stiffness kt", car->kt[i], "N/m", dg) ||
		    isd_param_range("full car", "tyre damping ct", car->ct[i], "N*s/m", dg))
			return ISD_E_ARG;
	return ISD_OK;
}

/* State layout of full.h (body.h's for four corners). */
enum { D1 = 0, T1 = 4, VZ = 8, VT = 9, VP = 10, VU1 = 11, XQ = 15 };

/* The full car as a body (body.h): heave, pitch (nose-up) and roll (right
 * side down) on corners FL, FR, RL, RR at x = (a, a, -b, -b), y = (h, -h,
 * h, -h), the left wheels on track 0, the right ones on track 1. */
enum isd_status isd_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_full_check(car, dg);
	if (st)
		return st;
	double a = car->a, b = car->b, L = a + b, h = car->track / 2;
	const double xs[4] = {a, a, -b, -b}, ys[4] = {h, -h, h, -h};
	struct isd_body bd = {.who = "full car", .k = 3, .e = 0, .N = 4, .p = ISD_FOUT_N,
	                      .names = fout_names, .dims = fout_dims};
	bd.M[0] = car->ms;
	bd.M[4] = car->Iy;
	bd.M[8] = car->Ix;
	for (int i = 0; i < 4; ++i)
		bd.corner[i] = (struct isd_body_corner){
			.J = {1, xs[i], ys[i]}, .mu = car->mu[i], .kt = car->kt[i], .ct = car->ct[i],
			.lag = i < 2 ? 0 : L, .track = (unsigned)(i % 2), .strut = car->strut[i]};
	/* heave, pitch and roll from the attachments, exact for a rigid body */
	struct isd_body_out out[ISD_FOUT_N] = {
		[ISD_FOUT_ZS] = {ISD_BODY_POS, 0, {b / (2 * L), b / (2 * L), a / (2 * L), a / (2 * L)}},
		[ISD_FOUT_PITCH] = {ISD_BODY_POS, 0,
		                    {1 / (2 * L), 1 / (2 * L), -1 / (2 * L), -1 / (2 * L)}},
		[ISD_FOUT_ROLL] = {ISD_BODY_POS, 0,
		                   {1 / (4 * h), -1 / (4 * h), 1 / (4 * h), -1 / (4 * h)}},
		[ISD_FOUT_ACC] = {ISD_BODY_ACC, 0, {0}},
		[ISD_FOUT_PITCH_ACC] = {ISD_BODY_ACC, 1, {0}},
		[ISD_FOUT_ROLL_ACC] = {ISD_BODY_ACC, 2, {0}}};
	for (size_t i = 0; i < 4; ++i) {
		out[ISD_FOUT_DEFL1 + i] = (struct isd_body_out){ISD_BODY_DEFL, i, {0}};
		out[ISD_FOUT_TYRE1 + i] = (struct isd_body_out){ISD_BODY_TYRE, i, {0}};
	}
	bd.out = out;
	return isd_body_sim_model(&bd, md, dg);
}

/* The model without the warp null vector (full.h (W)): the state minus a
 * pivot position state, p = d_1 when every strut has static stiffness
 * (the null vector v0 is then the warp equilibrium d_i = s_i/k0_i,
 * delta_i = s_i/kt_i) and otherwise the deflection of the first strut
 * without it (a zero column of A; v0 = e_p).  With l0 = (s, s, 0) (l0^T A
 * = 0 by the kinematics) and v~ = v0 / (l0^T v0):
 *     x = V xi + v~ c,  c = l0^T x = -sum s_k z_k  (W),
 *     xi = S Pi x,  Pi = I - v~ l0^T,  V xi fills the pivot from l0^T V xi = 0,
 *     xi' = S A V xi + S Pi B w,   y = C V xi + Dz' z,  Dz'_k = Dz_k - (C v~) s_k.
 * Fills Ar (nr*nr, nr = n - 1), Fr (nr*4: the corners' S Pi Bw), Cr
 * (p*nr) and Dzr (p*4). */
struct reduced {
	size_t n, nr, p;
	double *Ar, *Fr, *Cr, *Dzr;
};

static void reduced_fini(struct reduced *r)
{
	free(r->Ar);
	memset(r, 0, sizeof *r);
}

static enum isd_status reduce(const struct isd_full *car, const struct isd_sim_model *md,
                              struct reduced *r, struct isd_diag *dg)
{
	size_t n = md->n, nr = n - 1, p = md->p;
	memset(r, 0, sizeof *r);
	double *buf = malloc((nr * nr + 4 * nr + p * nr + 4 * p + 2 * n) * sizeof *buf);
	if (!buf)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
	r->n = n;
	r->nr = nr;
	r->p = p;
	r->Ar = buf;
	r->Fr = r->Ar + nr * nr;
	r->Cr = r->Fr + 4 * nr;
	r->Dzr = r->Cr + p * nr;
	double *l0 = r->Dzr + 4 * p, *v0 = l0 + n;
	memset(l0, 0, 2 * n * sizeof *l0);
	for (int i = 0; i < 4; ++i)
		l0[D1 + i] = l0[T1 + i] = warp[i];
	size_t piv = D1;
	bool stiff = true;
	for (int i = 0; i < 4 && stiff; ++i) {
		bool zero = true;
		for (size_t j = 0; j < n && zero; ++j)
			zero = md->A[j + (size_t)(D1 + i) * n] == 0.0;
		if (zero) {
			stiff = false;
			piv = (size_t)(D1 + i);
		}
	}
	if (stiff) {
		/* The static force of strut i balances its tyre and the four
		 * form the warp pattern: k0_i d_i = kt_i delta_i = s_i. */
		for (int i = 0; i < 4; ++i) {
			struct isd_net_real rr;
			enum isd_status st = isd_net_realize(car->strut[i], &rr, dg);
			if (st) {
				reduced_fini(r);
				return st;
			}
			v0[D1 + i] = warp[i] / rr.k0;
			v0[T1 + i] = warp[i] / car->kt[i];
			isd_net_real_fini(&rr);
		}
	} else {
		v0[piv] = 1.0;
	}
	double lv = 0;
	for (size_t j = 0; j < n; ++j)
		lv += l0[j] * v0[j];
	for (size_t j = 0; j < n; ++j)
		v0[j] /= lv;
		/* xi index j <-> state k(j) = j + (j >= piv); V[piv, j] = -l0[k]/l0[piv]. */
#define KOF(j) ((j) + ((j) >= piv))
	double lp = l0[piv];
	for (size_t j = 0; j < nr; ++j) {
		size_t kj = KOF(j);
		double vp = -l0[kj] / lp;
		for (size_t i = 0; i < nr; ++i) {
			size_t ki = KOF(i);
			r->Ar[i + j * nr] = md->A[ki + kj * n] + md->A[ki + piv * n] * vp;
		}
		for (size_t o = 0; o < p; ++o)
			r->Cr[o + j * p] = md->C[o + kj * p] + md->C[o + piv * p] * vp;
	}
	for (size_t k = 0; k < 4; ++k) {
		const double *Bk = md->Bw + k * n;
		double lb = 0;
		for (size_t j = 0; j < n; ++j)
			lb += l0[j] * Bk[j];
		for (size_t i = 0; i < nr; ++i)
			r->Fr[i + k * nr] = Bk[KOF(i)] - v0[KOF(i)] * lb;
	}
#undef KOF
	for (size_t o = 0; o < p; ++o) {
		double cv = 0;
		for (size_t j = 0; j < n; ++j)
			cv += md->C[o + j * p] * v0[j];
		for (size_t k = 0; k < 4; ++k)
			r->Dzr[o + k * p] = md->Dz[o + k * p] - cv * warp[k];
	}
	return ISD_OK;
}

/* States of the reduced model nothing depends on (a zero column of Ar):
 * pure integrators of their inputs.  keep[] gets the others; returns
 * their count. */
static size_t kept_states(size_t n, const double *A, size_t *keep, bool *dropped)
{
	size_t nk = 0;
	for (size_t j = 0; j < n; ++j) {
		bool zero = true;
		for (size_t i = 0; i < n && zero; ++i)
			zero = A[i + j * n] == 0.0;
		dropped[j] = zero;
		if (!zero)
			keep[nk++] = j;
	}
	return nk;
}

enum isd_status isd_full_poles(const struct isd_full *car, struct isd_mode *v, size_t cap,
                               size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_sim_model md;
	struct reduced rd = {0};
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (st)
		return st;
	size_t *keep = NULL;
	bool *drop = NULL;
	double *Ak = NULL, *wr = NULL;
	if ((st = reduce(car, &md, &rd, dg)))
		goto out;
	size_t N = rd.nr;
	keep = malloc(N * sizeof *keep);
	drop = malloc(N * sizeof *drop);
	Ak = malloc(N * N * sizeof *Ak);
	wr = malloc(2 * N * sizeof *wr);
	if (!keep || !drop || !Ak || !wr) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
		goto out;
	}
	size_t nk = kept_states(N, rd.Ar, keep, drop);
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Ak[i + j * nk] = rd.Ar[keep[i] + keep[j] * N];
	double *wi = wr + N;
	if ((st = isd_la_eig(nk, Ak, wr, wi, dg)))
		goto out;
	st = isd_modes_from_eig(wr, wi, nk, nk, v, cap, n, dg);
out:
	free(keep);
	free(drop);
	free(Ak);
	free(wr);
	reduced_fini(&rd);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_full_modes(const struct isd_full *car, struct isd_table **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	struct isd_mode v[ISD_LA_MAXN / 4];
	size_t n;
	enum isd_status st = isd_full_poles(car, v, sizeof v / sizeof *v, &n, dg);
	if (st)
		return st;
	return isd_modes_table(v, n, out, dg);
}

static enum isd_status check_speed(double V, struct isd_diag *dg)
{
	if (!isfinite(V) || !(V > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "full car: speed must be positive and finite (got %g m/s)", V);
	return ISD_OK;
}

/* Weight of the left and right tracks for each input selection. */
static enum isd_status input_weights(enum isd_full_input in, double wt[2], struct isd_diag *dg)
{
	switch (in) {
	case ISD_FIN_BOTH: wt[0] = wt[1] = 1; return ISD_OK;
	case ISD_FIN_LEFT:
		wt[0] = 1;
		wt[1] = 0;
		return ISD_OK;
	case ISD_FIN_RIGHT:
		wt[0] = 0;
		wt[1] = 1;
		return ISD_OK;
	case ISD_FIN_ANTI:
		wt[0] = 1;
		wt[1] = -1;
		return ISD_OK;
	}
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "full car: unknown road input %d", (int)in);
}

enum isd_status isd_full_freq(const struct isd_full *car, double V, enum isd_full_input in,
                              const double *w, size_t n, double *const re[ISD_FOUT_N],
                              double *const im[ISD_FOUT_N], struct isd_diag *dg)
{
	double wt[2];
	enum isd_status st = check_speed(V, dg);
	if (st || (st = input_weights(in, wt, dg)))
		return st;
	for (size_t i = 0; i < n; ++i)
		if (!isfinite(w[i]) || w[i] < 0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "full car: frequencies must be finite and >= 0 (got %g rad/s)",
			        w[i]);
	struct isd_sim_model md;
	if ((st = isd_full_sim_model(car, &md, dg)))
		return st;
	/* Each input's columns scaled by its track's weight. */
	for (size_t k = 0; k < 4; ++k) {
		double s = wt[md.track[k]];
		for (size_t i = 0; i < md.n; ++i) {
			md.Bz[i + k * md.n] *= s;
			md.Bw[i + k * md.n] *= s;
		}
		for (size_t o = 0; o < md.p; ++o) {
			md.Dz[o + k * md.p] *= s;
			md.Dw[o + k * md.p] *= s;
		}
	}
	double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
	if (!work) {
		isd_sim_model_fini(&md);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
	}
	double r[ISD_FOUT_N], q[ISD_FOUT_N];
	for (size_t i = 0; i < n; ++i) {
		/* The warp null vector makes jwI - A singular at w = 0 itself. */
		bool ok = isd_sim_model_freq(&md, V, w[i] > 0 ? w[i] : 1e-9, r, q, work);
		if (!ok) {
			st = isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			        "full car: %g rad/s is on an undamped mode (or the model's "
			        "numbers overflow there): the response is not finite",
			        w[i]);
			break;
		}
		for (int o = 0; o < ISD_FOUT_N; ++o) {
			if (re[o])
				re[o][i] = r[o];
			if (im[o])
				im[o][i] = q[o];
		}
	}
	free(work);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_full_response(const struct isd_full *car, double V, enum isd_full_input in,
                                  const double *w, size_t n, struct isd_table **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	if (n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "a response needs at least one "
		                  "frequency");
	struct isd_table *t = isd_table_new(n);
	double *buf = malloc(2 * ISD_FOUT_N * n * sizeof *buf);
	if (!t || !buf) {
		isd_table_free(t);
		free(buf);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "out of memory for a response table");
	}
	double *re[ISD_FOUT_N], *im[ISD_FOUT_N];
	for (int o = 0; o < ISD_FOUT_N; ++o) {
		re[o] = buf + (size_t)o * n;
		im[o] = buf + (size_t)(ISD_FOUT_N + o) * n;
	}
	enum isd_status st = isd_full_freq(car, V, in, w, n, re, im, dg);
	const struct isd_dim rad_s = isd_dim_make(0, 0, -1, 1, 0);
	const struct isd_dim ang = isd_dim_make(0, -1, 0, 1, 0),
	                     angacc = isd_dim_make(0, -1, -2, 1, 0);
	const struct isd_dim tyre = isd_dim_make(1, 0, -2, 0, 0);
	const struct isd_dim dims[ISD_FOUT_N] = {ISD_DIM_NONE, isd_dim_make(0, 0, -2, 0, 0),
	                                         ang,          ang,
	                                         angacc,       angacc,
	                                         ISD_DIM_NONE, ISD_DIM_NONE,
	                                         ISD_DIM_NONE, ISD_DIM_NONE,
	                                         tyre,         tyre,
	                                         tyre,         tyre};
	double *cw = st ? NULL : isd_table_add_num(t, "w", rad_s, NULL, 1.0);
	double *cf = cw ? isd_table_add_num(t, "f", rad_s, "Hz", 2.0 * M_PI) : NULL;
	bool ok = cf != NULL;
	char name[32];
	for (int o = 0; o < ISD_FOUT_N && ok; ++o) {
		double *mg = isd_table_add_num(t, fout_names[o], dims[o], NULL, 1.0);
		snprintf(name, sizeof name, "%s_phase", fout_names[o]);
		double *ph = mg ? isd_table_add_num(t, name, isd_dim_make(0, 0, 0, 1, 0), "deg",
		                                    M_PI / 180.0)
		                : NULL;
		ok = ph != NULL;
		for (size_t i = 0; i < n && ok; ++i) {
			mg[i] = hypot(re[o][i], im[o][i]);
			double a = atan2(im[o][i], re[o][i]);
			if (i > 0)
				a += 2.0 * M_PI * nearbyint((ph[i - 1] - a) / (2.0 * M_PI));
			ph[i] = a;
		}
	}
	for (size_t i = 0; i < n && ok; ++i)
		cw[i] = cf[i] = w[i];
	free(buf);
	if (!st && !ok)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                "out of memory for a response table");
	if (st) {
		isd_table_free(t);
		return st;
	}
	*out = t;
	return ISD_OK;
}

/* c^T S c for the n x n matrix S (column-major), and the same with
 * absolute values (the size of the terms, to judge rounding). */
static double quad(size_t n, const double *c, size_t inc, const double *S, bool absval)
{
	double s = 0;
	for (size_t j = 0; j < n; ++j) {
		double t = 0;
		for (size_t i = 0; i < n; ++i)
			t += absval ? fabs(c[i * inc] * S[i + j * n]) : c[i * inc] * S[i + j * n];
		s += absval ? t * fabs(c[j * inc]) : t * c[j * inc];
	}
	return s;
}

/* The exact delayed two-track variance of full.h on the reduced model
 * (reduce) without its pure integrators. */
enum isd_status isd_full_rms(const struct isd_full *car, double V, double kappa, double rho,
                             struct isd_full_rms *out, struct isd_diag *dg)
{
	for (int o = 0; o < ISD_FOUT_N; ++o) {
		out->J[o] = NAN;
		out->reason[o][0] = '\0';
	}
	enum isd_status st = check_speed(V, dg);
	if (st)
		return st;
	if (!isfinite(kappa) || !(kappa > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "road roughness kappa must be positive and finite (got %g m^3)",
		                  kappa);
	if (!isfinite(rho) || rho < -1 || rho > 1)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "full car: track coherence rho must be between -1 and 1 (got %g)",
		                  rho);
	struct isd_sim_model md;
	if ((st = isd_full_sim_model(car, &md, dg)))
		return st;
	struct reduced rd = {0};
	struct isd_lyap ly = {0};
	size_t *keep = NULL;
	bool *drop = NULL;
	double *buf = NULL;
	int *ipiv = NULL;
	if ((st = reduce(car, &md, &rd, dg)))
		goto out;
	size_t N = rd.nr, p = md.p, M2 = N + 2;
	keep = malloc(N * sizeof *keep);
	drop = malloc(N * sizeof *drop);
	buf = malloc((6 * N * N + 2 * M2 * M2 + isd_la_expm_work(M2) + 6 * N + p * N) *
	             sizeof *buf);
	ipiv = malloc(M2 * sizeof *ipiv);
	if (!keep || !drop || !buf || !ipiv) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
		goto out;
	}
	size_t nk = kept_states(N, rd.Ar, keep, drop), mk = nk + 2;
	double *Ak = buf, *Q = Ak + N * N, *P00 = Q + N * N, *P11 = P00 + N * N, *X = P11 + N * N,
	       *S = X + N * N, *Mx = S + N * N, *E = Mx + M2 * M2, *ew = E + M2 * M2,
	       *F0 = ew + isd_la_expm_work(M2), *F1 = F0 + 2 * N, *phi = F1 + 2 * N,
	       *Ck = phi + 2 * N;
	/* eps -> tracks: w = Lr eps, Lr = [[1, 0], [rho, sqrt(1 - rho^2)]]. */
	const double Lr[2][2] = {{1, 0}, {rho, sqrt(fmax(0, 1 - rho * rho))}};
	for (size_t j = 0; j < nk; ++j) {
		for (size_t i = 0; i < nk; ++i)
			Ak[i + j * nk] = rd.Ar[keep[i] + keep[j] * N];
		for (size_t o = 0; o < p; ++o)
			Ck[o + j * p] = rd.Cr[o + keep[j] * p];
	}
	/* Corner k reads track k % 2: FL, FR at the front (F0), RL, RR at the
	 * rear (F1). */
	for (size_t e = 0; e < 2; ++e)
		for (size_t i = 0; i < nk; ++i) {
			F0[i + e * nk] = rd.Fr[keep[i] + 0 * N] * Lr[0][e] +
			                 rd.Fr[keep[i] + 1 * N] * Lr[1][e];
			F1[i + e * nk] = rd.Fr[keep[i] + 2 * N] * Lr[0][e] +
			                 rd.Fr[keep[i] + 3 * N] * Lr[1][e];
		}
	double L = car->a + car->b, tau = L / V;
	/* h = D_0 per eps; finite only when D_1 = -D_0. */
	double hh[ISD_FOUT_N][2];
	bool cand[ISD_FOUT_N];
	int ncand = 0;
	for (size_t o = 0; o < p; ++o) {
		const double *Dz = rd.Dzr;
		bool walk = false, drift = false;
		for (size_t e = 0; e < 2; ++e) {
			double d0 = Dz[o + 0 * p] * Lr[0][e] + Dz[o + 1 * p] * Lr[1][e];
			double d1 = Dz[o + 2 * p] * Lr[0][e] + Dz[o + 3 * p] * Lr[1][e];
			double mag = 0;
			for (size_t k = 0; k < 4; ++k)
				mag += fabs(Dz[o + k * p]);
			walk |= fabs(d0 + d1) > 1e-12 * mag;
			hh[o][e] = d0;
		}
		for (size_t j = 0; j < N; ++j)
			drift |= drop[j] && rd.Cr[o + j * p] != 0.0;
		bool feed = false;
		for (size_t k = 0; k < 4; ++k)
			feed |= md.Dw[o + k * p] != 0.0;
		cand[o] = false;
		out->J[o] = INFINITY;
		if (walk)
			say(out->reason[o], sizeof out->reason[o],
			    "%s follows the road's random walk under white road velocity%s: its "
			    "RMS is "
			    "infinite",
			    fout_names[o],
			    o == ISD_FOUT_ZS
			            ? ""
			            : " (the tracks' cross slope, unless they are one road)");
		else if (feed)
			say(out->reason[o], sizeof out->reason[o],
			    "%s: road velocity passes straight into it (tyre damping%s), so its "
			    "RMS "
			    "under white road velocity is infinite",
			    fout_names[o], o >= ISD_FOUT_TYRE1 ? "" : " with an inerter");
		else if (drift)
			say(out->reason[o], sizeof out->reason[o],
			    "struts without static stiffness let the body drift under white road "
			    "velocity: the RMS of %s is infinite",
			    fout_names[o]);
		else {
			cand[o] = true;
			++ncand;
		}
	}
	if (ncand == 0 || nk == 0)
		goto out;
	if ((st = isd_lyap_init(&ly, nk, Ak, dg)))
		goto out;
	char why[192];
	if (isd_stab_classify(nk, ly.wr, ly.wi, why, sizeof why) != ISD_STAB_STABLE) {
		for (size_t o = 0; o < p; ++o)
			if (cand[o]) {
				out->J[o] = INFINITY;
				say(out->reason[o], sizeof out->reason[o],
				    "%s: the RMS under white road velocity is infinite", why);
			}
		goto out;
	}
	/* Q = F_a F_b^T over both eps components. */
	const double *FF[3][2] = {{F0, F0}, {F1, F1}, {F0, F1}};
	double *PP[3] = {P00, P11, X};
	for (int c = 0; c < 3; ++c) {
		for (size_t j = 0; j < nk; ++j)
			for (size_t i = 0; i < nk; ++i)
				Q[i + j * nk] = FF[c][0][i] * FF[c][1][j] +
				                FF[c][0][i + nk] * FF[c][1][j + nk];
		if ((st = isd_lyap_solve(&ly, Q, PP[c], dg)))
			goto out;
	}
	/* exp([[A, F_0], [0, 0]] tau) = [[e^(A tau), Phi], [0, I]] */
	memset(Mx, 0, mk * mk * sizeof *Mx);
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Mx[i + j * mk] = Ak[i + j * nk] * tau;
	for (size_t e = 0; e < 2; ++e)
		for (size_t i = 0; i < nk; ++i)
			Mx[i + (nk + e) * mk] = F0[i + e * nk] * tau;
	if ((st = isd_la_expm(mk, Mx, E, ew, ipiv, dg)))
		goto out;
	for (size_t e = 0; e < 2; ++e)
		for (size_t i = 0; i < nk; ++i)
			phi[i + e * nk] = E[i + (nk + e) * mk];
	/* Q = e^(A tau) X; S = P_00 + P_11 + Q + Q^T */
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i) {
			double s = 0;
			for (size_t l = 0; l < nk; ++l)
				s += E[i + l * mk] * X[l + j * nk];
			Q[i + j * nk] = s;
		}
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			S[i + j * nk] =
			        P00[i + j * nk] + P11[i + j * nk] + Q[i + j * nk] + Q[j + i * nk];
	double scale = 2.0 * M_PI * sqrt(V * kappa);
	for (size_t o = 0; o < p; ++o) {
		if (!cand[o])
			continue;
		const double *c = Ck + o;
		double v = quad(nk, c, p, S, false);
		double ref = quad(nk, c, p, P00, true) + quad(nk, c, p, P11, true) +
		             2 * quad(nk, c, p, Q, true);
		for (size_t e = 0; e < 2; ++e) {
			double cp = 0, ca = 0;
			for (size_t i = 0; i < nk; ++i) {
				cp += c[i * p] * phi[i + e * nk];
				ca += fabs(c[i * p] * phi[i + e * nk]);
			}
			v += 2.0 * hh[o][e] * cp + hh[o][e] * hh[o][e] * tau;
			ref += 2.0 * fabs(hh[o][e]) * ca + hh[o][e] * hh[o][e] * tau;
		}
		if (v < 0) {
			if (-v > 1e-9 * ref) {
				st = isd_errorf(
				        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
				        "full car: negative variance of %s (ill-conditioned model)",
				        fout_names[o]);
				goto out;
			}
			v = 0;
		}
		out->J[o] = scale * sqrt(v);
	}
out:
	isd_lyap_fini(&ly);
	free(keep);
	free(drop);
	free(buf);
	free(ipiv);
	reduced_fini(&rd);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_sim_full(const struct isd_full *car, const struct isd_tracks *tr, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg)
{
	*out = NULL;
	if (!tr || !tr->left || !tr->right)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "full car: simulate needs a %s track",
		                  tr && tr->left ? "right" : "left");
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (st)
		return st;
	const struct isd_road *roads[2] = {tr->left, tr->right};
	st = isd_sim_run(&md, roads, 2, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}
