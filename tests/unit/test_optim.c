/* Tests of the optimisation engine (src/solve/optim_nlopt.c): answers
 * checked against closed forms or an independent grid search in the test.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/optim.h"

#include <math.h>
#include <string.h>

#include "isd/interrupt.h"
#include "tap.h"

/* Counters and logs written by the objectives below. */
static long ncalls;
static long fail_at;      /* objective fails at this call (0: never) */
static long interrupt_at; /* objective raises Ctrl-C at this call (0: never) */
#define LOG_MAX 64
static double log_x[LOG_MAX][2], log_f[LOG_MAX];

static void reset(void)
{
	ncalls = 0;
	fail_at = 0;
	interrupt_at = 0;
}

static enum isd_status rosenbrock(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	double a = x[1] - x[0] * x[0], b = 1.0 - x[0];
	*v = 100.0 * a * a + b * b;
	return ISD_OK;
}

/* One-dimensional, several local minima on [-5, 5]. */
static double wavy(double x)
{
	return sin(3.0 * x) + 0.1 * (x - 2.0) * (x - 2.0);
}

static enum isd_status wavy_fn(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	*v = wavy(x[0]);
	return ISD_OK;
}

/* Rastrigin in 2-D shifted to (1.3, -0.7): global minimum 0 there, local
 * minima near every other shifted integer point. */
static enum isd_status rastrigin(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	double s = 20.0;
	const double c[2] = {1.3, -0.7};
	for (int i = 0; i < 2; ++i) {
		double z = x[i] - c[i];
		s += z * z - 10.0 * cos(2.0 * M_PI * z);
	}
	*v = s;
	return ISD_OK;
}

static enum isd_status sum_xy(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	*v = x[0] + x[1];
	return ISD_OK;
}

static enum isd_status unit_disc(const double *x, double *g, void *ud)
{
	(void)ud;
	g[0] = x[0] * x[0] + x[1] * x[1] - 1.0;
	return ISD_OK;
}

/* A narrow well at b = 300 on a gentle slope in ln b: 2 % wide in b. */
static enum isd_status narrow_well(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	double z = log(x[0] / 300.0);
	*v = 1e-3 * z * z - exp(-(z / 0.02) * (z / 0.02));
	return ISD_OK;
}

/* A paraboloid at (0.5, 0.5), infinite where x + y > 1.5 (an unstable
 * design) and NaN where x < -1 (a model that cannot be evaluated). */
static long ninf, nnan;
static enum isd_status holes(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	if (x[0] + x[1] > 1.5) {
		*v = INFINITY;
		++ninf;
	} else if (x[0] < -1.0) {
		*v = NAN;
		++nnan;
	} else
		*v = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5);
	return ISD_OK;
}

static enum isd_status always_nan(const double *x, double *v, void *ud)
{
	(void)x;
	(void)ud;
	++ncalls;
	*v = NAN;
	return ISD_OK;
}

/* Constraint x >= 0.2, NaN where y > 1 (counts as violated). */
static enum isd_status x_above(const double *x, double *g, void *ud)
{
	(void)ud;
	g[0] = x[1] > 1.0 ? NAN : 0.2 - x[0];
	return ISD_OK;
}

/* A bowl that records its first LOG_MAX points, fails or raises Ctrl-C on
 * request. */
static enum isd_status logged_bowl(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	if (fail_at && ncalls == fail_at)
		return ISD_E_DIM;
	*v = (x[0] - 0.3) * (x[0] - 0.3) + 2.0 * (x[1] + 0.4) * (x[1] + 0.4);
	if (ncalls <= LOG_MAX) {
		log_x[ncalls - 1][0] = x[0];
		log_x[ncalls - 1][1] = x[1];
		log_f[ncalls - 1] = *v;
	}
	if (interrupt_at && ncalls == interrupt_at)
		isd_interrupt_raise();
	return ISD_OK;
}

static enum isd_status x_min(const double *x, double *g, void *ud)
{
	(void)ud;
	g[0] = 0.2 - x[0];
	return ISD_OK;
}

static enum isd_status hill(const double *x, double *v, void *ud)
{
	(void)ud;
	++ncalls;
	*v = -(x[0] - 3.0) * (x[0] - 3.0) + 2.0;
	return ISD_OK;
}

static const struct isd_optim_var box2[2] = {{"x", -2, 2, ISD_OPTIM_SCALE_AUTO},
                                             {"y", -2, 2, ISD_OPTIM_SCALE_AUTO}};

static enum isd_status solve(const struct isd_optim_problem *p, const char *method,
                             struct isd_optim_options *o, struct isd_optim_result *r,
                             struct isd_diag *dg)
{
	o->method = method;
	o->progress = false;
	isd_diag_clear(dg);
	reset();
	return isd_optim_solve(p, o, r, dg);
}

