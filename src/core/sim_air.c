/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/airspring.h"
#include "isd/interrupt.h"
#include "solve/cvode_glue.h"
#include "solve/cvode_piecewise.h"

/* States of the quarter car: body and wheel about the static point, the
 * gas masses of bellows and reservoir, then the network's strictly proper
 * states.  With the masses as states m1' = -q, m2' = q, the sum is a linear
 * invariant that BDF keeps to rounding; the pressures follow from the
 * polytropic law, which is the same model as the pressure equations
 *     p1' = n/V1 (p1 Ae x' - Rg T1 q),  p2' = n/V2 Rg T2 q
 * (PHYSICS.md §6.2, from p/rho^n constant and m' = (rho V)'). */
enum { S_ZS, S_VS, S_ZU, S_VU, S_M1, S_M2, S_XQ };
/* States of the stroke model. */
enum { T_M1, T_M2 };

#define AIR_EXACT_REFUSED "the air spring model is nonlinear and needs the CVODE method"

enum air_out { O_ZS, O_ZU, O_ACC, O_DEFL, O_TYRE, O_P1, O_P2, O_FLOW, O_N };
static const char *const car_names[O_N] = {"zs", "zu", "acc", "defl", "tyre", "p1", "p2", "flow"};
static const struct isd_dim car_dims[O_N] = {
	ISD_DIM_LENGTH, ISD_DIM_LENGTH,   ISD_DIM_ACC,      ISD_DIM_LENGTH,
	ISD_DIM_FORCE,  ISD_DIM_PRESSURE, ISD_DIM_PRESSURE, ISD_DIM_MASS_FLOW};
enum { Q_X, Q_F, Q_P1, Q_P2, Q_FLOW, Q_M1, Q_M2, Q_N };
static const char *const stroke_names[Q_N] = {"x", "force", "p1", "p2", "flow", "m1", "m2"};
static const struct isd_dim stroke_dims[Q_N] = {
	ISD_DIM_LENGTH,    ISD_DIM_FORCE, ISD_DIM_PRESSURE, ISD_DIM_PRESSURE,
	ISD_DIM_MASS_FLOW, ISD_DIM_MASS,  ISD_DIM_MASS};

/* What the right-hand side, the outputs and the limits share. */
struct air_ctx {
	const struct isd_airspring_params *p;
	struct isd_airspring_static st;
	double ex;               /* (n - 1)/n */
	/* quarter car (road != NULL) */
	const struct isd_quarter_air *car;
	const struct isd_road *road;
	double V, t_ref;
	struct isd_net_real nr; /* the network's realisation (zero when none) */
	double det;             /* ms mu + b_inf (ms + mu) */
	/* stroke */
	double X, w;
	size_t n;               /* states */
};

/* The air quantities at compression x from the design height with gas
 * masses m1, m2: area, bellows volume, pressures and temperatures from the
 * polytropic law p = Ps (rho/rho_s)^n, T = T (rho/rho_s)^(n-1), the flow
 * and the force. */
struct air_eval {
	double A, V1, p1, p2, T1, T2, q, F;
};

static void air_eval(const struct air_ctx *cx, double x, double m1, double m2,
                     struct air_eval *e)
{
	const struct isd_airspring_params *p = cx->p;
	double n = p->n, rs = cx->st.rho;
	e->A = p->Ae - p->dAe_dh * x;
	e->V1 = p->V1 - p->Ae * x + 0.5 * p->dAe_dh * x * x;
	double r1 = m1 / (e->V1 * rs), r2 = m2 / (p->V2 * rs);
	e->p1 = cx->st.Ps * pow(r1, n);
	e->p2 = cx->st.Ps * pow(r2, n);
	e->T1 = p->T * pow(r1, n - 1);
	e->T2 = p->T * pow(r2, n - 1);
	e->q = isd_airspring_flow(p, e->p1, e->p2, e->T1, e->T2);
	e->F = (e->p1 - p->pa) * e->A - cx->st.load;
}

