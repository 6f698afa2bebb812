/* SPDX-License-Identifier: GPL-3.0-or-later
 * Real inerter devices in the time domain (isd/sim_device.h): the strut's
 * tree laid out as nodes and elements, integrated with CVODE BDF. */
#include "isd/sim_device.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "nodal.h"
#include "solve/cvode_glue.h"
#include "solve/cvode_piecewise.h"

#define DEVICE_EXACT_REFUSED                                                        \
	"a strut with friction, backlash or quadratic damping is nonlinear and needs the " \
	"CVODE method, not \"exact\""

/* What the right-hand side and the outputs share. */
struct dev_ctx {
	struct nodal m;
	/* the driver: a road (car) or x = X sin(w t) (stroke) */
	const struct isd_road *road;
	double V, t_ref;
	double X, w;
	int body, wheel; /* car: free nodes 0 and 1; stroke: -1 */
	double kt, ct;   /* car's tyre (its elements too; kept for the output) */
	double *f, *acc; /* n each: scratch */
	double *Kt;      /* 2 n^2: the Jacobian's tangent stiffness and damping */
	double *atol;    /* 2 n: positions', then velocities' absolute tolerance */
	double *y0;      /* 2 n: the state at t = 0, rest (zero) */
};

static void driver(const struct dev_ctx *cx, double t, double *x, double *v, double *a)
{
	if (cx->road) {
		isd_road_eval(cx->road, cx->V, t, cx->t_ref, x, v);
		*a = 0; /* no inerter meets the road */
	} else {
		double s = sin(cx->w * t), c = cos(cx->w * t);
		*x = cx->X * s;
		*v = cx->X * cx->w * c;
		*a = -cx->X * cx->w * cx->w * s;
	}
}

static double pos(const double *y, int i, double xd)
{
	return i >= 0 ? y[i] : i == NODAL_DRIVER ? xd : 0;
}

/* g of element e at relative displacement u and velocity w (not inerters). */
static double el_force(const struct dev_ctx *cx, const struct element *e, double u, double w)
{
	switch (e->kind) {
	case EL_SPRING: return e->p * u;
	case EL_DAMPER: return e->p * w;
	case EL_PLAY: return fabs(u) > e->q ? e->p * (u - copysign(e->q, u)) : 0.0;
	case EL_FRICTION: return e->p * tanh(w / cx->m.v0);
	case EL_QUADRATIC: return e->p * fabs(w) * w;
	case EL_INERTER: break;
	}
	return 0.0;
}

/* The accelerations of the free nodes at (t, y) into cx->acc; the driver's
 * state into xd, vd, ad. */
static void accelerations(struct dev_ctx *cx, double t, const double *y, double *xd, double *vd,
                          double *ad)
{
	size_t n = cx->m.n;
	const double *x = y, *v = y + n;
	driver(cx, t, xd, vd, ad);
	memset(cx->f, 0, n * sizeof *cx->f);
	for (size_t k = 0; k < cx->m.nel; ++k) {
		const struct element *e = &cx->m.el[k];
		double g;
		if (e->kind == EL_INERTER) {
			/* the prescribed side's acceleration is a force on the free side */
			if (e->i >= 0 && e->j == NODAL_DRIVER)
				cx->f[e->i] += e->p * *ad;
			if (e->j >= 0 && e->i == NODAL_DRIVER)
				cx->f[e->j] += e->p * *ad;
			continue;
		}
		g = el_force(cx, e, pos(x, e->i, *xd) - pos(x, e->j, *xd),
		             pos(v, e->i, *vd) - pos(v, e->j, *vd));
		if (e->i >= 0)
			cx->f[e->i] -= g;
		if (e->j >= 0)
			cx->f[e->j] += g;
	}
	for (size_t i = 0; i < n; ++i) {
		double s = 0;
		for (size_t j = 0; j < n; ++j)
			s += cx->m.Minv[i + j * n] * cx->f[j];
		cx->acc[i] = s;
	}
}

/* y = (x, v) of the free nodes: x' = v, v' = the accelerations; 1 (CVODE
 * retries with a smaller step) for a trial state with a non-finite one. */
static int rhs(void *ud, double t, const double *y, double *dy)
{
	struct dev_ctx *cx = ud;
	size_t n = cx->m.n;
	double xd, vd, ad;
	accelerations(cx, t, y, &xd, &vd, &ad);
	for (size_t i = 0; i < n; ++i) {
		dy[i] = y[n + i];
		dy[n + i] = cx->acc[i];
		if (!isfinite(dy[n + i]))
			return 1;
	}
	return 0;
}

/* The tangent of element e's g at (u, w): dg/du into *kt, dg/dw into *ct
 * (0 for inerters, which are in the mass matrix). */
