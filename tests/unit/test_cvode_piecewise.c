/* SPDX-License-Identifier: GPL-3.0-or-later
 * The piecewise CVODE driver (src/solve/cvode_piecewise.c) on models whose
 * solutions are known in closed form: x' = -x with x jumping by +1 at each
 * break, x(t) = x(ta+) e^-(t - ta) on a piece [ta, tb); its first zero of
 * x - 1/2 at ln 2; outputs without states.  Checked: the samples against
 * the closed form, the sample times, a sample on a break taken after the
 * jump, the state the jump sees (carried to the break, not past it), the
 * pieces the model is told of, the restarts counted, Ctrl-C, a CVODE
 * failure named by the model, and the road helpers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "solve/cvode_piecewise.h"
#include "tap.h"

static struct isd_diag dg;

#define MAXLOG 8

/* The decay model's context: what the driver told it. */
struct decay {
	double jump;                      /* added to x at each break */
	double ta, tb;                    /* the current piece */
	double tmax_past;                 /* the largest t - tb CVODE asked rhs for */
	long npiece, njump, njac;
	double piece_ta[MAXLOG], piece_tb[MAXLOG];
	double jump_t[MAXLOG], jump_after[MAXLOG], jump_x[MAXLOG];
	double root_t;
	int root_which;
};

static int decay_rhs(void *ud, double t, const double *y, double *dy)
{
	struct decay *d = ud;
	d->tmax_past = fmax(d->tmax_past, t - d->tb);
	dy[0] = -y[0];
	return 0;
}

static int decay_jac(void *ud, double t, const double *y, double *J, size_t ld)
{
	(void)t, (void)y, (void)ld;
	struct decay *d = ud;
	++d->njac;
	J[0] = -1;
	return 0;
}

static void decay_piece(void *ud, double ta, double tb)
{
	struct decay *d = ud;
	d->ta = ta;
	d->tb = tb;
	if (d->npiece < MAXLOG) {
		d->piece_ta[d->npiece] = ta;
		d->piece_tb[d->npiece] = tb;
	}
	++d->npiece;
}

static void decay_jump(void *ud, double t, double t_after, double *y)
{
	struct decay *d = ud;
	if (d->njump < MAXLOG) {
		d->jump_t[d->njump] = t;
		d->jump_after[d->njump] = t_after;
		d->jump_x[d->njump] = y[0];
	}
	++d->njump;
	y[0] += d->jump;
}

/* Outputs x and the sample's time. */
static void decay_sample(void *ud, double t, const double *y, double *out)
{
	(void)ud;
	out[0] = y[0];
	out[1] = t;
}

static int half_root(void *ud, double t, const double *y, double *g)
{
	(void)ud, (void)t;
	g[0] = y[0] - 0.5;
	return 0;
}

static enum isd_status at_half(void *ud, double t, const double *y, const int *which,
                               struct isd_diag *d)
{
	(void)y;
	struct decay *dc = ud;
	dc->root_t = t;
	dc->root_which = which ? which[0] : -1;
	return isd_errorf(d, ISD_LOC_NONE, ISD_E_NUMERIC, "x reaches 1/2 at t = %.9g s", t);
}

static const struct isd_cv_model decay_model = {
        .what = "decay",
        .rhs = decay_rhs,
        .piece = decay_piece,
        .jump = decay_jump,
        .sample = decay_sample,
};

/* x on the closed form: 1 at 0, e^-t, +jump at each break. */
static double decay_exact(double t, const double *brk, size_t nbrk, double jump)
{
	double x = 1, ta = 0;
	for (size_t k = 0; k < nbrk && brk[k] <= t; ++k) {
		x = x * exp(-(brk[k] - ta)) + jump;
		ta = brk[k];
	}
	return x * exp(-(t - ta));
}

/* The run of m with jumps of x by `jump` at the breaks (one at 0.33 s
 * between samples, one at 0.75 s on one), 21 samples 0.05 s apart; *d what
 * the model saw. */
static enum isd_status decay_run(const struct isd_cv_model *m, double jump, struct decay *d,
                                 struct isd_run **out)
{
	static const double brk[2] = {0.33, 0.75};
	double y0 = 1, atol = 1e-12;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 1.0, 0.05);
	o.rtol = 1e-10;
	memset(d, 0, sizeof *d);
	d->jump = jump;
	d->tmax_past = -INFINITY;
	*out = isd_run_new(2, 21, o.dt);
	if (!*out)
		return ISD_E_NOMEM;
	struct isd_cv_problem pb = {.n = 1, .y0 = &y0, .atol = &atol, .brk = brk, .nbrk = 2};
	isd_diag_clear(&dg);
	return isd_cv_piecewise(m, d, &pb, &o, *out, &dg);
}

