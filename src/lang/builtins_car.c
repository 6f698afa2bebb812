/* SPDX-License-Identifier: GPL-3.0-or-later
 * Vehicle builtins: quarter, whitenoise, and the frequency-domain analyses
 * response, modes, peaks and rms. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "isd/param.h"
#include "isd/h2.h"
#include "isd/sim.h"
#include "model_air.h"
#include "model_net.h"
#include "model_run.h"
#include "model_table.h"

static const struct isd_dim dim_mass = ISD_DIM_MASS;
static const struct isd_dim dim_stiffness = ISD_DIM_STIFFNESS;
static const struct isd_dim dim_damping = ISD_DIM_DAMPING;
static const struct isd_dim dim_speed = ISD_DIM_SPEED;
static const struct isd_dim dim_volume = ISD_DIM_VOLUME;
static const struct isd_dim dim_freq = ISD_DIM_FREQ;

/* Smith & Wang's quarter car (PHYSICS.md §1.5) and road (§1.4). */
static const double DEFAULT_MS = 250, DEFAULT_MU = 35, DEFAULT_KT = 150e3;
static const double DEFAULT_V = 25, DEFAULT_KAPPA = 5e-7;

static enum isd_status bi_quarter(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_quarter car = {0};
	enum isd_status st;
	if ((st = isd_arg_num_or(cx, c, 0, dim_mass, DEFAULT_MS, &car.ms)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 1, dim_mass, DEFAULT_MU, &car.mu)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 2, dim_stiffness, DEFAULT_KT, &car.kt)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 4, dim_damping, 0, &car.ct)) != ISD_OK)
		return st;
	if (!c->present[3])
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG, "quarter(): missing argument 'strut' (%s)",
		                  c->bi->synopsis);
	car.strut = isd_val_as_net(c->args[3]);
	if (!car.strut)
		return isd_arg_error(cx, c, 3, ISD_E_TYPE, "must be a network, got %s",
		                     isd_val_a_type_name(c->args[3]));
	double vals[] = {car.ms, car.mu, car.kt};
	static const char *const units[] = {"kg", "kg", "N/m"};
	for (size_t i = 0; i < 3; ++i) {
		if (!(vals[i] > 0) || !isfinite(vals[i]))
			return isd_arg_error(cx, c, i, ISD_E_ARG, "must be positive and finite, got %g", vals[i]);
		if (vals[i] < ISD_PARAM_MIN || vals[i] > ISD_PARAM_MAX)
			return isd_arg_error(cx, c, i, ISD_E_ARG,
			                     "is %g %s, outside the range isd computes with (%g to %g in SI "
			                     "units, so that no analysis overflows)",
			                     vals[i], units[i], ISD_PARAM_MIN, ISD_PARAM_MAX);
	}
	if (!(car.ct >= 0) || !isfinite(car.ct))
		return isd_arg_error(cx, c, 4, ISD_E_ARG, "must be zero or positive, got %g", car.ct);
	if ((st = isd_quarter_check(&car, cx->dg)) != ISD_OK)
		return st;
	struct isd_quarter_obj *q = calloc(1, sizeof *q);
	if (!q)
		return isd_err_nomem(cx, c->loc);
	q->car = car;
	const struct isd_air_obj *air = isd_val_model_as(c->args[3], &isd_type_air);
	if (air) {
		/* the air spring carries this car's body: linearise it there */
		q->has_air = true;
		q->air = (struct isd_quarter_air){car.ms, car.mu, car.kt, car.ct, air->p, isd_net_ref(air->rest)};
		q->car.strut = NULL;
		if ((st = isd_quarter_air_strut(&q->air, NAN, &q->car.strut, cx->dg)) != ISD_OK) {
			isd_net_unref(q->air.net);
			free(q);
			isd_diag_default_loc(cx->dg, c->locs[3]);
			return st;
		}
	} else {
		q->car.strut = isd_net_ref(car.strut);
	}
	return isd_val_model(&isd_type_quarter, q, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* The parameters of half(), in the order of p_half below. */
enum {
	H_MS,
	H_IY,
	H_A,
	H_B,
	H_MU_F,
	H_MU_R,
	H_KT_F,
	H_KT_R,
	H_STRUT_F,
	H_STRUT_R,
	H_CT_F,
	H_CT_R,
	H_STRUT
};

static enum isd_status bi_half(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_half car = {0};
	enum isd_status st;
	static const struct isd_dim dim_inertia = ISD_DIM_INERTIA;
	static const struct isd_dim dim_len = ISD_DIM_LENGTH;
	if ((st = isd_arg_num(cx, c, H_MS, dim_mass, &car.ms)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, H_IY, dim_inertia, &car.Iy)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, H_A, dim_len, &car.a)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, H_B, dim_len, &car.b)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_MU_F, dim_mass, DEFAULT_MU, &car.mu_f)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_MU_R, dim_mass, DEFAULT_MU, &car.mu_r)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_KT_F, dim_stiffness, DEFAULT_KT, &car.kt_f)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_KT_R, dim_stiffness, DEFAULT_KT, &car.kt_r)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_CT_F, dim_damping, 0, &car.ct_f)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, H_CT_R, dim_damping, 0, &car.ct_r)) != ISD_OK)
		return st;
	/* strut = ... sets both axles; strut_f / strut_r set one */
	for (size_t i = H_STRUT_F; i <= H_STRUT_R; ++i) {
		size_t k = c->present[i] ? i : H_STRUT;
		if (!c->present[k])
			return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
			                  "half(): missing argument '%s' (or strut = for both axles)",
			                  c->bi->params[i]);
		struct isd_net *net = isd_val_as_net(c->args[k]);
		if (!net)
			return isd_arg_error(cx, c, k, ISD_E_TYPE, "must be a network, got %s",
			                     isd_val_a_type_name(c->args[k]));
		*(i == H_STRUT_F ? &car.strut_f : &car.strut_r) = net;
	}
	if ((st = isd_half_check(&car, cx->dg)) != ISD_OK)
		return st;
	struct isd_half_obj *h = malloc(sizeof *h);
	if (!h)
		return isd_err_nomem(cx, c->loc);
	h->car = car;
	h->car.strut_f = isd_net_ref(car.strut_f);
	h->car.strut_r = isd_net_ref(car.strut_r);
	return isd_val_model(&isd_type_half, h, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* The parameters of full(), in the order of p_full below. */
enum { F_MS, F_IX, F_IY, F_A, F_B, F_TRACK, F_MU, F_KT, F_STRUTS, F_CT, F_STRUT };

/* How full() numbers its corners in the lists it takes. */
static const char full_corners[] = "front-left, front-right, rear-left, rear-right";

static enum isd_status bi_full(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_full car = {0};
	static const struct isd_dim dim_inertia = ISD_DIM_INERTIA;
	static const struct isd_dim dim_len = ISD_DIM_LENGTH;
	enum isd_status st;
	if ((st = isd_arg_num(cx, c, F_MS, dim_mass, &car.ms)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, F_IX, dim_inertia, &car.Ix)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, F_IY, dim_inertia, &car.Iy)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, F_A, dim_len, &car.a)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, F_B, dim_len, &car.b)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, F_TRACK, dim_len, &car.track)) != ISD_OK ||
	    (st = isd_arg_corners(cx, c, F_MU, dim_mass, DEFAULT_MU, full_corners, car.mu)) !=
	            ISD_OK ||
	    (st = isd_arg_corners(cx, c, F_KT, dim_stiffness, DEFAULT_KT, full_corners, car.kt)) !=
	            ISD_OK ||
	    (st = isd_arg_corners(cx, c, F_CT, dim_damping, 0, full_corners, car.ct)) != ISD_OK ||
	    (st = isd_arg_struts(cx, c, F_STRUTS, F_STRUT, full_corners, car.strut)) != ISD_OK)
		return st;
	if ((st = isd_full_check(&car, cx->dg)) != ISD_OK)
		return st;
	struct isd_full_obj *f = malloc(sizeof *f);
	if (!f)
		return isd_err_nomem(cx, c->loc);
	f->car = car;
	for (size_t k = 0; k < 4; ++k)
		f->car.strut[k] = isd_net_ref(car.strut[k]);
	return isd_val_model(&isd_type_full, f, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_whitenoise(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_whitenoise w;
	enum isd_status st;
	if ((st = isd_arg_num_or(cx, c, 0, dim_speed, DEFAULT_V, &w.V)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 1, dim_volume, DEFAULT_KAPPA, &w.kappa)) != ISD_OK)
		return st;
	if (!(w.V > 0) || !isfinite(w.V))
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "must be a positive speed, got %g m/s", w.V);
	if (!(w.kappa > 0) || !isfinite(w.kappa))
		return isd_arg_error(cx, c, 1, ISD_E_ARG, "must be positive, got %g m^3", w.kappa);
	struct isd_whitenoise *p = malloc(sizeof *p);
	if (!p)
		return isd_err_nomem(cx, c->loc);
	*p = w;
	return isd_val_model(&isd_type_whitenoise, p, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* What the analyses take, for their messages. */
static const char any_model[] = "a quarter, half or full car or a vehicle (quarter(...), half(...), full(...), vehicle(...))";
static const char rms_models[] = "a quarter, half or full car (quarter(...), half(...), full(...)) or a run (from simulate)";

/* The quarter car of argument i; otherwise an error saying which models
 * the builtin takes (`accepts`, e.g. "a quarter, half or full car"). */
static enum isd_status want_quarter(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                    const char *accepts, const struct isd_quarter **car)
{
	const struct isd_quarter_obj *q = isd_val_model_as(c->args[i], &isd_type_quarter);
	if (!q)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be %s, got %s", accepts,
		                     isd_val_a_type_name(c->args[i]));
	*car = &q->car;
	return ISD_OK;
}