static void el_tangent(const struct dev_ctx *cx, const struct element *e, double u, double w,
                       double *kt, double *ct)
{
	*kt = *ct = 0;
	switch (e->kind) {
	case EL_SPRING: *kt = e->p; break;
	case EL_PLAY: *kt = fabs(u) > e->q ? e->p : 0; break;
	case EL_DAMPER: *ct = e->p; break;
	case EL_FRICTION: {
		double ch = cosh(w / cx->m.v0);
		*ct = isfinite(ch) ? e->p / (cx->m.v0 * ch * ch) : 0;
		break;
	}
	case EL_QUADRATIC: *ct = 2 * e->p * fabs(w); break;
	case EL_INERTER: break;
	}
}

/* The exact Jacobian of rhs: [[0, I], [-Minv Kt, -Minv Ct]] with Kt, Ct
 * the tangent stiffness and damping assembled over the elements (the
 * regularised friction is steep: difference quotients across its tanh
 * would misjudge it). */
static int jac(void *ud, double t, const double *y, double *d, size_t ld)
{
	struct dev_ctx *cx = ud;
	size_t n = cx->m.n, N = 2 * n;
	double xd, vd, ad, *Kt = cx->Kt, *Ct = cx->Kt + n * n;
	driver(cx, t, &xd, &vd, &ad);
	memset(Kt, 0, 2 * n * n * sizeof *Kt);
	for (size_t k = 0; k < cx->m.nel; ++k) {
		const struct element *e = &cx->m.el[k];
		double kt, ct;
		el_tangent(cx, e, pos(y, e->i, xd) - pos(y, e->j, xd),
		           pos(y + n, e->i, vd) - pos(y + n, e->j, vd), &kt, &ct);
		if (kt == 0 && ct == 0)
			continue;
		int ij[2] = {e->i, e->j};
		for (int a = 0; a < 2; ++a)
			for (int b = 0; b < 2; ++b)
				if (ij[a] >= 0 && ij[b] >= 0) {
					size_t at = (size_t)ij[a] + (size_t)ij[b] * n;
					Kt[at] += a == b ? kt : -kt;
					Ct[at] += a == b ? ct : -ct;
				}
	}
	memset(d, 0, ld * N * sizeof *d);
	for (size_t i = 0; i < n; ++i)
		d[i + (n + i) * ld] = 1;
	for (size_t c = 0; c < n; ++c)
		for (size_t i = 0; i < n; ++i) {
			double sk = 0, sc = 0;
			for (size_t k = 0; k < n; ++k) {
				sk += cx->m.Minv[i + k * n] * Kt[k + c * n];
				sc += cx->m.Minv[i + k * n] * Ct[k + c * n];
			}
			d[n + i + c * ld] = -sk;
			d[n + i + (n + c) * ld] = -sc;
		}
	return 0;
}

/* The force the elements between `node` and the rest exert on it, with the
 * inerters' b (a_other - a_node) (the strut's force on the body). */
static double force_on(const struct dev_ctx *cx, const double *y, int node, double xd, double vd,
                       double ad)
{
	size_t n = cx->m.n;
	double F = 0;
	for (size_t k = 0; k < cx->m.nel; ++k) {
		const struct element *e = &cx->m.el[k];
		if (e->i != node && e->j != node)
			continue;
		double sgn = e->i == node ? -1 : 1, g;
		if (e->kind == EL_INERTER) {
			double ai = e->i >= 0 ? cx->acc[e->i] : e->i == NODAL_DRIVER ? ad : 0;
			double aj = e->j >= 0 ? cx->acc[e->j] : e->j == NODAL_DRIVER ? ad : 0;
			g = e->p * (ai - aj);
		} else {
			g = el_force(cx, e, pos(y, e->i, xd) - pos(y, e->j, xd),
			             pos(y + n, e->i, vd) - pos(y + n, e->j, vd));
		}
		F += sgn * g;
	}
	return F;
}

enum car_out { O_ZS, O_ZU, O_ACC, O_DEFL, O_TYRE, O_FORCE, O_N };
static const char *const car_names[O_N] = {"zs", "zu", "acc", "defl", "tyre", "force"};
static const struct isd_dim car_dims[O_N] = {ISD_DIM_LENGTH, ISD_DIM_LENGTH, ISD_DIM_ACC,
                                             ISD_DIM_LENGTH, ISD_DIM_FORCE,  ISD_DIM_FORCE};
enum stroke_out { Q_X, Q_V, Q_F, Q_E, Q_N };
static const char *const stroke_names[Q_N] = {"x", "v", "force", "stored"};
static const struct isd_dim stroke_dims[Q_N] = {ISD_DIM_LENGTH, ISD_DIM_SPEED, ISD_DIM_FORCE,
                                                ISD_DIM_E2(1, 2, -2, 0, 0)};

