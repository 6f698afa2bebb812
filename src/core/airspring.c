/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/airspring.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The typical passenger-car set.  The AISD paper uses a Pirelli T26 spring
 * whose data (area, volumes, pressure) are not available (PHYSICS.md §6.2),
 * so these are round values typical of published passenger-car rolling-lobe
 * air springs, not one component's data:
 *  - Ae 0.0064 m^2: an effective diameter of 90 mm (car air springs are
 *    about 80..120 mm);
 *  - load 3000 N, a corner's sprung load of about 306 kg; with Ae it gives
 *    4.69 bar gauge, inside the 4..10 bar working range of such springs;
 *  - V1 1.5 L bellows and V2 1.5 L reservoir (switchable-volume car
 *    springs hold about 1..2 L each); equal volumes halve the stiffness
 *    when connected: Kinf = 21.8 kN/m, K0 = 10.9 kN/m, body modes of 1.34
 *    and 0.95 Hz with 306 kg, the usual ride range;
 *  - n 1.4: adiabatic, the usual choice at ride frequencies;
 *  - pa 101325 Pa, T 293.15 K: standard atmosphere and the ISO 8778
 *    reference temperature;
 *  - C 5e-9 m^3/(s Pa) = 0.5 dm^3/(s bar), b 0.3: a connection of about
 *    4 mm bore (small pneumatic fittings and short lines have C of order
 *    0.1..1 dm^3/(s bar), b of 0.2..0.5); the value is chosen, not
 *    measured, so that the paper's secant at a 1 cm stroke puts the peak
 *    loss at 0.95 Hz, on the body mode (small-signal tau is 0.02 s);
 *  - m 0.5 (the classical ellipse) and b_lam 0.999 (the MathWorks default
 *    laminar ratio, PHYSICS.md §6.1);
 *  - amplitude 0.01 m by secant: the paper's secant linearisation for a
 *    stroke of 1 cm, typical of ride on an ordinary road;
 *  - bump 0.12 m and rebound 0.1 m: passenger-car wheel travel from the
 *    design height is about 80..120 mm in bump and 70..110 mm in rebound;
 *    the stop rubbers engage there, and the model has no stop element;
 *  - p_max 16 bar gauge: the maximum working pressure such springs are
 *    rated for (about 10..16 bar; bursting is several times higher), with
 *    room above the 4.7 bar design charge for a full bump stroke (14.8 bar
 *    gauge with the bellows closed, (1.5/0.73)^1.4 times the charge). */
void isd_airspring_defaults(struct isd_airspring_params *p)
{
	memset(p, 0, sizeof *p);
	p->Ae = 0.0064;
	p->dAe_dh = 0.0;
	p->charge = ISD_AIR_LOAD;
	p->F0 = 3000.0;
	p->p0 = 3000.0 / 0.0064;
	p->levelled = false;
	p->V1 = 1.5e-3;
	p->V2 = 1.5e-3;
	p->n = 1.4;
	p->pa = 101325.0;
	p->T = 293.15;
	p->restr = ISD_AIR_ISO6358;
	p->C = 5e-9;
	p->b = 0.3;
	p->m = 0.5;
	p->b_lam = 0.999;
	p->R = 1e7;
	p->amplitude = 0.01;
	p->lin = ISD_AIR_LIN_SECANT;
	p->bump = 0.12;
	p->rebound = 0.1;
	p->p_max = 16e5;
}

static double area_at(const struct isd_airspring_params *p, double x);
static double vol_at(const struct isd_airspring_params *p, double x);
static double design_pressure(const struct isd_airspring_params *p);

/* Positive and finite. */
static bool pos(double x) { return isfinite(x) && x > 0; }

#define BAD(name, fmt, ...)                                                                  \
	isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "airspring: '" name "' " fmt, __VA_ARGS__)

