/* isd — the air spring with an auxiliary reservoir (PHYSICS.md §6).
 *
 * A bellows of volume V1 and effective area Ae is connected to a reservoir
 * of volume V2 through a restriction (ISO 6358 sonic conductance C and
 * critical pressure ratio b, or a linear resistance R).  x is the spring's
 * compression (the body moving toward the axle), measured from the design
 * height where the parameters are given:
 *     Ae(x) = Ae - dAe_dh x                 (dAe_dh: slope with height)
 *     V1(x) = V1 - Ae x + dAe_dh x^2 / 2    (= V1 - integral of Ae(x) dx)
 *     F     = (p1 - pa) Ae(x)               force pushing body and axle apart
 *     q     = mass flow from bellows to reservoir, kg/s (ISO 6358, §6.1)
 *     p1'   = n / V1 (p1 Ae(x) x' - (p1/rho1) q),   p2' = n / V2 (p2/rho2) q
 * with one polytropic law p / rho^n = Ps / rho_s^n for both volumes
 * (rho_s = Ps / (Rg T) at the static pressure Ps), so the gas temperature
 * is T (p/Ps)^((n-1)/n) and m1 + m2 = rho1 V1 + rho2 V2 is conserved (the
 * simulations integrate the masses, m1' = -q, m2' = q, and take the
 * pressures from the law: the same equations, conservative to rounding).
 * Pressures are absolute inside; the parameter set takes the charge as a
 * gauge pressure or as the load carried at the design height.
 *
 * Static point.  The charge (the gas mass) is fixed at the design height;
 * under a load F0 [N] the static compression xs solves
 *     (P(xs) - pa) Ae(xs) = F0,   P(xs) (V1(xs) + V2) = Pd (V1 + V2)
 * (isothermal: at rest the gas is at the ambient temperature T), unless the
 * set is `levelled` (a levelling valve restores the design height: xs = 0,
 * Ps = pa + F0/Ae).  Gravity enters only there: the dynamic models work
 * about the static point, as the linear ones that leave gravity out.
 *
 * Linearisation about the static point (exact for the laminar conductance
 * g [kg/(s Pa)] or g = 1/R):
 *     K(s) = (Kinf tau s + K0) / (tau s + 1),
 *     Kinf = n Ps Ae^2 / V1 + kA,  K0 = n Ps Ae^2 / (V1 + V2) + kA,
 *     kA = -(Ps - pa) dAe_dh,      tau = V1 V2 / (n g Rg T (V1 + V2)),
 * as the network parallel(spring(K0), series(spring(Kinf - K0),
 * damper(c_eq))), c_eq = tau (Kinf - K0), whose admittance is K(s)/s.  For
 * an ISO 6358 restriction the flow has a vertical tangent at zero pressure
 * drop (only the laminar regularisation gives it a slope), so a finite
 * stroke amplitude X is linearised through an equivalent conductance at the
 * pressure-drop amplitude that X produces (the AISD paper's secant, or the
 * describing function; isd_airspring_linearize).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_AIRSPRING_H
#define ISD_ISD_AIRSPRING_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/network.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/status.h"

#define ISD_AIR_RG      287.05   /* specific gas constant of dry air, J/(kg K) */
#define ISD_AIR_RHO0    1.185    /* ISO 8778 reference density, kg/m^3 */
#define ISD_AIR_T0      293.15   /* ISO 8778 reference temperature, K */
#define ISD_AIR_GRAVITY 9.80665  /* standard gravity, m/s^2 (static load ms g) */

/* How the charge is given at the design height. */
enum isd_air_charge {
	ISD_AIR_LOAD,     /* the load F0 carried there, N */
	ISD_AIR_PRESSURE, /* the gauge pressure p0 there, Pa */
};

/* The restriction between bellows and reservoir. */
enum isd_air_restr {
	ISD_AIR_ISO6358, /* sonic conductance C, critical ratio b, index m, laminar b_lam */
	ISD_AIR_LINEAR,  /* q = (p1 - p2) / R */
};

