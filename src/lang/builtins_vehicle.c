/* SPDX-License-Identifier: GPL-3.0-or-later
 * The ISD full-vehicle paper's model in the language: vehicle(...),
 * paper_vehicle(...), paper_road(...). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "choice.h"
#include "model_air.h"
#include "model_net.h"
#include "model_table.h"

/* Check the data; print what it warns about; wrap (the value takes the
 * strut references of v). */
static enum isd_status wrap_vehicle(struct isd_ctx *cx, const struct isd_call *c, struct isd_vehicle *v,
                                    struct isd_value *out)
{
	struct isd_vehicle_report rep;
	enum isd_status st = isd_vehicle_check(v, &rep, cx->dg);
	if (st != ISD_OK) {
		isd_vehicle_fini(v);
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	for (size_t i = 0; i < rep.nwarn; ++i)
		fprintf(cx->err, "%s(): warning: %s\n", c->bi->name, rep.warn[i]);
	struct isd_vehicle_obj *o = malloc(sizeof *o);
	if (!o) {
		isd_vehicle_fini(v);
		return isd_err_nomem(cx, c->loc);
	}
	o->v = *v;
	return isd_val_model(&isd_type_vehicle, o, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* How vehicle() numbers its corners in the lists it takes (the paper's
 * numbering). */
static const char vehicle_corners[] = "corners 1 to 4";

enum { V_M, V_MS, V_MU, V_IX, V_IY, V_IZ, V_I, V_IXZ, V_H, V_LS, V_A, V_E, V_D, V_KT, V_STRUTS, V_CT, V_STRUT, V_ZS_AT };

/* zs_at = "body" (default) or "R": where zs, a and e are measured. */
static enum isd_status zs_at_arg(struct isd_ctx *cx, const struct isd_call *c, size_t i, enum isd_zs_at *z)
{
	*z = ISD_ZS_AT_BODY;
	if (!c->present[i])
		return ISD_OK;
	size_t k;
	enum isd_status st = isd_arg_choice(cx, c, i, &k);
	if (st != ISD_OK)
		return st;
	/* options.c's values are the library's names (a unit test checks) */
	const char *s = isd_option_find(c->bi->name, c->params[i])->choices[k].value;
	for (int e = ISD_ZS_AT_BODY; e <= ISD_ZS_AT_R; ++e)
		if (strcmp(s, isd_zs_at_name((enum isd_zs_at)e)) == 0) {
			*z = (enum isd_zs_at)e;
			return ISD_OK;
		}
	return isd_arg_error(cx, c, i, ISD_E_ARG, "names no place of the library (a defect of isd)");
}

static enum isd_status bi_vehicle(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_vehicle v = {0};
	static const struct isd_dim mass = ISD_DIM_MASS, inertia = ISD_DIM_INERTIA,
	                            len = ISD_DIM_LENGTH, stiff = ISD_DIM_STIFFNESS,
	                            damp = ISD_DIM_DAMPING;
	const char *const corners = vehicle_corners;
	enum isd_status st;
	if ((st = isd_arg_num(cx, c, V_M, mass, &v.m)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_MS, mass, &v.ms)) != ISD_OK ||
	    (st = isd_arg_corners(cx, c, V_MU, mass, 0, corners, v.mu)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_IX, inertia, &v.Ix)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_IY, inertia, &v.Iy)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_IZ, inertia, &v.Iz)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_I, inertia, &v.I)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, V_IXZ, inertia, 0, &v.Ixz)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, V_H, len, 0, &v.H)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, V_LS, len, 0, &v.Ls)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_A, len, &v.a)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_E, len, &v.e)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, V_D, len, &v.d)) != ISD_OK ||
	    (st = isd_arg_corners(cx, c, V_KT, stiff, 150e3, corners, v.kt)) != ISD_OK ||
	    (st = isd_arg_corners(cx, c, V_CT, damp, 0, corners, v.ct)) != ISD_OK ||
	    (st = zs_at_arg(cx, c, V_ZS_AT, &v.zs_at)) != ISD_OK)
		return st;
	if (!c->present[V_MU])
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
		                  "vehicle(): missing argument 'mu' (one value or a list of four: %s)", corners);
	if ((st = isd_arg_struts(cx, c, V_STRUTS, V_STRUT, corners, v.strut)) != ISD_OK)
		return st;
	for (size_t k = 0; k < 4; ++k)
		isd_net_ref(v.strut[k]);
	return wrap_vehicle(cx, c, &v, out);
}