/* Rosenbrock's valley on [-2, 2]^2, minimum 0 at (1, 1).  BOBYQA,
 * Nelder-Mead and Subplex reach 1e-6 with the defaults: f falls to about
 * 1e-15 or below, so the stopping test is xtol (1e-8 of the range) and the
 * distance left is set by the valley's conditioning, a few 1e-8.  COBYLA
 * builds linear models: its accuracy in f is about 1e-9 at best here, so
 * the point is within about sqrt(1e-9) = 3e-5 of (1, 1) even with 20000
 * evaluations; checked to 1e-4. */
static void test_rosenbrock(void)
{
	const char *local[] = {"bobyqa", "neldermead", "sbplx", "auto"};
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = rosenbrock};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	for (size_t k = 0; k < sizeof local / sizeof *local; ++k) {
		isd_optim_options_init(&o);
		enum isd_status st = solve(&p, local[k], &o, &r, &dg);
		is_int(st, ISD_OK, "rosenbrock %s: status", local[k]);
		is_rel(r.x[0], 1.0, 1e-6, "rosenbrock %s: x = 1", local[k]);
		is_rel(r.x[1], 1.0, 1e-6, "rosenbrock %s: y = 1", local[k]);
		ok(r.f >= 0 && r.f < 1e-10, "rosenbrock %s: f = %g near 0", local[k], r.f);
		is_int(r.nevals, ncalls, "rosenbrock %s: evaluation count = calls", local[k]);
	}
	isd_optim_options_init(&o);
	o.maxeval = 20000;
	enum isd_status st = solve(&p, "COBYLA", &o, &r, &dg);
	is_int(st, ISD_OK, "rosenbrock cobyla: status (method name in capitals)");
	is_rel(r.x[0], 1.0, 1e-4, "rosenbrock cobyla: x = 1");
	is_rel(r.x[1], 1.0, 1e-4, "rosenbrock cobyla: y = 1");
	ok(r.nevals <= 20000, "rosenbrock cobyla: within maxeval (%ld)", r.nevals);
}

/* Golden-section search for a minimum of wavy() in [a, b], to 1e-13. */
static double golden(double a, double b)
{
	const double g = (sqrt(5.0) - 1.0) / 2.0;
	double c = b - g * (b - a), d = a + g * (b - a);
	while (b - a > 1e-13) {
		if (wavy(c) < wavy(d))
			b = d;
		else
			a = c;
		c = b - g * (b - a);
		d = a + g * (b - a);
	}
	return (a + b) / 2.0;
}

/* sin(3x) + 0.1 (x-2)^2 on [-5, 5]: the reference is the best of a grid of
 * 200001 points (spacing 5e-5, far finer than the 2.1 between minima),
 * refined by golden section.  BOBYQA from the centre x = 0 stops in the
 * local minimum near -0.47; auto and DIRECT-L find the global one.
 * Tolerance 1e-6 relative: ftol_rel = 1e-12 leaves an error of about
 * sqrt(2e-12 |f| / f'') = 5e-7 in x at this minimum (f'' = 9.2). */
static void test_multimodal(void)
{
	double xg = -5.0, fg = wavy(-5.0);
	for (long i = 1; i <= 200000; ++i) {
		double x = -5.0 + 10.0 * (double)i / 200000.0;
		if (wavy(x) < fg) {
			fg = wavy(x);
			xg = x;
		}
	}
	double xstar = golden(xg - 5e-5, xg + 5e-5);
	const struct isd_optim_var v = {"x", -5, 5, ISD_OPTIM_SCALE_AUTO};
	struct isd_optim_problem p = {.n = 1, .var = &v, .f = wavy_fn};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;

	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "bobyqa", &o, &r, &dg);
	is_int(st, ISD_OK, "wavy bobyqa: status");
	ok(fabs(r.x[0] - xstar) > 1.0 && r.f > wavy(xstar) + 0.5,
	   "wavy bobyqa from the centre: a local minimum (x = %g, f = %g)", r.x[0], r.f);
	is_rel(r.x[0], golden(r.x[0] - 1e-3, r.x[0] + 1e-3), 1e-6,
	       "wavy bobyqa: still a local minimum of f");

	const char *global[] = {"auto", "direct"};
	for (int k = 0; k < 2; ++k) {
		isd_optim_options_init(&o);
		st = solve(&p, global[k], &o, &r, &dg);
		is_int(st, ISD_OK, "wavy %s: status", global[k]);
		is_rel(r.x[0], xstar, 1e-6, "wavy %s: global minimiser %.10f", global[k], xstar);
		is_rel(r.f, wavy(xstar), 1e-12, "wavy %s: global minimum", global[k]);
		ok(r.finite && r.feasible && !r.interrupted, "wavy %s: flags", global[k]);
	}

	/* 2-D Rastrigin: from the centre (0, 0) a local method lands in the
	 * local minimum near it; global (DIRECT-L on half the budget, then
	 * local runs) reaches the global minimum 0 at the shift (a closed
	 * form); auto, local first, is not meant for a hundred basins.  Tolerance 1e-6: f = 0 there, so ftol_rel
	 * cannot stop the polish early and xtol (1e-7 in x) decides. */
	const struct isd_optim_var v2[2] = {{"x", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO},
	                                    {"y", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO}};
	struct isd_optim_problem pr = {.n = 2, .var = v2, .f = rastrigin};
	isd_optim_options_init(&o);
	st = solve(&pr, "bobyqa", &o, &r, &dg);
	ok(st == ISD_OK && r.f > 0.5, "rastrigin bobyqa: a local minimum (f = %g)", r.f);
	isd_optim_options_init(&o);
	st = solve(&pr, "global", &o, &r, &dg);
	is_int(st, ISD_OK, "rastrigin global: status");
	is_rel(r.x[0], 1.3, 1e-6, "rastrigin global: x = 1.3");
	is_rel(r.x[1], -0.7, 1e-6, "rastrigin global: y = -0.7");
	ok(r.f >= 0 && r.f < 1e-10, "rastrigin global: f = %g near 0", r.f);
	/* auto's local runs disagree there, so it samples the box: it ends
	 * in a basin no worse than the one a local method finds from the
	 * centre */
	isd_optim_options_init(&o);
	st = solve(&pr, "bobyqa", &o, &r, &dg);
	double f_local = r.f;
	isd_optim_options_init(&o);
	st = solve(&pr, "auto", &o, &r, &dg);
	ok(st == ISD_OK && r.f <= f_local && strstr(r.method, "DIRECT-L") != NULL,
	   "rastrigin auto: f = %g, no worse than bobyqa's %g (%s)", r.f, f_local, r.method);
}