static void test_jumps(const struct isd_cv_model *m, const char *how)
{
	static const double brk[2] = {0.33, 0.75};
	struct decay d;
	struct isd_run *r = NULL;
	if (!is_int(decay_run(m, 1, &d, &r), ISD_OK, "%s: x' = -x with jumps runs (%s)", how, dg.msg)) {
		isd_run_free(r);
		return;
	}
	double worst = 0;
	bool times = true;
	for (size_t i = 0; i < r->n; ++i) {
		double ti = (double)i * 0.05, x = decay_exact(ti, brk, 2, 1);
		worst = fmax(worst, fabs(r->y[i] - x) / x);
		times = times && r->y[r->n + i] == ti;
	}
	ok(worst < 1e-8, "%s: samples = the closed form (worst %.2g, tolerance 1e-8)", how, worst);
	ok(times, "%s: sample i is taken at i dt exactly", how);
	/* the sample on the break 0.75 (i = 15) is the value after the jump */
	double before = decay_exact(0.75, brk, 1, 1), after = before + 1;
	is_rel(r->y[15], after, 1e-8, "%s: the sample on a break is after its jump (%.9g, before "
	       "it %.9g)", how, r->y[15], before);
	is_int(d.njump, 2, "%s: a jump at each break", how);
	ok(d.jump_t[0] == 0.33 && d.jump_t[1] == 0.75, "%s: at 0.33 and 0.75 s (%g, %g)", how,
	   d.jump_t[0], d.jump_t[1]);
	ok(d.jump_after[0] > 0.33 && d.jump_after[0] - 0.33 < 1e-9 && d.jump_after[1] > 0.75 &&
	           d.jump_after[1] - 0.75 < 1e-9,
	   "%s: t_after just past the break", how);
	is_rel(d.jump_x[0], exp(-0.33), 1e-8, "%s: the jump at 0.33 s sees x(0.33-) = e^-0.33", how);
	is_rel(d.jump_x[1], before, 1e-8, "%s: the jump at 0.75 s sees x(0.75-)", how);
	ok(d.tmax_past <= 1e-12, "%s: CVODE never evaluates past the piece's end (%.3g s)", how,
	   d.tmax_past);
	/* before the first step, then at each of the three pieces */
	bool pieces = d.npiece == 4 && d.piece_ta[0] == 0 && d.piece_tb[0] == 0.33 &&
	              d.piece_ta[1] == 0 && d.piece_tb[1] == 0.33 && d.piece_ta[2] == 0.33 &&
	              d.piece_tb[2] == 0.75 && d.piece_ta[3] == 0.75 && d.piece_tb[3] == 1.0;
	ok(pieces, "%s: pieces [0, 0.33] (twice: once before the start), [0.33, 0.75], "
	   "[0.75, 1] (%ld calls)", how, d.npiece);
	is_int(r->stats.restarts, 2, "%s: two restarts", how);
	ok(r->stats.steps > 0 && r->stats.rhs >= r->stats.steps, "%s: counters (%ld steps, %ld rhs)",
	   how, r->stats.steps, r->stats.rhs);
	if (m->jac)
		ok(d.njac > 0, "%s: the model's Jacobian is used (%ld calls)", how, d.njac);
	isd_run_free(r);
}

static void test_root(void)
{
	struct isd_cv_model m = decay_model;
	m.nroots = 1;
	m.roots = half_root;
	m.at_root = at_half;
	struct decay d;
	struct isd_run *r = NULL;
	/* no jumps: x = e^-t reaches 1/2 at ln 2, on the piece after 0.33 s */
	is_int(decay_run(&m, 0, &d, &r), ISD_E_NUMERIC, "a root ends the run with the model's status");
	is_rel(d.root_t, log(2), 1e-6, "at x = 1/2, t = ln 2 (%.9g), after a restart", d.root_t);
	ok(d.root_which != 0, "the root function is named (%d)", d.root_which);
	ok(strncmp(dg.msg, "x reaches 1/2 at t = 0.693", 26) == 0, "the model's message: %s", dg.msg);
	isd_run_free(r);
}

