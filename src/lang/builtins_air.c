/* SPDX-License-Identifier: GPL-3.0-or-later
 * airspring(...) and linearize(...): the air spring with auxiliary
 * reservoir of the AISD paper as a network element. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "choice.h"
#include "model_air.h"
#include "model_device.h"
#include "model_net.h"

enum {
	A_BASE,
	A_AE,
	A_DAE,
	A_LOAD,
	A_P0,
	A_V1,
	A_V2,
	A_N,
	A_PA,
	A_T,
	A_C,
	A_B,
	A_M,
	A_BLAM,
	A_R,
	A_AMP,
	A_METHOD,
	A_LEVELLED,
	A_BUMP,
	A_REBOUND,
	A_PMAX,
	A_N_PARAMS
};

/* A new air-spring value for parameters p with networks `rest` in parallel. */
enum isd_status isd_air_value(struct isd_ctx *cx, struct isd_loc loc, const struct isd_airspring_params *p,
                              struct isd_net *rest, struct isd_value *out)
{
	struct isd_airspring_lin lin;
	enum isd_status st = isd_airspring_linearize(p, NAN, NAN, &lin, cx->dg);
	struct isd_air_obj *a = NULL;
	if (st == ISD_OK) {
		a = calloc(1, sizeof *a);
		if (!a)
			return isd_err_nomem(cx, loc);
		a->p = *p;
		st = isd_airspring_net(&lin, &a->air, cx->dg);
	}
	if (st == ISD_OK && rest) {
		struct isd_net *kids[2] = {a->air, rest};
		a->rest = isd_net_ref(rest);
		st = isd_net_parallel(kids, 2, &a->lin, cx->dg);
	} else if (st == ISD_OK) {
		a->lin = isd_net_ref(a->air);
	}
	if (st != ISD_OK) {
		if (a) {
			isd_net_unref(a->air);
			isd_net_unref(a->rest);
			free(a);
		}
		isd_diag_default_loc(cx->dg, loc);
		return st;
	}
	return isd_val_air(a, out) ? ISD_OK : isd_err_nomem(cx, loc);
}

static const char *const p_air[] = {"base", "Ae",      "dAe_dh", "load",      "p0",     "V1",
                                    "V2",   "n",       "pa",     "T",         "C",      "b",
                                    "m",    "b_lam",   "R",      "amplitude", "method", "levelled",
                                    "bump", "rebound", "p_max",  NULL};


/* Argument i, if given, into *x, in the dimension its row of the
 * parameter table (model_air.c) gives, the one its field reads back in. */
static enum isd_status num(struct isd_ctx *cx, const struct isd_call *c, size_t i, double *x)
{
	return c->present[i] ? isd_arg_num(cx, c, i, isd_air_param(p_air[i])->dim, x) : ISD_OK;
}

/* method: options.c's "secant", "df" */
static const enum isd_air_lin air_lin_methods[] = {ISD_AIR_LIN_SECANT, ISD_AIR_LIN_DF};