/* min x + y subject to x^2 + y^2 <= 1: (-1/sqrt 2, -1/sqrt 2), f = -sqrt 2.
 * COBYLA takes the constraint itself; BOBYQA and MLSL (global) go through
 * the augmented Lagrangian; auto runs DIRECT-L through it and polishes with
 * COBYLA.  Tolerance 1e-6: each ends within about 2e-7 of the optimum,
 * where xtol (4e-8 in x) and the constraint tolerance (1e-8 in g) stop
 * them; the point reported is the one NLopt returns, not the lowest f
 * within the tolerance band (which can lie 1e-6 along the circle, where f
 * changes by only sqrt(2) t^2 / 2).  DIRECT-L alone samples the centres of
 * its boxes and meets the circle only at the resolution of its grid:
 * checked to be feasible and within 1 % of the optimum. */
static void test_constrained(void)
{
	const double want = -M_SQRT1_2;
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = sum_xy, .m = 1, .g = unit_disc};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	const char *meth[] = {"cobyla", "bobyqa", "mlsl", "auto"};
	for (int k = 0; k < 4; ++k) {
		isd_optim_options_init(&o);
		enum isd_status st = solve(&p, meth[k], &o, &r, &dg);
		is_int(st, ISD_OK, "disc %s: status", meth[k]);
		is_rel(r.x[0], want, 1e-6, "disc %s: x = -1/sqrt 2", meth[k]);
		is_rel(r.x[1], want, 1e-6, "disc %s: y = -1/sqrt 2", meth[k]);
		is_rel(r.f, -M_SQRT2, 1e-6, "disc %s: f = -sqrt 2", meth[k]);
		ok(r.feasible && r.g[0] <= ISD_OPTIM_CTOL, "disc %s: feasible (g = %g)", meth[k],
		   r.g[0]);
		is_rel(r.g[0], r.x[0] * r.x[0] + r.x[1] * r.x[1] - 1.0, 1e-15,
		       "disc %s: g reported at x", meth[k]);
	}
	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "direct", &o, &r, &dg);
	ok(st == ISD_OK && r.feasible && r.f < -M_SQRT2 * 0.99,
	   "disc direct: feasible, within 1 %% (f = %g)", r.f);
	ok(strstr(r.method, "augmented Lagrangian") != NULL, "disc direct: through AUGLAG (%s)",
	   r.method);

	/* A constraint that is NaN where y > 1 counts as violated: min of the
	 * bowl (x-0.5)^2 + (y-0.5)^2 over x >= 0.2 is (0.5, 0.5), interior. */
	struct isd_optim_problem q = {.n = 2, .var = box2, .f = holes, .m = 1, .g = x_above};
	isd_optim_options_init(&o);
	st = solve(&q, "auto", &o, &r, &dg);
	is_int(st, ISD_OK, "NaN constraint: status");
	is_rel(r.x[0], 0.5, 1e-6, "NaN constraint: x = 0.5");
	is_rel(r.x[1], 0.5, 1e-6, "NaN constraint: y = 0.5");
	ok(r.feasible, "NaN constraint: feasible");
}

/* A 2 %-wide well at b = 300 in [1, 1e5]: ten thousand times narrower than
 * the range in b, and the scale must be chosen as log.  Tolerance 1e-6
 * relative: in ln b the well has curvature 2 / 0.02^2 = 5000, far above
 * what ftol and xtol (1e-8 of ln 1e5) need to resolve 1e-6. */