/* The full car of argument i, or NULL. */
static const struct isd_full *as_full(const struct isd_call *c, size_t i)
{
	const struct isd_full_obj *f = isd_val_model_as(c->args[i], &isd_type_full);
	return f ? &f->car : NULL;
}

/* The half car of argument i, or NULL. */
static const struct isd_half *as_half(const struct isd_call *c, size_t i)
{
	const struct isd_half_obj *h = isd_val_model_as(c->args[i], &isd_type_half);
	return h ? &h->car : NULL;
}

/* Most points a response may ask for: a clear error rather than gigabytes. */
enum { MAX_POINTS = 1000000 };

/* The analyses below (response, modes, peaks, rms) report allocation
 * failures through this; it forwards to the language's one helper. */
static enum isd_status nomem(struct isd_ctx *cx, const struct isd_call *c)
{
	return isd_err_nomem(cx, c->loc);
}

/* The frequency response of the six-motion vehicle, the same road under
 * both sides, through its simulation model: |H| and phase of every output
 * per unit road displacement, with the rear delay exact. */
static enum isd_status vehicle_response(struct isd_ctx *cx, const struct isd_call *c,
                                        const struct isd_vehicle *v, double V, const double *w,
                                        size_t n, struct isd_table **out)
{
	struct isd_sim_model md = {0};
	enum isd_status st = isd_vehicle_sim_model(v, &md, cx->dg);
	if (st != ISD_OK)
		return st;
	double *work = malloc(isd_sim_model_freq_work(md.n) * sizeof *work);
	double *re = malloc(md.p * sizeof *re), *im = malloc(md.p * sizeof *im);
	struct isd_table *t = isd_table_new(n);
	const struct isd_dim rad_s = isd_dim_make(0, 0, -1, 1, 0), angle = isd_dim_make(0, 0, 0, 1, 0);
	double *wc = t ? isd_table_add_num(t, "w", rad_s, NULL, 1) : NULL;
	double *fc = wc ? isd_table_add_num(t, "f", rad_s, "Hz", 2 * M_PI) : NULL;
	double *mag[32], *ph[32];
	bool okc = work && re && im && fc && md.p <= 32;
	for (size_t k = 0; okc && k < md.p; ++k) {
		char name[64];
		struct isd_dim d;
		okc = isd_dim_div_checked(md.dims[k], isd_dim_make(0, 1, 0, 0, 0), &d) == ISD_OK;
		snprintf(name, sizeof name, "%s_phase", md.names[k]);
		okc = okc && (mag[k] = isd_table_add_num(t, md.names[k], d, NULL, 1)) &&
		      (ph[k] = isd_table_add_num(t, name, angle, "deg", M_PI / 180));
	}
	if (!okc)
		st = isd_errorf(cx->dg, c->loc, ISD_E_NOMEM, "out of memory");
	for (size_t i = 0; st == ISD_OK && i < n; ++i) {
		wc[i] = fc[i] = w[i];
		if (!isd_sim_model_freq(&md, V, w[i], re, im, work)) {
			st = isd_errorf(cx->dg, c->loc, ISD_E_NUMERIC,
			                "response(): %g rad/s falls on an undamped mode of the vehicle", w[i]);
			break;
		}
		for (size_t k = 0; k < md.p; ++k) {
			mag[k][i] = hypot(re[k], im[k]);
			ph[k][i] = atan2(im[k], re[k]);
		}
	}
	/* phases unwrapped along frequency, as for the other models */
	for (size_t k = 0; st == ISD_OK && k < md.p; ++k)
		for (size_t i = 1; i < n; ++i) {
			double d = ph[k][i] - ph[k][i - 1];
			ph[k][i] -= 2 * M_PI * nearbyint(d / (2 * M_PI));
		}
	free(work);
	free(re);
	free(im);
	isd_sim_model_fini(&md);
	if (st != ISD_OK) {
		isd_table_free(t);
		return st;
	}
	*out = t;
	return ISD_OK;
}