static void test_failures(void)
{
	struct decay d;
	struct isd_run *r = NULL;
	isd_interrupt_raise();
	is_int(decay_run(&decay_model, 1, &d, &r), ISD_E_INTERRUPT, "Ctrl-C stops the run");
	isd_interrupt_clear();
	is_str(dg.msg, "simulation interrupted at t = 0 s", "said with the time");
	isd_run_free(r);

	/* one step per output interval cannot reach the first sample */
	static const double brk[1] = {0.5};
	double y0 = 1, atol = 1e-12;
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 1.0, 0.25);
	o.rtol = 1e-10;
	o.max_steps = 1;
	memset(&d, 0, sizeof d);
	r = isd_run_new(2, 5, o.dt);
	struct isd_cv_problem pb = {.n = 1, .y0 = &y0, .atol = &atol, .brk = brk, .nbrk = 1};
	isd_diag_clear(&dg);
	is_int(r ? isd_cv_piecewise(&decay_model, &d, &pb, &o, r, &dg) : ISD_E_NOMEM, ISD_E_SOLVER,
	       "too few steps: a solver error");
	ok(strncmp(dg.msg, "decay failed at t = ", 20) == 0 &&
	           strstr(dg.msg, ": CVode returned CV_TOO_MUCH_WORK") != NULL,
	   "named by the model: %s", dg.msg);
	isd_run_free(r);
}

/* A model without states: x = sin(t) sampled, no integrator. */
static void sine_sample(void *ud, double t, const double *y, double *out)
{
	(void)ud, (void)y;
	out[0] = sin(t);
	out[1] = t;
}

static void test_no_states(void)
{
	struct decay d = {0};
	struct isd_cv_model m = {.what = "sine", .piece = decay_piece, .sample = sine_sample};
	struct isd_sim_opts o;
	isd_sim_opts_init(&o, 0.5, 1e-3);
	struct isd_run *r = isd_run_new(2, 501, o.dt);
	struct isd_cv_problem pb = {.n = 0};
	isd_diag_clear(&dg);
	if (!is_int(r ? isd_cv_piecewise(&m, &d, &pb, &o, r, &dg) : ISD_E_NOMEM, ISD_OK,
	            "no states: runs (%s)", dg.msg)) {
		isd_run_free(r);
		return;
	}
	bool same = true;
	for (size_t i = 0; i < r->n; ++i)
		same = same && r->y[i] == sin((double)i * 1e-3);
	ok(same, "no states: the samples are the model's outputs");
	ok(r->stats.steps == 0 && r->stats.rhs == 0, "no states: no integrator");
	/* Ctrl-C reaches a run that never enters CVODE, at sample 256 */
	isd_interrupt_raise();
	isd_diag_clear(&dg);
	is_int(isd_cv_piecewise(&m, &d, &pb, &o, r, &dg), ISD_E_INTERRUPT, "no states: Ctrl-C");
	isd_interrupt_clear();
	is_str(dg.msg, "simulation interrupted at t = 0.255 s", "at the 256th sample");
	isd_run_free(r);
}

static void test_road_helpers(void)
{
	struct isd_road *step = NULL, *bump = NULL, *road = NULL;
	isd_diag_clear(&dg);
	if (isd_road_step(0.03, 0.7, ISD_ROAD_TIME, &step, &dg) ||
	    isd_road_bump(0.01, 0.2, 0.2, ISD_ROAD_TIME, &bump, &dg) ||
	    isd_road_add(step, bump, &road, &dg)) {
		ok(0, "roads: %s", dg.msg);
		goto out;
	}
	double *brk = NULL;
	size_t nbrk = 0;
	is_int(isd_cv_road_breaks(road, 0, 1.0, &brk, &nbrk, &dg), ISD_OK, "breaks of step + bump");
	ok(nbrk == 3 && brk[0] == 0.2 && brk[1] == 0.4 && brk[2] == 0.7,
	   "at 0.2, 0.4 (the bump's ends) and 0.7 s (the step), sorted (%zu)", nbrk);
	free(brk);
	is_int(isd_cv_road_breaks(road, 0, 0.7, &brk, &nbrk, &dg), ISD_OK, "up to the step");
	ok(nbrk == 2 && brk[1] == 0.4, "a break at the end is no restart (%zu)", nbrk);
	free(brk);
	is_int(isd_cv_road_breaks(bump, 0, 0.1, &brk, &nbrk, &dg), ISD_OK, "before the bump");
	ok(nbrk == 0 && brk == NULL, "no breaks: none, NULL");
	is_rel(isd_cv_height_jump(road, 0, 0.7, 0.55, 0.7 + 1e-12), 0.03, 1e-12,
	       "the height jump across the step: 3 cm");
	ok(isd_cv_height_jump(road, 0, 0.2, 0.1, 0.2 + 1e-12) == 0,
	   "none across the bump's start (its height is continuous)");
out:
	isd_road_unref(road);
	isd_road_unref(bump);
	isd_road_unref(step);
}

int main(void)
{
	test_jumps(&decay_model, "difference quotients");
	struct isd_cv_model with_jac = decay_model;
	with_jac.jac = decay_jac;
	test_jumps(&with_jac, "the model's Jacobian");
	test_root();
	test_failures();
	test_no_states();
	test_road_helpers();
	printf("1..%d\n", tap_n);
	return tap_failed != 0;
}