/* Everything of the quarter car at (t, y): derivatives into dy (may be
 * NULL), outputs into out (may be NULL). */
static void car_eval(const struct air_ctx *cx, double t, const double *y, double *dy, double *out)
{
	const struct isd_quarter_air *car = cx->car;
	const struct isd_net_real *nr = &cx->nr;
	double z, zd;
	isd_road_eval(cx->road, cx->V, t, cx->t_ref, &z, &zd);
	double d = y[S_ZS] - y[S_ZU], v = y[S_VS] - y[S_VU];
	struct air_eval e;
	air_eval(cx, cx->st.xs - d, y[S_M1], y[S_M2], &e);
	double fn = nr->k0 * d + nr->c0 * v;
	for (size_t j = 0; j < nr->sp.n; ++j)
		fn += nr->sp.C[j] * y[S_XQ + j];
	double P = car->kt * (y[S_ZU] - z) + car->ct * (y[S_VU] - zd);
	double b = nr->b_inf, r1 = e.F - fn, r2 = -e.F + fn - P;
	double as = ((car->mu + b) * r1 + b * r2) / cx->det;
	double au = (b * r1 + (car->ms + b) * r2) / cx->det;
	if (dy) {
		dy[S_ZS] = y[S_VS];
		dy[S_VS] = as;
		dy[S_ZU] = y[S_VU];
		dy[S_VU] = au;
		dy[S_M1] = -e.q;
		dy[S_M2] = e.q;
		size_t nq = nr->sp.n;
		for (size_t i = 0; i < nq; ++i) {
			double s = nr->sp.B[i] * v;
			for (size_t j = 0; j < nq; ++j)
				s += nr->sp.A[i + j * nq] * y[S_XQ + j];
			dy[S_XQ + i] = s;
		}
	}
	if (out) {
		out[O_ZS] = y[S_ZS];
		out[O_ZU] = y[S_ZU];
		out[O_ACC] = as;
		out[O_DEFL] = d;
		out[O_TYRE] = P;
		out[O_P1] = e.p1;
		out[O_P2] = e.p2;
		out[O_FLOW] = e.q;
	}
}

/* The same for the stroke model: x(t) = X sin(w t) prescribed; outputs in
 * stroke_names order (force is F - load). */
static void stroke_eval(const struct air_ctx *cx, double t, const double *y, double *dy,
                        double *out)
{
	double x = cx->X * sin(cx->w * t);
	struct air_eval e;
	air_eval(cx, cx->st.xs + x, y[T_M1], y[T_M2], &e);
	if (dy) {
		dy[T_M1] = -e.q;
		dy[T_M2] = e.q;
	}
	if (out) {
		out[Q_X] = x;
		out[Q_F] = e.F;
		out[Q_P1] = e.p1;
		out[Q_P2] = e.p2;
		out[Q_FLOW] = e.q;
		out[Q_M1] = y[T_M1];
		out[Q_M2] = y[T_M2];
	}
}

/* The right-hand side for either model.  Returns 1 (recoverable: CVODE
 * retries with a smaller step) when a trial state has no gas left or gives
 * a non-finite rate. */
static int rhs(void *ud, double t, const double *yv, double *dy)
{
	const struct air_ctx *cx = ud;
	if (yv[cx->road ? S_M1 : T_M1] <= 0 || yv[cx->road ? S_M2 : T_M2] <= 0)
		return 1; /* a non-physical trial step: CVODE retries with a smaller one */
	if (cx->road)
		car_eval(cx, t, yv, dy, NULL);
	else
		stroke_eval(cx, t, yv, dy, NULL);
	for (size_t i = 0; i < cx->n; ++i)
		if (!isfinite(dy[i]))
			return 1;
	return 0;
}

/* The air spring's limits as CVODE root functions, each positive inside:
 * compression from the design height below the bump stop and above minus
 * the rebound stop, both gauge pressures below p_max.  The model has no
 * stop element and no burst, so a run that reaches one is stopped there
 * (limit_error) rather than carried on into states that describe nothing
 * real: warning and going on would print pressures and travels that the
 * spring cannot have. */
