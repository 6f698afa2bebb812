/* isd — the piecewise CVODE driver of the nonlinear models (see
 * cvode_piecewise.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "cvode_piecewise.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "cvode_glue.h"
#include "isd/interrupt.h"
#include "isd/progress.h"

/* One run: the model, its integrator and how far the samples have got.
 * It is CVODE's user data, so that the callbacks below reach the model's
 * and Ctrl-C is checked here, once for every model. */
struct piecewise {
	const struct isd_cv_model *m;
	void *ctx;
	struct cv_report rep;
	struct isd_cv cv;
	size_t n;     /* states; 0: no integrator */
	double *y;    /* the state: cv.y's entries, or &none */
	double none;  /* what y points to without states (never read) */
	double t;     /* the integrator's time, where a failure is reported */
	int *which;   /* m->nroots: the root functions CVODE found zero */
	struct isd_run *run;
	double dt, eps; /* the sample step; times closer than eps are one */
	double *yout; /* run->nout: one sample's outputs */
	size_t i;     /* the next sample */
	struct isd_progress pg;
};

static int pw_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
	struct piecewise *pw = ud;
	if (isd_interrupt_pending()) {
		pw->rep.interrupted = true;
		return -1;
	}
	return pw->m->rhs(pw->ctx, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

static int pw_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud, N_Vector t1,
                  N_Vector t2, N_Vector t3)
{
	(void)fy, (void)t1, (void)t2, (void)t3;
	struct piecewise *pw = ud;
	return pw->m->jac(pw->ctx, t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J),
	                  (size_t)SUNDenseMatrix_Rows(J));
}

static int pw_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	struct piecewise *pw = ud;
	return pw->m->roots(pw->ctx, t, N_VGetArrayPointer(y), g);
}

/* The integrator at t = 0 from pb->y0 with the model's Jacobian and root
 * functions. */
static enum isd_status start(struct piecewise *pw, const struct isd_cv_problem *pb,
                             const struct isd_sim_opts *o, struct isd_diag *dg)
{
	enum isd_status st = isd_cv_open(&pw->cv, pb->n, dg);
	double t = 0;
	if (st)
		return st;
	memcpy(N_VGetArrayPointer(pw->cv.y), pb->y0, pb->n * sizeof *pb->y0);
	memcpy(N_VGetArrayPointer(pw->cv.atol), pb->atol, pb->n * sizeof *pb->atol);
	if ((st = isd_cv_start(&pw->cv, CV_BDF, pw_rhs, pw->m->jac ? pw_jac : NULL, pw, &pw->rep,
	                       o->rtol, o->max_steps, pw->m->what, dg)))
		return st;
	pw->y = N_VGetArrayPointer(pw->cv.y);
	if (pw->m->nroots)
		CV_CHECK(&pw->rep, pw->m->what, "CVodeRootInit",
		         CVodeRootInit(pw->cv.mem, (int)pw->m->nroots, pw_roots));
out:
	return st;
}

/* CVode to tout; a root met on the way ends the run with the model's
 * diagnostic. */
static enum isd_status advance(struct piecewise *pw, double tout, struct isd_diag *dg)
{
	int flag = CVode(pw->cv.mem, tout, pw->cv.y, &pw->t, CV_NORMAL);
	if (flag == CV_ROOT_RETURN) {
		bool known = CVodeGetRootInfo(pw->cv.mem, pw->which) == CV_SUCCESS;
		return pw->m->at_root(pw->ctx, pw->t, pw->y, known ? pw->which : NULL, dg);
	}
	if (flag < 0)
		return isd_cv_fail(&pw->rep, pw->m->what, "CVode", flag, pw->t, dg);
	return ISD_OK;
}

/* The piece [ta, tb]: the integrator restarted at ta (after a break, where
 * the state may have jumped and the model's equations change, so the
 * history of its multistep method means nothing), the samples of the
 * piece, the integrator carried to the break tb, never past it (the stop
 * time: the equations past it are another piece's).  The last piece ends
 * at T and holds its end; any other leaves a sample on tb to the next. */