static enum isd_status flag(struct isd_ctx *cx, const struct isd_call *c, size_t i, bool def, bool *b)
{
	*b = def;
	return isd_arg_bool(cx, c, i, b);
}

static enum isd_status bi_paper_vehicle(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	bool corrected, isd;
	enum isd_zs_at zs_at;
	enum isd_status st;
	if ((st = flag(cx, c, 0, true, &corrected)) != ISD_OK || (st = flag(cx, c, 1, true, &isd)) != ISD_OK ||
	    (st = zs_at_arg(cx, c, 2, &zs_at)) != ISD_OK)
		return st;
	struct isd_vehicle v;
	if ((st = isd_vehicle_paper_data(&v, corrected, isd, cx->dg)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	v.zs_at = zs_at;
	return wrap_vehicle(cx, c, &v, out);
}

static enum isd_status bi_paper_road(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_paper_road_obj r;
	isd_paper_road_init(&r.p);
	size_t kind_k;
	enum isd_status st = isd_arg_choice(cx, c, 0, &kind_k);
	if (st != ISD_OK)
		return st;
	/* options.c's values are the library's names (a unit test checks) */
	const char *kind = isd_option_find("paper_road", "kind")->choices[kind_k].value;
	bool found = false;
	for (int k = ISD_PAPER_PERIODIC; k <= ISD_PAPER_COUPLED && !found; ++k)
		if (strcmp(isd_paper_kind_name((enum isd_paper_kind)k), kind) == 0) {
			r.kind = (enum isd_paper_kind)k;
			found = true;
		}
	if (!found)
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "names no road of the library (a defect of isd)");
	if ((st = flag(cx, c, 1, false, &r.p.hz)) != ISD_OK || (st = flag(cx, c, 2, false, &r.p.phase)) != ISD_OK)
		return st;
	if (c->present[3]) {
		/* in options.c's order: "left", "both", "shift" */
		static const enum isd_paper_side sides[] = {ISD_PSIDE_LEFT, ISD_PSIDE_BOTH, ISD_PSIDE_SHIFT};
		size_t k;
		if ((st = isd_arg_choice(cx, c, 3, &k)) != ISD_OK)
			return st;
		r.p.side = sides[k];
	}
	if ((st = isd_arg_num_or(cx, c, 4, isd_dim_make(0, 1, 0, 0, 0), 0, &r.p.shift)) != ISD_OK)
		return st;
	if (c->present[5]) {
		long n;
		if ((st = isd_arg_count(cx, c, 5, 1, 1000, &n)) != ISD_OK)
			return st;
		r.p.count = n;
	}
	struct isd_paper_road_obj *p = malloc(sizeof *p);
	if (!p)
		return isd_err_nomem(cx, c->loc);
	*p = r;
	return isd_val_model(&isd_type_paper_road, p, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* The full-vehicle paper's objective over a speed sweep: for each row,
 * sum_k w_k x_k / min x_k over the columns (JSD, DXC, DZH by default). */
static enum isd_status bi_speed_objective(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_table *t = isd_val_model_as(c->args[0], &isd_type_table);
	if (!t)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a table (a sweep over speed), got %s",
		                     isd_val_a_type_name(c->args[0]));
	static const char *const def_cols[] = {"JSD", "DXC", "DZH"};
	double w[8] = {0.4, 0.3, 0.3};
	const char *cols[8] = {def_cols[0], def_cols[1], def_cols[2]};
	size_t n = 3;
	if (c->present[2]) {
		const struct isd_list *l = c->args[2].kind == ISD_V_LIST ? (const struct isd_list *)c->args[2].u.o : NULL;
		if (!l || l->n == 0 || l->n > 8)
			return isd_arg_error(cx, c, 2, ISD_E_ARG, "must be a list of 1 to 8 column names");
		for (size_t k = 0; k < l->n; ++k) {
			if (l->v[k].kind != ISD_V_STR)
				return isd_arg_error(cx, c, 2, ISD_E_TYPE, "must hold column names in quotes");
			cols[k] = ((const struct isd_str *)l->v[k].u.o)->s;
		}
		n = l->n;
	}
	if (c->present[1]) {
		const struct isd_list *l = c->args[1].kind == ISD_V_LIST ? (const struct isd_list *)c->args[1].u.o : NULL;
		if (!l || l->n != n)
		{
			char got[64];
			if (l)
				snprintf(got, sizeof got, "a list of %zu", l->n);
			return isd_arg_error(cx, c, 1, ISD_E_ARG, "must be a list of %zu weights, one per column, got %s",
			                     n, l ? got : isd_val_a_type_name(c->args[1]));
		}
		for (size_t k = 0; k < n; ++k) {
			if (l->v[k].kind != ISD_V_NUM || !isd_dim_is_none(l->v[k].u.q.dim))
				return isd_arg_error(cx, c, 1, ISD_E_TYPE, "must hold plain numbers, element %zu is %s",
				                     k + 1, l->v[k].kind == ISD_V_NUM ? "a quantity with a unit"
				                                                      : isd_val_a_type_name(l->v[k]));
			w[k] = l->v[k].u.q.x;
			/* a weighted sum of normalised measures: each weight counts a
			 * measure for or not at all, never against */
			if (!(w[k] >= 0) || isinf(w[k]))
				return isd_arg_error(cx, c, 1, ISD_E_ARG,
				                     "must hold finite weights of at least 0, element %zu is %g", k + 1,
				                     w[k]);
		}
	} else if (n != 3) {
		for (size_t k = 0; k < n; ++k)
			w[k] = 1.0 / (double)n;
	}
	struct isd_list *r = isd_list_new(t->nrow);
	if (!r)
		return isd_err_nomem(cx, c->loc);
	for (size_t i = 0; i < t->nrow; ++i)
		r->v[i] = isd_val_num(0, ISD_DIM_NONE);
	for (size_t k = 0; k < n; ++k) {
		long j = isd_table_find(t, cols[k]);
		if (j < 0 || !t->cols[j].num) {
			isd_val_unref(isd_val_list(r));
			return isd_arg_error(cx, c, 0, ISD_E_NAME, "has no number column '%s'", cols[k]);
		}
		double mn = INFINITY;
		for (size_t i = 0; i < t->nrow; ++i)
			mn = fmin(mn, t->cols[j].num[i]);
		if (!(mn > 0)) {
			isd_val_unref(isd_val_list(r));
			return isd_arg_error(cx, c, 0, ISD_E_NUMERIC, "column '%s' must be positive to be normalised", cols[k]);
		}
		for (size_t i = 0; i < t->nrow; ++i)
			r->v[i].u.q.x += w[k] * t->cols[j].num[i] / mn;
	}
	*out = isd_val_list(r);
	return ISD_OK;
}

static const char *const p_vehicle[] = {"m", "ms", "mu", "Ix", "Iy", "Iz", "I", "Ixz", "H", "Ls",
                                        "a", "e", "d", "kt", "struts", "ct", "strut", "zs_at", NULL};
static const char *const p_paper_vehicle[] = {"corrected", "isd", "zs_at", NULL};
static const char *const p_objective[] = {"t", "weights", "columns", NULL};
static const char *const p_paper_road[] = {"kind", "hz", "phase", "side", "shift", "count", NULL};

const struct isd_builtin isd_builtins_vehicle[] = {
	{"vehicle", p_vehicle, 0, false, bi_vehicle,
	 "vehicle(m, ms, mu, Ix, Iy, Iz, I, Ixz, H, Ls, a, e, d, kt, struts, ct, strut, zs_at = \"body\")",
	 "The ISD full-vehicle paper's model: body (ms, Ix, Iy, Iz, Ixz) with\n"
	 "vertical, pitch, roll, yaw, longitudinal and lateral motion about the roll\n"
	 "centre H below it, vehicle mass m and yaw inertia I, axles a in front of\n"
	 "and e behind the point zs is measured at, half tread d, four wheels mu and\n"
	 "tyres kt, and a strut network at each corner, numbered as the paper: 1, 2\n"
	 "front, 3, 4 rear, 1 and 4 on one side (struts = [...], or strut = one for\n"
	 "all).  The body's centre of mass lies Ls ahead of the vehicle's reference\n"
	 "point R (on the roll axis below the vehicle's centre of mass).  zs_at:\n"
	 "\"body\" (default, Table 1's geometry) measures zs, a and e at the body's\n"
	 "centre of mass, and Ls enters only the yaw coupling Ixz + ms H Ls; \"R\"\n"
	 "(the paper's equations) measures them at R, the body heaving by zs + Ls\n"
	 "pitch, which gives the paper's ms (zs'' - Ls theta'') and ms Ls^2 in the\n"
	 "pitch inertia; zs and acc are then R's, and the body's centre of mass\n"
	 "(a - Ls behind the front axle) must lie between the axles.  \"R\" with a,\n"
	 "e is \"body\" with a - Ls, e + Ls.  The data are checked: an indefinite\n"
	 "body inertia (Ix Iz < Ixz^2) or mass matrix is refused, m != ms + sum mu\n"
	 "and a large static sag are warned about.  Outputs as full() plus yaw,\n"
	 "yaw_acc, lat_acc, lon_acc.",
	 "modes(vehicle(m = 1662 kg, ms = 1342 kg, mu = 80 kg, Ix = 521 kg*m^2, Iy = 2436 kg*m^2, Iz = 2120 kg*m^2, I = 2414 kg*m^2, Ixz = 116.5 kg*m^2, H = 0.083 m, Ls = 0.12 m, a = 1.219 m, e = 1.252 m, d = 0.72 m, strut = parallel(spring(40 kN/m), damper(2 kN*s/m))))", "vehicles"},
	{"paper_vehicle", p_paper_vehicle, 0, false, bi_paper_vehicle,
	 "paper_vehicle(corrected = true, isd = true, zs_at = \"body\")",
	 "The full-vehicle paper's Table 1 with its two-stage ISD struts (isd =\n"
	 "false: the passive k1 || c1 struts).  As printed (corrected = false) the\n"
	 "body inertia is indefinite and vehicle() refuses it; the corrected set\n"
	 "reads Ixz = 116.5 kg*m^2 (a misplaced decimal point) and m = ms + sum mu.\n"
	 "zs_at = \"R\": the paper's heave-pitch terms in Ls (see vehicle).",
	 "paper_vehicle(isd = false)", "vehicles"},
	{"paper_road", p_paper_road, 1, false, bi_paper_road,
	 "paper_road(kind, hz = false, phase = false, side = \"left\", shift = 0 m, count = 3)",
	 "The full-vehicle paper's roads: \"periodic\" (A1 sin w1 t + A2 sin w2 t,\n"
	 "3 cm at 7.9 and 30.3 rad/s; hz = true reads them as Hz), \"humps\" (sets of\n"
	 "`count` 1.5 cm humps 0.5 m wide and apart, sets 6 m apart) and \"coupled\"\n"
	 "(their sum).  The rear wheels see the road (a + e)/speed later; phase =\n"
	 "true adds it to the sines' argument as the paper prints.  side: \"left\"\n"
	 "(the road under wheels 1 and 4, the other side flat, so that roll is\n"
	 "excited), \"both\" (identical tracks: no roll) or \"shift\" (the other side\n"
	 "`shift` further on).  For simulate(vehicle, paper_road(...), speed, ...).",
	 "paper_road(\"coupled\")", "roads"},
	{"speed_objective", p_objective, 1, false, bi_speed_objective,
	 "speed_objective(t, weights = [0.4, 0.3, 0.3], columns = [\"JSD\", \"DXC\", \"DZH\"])",
	 "The full-vehicle paper's objective over a sweep: for each row of t,\n"
	 "J = sum of weight * column / (its least value in t); 0.4 JSD + 0.3 DXC +\n"
	 "0.3 DZH by default (RMS centroid acceleration, suspension working space,\n"
	 "tyre dynamic load).  argmin(J) is the optimal row.",
	 "speed_objective(table({JSD: [2, 1, 3], DXC: [1, 1, 2], DZH: [3, 2, 1]}))", "optimisation"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