enum { G_BUMP, G_REBOUND, G_P1, G_P2, G_N };

/* Compression from the design height and the air quantities at (t, y). */
static double state_at(const struct air_ctx *cx, double t, const double *y, struct air_eval *e)
{
	double x = cx->road ? cx->st.xs - (y[S_ZS] - y[S_ZU]) : cx->st.xs + cx->X * sin(cx->w * t);
	air_eval(cx, x, y[cx->road ? S_M1 : T_M1], y[cx->road ? S_M2 : T_M2], e);
	return x;
}

static int limits(void *ud, double t, const double *y, double *g)
{
	const struct air_ctx *cx = ud;
	const struct isd_airspring_params *p = cx->p;
	struct air_eval e;
	double x = state_at(cx, t, y, &e);
	g[G_BUMP] = p->bump - x;
	g[G_REBOUND] = x + p->rebound;
	g[G_P1] = p->p_max - (e.p1 - p->pa);
	g[G_P2] = p->p_max - (e.p2 - p->pa);
	for (int i = 0; i < G_N; ++i)
		if (!isfinite(g[i]))
			return 1; /* as the right-hand side: a trial state CVODE retries */
	return 0;
}

/* The diagnostic for the limit CVODE found at t (found[] the limits
 * reached, NULL: not known, said as the bump stop): which quantity, its
 * value there and the limit. */
static enum isd_status limit_error(void *ud, double t, const double *y, const int *found,
                                   struct isd_diag *dg)
{
	const struct air_ctx *cx = ud;
	const struct isd_airspring_params *p = cx->p;
	int which[G_N] = {0};
	struct air_eval e;
	double x = state_at(cx, t, y, &e);
	if (found)
		memcpy(which, found, sizeof which);
	else
		which[G_BUMP] = 1;
	if (which[G_BUMP] || which[G_REBOUND]) {
		bool bump = which[G_BUMP] != 0;
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
		        "simulate: at t = %.6g s the air spring's %s reaches %.6g m, its %s "
		        "stop (airspring %s = %g m): the model has no stop element, so the run "
		        "ends there",
		        t,
		        bump ? "compression from the design height"
		             : "extension from the design height",
		        bump ? x : -x, bump ? "bump" : "rebound", bump ? "bump" : "rebound",
		        bump ? p->bump : p->rebound);
	}
	bool bellows = which[G_P1] != 0;
	return isd_errorf(
	        dg, ISD_LOC_NONE, ISD_E_NUMERIC,
	        "simulate: at t = %.6g s the air spring's %s gauge pressure %s reaches %.6g Pa, "
	        "its limit (airspring p_max = %g Pa): the run ends there",
	        t, bellows ? "bellows" : "reservoir", bellows ? "p1" : "p2",
	        (bellows ? e.p1 : e.p2) - p->pa, p->p_max);
}

/* A piece between road breaks reads the road about its middle, so that a
 * height jump at either end counts on its own side. */
static void air_piece(void *ud, double ta, double tb)
{
	struct air_ctx *cx = ud;
	cx->t_ref = 0.5 * (ta + tb);
}

/* At a road break t of the quarter car: the impulse ct dz of a height jump
 * on the wheel, through the mass matrix. */
static void air_jump(void *ud, double t, double t_after, double *y)
{
	const struct air_ctx *cx = ud;
	if (cx->road && cx->car->ct > 0) {
		double dz = isd_cv_height_jump(cx->road, cx->V, t, cx->t_ref, t_after);
		double imp = cx->car->ct * dz, b = cx->nr.b_inf;
		y[S_VS] += b * imp / cx->det;
		y[S_VU] += (cx->car->ms + b) * imp / cx->det;
	}
}

/* A sample's outputs: car_names or stroke_names. */
static void air_sample(void *ud, double t, const double *y, double *out)
{
	const struct air_ctx *cx = ud;
	if (cx->road)
		car_eval(cx, t, y, NULL, out);
	else
		stroke_eval(cx, t, y, NULL, out);
}