/* The energy the elements hold at (y, driver): the springs' and plays'
 * k u^2/2 (beyond the play), the inerters' b w^2/2 and the lumped
 * masses' m v^2/2. */
static double stored(const struct dev_ctx *cx, const double *y, double xd, double vd)
{
	size_t n = cx->m.n;
	double E = 0;
	for (size_t i = 0; i < n; ++i)
		E += 0.5 * cx->m.mass[i] * y[n + i] * y[n + i];
	for (size_t k = 0; k < cx->m.nel; ++k) {
		const struct element *e = &cx->m.el[k];
		double u = pos(y, e->i, xd) - pos(y, e->j, xd);
		double w = pos(y + n, e->i, vd) - pos(y + n, e->j, vd);
		if (e->kind == EL_SPRING)
			E += 0.5 * e->p * u * u;
		else if (e->kind == EL_PLAY && fabs(u) > e->q)
			E += 0.5 * e->p * (fabs(u) - e->q) * (fabs(u) - e->q);
		else if (e->kind == EL_INERTER)
			E += 0.5 * e->p * w * w;
	}
	return E;
}

/* A sample's outputs: car_names or stroke_names. */
static void outputs(void *ud, double t, const double *y, double *out)
{
	struct dev_ctx *cx = ud;
	double xd, vd, ad;
	accelerations(cx, t, y, &xd, &vd, &ad);
	size_t n = cx->m.n;
	if (cx->road) {
		out[O_ZS] = y[cx->body];
		out[O_ZU] = y[cx->wheel];
		out[O_ACC] = cx->acc[cx->body];
		out[O_DEFL] = y[cx->body] - y[cx->wheel];
		out[O_TYRE] = cx->kt * (y[cx->wheel] - xd) + cx->ct * (y[n + cx->wheel] - vd);
		/* the strut's force on the body: everything on it but its weight */
		out[O_FORCE] = force_on(cx, y, cx->body, xd, vd, ad);
	} else {
		out[Q_X] = xd;
		out[Q_V] = vd;
		/* the device's force on the driven terminal is minus its resistance */
		out[Q_F] = -force_on(cx, y, NODAL_DRIVER, xd, vd, ad);
		out[Q_E] = stored(cx, y, xd, vd);
	}
}

/* A piece between road breaks reads the road about its middle, so that a
 * height jump at either end counts on its own side. */
static void dev_piece(void *ud, double ta, double tb)
{
	struct dev_ctx *cx = ud;
	cx->t_ref = 0.5 * (ta + tb);
}

/* At a road break t of the car: a height jump passes its impulse ct dz to
 * the wheel, and through the mass matrix to every free node. */
static void dev_jump(void *ud, double t, double t_after, double *y)
{
	const struct dev_ctx *cx = ud;
	if (cx->road && cx->ct > 0) {
		size_t n = cx->m.n;
		double imp = cx->ct * isd_cv_height_jump(cx->road, cx->V, t, cx->t_ref, t_after);
		for (size_t k = 0; k < n; ++k)
			y[n + k] += cx->m.Minv[k + (size_t)cx->wheel * n] * imp;
	}
}

/* Both models for the piecewise driver, with the exact Jacobian.  Without
 * free nodes (no states) the outputs are algebraic in the driver. */
static const struct isd_cv_model dev_model = {
        .what = "simulation of the inerter devices",
        .rhs = rhs,
        .jac = jac,
        .piece = dev_piece,
        .jump = dev_jump,
        .sample = outputs,
};

/* From rest (y = 0), samples i dt into run, restarting at the breaks
 * brk[0..nbrk).  Tolerances atol on positions and 100 atol (1/s) on
 * velocities, as the air spring's car. */
static enum isd_status integrate(struct dev_ctx *cx, const double *brk, size_t nbrk,
                                 const struct isd_sim_opts *o, struct isd_run *run,
                                 struct isd_diag *dg)
{
	size_t n = cx->m.n;
	for (size_t i = 0; i < n; ++i) {
		cx->atol[i] = o->atol;
		cx->atol[n + i] = 100 * o->atol;
	}
	struct isd_cv_problem pb = {
	        .n = 2 * n, .y0 = cx->y0, .atol = cx->atol, .brk = brk, .nbrk = nbrk};
	return isd_cv_piecewise(&dev_model, cx, &pb, o, run, dg);
}

/* The free nodes' scratch and masses once the layout is known. */
static enum isd_status ctx_alloc(struct dev_ctx *cx, const double *lumped, size_t nlumped,
                                 double mreg, struct isd_diag *dg)
{
	size_t n = cx->m.n;
	cx->m.mass = calloc(n + 1, sizeof *cx->m.mass);
	cx->f = calloc(6 * n + 2 * n * n + 1, sizeof *cx->f);
	if (!cx->m.mass || !cx->f)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate: out of memory");
	cx->acc = cx->f + n;
	cx->Kt = cx->f + 2 * n;
	cx->atol = cx->Kt + 2 * n * n;
	cx->y0 = cx->atol + 2 * n;
	if (nlumped)
		memcpy(cx->m.mass, lumped, nlumped * sizeof *lumped);
	return isd_nodal_mass_matrix(&cx->m, mreg, dg);
}