/* A numerical failure deep in an analysis names the analysis: "modes(): the
 * roots ... cannot be resolved". */
static enum isd_status named(struct isd_ctx *cx, const struct isd_call *c, enum isd_status st)
{
	size_t k = strlen(c->bi->name);
	if (st == ISD_E_NUMERIC &&
	    !(strncmp(cx->dg->msg, c->bi->name, k) == 0 && cx->dg->msg[k] == '(')) {
		char msg[sizeof cx->dg->msg];
		int room = (int)(sizeof msg - k - 4);
		snprintf(msg, sizeof msg, "%s(): %.*s", c->bi->name, room > 0 ? room : 0,
		         cx->dg->msg);
		memcpy(cx->dg->msg, msg, sizeof msg);
	}
	return st;
}

static enum isd_status bi_response(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_quarter *car = NULL;
	double w0, w1;
	long n = 200;
	const char *spacing = "log";
	enum isd_status st;
	const struct isd_half *half = as_half(c, 0);
	const struct isd_full *full = as_full(c, 0);
	const struct isd_vehicle_obj *veh = isd_val_model_as(c->args[0], &isd_type_vehicle);
	if ((!half && !full && !veh && (st = want_quarter(cx, c, 0, any_model, &car)) != ISD_OK) ||
	    (st = isd_arg_num(cx, c, 1, dim_freq, &w0)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, 2, dim_freq, &w1)) != ISD_OK ||
	    (c->present[3] && (st = isd_arg_count(cx, c, 3, 1, MAX_POINTS, &n)) != ISD_OK) ||
	    (c->present[4] && (st = isd_arg_str(cx, c, 4, &spacing)) != ISD_OK))
		return st;
	bool log_spacing = strcmp(spacing, "log") == 0;
	if (!log_spacing && strcmp(spacing, "linear") != 0)
		return isd_arg_error(cx, c, 4, ISD_E_ARG, "must be \"log\" or \"linear\", got \"%s\"", spacing);
	if (!(w1 > w0) && n > 1)
		return isd_arg_error(cx, c, 2, ISD_E_ARG, "must be above 'from' (from = %g rad/s, to = %g rad/s)",
		                     w0, w1);
	if (car && c->present[5])
		return isd_arg_error(cx, c, 5, ISD_E_ARG,
		                     "means nothing for a quarter car (speed sets a half or full car's "
		                     "wheelbase delay)");
	if (log_spacing && !(w0 > 0))
		return isd_arg_error(cx, c, 1, ISD_E_ARG,
		                     "must be above zero for log spacing (or use spacing = \"linear\")");
	if (w0 < 0)
		return isd_arg_error(cx, c, 1, ISD_E_ARG, "must not be negative");
	double V = 0;
	enum isd_full_input in = ISD_FIN_BOTH;
	if (c->present[6]) {
		const char *name;
		if ((st = isd_arg_str(cx, c, 6, &name)) != ISD_OK)
			return st;
		bool found = false;
		for (int k = ISD_FIN_BOTH; k <= ISD_FIN_ANTI && !found; ++k)
			if (strcmp(isd_full_input_name((enum isd_full_input)k), name) == 0) {
				in = (enum isd_full_input)k;
				found = true;
			}
		if (!found || !full)
			return isd_arg_error(cx, c, 6, ISD_E_ARG, full ? "must be \"both\", \"left\", \"right\" or \"anti\", got \"%s\""
			                                             : "is for a full car (got \"%s\")", name);
	}
	if ((half || full || veh) && (st = isd_arg_num(cx, c, 5, dim_speed, &V)) != ISD_OK) {
		if (!c->present[5]) {
			isd_diag_clear(cx->dg);
			return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
			                  "response(): a half or full car needs `speed` (the rear axle's road is the "
			                  "front's delayed by wheelbase / speed)");
		}
		return st;
	}
	if ((st = isd_ctx_charge(cx, (double)n / 1000, c->loc)) != ISD_OK)
		return st;
	double *w = malloc((size_t)n * sizeof *w);
	if (!w)
		return nomem(cx, c);
	st = log_spacing ? isd_freq_logspace(w0, w1, (size_t)n, w, cx->dg)
	                 : isd_freq_linspace(w0, w1, (size_t)n, w, cx->dg);
	struct isd_table *t = NULL;
	if (st == ISD_OK)
		st = veh ? vehicle_response(cx, c, &veh->v, V, w, (size_t)n, &t)
		     : full ? isd_full_response(full, V, in, w, (size_t)n, &t, cx->dg)
		     : half ? isd_half_response(half, V, w, (size_t)n, &t, cx->dg)
		            : isd_quarter_response(car, w, (size_t)n, &t, cx->dg);
	free(w);
	if (st != ISD_OK)
		return named(cx, c, st);
	return isd_val_table(t, out) ? ISD_OK : nomem(cx, c);
}