static enum isd_status run_piece(struct piecewise *pw, bool restart, double ta, double tb,
                                 bool last, struct isd_diag *dg)
{
	enum isd_status st = ISD_OK;
	struct isd_run *run = pw->run;
	size_t ns = run->n;
	double t = ta;
	if (pw->n && restart) {
		isd_cv_add_stats(pw->cv.mem, &run->stats);
		++run->stats.restarts;
		pw->t = ta;
		CV_CHECK(&pw->rep, pw->m->what, "CVodeReInit", CVodeReInit(pw->cv.mem, ta, pw->cv.y));
	}
	if (pw->n)
		CV_CHECK(&pw->rep, pw->m->what, "CVodeSetStopTime", CVodeSetStopTime(pw->cv.mem, tb));
	double tcur = ta;
	while (pw->i < ns) {
		double ti = (double)pw->i * pw->dt;
		if (last ? ti > tb + pw->eps : ti >= tb - pw->eps)
			break;
		if (pw->n && ti - tcur > pw->eps) {
			if ((st = advance(pw, fmin(ti, tb), dg)))
				return st;
			tcur = pw->t;
		}
		pw->m->sample(pw->ctx, ti, pw->y, pw->yout);
		for (size_t k = 0; k < run->nout; ++k)
			run->y[k * ns + pw->i] = pw->yout[k];
		++pw->i;
		/* every 256 samples: a model without states never enters CVODE,
		 * where the right-hand side would see Ctrl-C */
		if ((pw->i & 255) == 0) {
			if (isd_interrupt_pending())
				return isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT,
				                  "simulation interrupted at t = %.6g s", ti);
			isd_progress_tick(&pw->pg, (long)pw->i, NAN);
		}
	}
	if (pw->n && !last && tb - tcur > pw->eps)
		st = advance(pw, tb, dg);
out:
	return st;
}

enum isd_status isd_cv_piecewise(const struct isd_cv_model *m, void *ctx,
                                 const struct isd_cv_problem *pb, const struct isd_sim_opts *o,
                                 struct isd_run *run, struct isd_diag *dg)
{
	size_t ns = run->n;
	double T = (double)(ns - 1) * o->dt;
	struct piecewise pw = {.m = m, .ctx = ctx, .n = pb->n, .run = run, .dt = o->dt,
	                       .eps = 1e-12 * fmax(1.0, T)};
	enum isd_status st = ISD_OK;
	pw.y = &pw.none;
	pw.yout = malloc((run->nout ? run->nout : 1) * sizeof *pw.yout);
	pw.which = calloc(m->nroots ? m->nroots : 1, sizeof *pw.which);
	isd_progress_init(&pw.pg, "simulate", "samples", (long)ns, o->progress);
	if (!pw.yout || !pw.which) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate: out of memory");
		goto out;
	}
	m->piece(ctx, 0.0, pb->nbrk ? pb->brk[0] : T);
	if (pb->n && (st = start(&pw, pb, o, dg)))
		goto out;
	run->stats = (struct isd_run_stats){0};
	double ta = 0.0;
	for (size_t ib = 0; pw.i < ns; ++ib) {
		bool last = ib >= pb->nbrk;
		double tb = last ? T : pb->brk[ib];
		m->piece(ctx, ta, tb);
		if ((st = run_piece(&pw, ib > 0, ta, tb, last, dg)))
			goto out;
		if (!last && pb->n && m->jump)
			m->jump(ctx, tb, tb + pw.eps, pw.y);
		ta = tb;
	}
	if (pb->n)
		isd_cv_add_stats(pw.cv.mem, &run->stats);
out:
	isd_progress_done(&pw.pg);
	isd_cv_close(&pw.cv);
	free(pw.which);
	free(pw.yout);
	return st;
}

double isd_cv_height_jump(const struct isd_road *road, double V, double t, double t_before,
                          double t_after)
{
	double z0, z1;
	isd_road_eval(road, V, t, t_before, &z0, NULL);
	isd_road_eval(road, V, t, t_after, &z1, NULL);
	return z1 - z0;
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

enum isd_status isd_cv_road_breaks(const struct isd_road *road, double V, double T, double **brk,
                                   size_t *nbrk, struct isd_diag *dg)
{
	/* a break within eps of either end is no restart: the run starts or
	 * stops there */
	double eps = 1e-12 * fmax(1.0, T);
	size_t nb = isd_road_breaks(road, V, 0.0, T, NULL, 0), w = 0;
	*brk = NULL;
	*nbrk = 0;
	if (!nb)
		return ISD_OK;
	struct isd_road_break *bv = malloc(nb * sizeof *bv);
	*brk = malloc(nb * sizeof **brk);
	if (!bv || !*brk) {
		free(bv);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM,
		                  "simulate: out of memory for %zu road breaks", nb);
	}
	size_t got = isd_road_breaks(road, V, 0.0, T, bv, nb);
	for (size_t i = 0; i < got && i < nb; ++i)
		if (bv[i].t > eps && bv[i].t < T - eps)
			(*brk)[w++] = bv[i].t;
	free(bv);
	qsort(*brk, w, sizeof **brk, cmp_double);
	*nbrk = w;
	return ISD_OK;
}