static void test_log_scale(void)
{
	struct isd_optim_var v = {"b", 1, 1e5, ISD_OPTIM_SCALE_AUTO};
	struct isd_optim_problem p = {.n = 1, .var = &v, .f = narrow_well};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "auto", &o, &r, &dg);
	is_int(st, ISD_OK, "log well: status");
	is_int(r.scale[0], ISD_OPTIM_SCALE_LOG, "log well: log scale chosen");
	is_rel(r.x[0], 300.0, 1e-6, "log well: b = 300");
	is_rel(r.f, -1.0, 1e-12, "log well: f = -1");

	v.scale = ISD_OPTIM_SCALE_LIN;
	st = solve(&p, "auto", &o, &r, &dg);
	is_int(r.scale[0], ISD_OPTIM_SCALE_LIN, "log well: linear scale when asked");
	v = (struct isd_optim_var){"b", 1, 99.9, ISD_OPTIM_SCALE_AUTO};
	st = solve(&p, "bobyqa", &o, &r, &dg);
	is_int(r.scale[0], ISD_OPTIM_SCALE_LIN, "hi/lo < 100: linear scale");
	v = (struct isd_optim_var){"b", -1, 1e5, ISD_OPTIM_SCALE_AUTO};
	st = solve(&p, "bobyqa", &o, &r, &dg);
	is_int(r.scale[0], ISD_OPTIM_SCALE_LIN, "lo <= 0: linear scale");
}

/* Where the optimum ended: the well at b = 300 lies above the box [1, 100]
 * (b on the upper bound), below [1000, 1e5] (lower) and inside [1, 1e5];
 * the bounded local methods end exactly on the bound, so within
 * ISD_OPTIM_BOUND_TOL.  A budget of 5 evaluations is spent (maxeval_hit),
 * the default one is not. */
static void test_bounds(void)
{
	static const char *const meth[] = {"auto", "global", "bobyqa", "cobyla"};
	static const struct {
		double lo, hi;
		int bound;
	} box[] = {{1, 100, 1}, {1000, 1e5, -1}, {1, 1e5, 0}};
	struct isd_optim_var v;
	struct isd_optim_problem p = {.n = 1, .var = &v, .f = narrow_well};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	for (size_t k = 0; k < sizeof meth / sizeof meth[0]; ++k)
		for (size_t b = 0; b < sizeof box / sizeof box[0]; ++b) {
			v = (struct isd_optim_var){"b", box[b].lo, box[b].hi, ISD_OPTIM_SCALE_AUTO};
			isd_optim_options_init(&o);
			enum isd_status st = solve(&p, meth[k], &o, &r, &dg);
			ok(st == ISD_OK && r.bound[0] == box[b].bound && !r.maxeval_hit,
			   "bounds %s [%g, %g]: bound %d (want %d), x = %g", meth[k], box[b].lo, box[b].hi,
			   r.bound[0], box[b].bound, r.x[0]);
		}
	v = (struct isd_optim_var){"b", 1, 1e5, ISD_OPTIM_SCALE_AUTO};
	isd_optim_options_init(&o);
	o.maxeval = 5;
	enum isd_status st = solve(&p, "auto", &o, &r, &dg);
	ok(st == ISD_OK && r.maxeval_hit && r.nevals == 5, "budget of 5: maxeval_hit (%ld evaluations)",
	   r.nevals);
}

/* Infinite and NaN objective values on parts of the box do not stop the
 * search: the minimum (0.5, 0.5) of the finite part is found, also by a
 * local method started next to the infinite part.  Tolerance 1e-6:
 * f'' = 2, f = 0 at the minimum, so ftol does not stop early and xtol
 * (4e-8 in x) decides.  (A local method started where f is not finite
 * sees nothing but penalties around it and may stay there; "auto" does not
 * depend on the start.) */
static void test_nonfinite(void)
{
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = holes};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	const char *meth[] = {"auto", "direct"};
	for (int k = 0; k < 2; ++k) {
		isd_optim_options_init(&o);
		ninf = nnan = 0;
		enum isd_status st = solve(&p, meth[k], &o, &r, &dg);
		ok(ninf > 0 && nnan > 0, "holes %s: %ld infinite, %ld NaN values met", meth[k],
		   ninf, nnan);
		is_int(st, ISD_OK, "holes %s: status", meth[k]);
		is_rel(r.x[0], 0.5, 1e-6, "holes %s: x = 0.5", meth[k]);
		is_rel(r.x[1], 0.5, 1e-6, "holes %s: y = 0.5", meth[k]);
		ok(r.finite && isfinite(r.f) && r.f < 1e-12, "holes %s: finite f = %g", meth[k],
		   r.f);
	}
	const double x0[2] = {0.9, 0.55};
	p.x0 = x0;
	const char *local[] = {"bobyqa", "neldermead", "sbplx", "cobyla"};
	enum isd_status st;
	for (int k = 0; k < 4; ++k) {
		isd_optim_options_init(&o);
		ninf = nnan = 0;
		st = solve(&p, local[k], &o, &r, &dg);
		ok(st == ISD_OK && ninf > 0 && r.finite && fabs(r.x[0] - 0.5) < 1e-6 &&
		           fabs(r.x[1] - 0.5) < 1e-6,
		   "holes %s from the edge of the infinite part: (%.9f, %.9f), %ld infinite",
		   local[k], r.x[0], r.x[1], ninf);
	}

	struct isd_optim_problem q = {.n = 2, .var = box2, .f = always_nan};
	isd_optim_options_init(&o);
	o.maxeval = 100;
	st = solve(&q, "auto", &o, &r, &dg);
	is_int(st, ISD_E_NUMERIC, "never finite: numeric error");
	ok(!r.finite && r.nevals > 0 && r.nevals <= 100, "never finite: flagged, within budget");
	char want[96];
	snprintf(want, sizeof want,
	         "the objective was not finite (inf or NaN) at any of the %ld points tried", r.nevals);
	is_str(dg.msg, want, "never finite: message");
}

