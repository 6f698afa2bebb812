/* SPDX-License-Identifier: GPL-3.0-or-later
 * Real inerters: inerter(b, stiffness, damping, friction, backlash,
 * quadratic), fluid_inerter(...) from its geometry, and linearize(device,
 * amplitude, freq) (isd/inerter_device.h has the models and their
 * sources), and mechatronic(...), the flywheel and machine with an
 * electrical shunt (isd/mechatronic.h). */
#include <math.h>

#include "builtins.h"
#include "choice.h"
#include "isd/mechatronic.h"
#include "model_device.h"
#include "model_net.h"
#include "model_nlnet.h"

static const struct isd_dim dim_mass = ISD_DIM_MASS;
static const struct isd_dim dim_stiffness = ISD_DIM_STIFFNESS;
static const struct isd_dim dim_damping = ISD_DIM_DAMPING;
static const struct isd_dim dim_force = ISD_DIM_FORCE;
static const struct isd_dim dim_length = ISD_DIM_LENGTH;
static const struct isd_dim dim_freq = ISD_DIM_FREQ;
static const struct isd_dim dim_constant = ISD_DIM_MACHINE_CONSTANT;
static const struct isd_dim dim_ohm = ISD_DIM_RESISTANCE;
static const struct isd_dim dim_henry = ISD_DIM_INDUCTANCE;
static const struct isd_dim dim_farad = ISD_DIM_CAPACITANCE;
static const struct isd_dim dim_area = ISD_DIM_E2(0, 2, 0, 0, 0);
static const struct isd_dim dim_density = ISD_DIM_E2(1, -3, 0, 0, 0);
static const struct isd_dim dim_viscosity = ISD_DIM_E2(1, -1, -1, 0, 0); /* Pa*s */
static const struct isd_dim dim_quadratic = ISD_DIM_E2(1, -1, 0, 0, 0);  /* N*s^2/m^2 */

/* Argument i, if given, into *x: positive (or zero when `zero_ok`). */
static enum isd_status opt(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                           struct isd_dim dim, bool zero_ok, double *x)
{
	if (!c->present[i])
		return ISD_OK;
	enum isd_status st = isd_arg_num(cx, c, i, dim, x);
	if (st != ISD_OK)
		return st;
	if (zero_ok ? !(*x >= 0 && isfinite(*x)) : !(*x > 0))
		return isd_arg_error(cx, c, i, ISD_E_ARG, "must be %s, got %g", zero_ok ? "zero or positive and finite" : "positive", *x);
	return ISD_OK;
}

enum isd_status isd_bi_inerter(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	double b;
	enum isd_status st = isd_arg_num(cx, c, 0, dim_mass, &b);
	if (st != ISD_OK)
		return st;
	if (!(b > 0 && isfinite(b)))
		return isd_arg_error(cx, c, 0, ISD_E_ARG,
		                     "must be positive and finite, got %g (leave the element out instead)", b);
	bool ideal = true; /* no device parameter: the element itself, the common case */
	for (size_t i = 1; c->params[i]; ++i)
		ideal = ideal && !c->present[i];
	if (ideal) {
		struct isd_net *net = NULL;
		if ((st = isd_net_inerter(b, &net, cx->dg)) != ISD_OK) {
			isd_diag_default_loc(cx->dg, c->loc);
			return st;
		}
		return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
	}
	struct isd_inerter_device d = isd_inerter_device_ideal(b);
	if ((st = opt(cx, c, 1, dim_stiffness, false, &d.k)) != ISD_OK ||
	    (st = opt(cx, c, 2, dim_damping, true, &d.c)) != ISD_OK ||
	    (st = opt(cx, c, 3, dim_force, true, &d.friction)) != ISD_OK ||
	    (st = opt(cx, c, 4, dim_length, true, &d.backlash)) != ISD_OK ||
	    (st = opt(cx, c, 5, dim_quadratic, true, &d.c2)) != ISD_OK)
		return st;
	return isd_device_value(cx, c->loc, &d, out);
}

enum { F_LENGTH, F_CHANNEL, F_DENSITY, F_VISCOSITY, F_AREA, F_BORE, F_ROD, F_LOSS };