static enum isd_status bi_modes(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_quarter *car = NULL;
	const struct isd_half *half = as_half(c, 0);
	const struct isd_full *full = as_full(c, 0);
	const struct isd_vehicle_obj *veh = isd_val_model_as(c->args[0], &isd_type_vehicle);
	enum isd_status st = half || full || veh ? ISD_OK : want_quarter(cx, c, 0, any_model, &car);
	struct isd_table *t = NULL;
	if (st == ISD_OK)
		st = veh ? isd_vehicle_modes(&veh->v, &t, cx->dg)
		     : full ? isd_full_modes(full, &t, cx->dg)
		     : half ? isd_half_modes(half, &t, cx->dg) : isd_quarter_modes(car, &t, cx->dg);
	if (st != ISD_OK)
		return named(cx, c, st);
	return isd_val_table(t, out) ? ISD_OK : nomem(cx, c);
}

static enum isd_status output_by_name(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                      enum isd_qout *o)
{
	const char *name = "zs";
	enum isd_status st;
	if (c->present[i] && (st = isd_arg_str(cx, c, i, &name)) != ISD_OK)
		return st;
	for (int k = 0; k < ISD_QOUT_N; ++k)
		if (strcmp(isd_qout_name((enum isd_qout)k), name) == 0) {
			*o = (enum isd_qout)k;
			return ISD_OK;
		}
	return isd_arg_error(cx, c, i, ISD_E_ARG,
	                     "must name an output: \"zs\", \"zu\", \"acc\", \"defl\" or \"tyre\", got \"%s\"",
	                     name);
}