/* An error status from the objective stops the search at once and is
 * returned as is. */
static void test_callback_error(void)
{
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = logged_bowl};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	const char *meth[] = {"auto", "cobyla", "crs"};
	for (int k = 0; k < 3; ++k) {
		isd_optim_options_init(&o);
		o.method = meth[k];
		o.progress = false;
		isd_diag_clear(&dg);
		reset();
		fail_at = 10;
		enum isd_status st = isd_optim_solve(&p, &o, &r, &dg);
		is_int(st, ISD_E_DIM, "failing objective %s: its status", meth[k]);
		is_int(ncalls, 10, "failing objective %s: no call after the failure", meth[k]);
		is_int(r.nevals, 9, "failing objective %s: 9 evaluations counted", meth[k]);
		is_str(dg.msg, "the objective or a constraint failed at evaluation 10",
		       "failing objective %s: message", meth[k]);
	}
}

/* Ctrl-C at the 50th evaluation: the best of the 50 points is returned,
 * bit for bit, marked interrupted. */
static void test_interrupt(void)
{
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = logged_bowl};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	const char *meth[] = {"auto", "neldermead", "isres"};
	for (int k = 0; k < 3; ++k) {
		isd_optim_options_init(&o);
		o.method = meth[k];
		o.progress = false;
		isd_diag_clear(&dg);
		reset();
		interrupt_at = 50;
		enum isd_status st = isd_optim_solve(&p, &o, &r, &dg);
		ok(isd_interrupt_pending(), "interrupt %s: flag left for the caller", meth[k]);
		isd_interrupt_clear();
		is_int(st, ISD_E_INTERRUPT, "interrupt %s: status", meth[k]);
		ok(r.interrupted, "interrupt %s: marked", meth[k]);
		is_int(ncalls, 50, "interrupt %s: stopped at the 50th call", meth[k]);
		is_int(r.nevals, 50, "interrupt %s: 50 evaluations", meth[k]);
		long best = 0;
		for (long i = 1; i < 50; ++i)
			if (log_f[i] < log_f[best])
				best = i;
		ok(r.f == log_f[best] && r.x[0] == log_x[best][0] && r.x[1] == log_x[best][1],
		   "interrupt %s: best of the 50 (f = %g, want %g)", meth[k], r.f, log_f[best]);
		is_str(dg.msg, "interrupted after 50 evaluations", "interrupt %s: message",
		       meth[k]);
		is_str(r.result, "interrupted", "interrupt %s: result", meth[k]);
	}
	/* with a constraint (x >= 0.2) through COBYLA and AUGLAG + MLSL: the
	 * best of the 50 ranks feasible points first, then by f; Ctrl-C
	 * reaches MLSL's local optimiser inside AUGLAG */
	struct isd_optim_problem q = {.n = 2, .var = box2, .f = logged_bowl, .m = 1, .g = x_min};
	const char *cmeth[] = {"cobyla", "mlsl", "auto"};
	for (int k = 0; k < 3; ++k) {
		isd_optim_options_init(&o);
		o.method = cmeth[k];
		o.progress = false;
		isd_diag_clear(&dg);
		reset();
		interrupt_at = 50;
		enum isd_status st = isd_optim_solve(&q, &o, &r, &dg);
		isd_interrupt_clear();
		is_int(st, ISD_E_INTERRUPT, "interrupt constrained %s: status", cmeth[k]);
		is_int(ncalls, 50, "interrupt constrained %s: stopped at the 50th call", cmeth[k]);
		long best = -1;
		for (long i = 0; i < 50; ++i) {
			if (0.2 - log_x[i][0] > ISD_OPTIM_CTOL)
				continue;
			if (best < 0 || log_f[i] < log_f[best])
				best = i;
		}
		ok(best >= 0 && r.f == log_f[best] && r.x[0] == log_x[best][0] &&
		           r.x[1] == log_x[best][1] && r.feasible && r.interrupted,
		   "interrupt constrained %s: best feasible of the 50 (f = %g)", cmeth[k], r.f);
	}

	/* after clearing, the same problem runs to the end: minimum (0.3, -0.4) */
	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "auto", &o, &r, &dg);
	ok(st == ISD_OK && !r.interrupted && fabs(r.x[0] - 0.3) < 1e-6 && fabs(r.x[1] + 0.4) < 1e-6,
	   "after the interrupt: runs normally");
}