/* How a finite stroke amplitude linearises the ISO 6358 flow. */
enum isd_air_lin {
	ISD_AIR_LIN_SECANT, /* g = q(dp) / dp at the amplitude dp (the AISD paper) */
	ISD_AIR_LIN_DF,     /* first harmonic of q for dp sin(wt) (describing function) */
};

/* A parameter set: a plain value, copy it freely.  All SI. */
struct isd_airspring_params {
	double Ae;          /* effective area at the design height, m^2 */
	double dAe_dh;      /* dAe/dh, slope of Ae with height, m^2/m (0: constant) */
	enum isd_air_charge charge;
	double F0;          /* static load at the design height, N (charge LOAD) */
	double p0;          /* static gauge pressure at the design height, Pa (charge PRESSURE) */
	bool levelled;      /* a levelling valve keeps the design height under any load */
	double V1;          /* bellows volume at the design height, m^3 */
	double V2;          /* reservoir volume, m^3 (> 0) */
	double n;           /* polytropic index, 1 (isothermal) .. 1.4 (adiabatic) */
	double pa;          /* atmospheric pressure, Pa (absolute) */
	double T;           /* gas (ambient) temperature, K */
	enum isd_air_restr restr;
	double C;           /* ISO 6358 sonic conductance, m^3/(s Pa) */
	double b;           /* ISO 6358 critical pressure ratio, in (0, 1) */
	double m;           /* ISO 6358 subsonic index (0.5: the ellipse) */
	double b_lam;       /* pressure ratio above which the flow is laminar, in (b, 1) */
	double R;           /* linear resistance, Pa s/kg (restr LINEAR) */
	double amplitude;   /* stroke amplitude the network form is linearised for, m
	                       (0: small-signal, the laminar conductance) */
	enum isd_air_lin lin; /* secant or describing function at that amplitude */
	/* Physical limits, from the design height: the model has no stop
	 * element and no burst, so a state past them is outside what it
	 * describes (simulations stop there, linearize refuses). */
	double bump;    /* largest compression (bump stop), m (> 0) */
	double rebound; /* largest extension (rebound stop), m (> 0) */
	double p_max;   /* largest gauge pressure in bellows or reservoir, Pa */
};

/* The documented typical passenger-car set (airspring.c gives the sources):
 * Ae 0.0064 m^2 (90 mm effective diameter), load 3000 N (4.7 bar gauge),
 * V1 1.5 L, V2 1.5 L, n 1.4, pa 101325 Pa, T 293.15 K, ISO 6358 with
 * C 5e-9 m^3/(s Pa) = 0.5 dm^3/(s bar), b 0.3, m 0.5, b_lam 0.999,
 * amplitude 0.01 m by secant, bump 0.12 m, rebound 0.1 m, p_max 16 bar gauge. */
void isd_airspring_defaults(struct isd_airspring_params *p);

/* Check every field: positive finite areas, volumes, pressures, n in
 * [1, 2], b in (0, 1), b_lam in (b, 1), C or R positive, a charge above
 * atmospheric; bump and rebound positive with a positive bellows volume
 * and area over the whole stroke; p_max above the design pressure.
 * ISD_E_ARG naming the parameter. */
enum isd_status isd_airspring_check(const struct isd_airspring_params *p,
                                    struct isd_diag *dg) ISD_MUST_CHECK;

/* A small registry of named sets, owned by the caller (no global state). */
#define ISD_AIR_NAMEMAX 48
#define ISD_AIR_MAXSETS 64
struct isd_airspring_registry {
	size_t n;
	char name[ISD_AIR_MAXSETS][ISD_AIR_NAMEMAX];
	struct isd_airspring_params set[ISD_AIR_MAXSETS];
};
/* An empty registry holding "default" (isd_airspring_defaults). */
void isd_airspring_registry_init(struct isd_airspring_registry *rg);
/* Store (or replace) a checked set under name.  ISD_E_ARG for a bad set, an
 * empty or too long name, a full registry. */
enum isd_status isd_airspring_set_named(struct isd_airspring_registry *rg, const char *name,
                                        const struct isd_airspring_params *p,
                                        struct isd_diag *dg) ISD_MUST_CHECK;