static enum isd_status bi_peaks(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_quarter *car = NULL;
	enum isd_qout o = ISD_QOUT_ZS;
	enum isd_status st;
	if ((st = want_quarter(cx, c, 0, "a quarter car (quarter(...))", &car)) != ISD_OK ||
	    (st = output_by_name(cx, c, 1, &o)) != ISD_OK)
		return st;
	struct isd_table *t = NULL;
	if ((st = isd_quarter_peaks_table(car, o, &t, cx->dg)) != ISD_OK)
		return st;
	return isd_val_table(t, out) ? ISD_OK : nomem(cx, c);
}

/* The reasons of the infinite measures as one sentence per distinct
 * reason, naming the measures it applies to ("J1, J3: undamped mode ..."). */
static void group_reasons(const char *const *keys, const double *J, const char (*reason)[160], size_t n,
                          char *why, size_t size)
{
	size_t used = 0;
	bool done[16] = {false};
	why[0] = '\0';
	for (size_t i = 0; i < n && i < 16; ++i) {
		if (!isinf(J[i]) || done[i] || used >= size)
			continue;
		used += (size_t)snprintf(why + used, size - used, "%s%s", used ? "; " : "", keys[i]);
		for (size_t j = i + 1; j < n && j < 16; ++j)
			if (isinf(J[j]) && !done[j] && strcmp(reason[i], reason[j]) == 0 && used < size) {
				done[j] = true;
				used += (size_t)snprintf(why + used, size - used, ", %s", keys[j]);
			}
		if (used < size)
			used += (size_t)snprintf(why + used, size - used, ": %s", reason[i]);
	}
}

/* rms of a half car: every output (displacements and angles are inf: a
 * random walk under white road velocity), with the exact wheelbase delay. */
static enum isd_status half_rms(struct isd_ctx *cx, const struct isd_call *c, const struct isd_half *half,
                                struct isd_whitenoise wn, struct isd_value *out)
{
	if (c->present[2])
		return isd_arg_error(cx, c, 2, ISD_E_ARG, "is for a quarter car (not yet for a half car)");
	struct isd_half_rms r;
	enum isd_status st = isd_half_rms(half, wn.V, wn.kappa, &r, cx->dg);
	if (st != ISD_OK)
		return st;
	static const struct isd_dim dims[ISD_HOUT_N] = {
		{{0, 2, 0, 0, 0}}, {{0, 0, 0, 2, 0}}, {{0, 2, -4, 0, 0}}, {{0, 0, -4, 2, 0}},
		{{0, 2, 0, 0, 0}}, {{0, 2, 0, 0, 0}}, {{2, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}},
	};
	const char *keys[ISD_HOUT_N];
	for (size_t i = 0; i < ISD_HOUT_N; ++i)
		keys[i] = isd_hout_name((enum isd_hout)i);
	char why[ISD_HOUT_N * 170];
	group_reasons(keys, r.J, (const char (*)[160])r.reason, ISD_HOUT_N, why, sizeof why);
	struct isd_record *rec = isd_record_new(ISD_HOUT_N + (why[0] ? 1 : 0));
	if (!rec)
		return nomem(cx, c);
	bool okr = true;
	for (size_t i = 0; i < ISD_HOUT_N; ++i)
		okr = okr && isd_record_set(rec, i, isd_hout_name((enum isd_hout)i), isd_val_num(r.J[i], dims[i]));
	if (why[0]) {
		struct isd_value sv;
		okr = okr && isd_val_str(why, strlen(why), &sv) && isd_record_set(rec, ISD_HOUT_N, "why", sv);
	}
	*out = isd_val_record(rec);
	return okr ? ISD_OK : nomem(cx, c);
}