/* max of -(x-3)^2 + 2 on [0, 10]: x = 3, f = 2 (true sign).  Tolerance
 * 1e-6 on x: ftol_rel = 1e-12 of f = 2 leaves sqrt(2e-12) = 1.4e-6
 * absolute, 5e-7 relative. */
static void test_maximize(void)
{
	const struct isd_optim_var v = {"x", 0, 10, ISD_OPTIM_SCALE_AUTO};
	struct isd_optim_problem p = {.n = 1, .var = &v, .f = hill, .maximize = true};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	const char *meth[] = {"auto", "bobyqa", "direct"};
	for (int k = 0; k < 3; ++k) {
		isd_optim_options_init(&o);
		enum isd_status st = solve(&p, meth[k], &o, &r, &dg);
		is_int(st, ISD_OK, "maximize %s: status", meth[k]);
		is_rel(r.x[0], 3.0, 1e-6, "maximize %s: x = 3", meth[k]);
		is_rel(r.f, 2.0, 1e-12, "maximize %s: f = 2", meth[k]);
	}
}

/* The same problem twice gives bit-identical records, including the
 * stochastic methods (NLopt reseeded before each run). */
static void test_determinism(void)
{
	const struct isd_optim_var v2[2] = {{"x", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO},
	                                    {"y", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO}};
	struct isd_optim_problem p = {.n = 2, .var = v2, .f = rastrigin};
	struct isd_optim_options o;
	struct isd_optim_result a, b;
	struct isd_diag dg;
	const char *meth[] = {"auto", "crs", "isres", "mlsl"};
	for (int k = 0; k < 4; ++k) {
		isd_optim_options_init(&o);
		o.maxeval = 600;
		enum isd_status s1 = solve(&p, meth[k], &o, &a, &dg);
		enum isd_status s2 = solve(&p, meth[k], &o, &b, &dg);
		ok(s1 == ISD_OK && s2 == ISD_OK && memcmp(&a, &b, sizeof a) == 0,
		   "determinism %s: identical records (f = %.17g, %ld evaluations)", meth[k], a.f,
		   a.nevals);
	}
	isd_optim_options_init(&o);
	o.maxeval = 600;
	enum isd_status s1 = solve(&p, "crs", &o, &a, &dg);
	o.seed = 7;
	enum isd_status s2 = solve(&p, "crs", &o, &b, &dg);
	ok(s1 == ISD_OK && s2 == ISD_OK && a.f != b.f, "another seed, another CRS2 search");
}

/* The evaluation budget holds for every method, with and without
 * constraints, and extra starts of a local method share it. */
static void test_budget(void)
{
	const struct isd_optim_var v2[2] = {{"x", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO},
	                                    {"y", -5.12, 5.12, ISD_OPTIM_SCALE_AUTO}};
	struct isd_optim_problem p = {.n = 2, .var = v2, .f = rastrigin};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	for (int c = 0; c < 2; ++c) {
		p.m = (size_t)c;
		p.g = c ? unit_disc : NULL;
		for (int k = 0; isd_optim_method_names[k]; ++k) {
			isd_optim_options_init(&o);
			o.maxeval = 57;
			enum isd_status st = solve(&p, isd_optim_method_names[k], &o, &r, &dg);
			ok(st == ISD_OK && r.nevals <= 57 && ncalls == r.nevals && r.finite,
			   "budget %s%s: %ld evaluations of 57 (%s)", isd_optim_method_names[k],
			   c ? " constrained" : "", r.nevals, r.result);
		}
	}
	/* four Nelder-Mead starts on Rastrigin: better than the one from the
	 * centre, which stops in the local minimum near (1, -1) */
	p.m = 0;
	p.g = NULL;
	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "neldermead", &o, &r, &dg);
	double f1 = r.f;
	o.starts = 3;
	st = solve(&p, "neldermead", &o, &r, &dg);
	ok(st == ISD_OK && r.f <= f1, "neldermead, 4 starts: f = %g <= %g", r.f, f1);
	is_str(r.method, "Nelder-Mead from 4 starts", "neldermead, 4 starts: method");
}

static void bad(const struct isd_optim_problem *p, const struct isd_optim_options *o,
                const char *want, const char *what)
{
	struct isd_diag dg;
	struct isd_optim_result r;
	isd_diag_clear(&dg);
	reset();
	enum isd_status st = isd_optim_solve(p, o, &r, &dg);
	is_int(st, ISD_E_ARG, "bad %s: argument error", what);
	is_str(dg.msg, want, "bad %s: message", what);
	ok(ncalls == 0 && r.nevals == 0, "bad %s: nothing evaluated", what);
}