/* Field by field, in declaration order, so the first bad one is named. */
enum isd_status isd_airspring_check(const struct isd_airspring_params *p, struct isd_diag *dg)
{
	if (!pos(p->Ae))
		return BAD("Ae", "(effective area) must be positive (got %g m^2)", p->Ae);
	if (!isfinite(p->dAe_dh))
		return BAD("dAe_dh", "(area slope) must be finite (got %g m^2/m)", p->dAe_dh);
	if (!pos(p->V1))
		return BAD("V1", "(bellows volume) must be positive (got %g m^3)", p->V1);
	if (!pos(p->V2))
		return BAD("V2", "(reservoir volume) must be positive (got %g m^3)", p->V2);
	if (!isfinite(p->n) || p->n < 1 || p->n > 2)
		return BAD("n", "(polytropic index) must be in [1, 2] (got %g)", p->n);
	if (!pos(p->pa))
		return BAD("pa", "(atmospheric pressure) must be positive (got %g Pa)", p->pa);
	if (!pos(p->T))
		return BAD("T", "(temperature) must be positive (got %g K)", p->T);
	if (p->charge == ISD_AIR_LOAD) {
		if (!pos(p->F0))
			return BAD("load", "must be positive: the pressure would not be above "
			           "atmospheric (got %g N)", p->F0);
	} else if (p->charge == ISD_AIR_PRESSURE) {
		if (!pos(p->p0))
			return BAD("p0", "(static gauge pressure) must be above atmospheric (got %g Pa "
			           "gauge)", p->p0);
	} else {
		return BAD("charge", "%s", "must be a load or a pressure");
	}
	if (p->restr == ISD_AIR_ISO6358) {
		if (!pos(p->C))
			return BAD("C", "(sonic conductance) must be positive (got %g m^3/s/Pa)", p->C);
		if (!isfinite(p->b) || !(p->b > 0) || !(p->b < 1))
			return BAD("b", "(critical pressure ratio) must be in (0, 1) (got %g)", p->b);
		if (!isfinite(p->m) || !(p->m > 0) || p->m > 1)
			return BAD("m", "(subsonic index) must be in (0, 1] (got %g)", p->m);
		if (!isfinite(p->b_lam) || !(p->b_lam > p->b) || !(p->b_lam < 1))
			return BAD("b_lam", "(laminar pressure ratio) must be in (b, 1) = (%g, 1) (got "
			           "%g)", p->b, p->b_lam);
	} else if (p->restr == ISD_AIR_LINEAR) {
		if (!pos(p->R))
			return BAD("R", "(linear resistance) must be positive (got %g Pa*s/kg)", p->R);
	} else {
		return BAD("restriction", "%s", "must be ISO 6358 or linear");
	}
	if (!isfinite(p->amplitude) || p->amplitude < 0)
		return BAD("amplitude", "must be zero or positive (got %g m)", p->amplitude);
	if (p->lin != ISD_AIR_LIN_SECANT && p->lin != ISD_AIR_LIN_DF)
		return BAD("lin", "%s", "must be secant or describing function");
	if (!pos(p->bump))
		return BAD("bump", "(largest compression) must be positive (got %g m)", p->bump);
	/* V1(x) is smallest and Ae(x) extreme at an end of the stroke */
	if (!(vol_at(p, p->bump) > 0))
		return BAD("bump",
		           "= %g m leaves no bellows volume (V1 - Ae bump + dAe_dh bump^2/2 = "
		           "%g m^3, must be positive)",
		           p->bump, vol_at(p, p->bump));
	if (!pos(p->rebound))
		return BAD("rebound", "(largest extension) must be positive (got %g m)",
		           p->rebound);
	if (!(area_at(p, p->bump) > 0) || !(area_at(p, -p->rebound) > 0))
		return BAD("dAe_dh",
		           "= %g m^2/m gives an effective area %g m^2 at a stop, must be "
		           "positive over the stroke",
		           p->dAe_dh, fmin(area_at(p, p->bump), area_at(p, -p->rebound)));
	if (!pos(p->p_max) || !(p->p_max > design_pressure(p) - p->pa))
		return BAD("p_max",
		           "(largest gauge pressure) must be above the design pressure %g Pa "
		           "gauge (got %g Pa)",
		           design_pressure(p) - p->pa, p->p_max);
	return ISD_OK;
}

