/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/param.h"
#include "isd/half.h"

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

static const char *const hout_names[ISD_HOUT_N] = {"zs",     "pitch",  "acc",    "pitch_acc",
                                                   "defl_f", "defl_r", "tyre_f", "tyre_r"};
/* e2 holds twice the exponents of kg, m, s, rad, K. */
static const struct isd_dim hout_dims[ISD_HOUT_N] = {
	{{0, 2, 0, 0, 0}},  {{0, 0, 0, 2, 0}}, {{0, 2, -4, 0, 0}}, {{0, 0, -4, 2, 0}},
	{{0, 2, 0, 0, 0}},  {{0, 2, 0, 0, 0}}, {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}};

const char *isd_hout_name(enum isd_hout o)
{
	return (unsigned)o < ISD_HOUT_N ? hout_names[o] : "?";
}

__attribute__((format(printf, 3, 4))) static void say(char *why, size_t n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(why, n, fmt, ap);
	va_end(ap);
}

enum isd_status isd_half_check(const struct isd_half *car, struct isd_diag *dg)
{
	static const char *const what[] = {
		"body mass ms", "pitch inertia Iy", "front distance a", "rear distance b",
		"front unsprung mass mu_f", "rear unsprung mass mu_r", "front tyre stiffness kt_f",
		"rear tyre stiffness kt_r"};
	static const char *const unit[] = {"kg", "kg*m^2", "m", "m", "kg", "kg", "N/m", "N/m"};
	const double v[] = {car->ms, car->Iy, car->a, car->b,
	                    car->mu_f, car->mu_r, car->kt_f, car->kt_r};
	for (int i = 0; i < 8; ++i)
		if (!isfinite(v[i]) || !(v[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "half car: %s must be positive and finite (got %g %s)", what[i],
			                  v[i], unit[i]);
	if (!isfinite(car->ct_f) || car->ct_f < 0 || !isfinite(car->ct_r) || car->ct_r < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "half car: tyre damping must be zero or positive and finite (got "
		                  "%g and %g N*s/m)", car->ct_f, car->ct_r);
	for (int i = 0; i < 8; ++i)
		if (isd_param_range("half car", what[i], v[i], unit[i], dg))
			return ISD_E_ARG;
	if (isd_param_range("half car", "front tyre damping ct_f", car->ct_f, "N*s/m", dg) ||
	    isd_param_range("half car", "rear tyre damping ct_r", car->ct_r, "N*s/m", dg))
		return ISD_E_ARG;
	if (!car->strut_f || !car->strut_r)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "half car: no %s strut network",
		                  car->strut_f ? "rear" : "front");
	return ISD_OK;
}

/* The half car as a body (body.h): heave and pitch (nose-up) on the front
 * corner a ahead of the centre of mass and the rear one b behind it. */
enum isd_status isd_half_sim_model(const struct isd_half *car, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	enum isd_status st = isd_half_check(car, dg);
	if (st)
		return st;
	double a = car->a, b = car->b, L = a + b;
	struct isd_body bd = {.who = "half car", .k = 2, .e = 0, .N = 2, .p = ISD_HOUT_N,
	                      .names = hout_names, .dims = hout_dims};
	bd.M[0] = car->ms;
	bd.M[3] = car->Iy;
	bd.corner[0] = (struct isd_body_corner){.J = {1, a}, .mu = car->mu_f, .kt = car->kt_f,
	                                        .ct = car->ct_f, .lag = 0, .strut = car->strut_f};
	bd.corner[1] = (struct isd_body_corner){.J = {1, -b}, .mu = car->mu_r, .kt = car->kt_r,
	                                        .ct = car->ct_r, .lag = L, .strut = car->strut_r};
	/* heave and pitch from the attachments, exact for a rigid body */
	const struct isd_body_out out[ISD_HOUT_N] = {
		[ISD_HOUT_ZS] = {ISD_BODY_POS, 0, {b / L, a / L}},
		[ISD_HOUT_PITCH] = {ISD_BODY_POS, 0, {1 / L, -1 / L}},
		[ISD_HOUT_ACC] = {ISD_BODY_ACC, 0, {0}},
		[ISD_HOUT_PITCH_ACC] = {ISD_BODY_ACC, 1, {0}},
		[ISD_HOUT_DEFL_F] = {ISD_BODY_DEFL, 0, {0}},
		[ISD_HOUT_DEFL_R] = {ISD_BODY_DEFL, 1, {0}},
		[ISD_HOUT_TYRE_F] = {ISD_BODY_TYRE, 0, {0}},
		[ISD_HOUT_TYRE_R] = {ISD_BODY_TYRE, 1, {0}}};
	bd.out = out;
	return isd_body_sim_model(&bd, md, dg);
}

/* States nothing depends on (a zero column of A): pure integrators of
 * their inputs.  keep[] gets the others; returns their count. */
static size_t kept_states(const struct isd_sim_model *md, size_t *keep, bool *dropped)
{
	size_t n = md->n, nk = 0;
	for (size_t j = 0; j < n; ++j) {
		bool zero = true;
		for (size_t i = 0; i < n && zero; ++i)
			zero = md->A[i + j * n] == 0.0;
		dropped[j] = zero;
		if (!zero)
			keep[nk++] = j;
	}
	return nk;
}

enum isd_status isd_half_poles(const struct isd_half *car, struct isd_mode *v, size_t cap,
                               size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (st)
		return st;
	size_t N = md.n, *keep = malloc(N * sizeof *keep);
	bool *drop = malloc(N * sizeof *drop);
	double *Ar = malloc(N * N * sizeof *Ar), *wr = malloc(2 * N * sizeof *wr);
	if (!keep || !drop || !Ar || !wr) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "half car: out of memory");
		goto out;
	}
	size_t nk = kept_states(&md, keep, drop);
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Ar[i + j * nk] = md.A[keep[i] + keep[j] * N];
	double *wi = wr + N;
	if ((st = isd_la_eig(nk, Ar, wr, wi, dg)))
		goto out;
	st = isd_modes_from_eig(wr, wi, nk, nk, v, cap, n, dg);