static void test_bad_args(void)
{
	struct isd_optim_options o;
	isd_optim_options_init(&o);
	o.progress = false;
	struct isd_optim_var v[33];
	for (int i = 0; i < 33; ++i)
		v[i] = (struct isd_optim_var){NULL, 0, 1, ISD_OPTIM_SCALE_AUTO};
	struct isd_optim_problem p = {.n = 0, .var = v, .f = rosenbrock};
	bad(&p, &o, "nothing to optimise: no variables", "n = 0");
	p.n = 33;
	bad(&p, &o, "too many variables: 33 (at most 32)", "n = 33");
	p.n = 2;
	v[0] = (struct isd_optim_var){"k", 5, 3, ISD_OPTIM_SCALE_AUTO};
	bad(&p, &o, "lower bound of 'k' (5) must be below its upper bound (3)", "lo > hi");
	v[0] = (struct isd_optim_var){"k", 2, 2, ISD_OPTIM_SCALE_AUTO};
	bad(&p, &o, "lower bound of 'k' (2) must be below its upper bound (2)", "lo = hi");
	v[0] = (struct isd_optim_var){NULL, 0, 1, ISD_OPTIM_SCALE_AUTO};
	v[1] = (struct isd_optim_var){NULL, -INFINITY, 1, ISD_OPTIM_SCALE_AUTO};
	bad(&p, &o, "bounds of variable 2 must be finite (got [-inf, 1])", "infinite bound");
	v[1] = (struct isd_optim_var){"c", 0, NAN, ISD_OPTIM_SCALE_AUTO};
	bad(&p, &o, "bounds of 'c' must be finite (got [0, nan])", "NaN bound");
	v[1] = (struct isd_optim_var){"c", 0, 100, ISD_OPTIM_SCALE_LOG};
	bad(&p, &o, "log scale for 'c' needs a positive lower bound (got 0)", "log with lo = 0");
	v[1] = (struct isd_optim_var){"c", 1, 100, ISD_OPTIM_SCALE_LOG};
	const double x0[2] = {0.5, 200};
	p.x0 = x0;
	bad(&p, &o, "start of 'c' (200) is outside its bounds [1, 100]", "start");
	p.x0 = NULL;
	o.maxeval = 0;
	bad(&p, &o, "maxeval must be between 1 and 2147483647 (got 0)", "maxeval = 0");
	isd_optim_options_init(&o);
	o.method = "newton";
	bad(&p, &o,
	    "unknown method 'newton' (known: auto, global, direct, crs, mlsl, isres, cobyla, "
	    "bobyqa, neldermead, sbplx, slsqp)",
	    "method");
	isd_optim_options_init(&o);
	o.xtol = -1;
	bad(&p, &o, "xtol must be at least 0 and below 1 (got -1)", "xtol");
	isd_optim_options_init(&o);
	p.m = 1;
	bad(&p, &o, "1 constraints but no function for them", "constraints without g");
	p.m = 65;
	p.g = unit_disc;
	bad(&p, &o, "too many constraints: 65 (at most 64)", "m = 65");

	int n = 0;
	while (isd_optim_method_names[n])
		++n;
	is_int(n, 11, "eleven method names");
}

/* "auto" (local runs first, a short DIRECT-L phase only where they
 * disagree) reaches the optimum of "global" (DIRECT-L on half the budget,
 * then local runs: the previous default) in at most a quarter of its
 * evaluations, on a bowl (minimum (0.3, -0.4)), the same bowl with the
 * constraint x >= 0.2 (inactive there), the disc (x + y least at
 * (-1/sqrt 2, -1/sqrt 2), on the circle), a maximum and the several
 * minima of wavy().  Both are deterministic, so
 * the counts are too.  Tolerance 1e-6 in x: both end at the xtol of a
 * local method from the same basin. */
static void test_auto_vs_global(void)
{
	const struct isd_optim_var v1 = {"x", -5, 5, ISD_OPTIM_SCALE_AUTO};
	const struct isd_optim_var v10 = {"x", 0, 10, ISD_OPTIM_SCALE_AUTO};
	const struct isd_optim_problem probs[] = {
	        {.n = 2, .var = box2, .f = logged_bowl},
	        {.n = 2, .var = box2, .f = logged_bowl, .m = 1, .g = x_min},
	        {.n = 2, .var = box2, .f = sum_xy, .m = 1, .g = unit_disc},
	        {.n = 1, .var = &v10, .f = hill, .maximize = true},
	        {.n = 1, .var = &v1, .f = wavy_fn},
	};
	const char *names[] = {"bowl", "bowl, x >= 0.2", "disc", "hill", "wavy"};
	/* a quarter or less; with the cut, global's DIRECT-L stops early
	 * (its augmented Lagrangian converges in 126 evaluations), and auto
	 * takes about as many: fewer is asked there */
	const bool quarter[] = {true, false, true, true, true};
	for (size_t k = 0; k < sizeof probs / sizeof probs[0]; ++k) {
		struct isd_optim_options o;
		struct isd_optim_result rg, ra;
		struct isd_diag dg;
		isd_optim_options_init(&o);
		enum isd_status sg = solve(&probs[k], "global", &o, &rg, &dg);
		isd_optim_options_init(&o);
		enum isd_status sa = solve(&probs[k], "auto", &o, &ra, &dg);
		ok(sg == ISD_OK && sa == ISD_OK && ra.feasible && rg.feasible,
		   "auto and global %s: status", names[k]);
		for (size_t i = 0; i < probs[k].n; ++i)
			ok(fabs(ra.x[i] - rg.x[i]) <= 1e-6 * fmax(1.0, fabs(rg.x[i])),
			   "auto and global %s: x%zu = %.9g and %.9g", names[k], i, ra.x[i], rg.x[i]);
		ok(fabs(ra.f - rg.f) <= 1e-9 * fmax(1.0, fabs(rg.f)), "auto and global %s: f = %.12g",
		   names[k], ra.f);
		ok(quarter[k] ? 4 * ra.nevals <= rg.nevals : ra.nevals < rg.nevals,
		   "auto %s: %ld evaluations, global %ld", names[k], ra.nevals, rg.nevals);
		ok(strncmp(ra.method, "auto: ", 6) == 0 && strncmp(rg.method, "global: DIRECT-L", 16) == 0,
		   "auto and global %s: methods '%s', '%s'", names[k], ra.method, rg.method);
	}
}