enum isd_status isd_sim_quarter_nl(const struct isd_quarter_nl *car, const struct isd_road *road,
                                   double V, const struct isd_sim_opts *o, struct isd_run **out,
                                   struct isd_diag *dg)
{
	*out = NULL;
	if (isd_interrupt_pending())
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "simulation interrupted");
	if (!(isfinite(car->ms) && car->ms > 0 && isfinite(car->mu) && car->mu > 0 &&
	      isfinite(car->kt) && car->kt > 0 && isfinite(car->ct) && car->ct >= 0) ||
	    !car->strut)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "quarter car: ms, mu, kt must be positive, ct not negative, and a "
		        "strut given");
	size_t nsamp = 0;
	double Vused = 0.0;
	enum isd_status st = isd_cv_road_speed(road, V, &Vused, dg);
	if (st == ISD_OK)
		st = isd_cv_nonlinear_samples(o, DEVICE_EXACT_REFUSED, &nsamp, dg);
	if (st)
		return st;
	struct dev_ctx cx;
	memset(&cx, 0, sizeof cx);
	cx.m.v0 = ISD_DEVICE_V0;
	cx.road = road;
	cx.V = Vused;
	cx.kt = car->kt;
	cx.ct = car->ct;
	cx.body = isd_nodal_new_node(&cx.m);
	cx.wheel = isd_nodal_new_node(&cx.m);
	double *brk = NULL;
	size_t nbrk = 0;
	struct isd_run *run = NULL;
	double lumped[2] = {car->ms, car->mu};
	if ((st = isd_nodal_place(&cx.m, car->strut, cx.body, cx.wheel, dg)) ||
	    (st = isd_nodal_add(&cx.m, EL_SPRING, cx.wheel, NODAL_DRIVER, car->kt, 0, dg)) ||
	    (car->ct > 0 &&
	     (st = isd_nodal_add(&cx.m, EL_DAMPER, cx.wheel, NODAL_DRIVER, car->ct, 0, dg))) ||
	    (st = ctx_alloc(&cx, lumped, 2, ISD_NODAL_MREG * (car->ms + car->mu), dg)))
		goto out;
	double T = (double)(nsamp - 1) * o->dt;
	if ((st = isd_cv_road_breaks(road, cx.V, T, &brk, &nbrk, dg)) ||
	    (st = isd_cv_run_new(O_N, nsamp, o->dt, car_names, car_dims, &run, dg)))
		goto out;
	run->speed = cx.V;
	if ((st = integrate(&cx, brk, nbrk, o, run, dg)))
		goto out;
	*out = run;
	run = NULL;
out:
	isd_run_free(run);
	free(brk);
	free(cx.f);
	isd_nodal_fini(&cx.m);
	return st;
}

enum isd_status isd_sim_device_stroke(const struct isd_inerter_device *d, double X, double w,
                                      const struct isd_sim_opts *o, struct isd_run **out,
                                      struct isd_diag *dg)
{
	*out = NULL;
	if (isd_interrupt_pending())
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT, "simulation interrupted");
	enum isd_status st = isd_inerter_device_check(d, dg);
	if (st)
		return st;
	if (!(isfinite(X) && X >= 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "stroke: the amplitude must be zero or positive (got %g m)", X);
	if (!(isfinite(w) && w > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "stroke: the frequency must be positive (got %g rad/s)", w);
	size_t nsamp = 0;
	if ((st = isd_cv_nonlinear_samples(o, DEVICE_EXACT_REFUSED, &nsamp, dg)))
		return st;
	struct dev_ctx cx;
	memset(&cx, 0, sizeof cx);
	cx.m.v0 = ISD_DEVICE_V0;
	cx.X = X;
	cx.w = w;
	cx.body = cx.wheel = -1;
	struct isd_run *run = NULL;
	if ((st = isd_nodal_place_device(&cx.m, d, NODAL_DRIVER, NODAL_GROUND, dg)) ||
	    (st = ctx_alloc(&cx, NULL, 0, ISD_NODAL_MREG * d->b, dg)) ||
	    (st = isd_cv_run_new(Q_N, nsamp, o->dt, stroke_names, stroke_dims, &run, dg)) ||
	    (st = integrate(&cx, NULL, 0, o, run, dg)))
		goto out;
	*out = run;
	run = NULL;
out:
	isd_run_free(run);
	free(cx.f);
	isd_nodal_fini(&cx.m);
	return st;
}