/* Registry: linear search over at most ISD_AIR_MAXSETS names. */
void isd_airspring_registry_init(struct isd_airspring_registry *rg)
{
	memset(rg, 0, sizeof *rg);
	snprintf(rg->name[0], sizeof rg->name[0], "default");
	isd_airspring_defaults(&rg->set[0]);
	rg->n = 1;
}

enum isd_status isd_airspring_set_named(struct isd_airspring_registry *rg, const char *name,
                                        const struct isd_airspring_params *p,
                                        struct isd_diag *dg)
{
	enum isd_status st = isd_airspring_check(p, dg);
	if (st)
		return st;
	size_t len = name ? strlen(name) : 0;
	if (len == 0 || len >= ISD_AIR_NAMEMAX)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "airspring: a set name must have 1 to "
		                  "%d characters", ISD_AIR_NAMEMAX - 1);
	for (size_t i = 0; i < rg->n; ++i) {
		if (strcmp(rg->name[i], name) == 0) {
			rg->set[i] = *p;
			return ISD_OK;
		}
	}
	if (rg->n == ISD_AIR_MAXSETS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "airspring: more than %d named sets",
		                  ISD_AIR_MAXSETS);
	memcpy(rg->name[rg->n], name, len + 1);
	rg->set[rg->n++] = *p;
	return ISD_OK;
}

enum isd_status isd_airspring_lookup(const struct isd_airspring_registry *rg, const char *name,
                                     struct isd_airspring_params *p, struct isd_diag *dg)
{
	for (size_t i = 0; name && i < rg->n; ++i) {
		if (strcmp(rg->name[i], name) == 0) {
			*p = rg->set[i];
			return ISD_OK;
		}
	}
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NAME, "no air spring set named '%s'",
	                  name ? name : "");
}

/* ---- static point ---- */

/* Ae(x) [m^2] and V1(x) [m^3] at compression x [m] from the design height. */
static double area_at(const struct isd_airspring_params *p, double x)
{
	return p->Ae - p->dAe_dh * x;
}

static double vol_at(const struct isd_airspring_params *p, double x)
{
	return p->V1 - p->Ae * x + 0.5 * p->dAe_dh * x * x;
}

/* The absolute pressure of the charge at the design height, Pa. */
static double design_pressure(const struct isd_airspring_params *p)
{
	return p->pa + (p->charge == ISD_AIR_LOAD ? p->F0 / p->Ae : p->p0);
}

/* Static force minus load at compression x (isothermal from the design
 * charge); *valid false outside V1 > 0, Ae > 0. */
static double static_residual(const struct isd_airspring_params *p, double Pd, double load,
                              double x, bool *valid)
{
	double V = vol_at(p, x), A = area_at(p, x);
	*valid = V > 0 && A > 0 && isfinite(V) && isfinite(A);
	if (!*valid)
		return NAN;
	double P = Pd * (p->V1 + p->V2) / (V + p->V2);
	return (P - p->pa) * A - load;
}

/* Bisection for the static compression: brackets grow from the bellows'
 * own length L = V1/Ae (compression toward V1 -> 0, extension outward)
 * until the residual changes sign, then 200 halvings (rounding is reached
 * long before).  The residual rises with compression for any physical set
 * (pressure and area together); with a strongly negative area slope it may
 * not, and bisection then returns one of the roots. */