/* Copy the set called name into *p.  ISD_E_NAME when there is none. */
enum isd_status isd_airspring_lookup(const struct isd_airspring_registry *rg, const char *name,
                                     struct isd_airspring_params *p,
                                     struct isd_diag *dg) ISD_MUST_CHECK;

/* The static point under a load (see the header comment). */
struct isd_airspring_static {
	double load; /* N */
	double xs;   /* static compression from the design height, m */
	double Ps;   /* static pressure in both volumes, Pa absolute */
	double Ae;   /* effective area there, m^2 */
	double dAe_dh; /* m^2/m */
	double V1;   /* bellows volume there, m^3 */
	double V2;   /* m^3 */
	double rho;  /* gas density, kg/m^3 */
	double m1, m2; /* gas masses, kg */
};
/* load [N] > 0, or NAN for the design load of the set.  ISD_E_ARG for a bad
 * set or load, when no compression inside the physical range (V1 > 0,
 * Ae > 0) carries the load, and when the static point is past a stop or
 * its pressure above p_max. */
enum isd_status isd_airspring_static(const struct isd_airspring_params *p, double load,
                                     struct isd_airspring_static *s,
                                     struct isd_diag *dg) ISD_MUST_CHECK;

/* ISO 6358 mass flow [kg/s] from 1 to 2 (negative when p2 > p1) between
 * absolute pressures p1, p2 [Pa] with temperatures T1, T2 [K] (the
 * upstream one counts):
 *     choked   r <= b:        q = C pu rho0 sqrt(T0/Tu)
 *     subsonic b < r < b_lam: q = C pu rho0 sqrt(T0/Tu) (1 - ((r - b)/(1 - b))^2)^m
 *     laminar  r >= b_lam:    q = C rho0 sqrt(T0/Tu) (pu - pd) (1 - ((b_lam - b)/(1 - b))^2)^m
 *                                 / (1 - b_lam)
 * r = pd/pu; continuous at both boundaries, odd under swapping the ends.
 * For restr LINEAR: (p1 - p2) / R.  The parameters must be checked. */
double isd_airspring_flow(const struct isd_airspring_params *p, double p1, double p2, double T1,
                          double T2);

/* The linearisation. */
struct isd_airspring_lin {
	struct isd_airspring_static st;
	double Kinf;  /* closed-bellows stiffness, N/m */
	double K0;    /* connected-volumes stiffness, N/m */
	double g;     /* conductance used, kg/(s Pa) */
	double g_lam; /* small-signal (laminar) conductance, kg/(s Pa) */
	double RF;    /* 1/g, Pa s/kg: the equivalent linear resistance */
	double tau;   /* s */
	double k2;    /* Kinf - K0, N/m */
	double c_eq;  /* tau (Kinf - K0), N s/m */
	double dp;    /* pressure-drop amplitude the conductance is taken at, Pa (0: small signal) */
	double w_star; /* peak-loss frequency sqrt(K0/Kinf)/tau, rad/s */
	double tan_phi; /* peak loss tan phi_max = (Kinf - K0) / (2 sqrt(Kinf K0)) */
};
/* Linearise under load (NAN: the design load) for a stroke amplitude X [m]
 * (0: small signal; NAN: the set's amplitude) by method (the set's `lin`;
 * the _at variant takes it and a frequency).  For ISO 6358 and X > 0 the
 * pressure drop across the restriction is a sinusoid of amplitude
 *     dp = (Kinf X / Ae) w tau / sqrt(1 + (w tau)^2)
 * (the linear model's drop per stroke); at the peak-loss frequency w* the
 * product w tau = sqrt(K0/Kinf) whatever g, so dp is explicit there and g
 * is the secant q(dp)/dp or the describing function (2/(pi dp)) times the
 * integral over [0, pi] of q(dp sin th) sin th, q taken symmetric about Ps.
 * With w > 0 given (the _at variant) dp and g are solved together by
 * bisection on dp.  A linear resistance gives g = 1/R for any X.
 * ISD_E_ARG for bad input, K0 <= 0 (an area slope that softens the
 * spring below zero), and a stroke xs +- X that passes a stop. */