/* Both models for the piecewise driver: no Jacobian (difference quotients
 * serve the smooth gas law), the spring's limits as root functions. */
static const struct isd_cv_model air_model = {
        .what = "air spring simulation",
        .rhs = rhs,
        .nroots = G_N,
        .roots = limits,
        .at_root = limit_error,
        .piece = air_piece,
        .jump = air_jump,
        .sample = air_sample,
};

/* Masses and tyre stiffness positive, tyre damping not negative, all finite. */
static bool car_ok(const struct isd_quarter_air *c)
{
	return isfinite(c->ms) && c->ms > 0 && isfinite(c->mu) && c->mu > 0 && isfinite(c->kt) &&
	       c->kt > 0 && isfinite(c->ct) && c->ct >= 0;
}

/* The air network under ms g for stroke amplitude X, parallel to the
 * car's network (header). */
enum isd_status isd_quarter_air_strut(const struct isd_quarter_air *car, double X,
                                      struct isd_net **out, struct isd_diag *dg)
{
	*out = NULL;
	if (!car_ok(car))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "quarter car: ms, mu, kt must be "
		                  "positive and ct not negative");
	struct isd_airspring_lin lin;
	struct isd_net *air = NULL;
	enum isd_status st = isd_airspring_linearize(&car->air, car->ms * ISD_AIR_GRAVITY, X, &lin,
	                                             dg);
	if (st || (st = isd_airspring_net(&lin, &air, dg)))
		return st;
	if (!car->net) {
		*out = air;
		return ISD_OK;
	}
	struct isd_net *kids[2] = {air, car->net};
	st = isd_net_parallel(kids, 2, out, dg);
	isd_net_unref(air);
	return st;
}

/* The quarter car: the static point under ms g, the network realised once
 * (its b_inf joins the mass matrix, k0 and c0 act on the deflection and
 * its rate, the strictly proper part runs as extra states driven by the
 * relative velocity), road breaks as restart times.
 *
 * Tolerances per state from the road's height scale atol: positions atol,
 * velocities atol times 100 1/s, gas masses atol rho Ae (the gas a stroke
 * of atol displaces), network states atol Kinf / |C_j| (their force per
 * metre). */
enum isd_status isd_sim_quarter_air(const struct isd_quarter_air *car, const struct isd_road *road,
                                    double V, const struct isd_sim_opts *o, struct isd_run **out,
                                    struct isd_diag *dg)
{
	*out = NULL;
	if (isd_interrupt_pending())
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "simulation interrupted");
	if (!car_ok(car))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "quarter car: ms, mu, kt must be "
		                  "positive and ct not negative");
	size_t nsamp = 0;
	double Vused = 0.0;
	enum isd_status st = isd_cv_road_speed(road, V, &Vused, dg);
	if (st == ISD_OK)
		st = isd_cv_nonlinear_samples(o, AIR_EXACT_REFUSED, &nsamp, dg);
	if (st)
		return st;
	struct air_ctx cx;
	memset(&cx, 0, sizeof cx);
	struct isd_airspring_lin lin;
	if ((st = isd_airspring_linearize(&car->air, car->ms * ISD_AIR_GRAVITY, 0.0, &lin, dg)))
		return st;
	cx.p = &car->air;
	cx.st = lin.st;
	cx.ex = (car->air.n - 1) / car->air.n;
	cx.car = car;
	cx.road = road;
	cx.V = Vused;
	if (car->net && (st = isd_net_realize(car->net, &cx.nr, dg)))
		return st;
	double b = cx.nr.b_inf;
	cx.det = car->ms * car->mu + b * (car->ms + car->mu);
	size_t nq = cx.nr.sp.n;
	cx.n = S_XQ + nq;
	double *y0 = calloc(2 * cx.n, sizeof *y0), *brk = NULL;
	struct isd_run *run = NULL;
	if (!y0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate: out of memory");
		goto out;
	}
	double *atol = y0 + cx.n;
	y0[S_M1] = cx.st.m1;
	y0[S_M2] = cx.st.m2;
	atol[S_ZS] = atol[S_ZU] = o->atol;
	atol[S_VS] = atol[S_VU] = 100 * o->atol;
	atol[S_M1] = atol[S_M2] = o->atol * cx.st.rho * cx.st.Ae;
	for (size_t j = 0; j < nq; ++j) {
		double c = fabs(cx.nr.sp.C[j]);
		atol[S_XQ + j] = c > 0 ? o->atol * lin.Kinf / c : o->atol;
	}
	size_t nbrk = 0;
	if ((st = isd_cv_road_breaks(road, cx.V, (double)(nsamp - 1) * o->dt, &brk, &nbrk, dg)) ||
	    (st = isd_cv_run_new(O_N, nsamp, o->dt, car_names, car_dims, &run, dg)))
		goto out;
	run->speed = cx.V;
	struct isd_cv_problem pb = {.n = cx.n, .y0 = y0, .atol = atol, .brk = brk, .nbrk = nbrk};
	if ((st = isd_cv_piecewise(&air_model, &cx, &pb, o, run, dg)))
		goto out;
	*out = run;
	run = NULL;