/* rms of a full car: every output, with the wheelbase delay and the two
 * tracks' coherence rho (0: independent, 1: the same road). */
static enum isd_status full_rms(struct isd_ctx *cx, const struct isd_call *c, const struct isd_full *full,
                                struct isd_whitenoise wn, struct isd_value *out)
{
	if (c->present[2])
		return isd_arg_error(cx, c, 2, ISD_E_ARG, "is for a quarter car (not yet for a full car)");
	double rho = 0;
	enum isd_status st = isd_arg_num_or(cx, c, 3, ISD_DIM_NONE, 0, &rho);
	if (st != ISD_OK)
		return st;
	if (!(rho >= -1 && rho <= 1))
		return isd_arg_error(cx, c, 3, ISD_E_ARG, "must be between -1 and 1, got %g", rho);
	struct isd_full_rms r;
	if ((st = isd_full_rms(full, wn.V, wn.kappa, rho, &r, cx->dg)) != ISD_OK)
		return st;
	static const struct isd_dim len = {{0, 2, 0, 0, 0}}, ang = {{0, 0, 0, 2, 0}}, acc = {{0, 2, -4, 0, 0}},
	                            aacc = {{0, 0, -4, 2, 0}}, force = {{2, 2, -4, 0, 0}};
	const char *keys[ISD_FOUT_N];
	struct isd_dim dims[ISD_FOUT_N];
	for (size_t i = 0; i < ISD_FOUT_N; ++i) {
		keys[i] = isd_fout_name((enum isd_fout)i);
		dims[i] = i == ISD_FOUT_ZS ? len : i == ISD_FOUT_ACC ? acc : i == ISD_FOUT_PITCH || i == ISD_FOUT_ROLL ? ang
		          : i == ISD_FOUT_PITCH_ACC || i == ISD_FOUT_ROLL_ACC ? aacc : i < ISD_FOUT_TYRE1 ? len : force;
	}
	char why[ISD_FOUT_N * 170];
	group_reasons(keys, r.J, (const char (*)[160])r.reason, ISD_FOUT_N, why, sizeof why);
	struct isd_record *rec = isd_record_new(ISD_FOUT_N + (why[0] ? 1 : 0));
	if (!rec)
		return nomem(cx, c);
	bool okr = true;
	for (size_t i = 0; i < ISD_FOUT_N; ++i)
		okr = okr && isd_record_set(rec, i, keys[i], isd_val_num(r.J[i], dims[i]));
	if (why[0]) {
		struct isd_value sv;
		okr = okr && isd_val_str(why, strlen(why), &sv) && isd_record_set(rec, ISD_FOUT_N, "why", sv);
	}
	*out = isd_val_record(rec);
	return okr ? ISD_OK : nomem(cx, c);
}