enum isd_status isd_airspring_linearize(const struct isd_airspring_params *p, double load,
                                        double X, struct isd_airspring_lin *out,
                                        struct isd_diag *dg) ISD_MUST_CHECK;
enum isd_status isd_airspring_linearize_at(const struct isd_airspring_params *p, double load,
                                           double X, enum isd_air_lin method, double w,
                                           struct isd_airspring_lin *out,
                                           struct isd_diag *dg) ISD_MUST_CHECK;
/* The network parallel(spring(K0), series(spring(k2), damper(c_eq))) of a
 * linearisation: *out gets a new node with one reference. */
enum isd_status isd_airspring_net(const struct isd_airspring_lin *lin, struct isd_net **out,
                                  struct isd_diag *dg) ISD_MUST_CHECK;
/* K(jw) of a linearisation, N/m, as re/im. */
void isd_airspring_stiffness(const struct isd_airspring_lin *lin, double w, double *re,
                             double *im);

/* ---- nonlinear simulation (src/core/sim_air.c) ---- */

/* A quarter car whose strut is the air spring in parallel with an optional
 * linear network: ms zs'' = F - ms g - Fn,  mu zu'' = -F + ms g + Fn - P,
 * F the air force (compression zu - zs from the static point plus xs), Fn
 * the network's force (isd_net_realize: b_inf, k0, c0 and the strictly
 * proper part, in the quarter car's sign: Fn = k0 (zs - zu) + c0 (zs' -
 * zu') + C xq + b_inf (zs'' - zu''), xq' = A xq + B (zs' - zu'); b_inf
 * joins the mass matrix [[ms + b_inf, -b_inf], [-b_inf, mu + b_inf]]),
 * P = kt (zu - zr) + ct (zu' - zr').  States zs, zs', zu, zu', m1, m2, xq;
 * it starts at rest at the computed static point.  The
 * network carries no static load (as in the linear models); the air spring
 * carries ms g. */
struct isd_quarter_air {
	double ms, mu; /* kg */
	double kt;     /* N/m */
	double ct;     /* N s/m (0 allowed) */
	struct isd_airspring_params air;
	struct isd_net *net; /* parallel network (borrowed), or NULL */
};
/* The linear strut at the car's static point: parallel(air network for
 * stroke amplitude X (NAN: the set's), net) (or the air network alone).
 * *out gets a new reference. */
enum isd_status isd_quarter_air_strut(const struct isd_quarter_air *car, double X,
                                      struct isd_net **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* Simulate the car from its computed static point on road at speed V with
 * CVODE BDF (options as isd_sim_run; method ISD_SIM_CVODE or ISD_SIM_AUTO),
 * restarted at every road break (a height jump passes its impulse ct dz
 * into the velocities).  Outputs zs, zu, acc, defl, tyre (as the linear
 * quarter car, about the static point), p1, p2 [Pa absolute], flow [kg/s
 * from bellows to reservoir].  ISD_E_ARG, ISD_E_SOLVER (CVODE's flag
 * name), ISD_E_INTERRUPT, ISD_E_NOMEM, and ISD_E_NUMERIC when the run
 * leaves the set's limits (compression past bump or rebound, a gauge
 * pressure above p_max): the message names the time (found by CVODE's
 * root finding), the quantity, its value and the limit. */
enum isd_status isd_sim_quarter_air(const struct isd_quarter_air *car, const struct isd_road *road,
                                    double V, const struct isd_sim_opts *o, struct isd_run **out,
                                    struct isd_diag *dg) ISD_MUST_CHECK;
/* The air spring alone under a prescribed compression x(t) = X sin(2 pi f t)
 * [m] about its static point under load (NAN: design load): outputs x [m],
 * force [N] (F - load), p1, p2 [Pa], flow [kg/s], m1, m2 [kg].  An
 * amplitude past a stop is refused (ISD_E_ARG); pressures above p_max stop
 * the run as for the quarter car. */
enum isd_status isd_sim_airspring_stroke(const struct isd_airspring_params *p, double load,
                                         double X, double f, const struct isd_sim_opts *o,
                                         struct isd_run **out,
                                         struct isd_diag *dg) ISD_MUST_CHECK;

#endif