static enum isd_status solve_static(const struct isd_airspring_params *p, double Pd, double load,
                                    double *xs, struct isd_diag *dg)
{
	double L = p->V1 / p->Ae;
	bool v;
	double f0 = static_residual(p, Pd, load, 0.0, &v);
	if (f0 == 0) {
		*xs = 0;
		return ISD_OK;
	}
	double lo = 0, hi = 0;
	if (f0 < 0) {
		/* compress toward V1 -> 0: x_k = L (1 - 2^-k) */
		for (int k = 1; k <= 60; ++k) {
			double x = L * (1 - ldexp(1.0, -k));
			double f = static_residual(p, Pd, load, x, &v);
			if (!v)
				break;
			if (f >= 0) {
				hi = x;
				goto bisect;
			}
			lo = x;
		}
	} else {
		/* extend: -L, -2L, ... */
		for (int k = 0; k < 12; ++k) {
			double x = -L * ldexp(1.0, k);
			double f = static_residual(p, Pd, load, x, &v);
			if (!v)
				break;
			if (f <= 0) {
				lo = x;
				goto bisect;
			}
			hi = x;
		}
	}
	return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
	                  "airspring: no static height carries %g N with this charge (%g Pa "
	                  "gauge at the design height)", load, Pd - p->pa);
bisect:
	for (int k = 0; k < 200 && hi - lo > 0; ++k) {
		double mid = 0.5 * (lo + hi);
		if (mid <= lo || mid >= hi)
			break;
		double f = static_residual(p, Pd, load, mid, &v);
		if (!v || f >= 0)
			hi = mid;
		else
			lo = mid;
	}
	*xs = 0.5 * (lo + hi);
	return ISD_OK;
}

enum isd_status isd_airspring_static(const struct isd_airspring_params *p, double load,
                                     struct isd_airspring_static *s, struct isd_diag *dg)
{
	memset(s, 0, sizeof *s);
	enum isd_status st = isd_airspring_check(p, dg);
	if (st)
		return st;
	double Pd = design_pressure(p);
	if (isnan(load))
		load = (Pd - p->pa) * p->Ae;
	if (!pos(load))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "airspring: the static load must be positive: the pressure would "
		                  "not be above atmospheric (got %g N)", load);
	double xs = 0;
	if (!p->levelled && (st = solve_static(p, Pd, load, &xs, dg)))
		return st;
	if (xs > p->bump || xs < -p->rebound)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "airspring: under %g N the static compression %g m is past the %s "
		        "stop at %g m",
		        load, xs, xs > 0 ? "bump" : "rebound", xs > 0 ? p->bump : -p->rebound);
	if (load / area_at(p, xs) > p->p_max)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "airspring: carrying %g N needs %g Pa gauge, above p_max = %g Pa",
		                  load, load / area_at(p, xs), p->p_max);
	s->load = load;
	s->xs = xs;
	s->Ae = area_at(p, xs);
	s->dAe_dh = p->dAe_dh;
	s->V1 = vol_at(p, xs);
	s->V2 = p->V2;
	/* the pressure that carries the load exactly at xs */
	s->Ps = p->pa + load / s->Ae;
	s->rho = s->Ps / (ISD_AIR_RG * p->T);
	s->m1 = s->rho * s->V1;
	s->m2 = s->rho * s->V2;
	return ISD_OK;
}

/* ---- ISO 6358 flow ---- */

/* Flow from the upstream end (pu >= pd). */
static double iso_forward(const struct isd_airspring_params *p, double pu, double pd, double Tu)
{
	double k = p->C * ISD_AIR_RHO0 * sqrt(ISD_AIR_T0 / Tu);
	double r = pd / pu;
	if (r <= p->b)
		return k * pu;
	if (r < p->b_lam) {
		double e = (r - p->b) / (1 - p->b);
		return k * pu * pow(1 - e * e, p->m);
	}
	double e = (p->b_lam - p->b) / (1 - p->b);
	return k * (pu - pd) * pow(1 - e * e, p->m) / (1 - p->b_lam);
}

double isd_airspring_flow(const struct isd_airspring_params *p, double p1, double p2, double T1,
                          double T2)
{
	if (p->restr == ISD_AIR_LINEAR)
		return (p1 - p2) / p->R;
	if (p1 >= p2)
		return p1 > 0 ? iso_forward(p, p1, p2, T1) : 0.0;
	return p2 > 0 ? -iso_forward(p, p2, p1, T2) : 0.0;
}

/* ---- linearisation ---- */