static enum isd_status bi_rms(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	/* rms(run, output, from, to): the second form, bound by the binder */
	if (c->form)
		return isd_run_rms_call(cx, c, out);
	if (isd_val_model_as(c->args[0], &isd_type_run))
		return isd_arg_error(cx, c, 0, ISD_E_ARG,
		                     "is a run: give it first or as run = (rms(run, output, from = start, "
		                     "to = end))");
	const struct isd_quarter *car = NULL;
	const struct isd_half *half = as_half(c, 0);
	const struct isd_full *full = as_full(c, 0);
	enum isd_status st = half || full ? ISD_OK : want_quarter(cx, c, 0, rms_models, &car);
	if (st != ISD_OK)
		return st;
	struct isd_whitenoise wn = {DEFAULT_V, DEFAULT_KAPPA};
	if (c->present[1]) {
		const struct isd_whitenoise *w = isd_val_model_as(c->args[1], &isd_type_whitenoise);
		if (!w)
			return isd_arg_error(cx, c, 1, ISD_E_TYPE, "must be a white-noise road (whitenoise(...)), got %s",
			                     isd_val_a_type_name(c->args[1]));
		wn = *w;
	}
	if (c->present[3] && !full)
		return isd_arg_error(cx, c, 3, ISD_E_ARG, "is for a full car (the coherence of its two tracks)");
	if (half)
		return half_rms(cx, c, half, wn, out);
	if (full)
		return full_rms(cx, c, full, wn, out);
	enum isd_weighting wt = ISD_WEIGHT_NONE;
	if (c->present[2]) {
		const char *name;
		if ((st = isd_arg_str(cx, c, 2, &name)) != ISD_OK)
			return st;
		if (!isd_weighting_from_name(name, &wt))
			return isd_arg_error(cx, c, 2, ISD_E_ARG,
			                     "must be an ISO 2631-1 weighting: \"Wk\", \"Wd\", \"Wc\", \"We\", \"Wj\", "
			                     "\"Wf\" or \"none\", got \"%s\"", name);
	}
	struct isd_rms r;
	if ((st = isd_quarter_rms(car, wn.V, wn.kappa, wt, &r, cx->dg)) != ISD_OK)
		return named(cx, c, st);
	static const char *const keys[] = {"J1", "J3", "J5", "aw"};
	static const struct isd_dim dims[] = {{{0, 2, -4, 0, 0}}, {{2, 2, -4, 0, 0}}, {{0, 2, 0, 0, 0}},
	                                      {{0, 2, -4, 0, 0}}};
	size_t nj = wt == ISD_WEIGHT_NONE ? 3 : 4;
	char why[4 * 170];
	group_reasons(keys, r.J, (const char (*)[160])r.reason, nj, why, sizeof why);
	struct isd_record *rec = isd_record_new(nj + (why[0] ? 1 : 0));
	if (!rec)
		return nomem(cx, c);
	bool okr = true;
	for (size_t i = 0; i < nj; ++i)
		okr = okr && isd_record_set(rec, i, keys[i], isd_val_num(r.J[i], dims[i]));
	if (why[0]) {
		struct isd_value s;
		okr = okr && isd_val_str(why, strlen(why), &s) && isd_record_set(rec, nj, "why", s);
	}
	*out = isd_val_record(rec);
	return okr ? ISD_OK : nomem(cx, c);
}

static const char *const p_quarter[] = {"ms", "mu", "kt", "strut", "ct", NULL};
static const char *const p_wn[] = {"V", "kappa", NULL};
static const char *const p_response[] = {"car", "from", "to", "points", "spacing", "speed", "input", NULL};
static const char *const p_full[] = {"ms", "Ix", "Iy", "a", "b", "track", "mu", "kt", "struts", "ct", "strut", NULL};
static const char *const p_half[] = {"ms", "Iy", "a", "b", "mu_f", "mu_r", "kt_f", "kt_r", "strut_f", "strut_r", "ct_f", "ct_r", "strut", NULL};
static const char *const p_car[] = {"car", NULL};
static const char *const p_peaks[] = {"car", "output", NULL};
static const char *const p_rms[] = {"car", "wn", "weighting", "coherence", NULL};