out:
	free(keep);
	free(drop);
	free(Ar);
	free(wr);
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_half_modes(const struct isd_half *car, struct isd_table **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	struct isd_mode v[ISD_LA_MAXN / 4];
	size_t n;
	enum isd_status st = isd_half_poles(car, v, sizeof v / sizeof *v, &n, dg);
	if (st)
		return st;
	return isd_modes_table(v, n, out, dg);
}

static enum isd_status check_speed(double V, struct isd_diag *dg)
{
	if (!isfinite(V) || !(V > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "half car: speed must be positive and finite (got %g m/s)", V);
	return ISD_OK;
}

enum isd_status isd_half_freq(const struct isd_half *car, double V, const double *w, size_t n,
                              double *const re[ISD_HOUT_N], double *const im[ISD_HOUT_N],
                              struct isd_diag *dg)
{
	enum isd_status st = check_speed(V, dg);
	if (st)
		return st;
	for (size_t i = 0; i < n; ++i)
		if (!isfinite(w[i]) || w[i] < 0)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "half car: frequencies must be finite and >= 0 (got %g rad/s)",
			                  w[i]);
	struct isd_sim_model md;
	if ((st = isd_half_sim_model(car, &md, dg)))
		return st;
	double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
	if (!work) {
		isd_sim_model_fini(&md);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "half car: out of memory");
	}
	double r[ISD_HOUT_N], q[ISD_HOUT_N];
	for (size_t i = 0; i < n && !st; ++i) {
		bool ok = isd_sim_model_freq(&md, V, w[i], r, q, work);
		if (!ok && w[i] == 0)
			ok = isd_sim_model_freq(&md, V, 1e-9, r, q, work);
		if (!ok) {
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                "half car: %g rad/s is on an undamped mode (or the model's "
			                "numbers overflow there): the response is not finite", w[i]);
			break;
		}
		for (int o = 0; o < ISD_HOUT_N; ++o) {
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

enum isd_status isd_half_response(const struct isd_half *car, double V, const double *w,
                                  size_t n, struct isd_table **out, struct isd_diag *dg)
{
	*out = NULL;
	if (n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "a response needs at least one "
		                  "frequency");
	struct isd_table *t = isd_table_new(n);
	double *buf = malloc(2 * ISD_HOUT_N * n * sizeof *buf);
	if (!t || !buf) {
		isd_table_free(t);
		free(buf);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a response table");
	}
	double *re[ISD_HOUT_N], *im[ISD_HOUT_N];
	for (int o = 0; o < ISD_HOUT_N; ++o) {
		re[o] = buf + (size_t)o * n;
		im[o] = buf + (size_t)(ISD_HOUT_N + o) * n;
	}
	enum isd_status st = isd_half_freq(car, V, w, n, re, im, dg);
	const struct isd_dim rad_s = isd_dim_make(0, 0, -1, 1, 0);
	const struct isd_dim dims[ISD_HOUT_N] = {
		ISD_DIM_NONE, isd_dim_make(0, -1, 0, 1, 0), isd_dim_make(0, 0, -2, 0, 0),
		isd_dim_make(0, -1, -2, 1, 0), ISD_DIM_NONE, ISD_DIM_NONE,
		isd_dim_make(1, 0, -2, 0, 0), isd_dim_make(1, 0, -2, 0, 0)};
	double *cw = st ? NULL : isd_table_add_num(t, "w", rad_s, NULL, 1.0);
	double *cf = cw ? isd_table_add_num(t, "f", rad_s, "Hz", 2.0 * M_PI) : NULL;
	bool ok = cf != NULL;
	char name[32];
	for (int o = 0; o < ISD_HOUT_N && ok; ++o) {
		double *mg = isd_table_add_num(t, hout_names[o], dims[o], NULL, 1.0);
		snprintf(name, sizeof name, "%s_phase", hout_names[o]);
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
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a response table");
	if (st) {
		isd_table_free(t);
		return st;
	}
	*out = t;
	return ISD_OK;
}

/* c^T S c for the n x n matrix S (column-major). */
static double quad(size_t n, const double *c, size_t inc, const double *S)
{
	double s = 0;
	for (size_t j = 0; j < n; ++j) {
		double t = 0;
		for (size_t i = 0; i < n; ++i)
			t += c[i * inc] * S[i + j * n];
		s += t * c[j * inc];
	}
	return s;
}

/* The exact delayed-input variance of half.h, on the model without its
 * pure integrators. */
enum isd_status isd_half_rms(const struct isd_half *car, double V, double kappa,
                             struct isd_half_rms *out, struct isd_diag *dg)
{
	for (int o = 0; o < ISD_HOUT_N; ++o) {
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
	struct isd_sim_model md;
	if ((st = isd_half_sim_model(car, &md, dg)))
		return st;
	size_t N = md.n, p = md.p;
	struct isd_lyap ly = {0};
	size_t *keep = malloc(N * sizeof *keep);
	bool *drop = malloc(N * sizeof *drop);
	size_t M1 = N + 1;
	double *buf = malloc((6 * N * N + 2 * M1 * M1 + isd_la_expm_work(M1) + 3 * N + p * N) *
	                     sizeof *buf);
	int *ipiv = malloc(M1 * sizeof *ipiv);
	if (!keep || !drop || !buf || !ipiv) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "half car: out of memory");
		goto out;
	}
	size_t nk = kept_states(&md, keep, drop), mk = nk + 1;
	double *Ar = buf, *Q = Ar + N * N, *Pff = Q + N * N, *Prr = Pff + N * N, *X = Prr + N * N,
	       *S = X + N * N, *Mx = S + N * N, *E = Mx + M1 * M1, *ew = E + M1 * M1,
	       *bf = ew + isd_la_expm_work(M1), *br = bf + N, *phi = br + N, *Cr = phi + N;
	for (size_t j = 0; j < nk; ++j) {
		for (size_t i = 0; i < nk; ++i)
			Ar[i + j * nk] = md.A[keep[i] + keep[j] * N];
		for (size_t o = 0; o < p; ++o)
			Cr[o + j * p] = md.C[o + keep[j] * p];
	}
	for (size_t i = 0; i < nk; ++i) {
		bf[i] = md.Bw[keep[i]];
		br[i] = md.Bw[keep[i] + N];
	}
	double L = car->a + car->b, tau = L / V;
	/* Which outputs are finite, in words for the others. */
	bool cand[ISD_HOUT_N];
	int ncand = 0;
	for (size_t o = 0; o < p; ++o) {
		double ef = md.Dz[o], er = md.Dz[o + p];
		bool drift = false;
		for (size_t j = 0; j < N; ++j)
			drift |= drop[j] && md.C[o + j * p] != 0.0;
		cand[o] = false;
		out->J[o] = INFINITY;
		if (fabs(ef + er) > 1e-12 * (fabs(ef) + fabs(er)))
			say(out->reason[o], sizeof out->reason[o],
			    "the body's absolute heave follows the road's random walk under white road "
			    "velocity: its RMS is infinite");
		else if (md.Dw[o] != 0.0 || md.Dw[o + p] != 0.0)
			say(out->reason[o], sizeof out->reason[o],
			    "%s: road velocity passes straight into it (tyre damping%s), so its RMS "
			    "under white road velocity is infinite", hout_names[o],
			    o == ISD_HOUT_TYRE_F || o == ISD_HOUT_TYRE_R ? "" : " with an inerter");
		else if (drift)
			say(out->reason[o], sizeof out->reason[o],
			    "a strut without static stiffness lets the suspension deflection drift "
			    "under white road velocity: the RMS of %s is infinite", hout_names[o]);
		else {
			cand[o] = true;
			++ncand;
		}
	}
	if (ncand == 0)
		goto out;
	if ((st = isd_lyap_init(&ly, nk, Ar, dg)))
		goto out;
	char why[192];
	if (isd_stab_classify(nk, ly.wr, ly.wi, why, sizeof why) != ISD_STAB_STABLE) {
		for (size_t o = 0; o < p; ++o)
			if (cand[o])
				say(out->reason[o], sizeof out->reason[o],
				    "%s: the RMS under white road velocity is infinite", why);
		goto out;
	}
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Q[i + j * nk] = bf[i] * bf[j];
	if ((st = isd_lyap_solve(&ly, Q, Pff, dg)))
		goto out;
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Q[i + j * nk] = br[i] * br[j];
	if ((st = isd_lyap_solve(&ly, Q, Prr, dg)))
		goto out;
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Q[i + j * nk] = bf[i] * br[j];
	if ((st = isd_lyap_solve(&ly, Q, X, dg)))
		goto out;
	/* exp([[A, B_f], [0, 0]] tau) = [[e^(A tau), Phi], [0, 1]] */
	memset(Mx, 0, mk * mk * sizeof *Mx);
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			Mx[i + j * mk] = Ar[i + j * nk] * tau;
	for (size_t i = 0; i < nk; ++i)
		Mx[i + nk * mk] = bf[i] * tau;
	if ((st = isd_la_expm(mk, Mx, E, ew, ipiv, dg)))
		goto out;
	for (size_t i = 0; i < nk; ++i)
		phi[i] = E[i + nk * mk];
	/* S = P_ff + P_rr + e^(A tau) X + (e^(A tau) X)^T */
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i) {
			double s = 0;
			for (size_t l = 0; l < nk; ++l)
				s += E[i + l * mk] * X[l + j * nk];
			Q[i + j * nk] = s;
		}
	for (size_t j = 0; j < nk; ++j)
		for (size_t i = 0; i < nk; ++i)
			S[i + j * nk] = Pff[i + j * nk] + Prr[i + j * nk] + Q[i + j * nk] + Q[j + i * nk];
	double scale = 2.0 * M_PI * sqrt(V * kappa);
	for (size_t o = 0; o < p; ++o) {
		if (!cand[o])
			continue;
		const double *c = Cr + o;
		double v = quad(nk, c, p, S), e = md.Dz[o];
		if (e != 0.0) {
			double cp = 0;
			for (size_t i = 0; i < nk; ++i)
				cp += c[i * p] * phi[i];
			v += 2.0 * e * cp + e * e * tau;
		}
		double ref = quad(nk, c, p, Pff) + quad(nk, c, p, Prr) + e * e * tau;
		if (v < 0) {
			if (-v > 1e-9 * ref) {
				st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
				                "half car: negative variance of %s (ill-conditioned model)",
				                hout_names[o]);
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
	isd_sim_model_fini(&md);
	return st;
}

enum isd_status isd_sim_half(const struct isd_half *car, const struct isd_road *road, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (st)
		return st;
	st = isd_sim_run(&md, &road, 1, V, o, out, dg);
	isd_sim_model_fini(&md);
	return st;
}