/* SLSQP on finite-difference gradients.  The disc of test_constrained():
 * to 1e-6 like the others, in fewer evaluations than COBYLA (the
 * gradients reach the circle in a few steps; the linear models of COBYLA
 * take dozens to settle along it).  Rosenbrock's curved valley: to 1e-3.
 * A forward difference of step h is biased by h f'' / 2: with h = 1e-7 of
 * the range 4 and f'' = 802 (in x, at the minimum) about 6e-4 in the
 * normalised gradient, which moves the point where it vanishes along the
 * valley (curvature about 0.4 there) by about 1e-4; the objective is off
 * by only the square of that, below 1e-7.  The narrow well at b = 300 above
 * [1, 100] and below [1000, 1e5]: ends exactly on the bound, as the
 * bounded methods do (on a bound the difference is taken backwards, so no
 * point outside the box is asked for). */
static void test_slsqp(void)
{
	struct isd_optim_problem p = {.n = 2, .var = box2, .f = sum_xy, .m = 1, .g = unit_disc};
	struct isd_optim_options o;
	struct isd_optim_result r;
	struct isd_diag dg;
	isd_optim_options_init(&o);
	enum isd_status st = solve(&p, "cobyla", &o, &r, &dg);
	long cobyla_evals = r.nevals;
	isd_optim_options_init(&o);
	st = solve(&p, "slsqp", &o, &r, &dg);
	is_int(st, ISD_OK, "disc slsqp: status");
	is_rel(r.x[0], -M_SQRT1_2, 1e-6, "disc slsqp: x = -1/sqrt 2");
	is_rel(r.x[1], -M_SQRT1_2, 1e-6, "disc slsqp: y = -1/sqrt 2");
	ok(r.feasible && r.g[0] <= ISD_OPTIM_CTOL, "disc slsqp: feasible (g = %g)", r.g[0]);
	ok(r.nevals < cobyla_evals, "disc slsqp: %ld evaluations, fewer than COBYLA's %ld",
	   r.nevals, cobyla_evals);
	is_int(r.nevals, ncalls, "disc slsqp: every difference counted as an evaluation");
	is_str(r.method, "SLSQP", "disc slsqp: takes the constraint itself (no AUGLAG)");

	struct isd_optim_problem q = {.n = 2, .var = box2, .f = rosenbrock};
	isd_optim_options_init(&o);
	st = solve(&q, "slsqp", &o, &r, &dg);
	ok(st == ISD_OK && fabs(r.x[0] - 1) < 1e-3 && fabs(r.x[1] - 1) < 1e-3 && r.f < 1e-7,
	   "rosenbrock slsqp: (%.9f, %.9f) within 1e-3 of (1, 1), f = %g, %ld evaluations",
	   r.x[0], r.x[1], r.f, r.nevals);

	struct isd_optim_var v;
	struct isd_optim_problem w = {.n = 1, .var = &v, .f = narrow_well};
	static const struct {
		double lo, hi;
		int bound;
	} box[] = {{1, 100, 1}, {1000, 1e5, -1}};
	for (size_t b = 0; b < sizeof box / sizeof box[0]; ++b) {
		v = (struct isd_optim_var){"b", box[b].lo, box[b].hi, ISD_OPTIM_SCALE_AUTO};
		isd_optim_options_init(&o);
		st = solve(&w, "slsqp", &o, &r, &dg);
		ok(st == ISD_OK && r.bound[0] == box[b].bound &&
		           r.x[0] == (box[b].bound > 0 ? box[b].hi : box[b].lo),
		   "bounds slsqp [%g, %g]: on the bound (x = %.17g)", box[b].lo, box[b].hi, r.x[0]);
	}
}

int main(void)
{
	test_rosenbrock();
	test_multimodal();
	test_constrained();
	test_log_scale();
	test_bounds();
	test_nonfinite();
	test_callback_error();
	test_interrupt();
	test_maximize();
	test_determinism();
	test_budget();
	test_auto_vs_global();
	test_bad_args();
	test_slsqp();
	return done_testing();
}