static enum isd_status bi_airspring(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_airspring_params p;
	isd_airspring_defaults(&p);
	if (c->present[A_BASE]) {
		const struct isd_air_obj *base = isd_val_model_as(c->args[A_BASE], &isd_type_air);
		if (!base)
			return isd_arg_error(cx, c, A_BASE, ISD_E_TYPE, "must be an air spring to start from, got %s",
			                     isd_val_a_type_name(c->args[A_BASE]));
		p = base->p;
	}
	enum isd_status st;
	if ((st = num(cx, c, A_AE, &p.Ae)) != ISD_OK ||
	    (st = num(cx, c, A_DAE, &p.dAe_dh)) != ISD_OK ||
	    (st = num(cx, c, A_V1, &p.V1)) != ISD_OK || (st = num(cx, c, A_V2, &p.V2)) != ISD_OK ||
	    (st = num(cx, c, A_N, &p.n)) != ISD_OK || (st = num(cx, c, A_PA, &p.pa)) != ISD_OK ||
	    (st = num(cx, c, A_T, &p.T)) != ISD_OK ||
	    (st = num(cx, c, A_AMP, &p.amplitude)) != ISD_OK ||
	    (st = num(cx, c, A_BUMP, &p.bump)) != ISD_OK ||
	    (st = num(cx, c, A_REBOUND, &p.rebound)) != ISD_OK ||
	    (st = num(cx, c, A_PMAX, &p.p_max)) != ISD_OK)
		return st;
	if (c->present[A_LOAD] && c->present[A_P0])
		return isd_arg_error(cx, c, A_P0, ISD_E_ARG, "and 'load' are two ways of saying one thing: give one");
	if (c->present[A_LOAD]) {
		if ((st = num(cx, c, A_LOAD, &p.F0)) != ISD_OK)
			return st;
		p.charge = ISD_AIR_LOAD;
	}
	if (c->present[A_P0]) {
		if ((st = num(cx, c, A_P0, &p.p0)) != ISD_OK)
			return st;
		p.charge = ISD_AIR_PRESSURE;
	}
	if (c->present[A_R] && (c->present[A_C] || c->present[A_B]))
		return isd_arg_error(cx, c, A_R, ISD_E_ARG, "(a linear resistance) or C and b (ISO 6358): not both");
	if (c->present[A_R]) {
		if ((st = num(cx, c, A_R, &p.R)) != ISD_OK)
			return st;
		p.restr = ISD_AIR_LINEAR;
	}
	if (c->present[A_C] || c->present[A_B] || c->present[A_M] || c->present[A_BLAM]) {
		if ((st = num(cx, c, A_C, &p.C)) != ISD_OK ||
		    (st = num(cx, c, A_B, &p.b)) != ISD_OK ||
		    (st = num(cx, c, A_M, &p.m)) != ISD_OK ||
		    (st = num(cx, c, A_BLAM, &p.b_lam)) != ISD_OK)
			return st;
		p.restr = ISD_AIR_ISO6358;
	}
	if (c->present[A_METHOD]) {
		size_t k;
		if ((st = isd_arg_choice(cx, c, A_METHOD, &k)) != ISD_OK)
			return st;
		p.lin = air_lin_methods[k];
	}
	if ((st = isd_arg_bool(cx, c, A_LEVELLED, &p.levelled)) != ISD_OK)
		return st;
	/* the check's error is placed by the call: at the argument it names */
	if ((st = isd_airspring_check(&p, cx->dg)) != ISD_OK)
		return st;
	return isd_air_value(cx, c->loc, &p, NULL, out);
}

/* linearize(air, amplitude, method, freq, load): the network that stands
 * for the air spring at that stroke amplitude. */