/* The small-signal conductance dq/d(dp) at dp = 0, kg/(s Pa). */
static double g_laminar(const struct isd_airspring_params *p)
{
	if (p->restr == ISD_AIR_LINEAR)
		return 1.0 / p->R;
	double e = (p->b_lam - p->b) / (1 - p->b);
	return p->C * ISD_AIR_RHO0 * sqrt(ISD_AIR_T0 / p->T) * pow(1 - e * e, p->m) /
	       (1 - p->b_lam);
}

/* Flow for a drop d split symmetrically about Ps (odd in d). */
static double q_sym(const struct isd_airspring_params *p, double Ps, double d)
{
	return isd_airspring_flow(p, Ps + 0.5 * d, Ps - 0.5 * d, p->T, p->T);
}

/* Describing function of q_sym for a sinusoidal drop of amplitude A:
 * (4/(pi A)) times the integral over [0, pi/2] of q(A sin th) sin th,
 * by 16-point Gauss-Legendre on 16 panels between the angles where the
 * flow changes regime (laminar/subsonic, subsonic/choked), so that the
 * integrand is smooth on every panel: relative error far below 1e-12. */
static double g_df(const struct isd_airspring_params *p, double Ps, double A)
{
	static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
	                            0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
	                            0.9445750230732326, 0.9894009349916499};
	static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
	                            0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
	                            0.0622535239386479, 0.0271524594117541};
	double cut[4] = {0, 0, 0, M_PI / 2};
	size_t nc = 1;
	double dl = 2 * Ps * (1 - p->b_lam) / (1 + p->b_lam);
	double dc = 2 * Ps * (1 - p->b) / (1 + p->b);
	if (dl < A)
		cut[nc++] = asin(dl / A);
	if (dc < A)
		cut[nc++] = asin(dc / A);
	cut[nc] = M_PI / 2;
	double sum = 0;
	for (size_t c = 0; c < nc; ++c) {
		double a = cut[c], h = (cut[c + 1] - a) / 16;
		for (int k = 0; k < 16; ++k) {
			double mid = a + (k + 0.5) * h, half = 0.5 * h;
			for (int j = 0; j < 8; ++j) {
				for (int sgn = -1; sgn <= 1; sgn += 2) {
					double th = mid + sgn * half * x[j];
					sum += half * w[j] * q_sym(p, Ps, A * sin(th)) * sin(th);
				}
			}
		}
	}
	return 4 * sum / (M_PI * A);
}

/* The conductance for a drop amplitude d [Pa] by method (d = 0: laminar). */
static double g_at(const struct isd_airspring_params *p, enum isd_air_lin method, double Ps,
                   double d)
{
	if (!(d > 0))
		return g_laminar(p);
	return method == ISD_AIR_LIN_DF ? g_df(p, Ps, d) : q_sym(p, Ps, d) / d;
}

/* Fill the conductance-dependent fields; cV = V1 V2 / (n Rg T (V1 + V2)),
 * so that tau = cV / g. */
static void finish(struct isd_airspring_lin *l, double g, double cV)
{
	l->g = g;
	l->RF = 1 / g;
	l->tau = cV / g;
	l->k2 = l->Kinf - l->K0;
	l->c_eq = l->tau * l->k2;
	l->w_star = sqrt(l->K0 / l->Kinf) / l->tau;
	l->tan_phi = l->k2 / (2 * sqrt(l->Kinf * l->K0));
}