out:
	isd_run_free(run);
	free(brk);
	free(y0);
	if (car->net)
		isd_net_real_fini(&cx.nr);
	return st;
}

/* The stroke model: the gas masses only, the compression prescribed.
 * Tolerances: masses atol rho Ae as above. */
enum isd_status isd_sim_airspring_stroke(const struct isd_airspring_params *p, double load,
                                         double X, double f, const struct isd_sim_opts *o,
                                         struct isd_run **out, struct isd_diag *dg)
{
	*out = NULL;
	if (isd_interrupt_pending())
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "simulation interrupted");
	if (!isfinite(X) || X < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "stroke: the amplitude must be zero or "
		                  "positive (got %g m)", X);
	if (!isfinite(f) || !(f > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "stroke: the frequency must be "
		                  "positive (got %g Hz)", f);
	size_t nsamp = 0;
	enum isd_status st = isd_cv_nonlinear_samples(o, AIR_EXACT_REFUSED, &nsamp, dg);
	if (st)
		return st;
	struct air_ctx cx;
	memset(&cx, 0, sizeof cx);
	struct isd_airspring_lin lin;
	if ((st = isd_airspring_linearize(p, load, 0.0, &lin, dg)))
		return st;
	cx.p = p;
	cx.st = lin.st;
	cx.ex = (p->n - 1) / p->n;
	cx.X = X;
	cx.w = 2 * M_PI * f;
	cx.n = 2;
	/* the stops lie inside the bellows' physical range (isd_airspring_check) */
	if (cx.st.xs + X > p->bump || cx.st.xs - X < -p->rebound) {
		bool up = cx.st.xs + X > p->bump;
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "stroke: an amplitude of %g m about the static compression %g m "
		                  "passes the %s stop at %g m (airspring %s = %g m)",
		                  X, cx.st.xs, up ? "bump" : "rebound", up ? p->bump : -p->rebound,
		                  up ? "bump" : "rebound", up ? p->bump : p->rebound);
	}
	double y0[2] = {cx.st.m1, cx.st.m2};
	double atol[2] = {o->atol * cx.st.rho * cx.st.Ae, o->atol * cx.st.rho * cx.st.Ae};
	struct isd_run *run = NULL;
	if ((st = isd_cv_run_new(Q_N, nsamp, o->dt, stroke_names, stroke_dims, &run, dg)))
		return st;
	struct isd_cv_problem pb = {.n = cx.n, .y0 = y0, .atol = atol};
	if ((st = isd_cv_piecewise(&air_model, &cx, &pb, o, run, dg))) {
		isd_run_free(run);
		return st;
	}
	*out = run;
	return ISD_OK;
}