static enum isd_status bi_linearize(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	if (c->form) /* linearize(device, amplitude, freq) */
		return isd_linearize_device(cx, c, out);
	const struct isd_air_obj *a = isd_val_model_as(c->args[0], &isd_type_air);
	if (!a)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be an air spring, an inerter device or a network, got %s",
		                     isd_val_a_type_name(c->args[0]));
	double X = NAN, w = 0, load = NAN;
	enum isd_air_lin method = a->p.lin;
	enum isd_status st;
	if ((c->present[1] && (st = isd_arg_num(cx, c, 1, isd_dim_make(0, 1, 0, 0, 0), &X)) != ISD_OK) ||
	    (c->present[3] && (st = isd_arg_num(cx, c, 3, isd_dim_make(0, 0, -1, 1, 0), &w)) != ISD_OK) ||
	    (c->present[4] && (st = isd_arg_num(cx, c, 4, isd_dim_make(1, 1, -2, 0, 0), &load)) != ISD_OK))
		return st;
	if (c->present[2]) {
		size_t k;
		if ((st = isd_arg_choice(cx, c, 2, &k)) != ISD_OK)
			return st;
		method = air_lin_methods[k];
	}
	struct isd_airspring_lin lin;
	struct isd_net *net = NULL;
	st = isd_airspring_linearize_at(&a->p, load, X, method, w, &lin, cx->dg);
	if (st == ISD_OK)
		st = isd_airspring_net(&lin, &net, cx->dg);
	if (st == ISD_OK && a->rest) {
		struct isd_net *kids[2] = {net, a->rest}, *both = NULL;
		st = isd_net_parallel(kids, 2, &both, cx->dg);
		isd_net_unref(net);
		net = both;
	}
	if (st != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static const char *const p_lin[] = {"air", "amplitude", "method", "freq", "load", NULL};

const struct isd_builtin isd_builtins_air[] = {
        {"airspring", p_air, 0, false, bi_airspring,
         "airspring(base, Ae, dAe_dh, load | p0, V1, V2, n, pa, T, C, b, m, b_lam | R, amplitude, "
         "method, levelled, bump = 12 cm, rebound = 10 cm, p_max = 16 bar)",
         "The AISD paper's air spring: a bellows (effective area Ae, its slope\n"
         "dAe_dh with height, volume V1) joined to a reservoir (V2) through a\n"
         "restriction, ISO 6358 (sonic conductance C, critical ratio b, subsonic\n"
         "index m, laminar above the ratio b_lam) or a linear resistance R; gas\n"
         "polytropic with index n at atmospheric pressure pa and temperature T,\n"
         "charged to carry `load` (or to gauge pressure p0) at the design height.\n"
         "Unset values come from `base` (another air spring) or the default set:\n"
         "a typical passenger-car spring (Ae 64 cm^2, 3000 N, V1 = V2 = 1.5 L, n 1.4,\n"
         "C 0.5 dm^3/s/bar, b 0.3).  It is a network: linearised at the static\n"
         "point (K0 connected volumes, Kinf closed bellows, the restriction's\n"
         "secant conductance for a stroke `amplitude`, default 1 cm), it works in\n"
         "series, parallel and every analysis; simulate() runs the nonlinear model\n"
         "for a quarter car whose strut is the air spring or parallel(air, ...).\n"
         "Its limits, from the design height: compression up to `bump`, extension\n"
         "up to `rebound`, gauge pressure up to `p_max` (typical car values; the\n"
         "model has no stop element): a simulation that reaches one stops with an\n"
         "error naming the time, and linearize() refuses an amplitude past a stop.\n"
         "Fields: every parameter by its keyword (C, b, m, b_lam or R, as the set\n"
         "uses), method, levelled, and the linearisation K0, Kinf, tau, c_eq, RF\n"
         "(the equivalent resistance R), w_star, tan_phi, Ps, network.",
         "admittance(airspring(V2 = 3 L))", "networks"},
        {"linearize", p_lin, 1, false, bi_linearize,
         "linearize(air, amplitude = 1 cm, method = \"secant\", freq, load) or linearize(device, amplitude, freq) or linearize(strut, amplitude, freq)",
         "The network equivalent of an air spring for a stroke of `amplitude`:\n"
         "K0 in parallel with (Kinf - K0 in series with a damper), the restriction\n"
         "linearised by the secant of the ISO 6358 flow (the AISD paper) or its\n"
         "describing function (method = \"df\"), at the peak-loss frequency or\n"
         "`freq`, under `load` (default: its design load).  amplitude = 0 m is the\n"
         "small-signal (laminar) model.  For a nonlinear inerter device (inerter()\n"
         "with friction, backlash or quadratic damping) the network of its\n"
         "describing functions at relative displacement `amplitude` and `freq`\n"
         "(isd(7), Real inerters); a network (a linear device) is its own\n"
         "linearisation.  For a strut that holds devices (series() or parallel()\n"
         "with one in it) each device is replaced by its network, the\n"
         "`amplitude` taken as the relative displacement across every device:\n"
         "exact for a device alone or in parallel with the rest of the strut,\n"
         "an approximation where an element in series with the device takes a\n"
         "share of the stroke (give the device's own amplitude then).",
         "admittance(linearize(airspring(), amplitude = 5 mm))", "networks"},
        {NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