static enum isd_status bi_fluid_inerter(struct isd_ctx *cx, const struct isd_call *c,
                                        struct isd_value *out)
{
	struct isd_fluid_geometry g = {0};
	double bore = 0, rod = 0;
	enum isd_status st;
	if (c->present[F_AREA] == c->present[F_BORE])
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
		                  "fluid_inerter: give the piston's 'area' or its 'bore' (and 'rod'): one of them");
	if (c->present[F_ROD] && !c->present[F_BORE])
		return isd_arg_error(cx, c, F_ROD, ISD_E_ARG, "goes with 'bore' (the piston area is then pi/4 (bore^2 - rod^2))");
	if ((st = opt(cx, c, F_AREA, dim_area, false, &g.A1)) != ISD_OK ||
	    (st = opt(cx, c, F_BORE, dim_length, false, &bore)) != ISD_OK ||
	    (st = opt(cx, c, F_ROD, dim_length, true, &rod)) != ISD_OK ||
	    (st = opt(cx, c, F_LENGTH, dim_length, false, &g.l)) != ISD_OK ||
	    (st = opt(cx, c, F_CHANNEL, dim_length, false, &g.dc)) != ISD_OK ||
	    (st = opt(cx, c, F_DENSITY, dim_density, false, &g.rho)) != ISD_OK ||
	    (st = opt(cx, c, F_VISCOSITY, dim_viscosity, false, &g.mu)) != ISD_OK ||
	    (st = opt(cx, c, F_LOSS, ISD_DIM_NONE, true, &g.K)) != ISD_OK)
		return st;
	if (c->present[F_BORE]) {
		if (!(rod < bore))
			return isd_arg_error(cx, c, F_ROD, ISD_E_ARG, "must be thinner than the bore (%g m), got %g m", bore, rod);
		g.A1 = M_PI / 4 * (bore * bore - rod * rod);
	}
	struct isd_inerter_device d;
	if ((st = isd_fluid_inerter(&g, &d, cx->dg)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_device_value(cx, c->loc, &d, out);
}

enum isd_status isd_linearize_device(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_inerter_device *d = isd_val_model_as(c->args[0], &isd_type_device);
	const struct isd_nlnet *strut = isd_val_model_as(c->args[0], &isd_type_nlnet);
	struct isd_net *linear = isd_val_model_as(c->args[0], &isd_type_network);
	if (!d && !strut && !linear)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE,
		                     "must be an inerter device, a strut that holds one or a network, "
		                     "got %s",
		                     isd_val_a_type_name(c->args[0]));
	double X, w;
	enum isd_status st;
	if ((st = isd_arg_num(cx, c, 1, dim_length, &X)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, 2, dim_freq, &w)) != ISD_OK)
		return st;
	if (!(X > 0 && isfinite(X)))
		return isd_arg_error(cx, c, 1, ISD_E_ARG, "must be positive and finite (the describing functions depend on it), got %g m", X);
	if (!(w > 0 && isfinite(w)))
		return isd_arg_error(cx, c, 2, ISD_E_ARG, "must be positive and finite, got %g rad/s", w);
	/* a linear device is a network already: the same at every amplitude */
	if (linear)
		return isd_val_net(isd_net_ref(linear), out) ? ISD_OK : isd_err_nomem(cx, c->loc);
	struct isd_net *net = NULL;
	if ((st = d ? isd_inerter_device_linearize(d, X, w, &net, cx->dg)
	            : isd_nlnet_linearize(strut, X, w, &net, cx->dg)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

enum { M_B, M_CONSTANT, M_COIL, M_COIL_L, M_RESISTOR, M_INDUCTOR, M_CAPACITOR, M_CONNECTION };

static enum isd_status bi_mechatronic(struct isd_ctx *cx, const struct isd_call *c,
                                      struct isd_value *out)
{
	struct isd_mechatronic m = {0};
	size_t connection = 0; /* "series" */
	enum isd_status st;
	if ((st = isd_arg_num(cx, c, M_B, dim_mass, &m.b)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, M_CONSTANT, dim_constant, &m.K)) != ISD_OK)
		return st;
	if (!(m.b > 0 && isfinite(m.b)))
		return isd_arg_error(cx, c, M_B, ISD_E_ARG, "must be positive and finite (the flywheel), got %g kg", m.b);
	if (!(m.K > 0 && isfinite(m.K)))
		return isd_arg_error(cx, c, M_CONSTANT, ISD_E_ARG, "must be positive and finite, got %g V*s/m", m.K);
	m.has_R = c->present[M_RESISTOR];
	m.has_L = c->present[M_INDUCTOR];
	m.has_C = c->present[M_CAPACITOR];
	if ((st = opt(cx, c, M_COIL, dim_ohm, true, &m.Rc)) != ISD_OK ||
	    (st = opt(cx, c, M_COIL_L, dim_henry, true, &m.Lc)) != ISD_OK ||
	    (st = opt(cx, c, M_RESISTOR, dim_ohm, true, &m.R)) != ISD_OK ||
	    (st = opt(cx, c, M_INDUCTOR, dim_henry, false, &m.L)) != ISD_OK ||
	    (st = opt(cx, c, M_CAPACITOR, dim_farad, false, &m.C)) != ISD_OK)
		return st;
	if ((m.has_L && !isfinite(m.L)) || (m.has_C && !isfinite(m.C)))
		return isd_arg_error(cx, c, m.has_L && !isfinite(m.L) ? M_INDUCTOR : M_CAPACITOR, ISD_E_ARG,
		                     "must be finite (leave it out for an open circuit)");
	if (c->present[M_CONNECTION] && (st = isd_arg_choice(cx, c, M_CONNECTION, &connection)) != ISD_OK)
		return st;
	m.parallel = connection == 1;
	struct isd_net *net = NULL;
	if ((st = isd_mechatronic_net(&m, &net, cx->dg)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static const char *const p_mechatronic[] = {"b",        "constant", "coil",      "coil_inductance",
                                            "resistor", "inductor", "capacitor", "connection",
                                            NULL};

static const char *const p_fluid[] = {"length", "channel", "density", "viscosity", "area",
                                      "bore",   "rod",     "loss",    NULL};

const struct isd_builtin isd_builtins_inerter[] = {
        {"fluid_inerter", p_fluid, 4, false, bi_fluid_inerter,
         "fluid_inerter(length, channel, density, viscosity, area | bore, rod = 0 m, loss = 0)",
         "The helical-channel fluid inerter of Swift et al. (2013): a piston of\n"
         "`area` (or bore and rod diameters) drives a fluid of `density` and\n"
         "dynamic `viscosity` through a channel of `length` and diameter `channel`\n"
         "(section A2).  Inertance b = density length A1^2/A2 (the channel's fluid\n"
         "moving A1/A2 times the piston's speed), laminar parasitic damping\n"
         "c = 8 pi viscosity length (A1/A2)^2 (Hagen-Poiseuille), and for a\n"
         "minor-loss coefficient `loss` > 0 (entrance and exit) the quadratic\n"
         "damping quadratic = loss density A1^3/(2 A2^2) [N*s^2/m^2].  The result\n"
         "is inerter(b, damping = c, quadratic = ...): a network when loss = 0.",
         "fluid_inerter(3 m, 8 mm, 870 kg/m^3, 0.02 Pa*s, bore = 40 mm, rod = 12 mm)",
         "networks"},
        {"mechatronic", p_mechatronic, 2, false, bi_mechatronic,
         "mechatronic(b, constant, coil = 0 ohm, coil_inductance = 0 H, resistor, inductor, "
         "capacitor, connection = \"series\")",
         "An electromechanical inerter: a ball-screw or rack drives a flywheel of\n"
         "inertance `b` and a motor/generator of machine `constant` K [V*s/m = N/A,\n"
         "translational: lead and gearing included].  Force = b dv/dt + K i,\n"
         "back-EMF e = K v, i = e/Z with Z = coil + s coil_inductance + Zs, where\n"
         "the shunt Zs is the `resistor`, `inductor` and `capacitor` given, in\n"
         "`connection` \"series\" or \"parallel\".  Q(s) = b s + K^2/Z(s), built as\n"
         "the network it is dual to (force-current analogy): a resistor R is\n"
         "damper(K^2/R), an inductor L spring(K^2/L), a capacitor C inerter(K^2 C),\n"
         "impedances in series are a mechanical series, in parallel a parallel;\n"
         "the result is parallel(inerter(b), series(coil, shunt)), a network.  No\n"
         "shunt element is an open circuit: the flywheel alone.  resistor = 0 ohm\n"
         "is a short; a short with no coil resistance or inductance is refused\n"
         "(infinite damping).",
         "mechatronic(0.5 kg, 20 V*s/m, coil = 1 ohm, resistor = 3 ohm)",
         "networks"},
        {NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