enum isd_status isd_airspring_linearize_at(const struct isd_airspring_params *p, double load,
                                           double X, enum isd_air_lin method, double w,
                                           struct isd_airspring_lin *out, struct isd_diag *dg)
{
	memset(out, 0, sizeof *out);
	enum isd_status st = isd_airspring_static(p, load, &out->st, dg);
	if (st)
		return st;
	if (isnan(X))
		X = p->amplitude;
	if (!isfinite(X) || X < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "linearize: the amplitude must be zero or positive (got %g m)", X);
	if (!isfinite(w) || w < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "linearize: the frequency must be zero or positive (got %g rad/s)",
		                  w);
	if (method != ISD_AIR_LIN_SECANT && method != ISD_AIR_LIN_DF)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "linearize: unknown method");
	const struct isd_airspring_static *s = &out->st;
	if (s->xs + X > p->bump || s->xs - X < -p->rebound) {
		bool up = s->xs + X > p->bump;
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "linearize: a stroke amplitude of %g m about the static compression "
		        "%g m passes the %s stop at %g m (airspring %s = %g m)",
		        X, s->xs, up ? "bump" : "rebound", up ? p->bump : -p->rebound,
		        up ? "bump" : "rebound", up ? p->bump : p->rebound);
	}
	double n = p->n, Ps = s->Ps, Ae = s->Ae;
	double kA = -(Ps - p->pa) * s->dAe_dh;
	out->Kinf = n * Ps * Ae * Ae / s->V1 + kA;
	out->K0 = n * Ps * Ae * Ae / (s->V1 + s->V2) + kA;
	if (!(out->K0 > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "airspring: dAe_dh = %g m^2/m makes the static stiffness %g N/m, not "
		                  "positive", p->dAe_dh, out->K0);
	double cV = s->V1 * s->V2 / (n * ISD_AIR_RG * p->T * (s->V1 + s->V2));
	out->g_lam = g_laminar(p);
	if (p->restr == ISD_AIR_LINEAR || X == 0) {
		finish(out, out->g_lam, cV);
		return ISD_OK;
	}
	/* drop amplitude per stroke at w: A w tau / sqrt(1 + (w tau)^2) */
	double Amax = n * Ps * Ae * X / s->V1;
	double d;
	if (w == 0) {
		double r = sqrt(out->K0 / out->Kinf);
		d = Amax * r / sqrt(1 + r * r);
	} else {
		/* h(d) = d - Amax phi(w cV / g(d)) < 0 at 0+, >= 0 at Amax */
		double lo = 0, hi = Amax;
		for (int k = 0; k < 100 && hi - lo > 1e-14 * Amax; ++k) {
			double mid = 0.5 * (lo + hi);
			double u = w * cV / g_at(p, method, Ps, mid);
			if (mid - Amax * u / sqrt(1 + u * u) >= 0)
				hi = mid;
			else
				lo = mid;
		}
		d = 0.5 * (lo + hi);
	}
	out->dp = d;
	finish(out, g_at(p, method, Ps, d), cV);
	return ISD_OK;
}

enum isd_status isd_airspring_linearize(const struct isd_airspring_params *p, double load,
                                        double X, struct isd_airspring_lin *out,
                                        struct isd_diag *dg)
{
	return isd_airspring_linearize_at(p, load, X, p->lin, 0.0, out, dg);
}

enum isd_status isd_airspring_net(const struct isd_airspring_lin *lin, struct isd_net **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	struct isd_net *k0 = NULL, *k2 = NULL, *c = NULL, *ser = NULL;
	enum isd_status st;
	if ((st = isd_net_spring(lin->K0, &k0, dg)) || (st = isd_net_spring(lin->k2, &k2, dg)) ||
	    (st = isd_net_damper(lin->c_eq, &c, dg)))
		goto out;
	struct isd_net *sk[2] = {k2, c};
	if ((st = isd_net_series(sk, 2, &ser, dg)))
		goto out;
	struct isd_net *pk[2] = {k0, ser};
	st = isd_net_parallel(pk, 2, out, dg);
out:
	isd_net_unref(ser);
	isd_net_unref(c);
	isd_net_unref(k2);
	isd_net_unref(k0);
	return st;
}

void isd_airspring_stiffness(const struct isd_airspring_lin *lin, double w, double *re,
                             double *im)
{
	/* (K0 + Kinf tau j w) / (1 + tau j w) */
	double a = lin->tau * w, den = 1 + a * a;
	*re = (lin->K0 + lin->Kinf * a * a) / den;
	*im = (lin->Kinf - lin->K0) * a / den;
}