const struct isd_builtin isd_builtins_car[] = {
	{"quarter", p_quarter, 0, false, bi_quarter, "quarter(ms = 250 kg, mu = 35 kg, kt = 150 kN/m, strut, ct = 0)",
	 "A quarter car: body mass ms on the strut network, wheel mass mu on a tyre\n"
	 "of stiffness kt (and damping ct).  The defaults are Smith & Wang's car;\n"
	 "the strut is required.  Inerters across the strut couple the two masses.\n"
	 "An air spring in the strut is linearised at this car's static load\n"
	 "(ms g), and simulate() runs its nonlinear model.",
	 "quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m)))", "vehicles"},
	{"half", p_half, 4, false, bi_half,
	 "half(ms, Iy, a, b, mu_f = 35 kg, mu_r = 35 kg, kt_f = 150 kN/m, kt_r = 150 kN/m, strut_f, strut_r, ct_f = 0, ct_r = 0, strut)",
	 "A half car in the pitch plane: body mass ms and pitch inertia Iy, front\n"
	 "axle a and rear axle b from the centre of mass, a wheel and tyre and any\n"
	 "strut network at each axle (strut = ... for both).  Outputs zs (heave),\n"
	 "pitch (nose up), acc, pitch_acc, defl_f, defl_r, tyre_f, tyre_r.  The rear\n"
	 "wheel sees the front's road delayed exactly by (a + b) / speed.",
	 "half(ms = 1200 kg, Iy = 2100 kg*m^2, a = 1.2 m, b = 1.5 m, strut = parallel(spring(40 kN/m), damper(3 kN*s/m)))",
	 "vehicles"},
	{"full", p_full, 6, false, bi_full,
	 "full(ms, Ix, Iy, a, b, track, mu = 35 kg, kt = 150 kN/m, struts, ct = 0, strut)",
	 "A full car: body mass ms with roll and pitch inertias Ix, Iy, axles a in\n"
	 "front of and b behind the centre of mass, wheels `track` apart, and at\n"
	 "each corner (front-left, front-right, rear-left, rear-right) a wheel mu,\n"
	 "a tyre kt (and ct) and a strut network: struts = [FL, FR, RL, RR], or\n"
	 "strut = one network for all; mu, kt, ct take one value or four.  Outputs\n"
	 "zs, acc, pitch (nose up), roll (right side down), pitch_acc, roll_acc,\n"
	 "defl1..4, tyre1..4.  response(..., speed, input = \"both\" | \"left\" |\n"
	 "\"right\" | \"anti\"), rms(..., coherence = 0) of its two tracks, and\n"
	 "simulate on a road (both tracks) or on tracks(left, right).",
	 "full(ms = 1200 kg, Ix = 450 kg*m^2, Iy = 2100 kg*m^2, a = 1.2 m, b = 1.5 m, track = 1.5 m, strut = parallel(spring(30 kN/m), damper(2 kN*s/m)))",
	 "vehicles"},
	{"whitenoise", p_wn, 0, false, bi_whitenoise, "whitenoise(V = 25 m/s, kappa = 5e-7 m^3)",
	 "A random road as Smith & Wang model it: spatial spectrum kappa |n|^-2 (two\n"
	 "sided, per cycle/m) driven at speed V, so that the road velocity is white\n"
	 "with two-sided PSD 4 pi^2 kappa V.  The default is their road.",
	 "whitenoise(V = 30 m/s)", "roads"},
	{"response", p_response, 3, false, bi_response,
	 "response(car, from, to, points = 200, spacing = \"log\", speed, input = \"both\")",
	 "Frequency response at `points` frequencies from `from` to `to` (rad/s or\n"
	 "Hz; spacing \"log\" or \"linear\").  Columns: w [rad/s], f [Hz], then per\n"
	 "output (zs, zu, acc, defl, tyre) the gain per unit road displacement and\n"
	 "its phase <out>_phase in degrees (a lag is negative), then the gains per\n"
	 "unit road velocity acc_v [1/s], defl_v [s], tyre_v [N*s/m].  defl is\n"
	 "zs - zu; tyre is the dynamic tyre load kt (zu - zr) + ct (zu' - zr').\n"
	 "A half car needs `speed`: its outputs (see half) respond to the front\n"
	 "road with the rear's exact delay e^(-jw(a+b)/speed).",
	 "response(quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m))), 1 rad/s, 100 rad/s, 5)",
	 "analysis"},
	{"modes", p_car, 1, false, bi_modes, "modes(car)",
	 "The poles of the car (a quarter car's from its characteristic polynomial,\n"
	 "the others' from the eigenvalues of a minimal state-space model): kind\n"
	 "(oscillatory or real), natural frequency w [rad/s] and f [Hz], damping\n"
	 "ratio zeta, damped frequency wd, real part sigma and damped (yes when\n"
	 "zeta > 1e-10, the stability decision rms and explore use too).  Pairs\n"
	 "appear once.",
	 "modes(quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m))))", "analysis"},
	{"peaks", p_peaks, 1, false, bi_peaks, "peaks(car, output = \"zs\")",
	 "The resonance peaks of |output / road displacement|: frequency w [rad/s],\n"
	 "f [Hz] and gain.  The first peak of zs is the body's natural frequency as\n"
	 "read off the transfer function.",
	 "peaks(quarter(strut = parallel(spring(60 kN/m), damper(500 N*s/m))))", "analysis"},
	{"rms", p_rms, 1, false, bi_rms,
	 "rms(car, wn = whitenoise(), weighting = \"none\", coherence = 0) or rms(run, output, from = start, to = end)",
	 "RMS measures under the white-noise road wn, as Smith & Wang (2004):\n"
	 "J = 2 pi sqrt(V kappa) ||H||2 with H from road velocity.  J1 body\n"
	 "acceleration [m/s^2], J3 dynamic tyre load [N], J5 suspension deflection\n"
	 "[m]; with weighting = \"Wk\" (ISO 2631-1, vertical) also aw, the weighted\n"
	 "RMS acceleration.  Exact H2 norms (Astrom's algorithm).  A measure that\n"
	 "is unbounded (an undamped mode, an unstable car, tyre damping passing\n"
	 "road velocity straight to the tyre load) is inf, and the field `why` says\n"
	 "why.  Given a run from simulate(), the RMS of one output over [from, to]\n"
	 "(trapezoidal rule on the samples).",
	 "rms(quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m))))", "analysis"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
