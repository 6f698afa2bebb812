/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "isd/matfun.h"
#include "isd/progress.h"
#include "sim_priv.h"

/* The exact method (sim.h).  The sinusoids of each piece go through their
 * steady state (sim_sines); e = x~ - x_p and the polynomial parts obey
 *     [e; p; q]' = M [e; p; q],  M = [[A, G_k at p_k], [0, p_k' = q_k]],
 * advanced over the output step by exp(M dt) (once per run) and over a
 * partial step to or from a break by the binary digits of delta/dt over a
 * table of exp(M dt 2^-(k+1)), then a short Taylor series.  Outputs:
 *     y = C e + sum_k (Cz_k p_k + Dw_k q_k) + phasor part. */
#define NPOW 24

struct ex_work {
	size_t N;         /* n + 2m */
	double *M, *Edt;  /* N*N: M and exp(M dt) */
	double *Epow;     /* NPOW N*N: exp(M dt 2^-(k+1)), k < NPOW */
	double *Mn;       /* N*N scratch */
	double *Co;       /* p*N: outputs of the augmented state */
	double *ework;    /* isd_la_expm_work(N) */
	int *ipiv;        /* N */
	double *s, *s2, *s3; /* N: augmented state, scratch */
	double *xt;       /* n: x~ */
	struct sim_sines ss;
};

static void ex_fini(struct ex_work *ew)
{
	free(ew->M);
	free(ew->Edt);
	free(ew->Epow);
	free(ew->Mn);
	free(ew->Co);
	free(ew->ework);
	free(ew->ipiv);
	free(ew->s);
	free(ew->s2);
	free(ew->s3);
	free(ew->xt);
	isd_sim_sines_fini(&ew->ss);
}

static void apply(struct ex_work *ew, const double *E)
{
	isd_sim_matvec(ew->N, E, ew->s, ew->s2);
	memcpy(ew->s, ew->s2, ew->N * sizeof *ew->s);
}

/* s <- exp(M delta) s by its Taylor series, for the tiny remainder of a
 * partial step (||M delta|| far below 1: a few terms), summed until a term
 * no longer changes the sum. */
static void taylor_step(struct ex_work *ew, double delta)
{
	size_t N = ew->N;
	for (size_t i = 0; i < N * N; ++i)
		ew->Mn[i] = ew->M[i] * delta;
	memcpy(ew->s2, ew->s, N * sizeof *ew->s2);
	for (int k = 1; k < 40; ++k) {
		isd_sim_matvec(N, ew->Mn, ew->s2, ew->s3);
		double tm = 0, sm = 0;
		for (size_t i = 0; i < N; ++i) {
			ew->s2[i] = ew->s3[i] / k;
			ew->s[i] += ew->s2[i];
			tm = fmax(tm, fabs(ew->s2[i]));
			sm = fmax(sm, fabs(ew->s[i]));
		}
		if (tm <= 1e-17 * sm)
			break;
	}
}

/* Advance the augmented state by 0 < delta <= dt. */
static void advance(struct ex_work *ew, double delta, double dt)
{
	if (delta >= dt) {
		apply(ew, ew->Edt);
		return;
	}
	size_t NN = ew->N * ew->N;
	double f = delta / dt, h = 0.5;
	for (int k = 0; k < NPOW; ++k, h *= 0.5)
		if (f >= h) {
			apply(ew, ew->Epow + (size_t)k * NN);
			f -= h;
		}
	if (f > 0)
		taylor_step(ew, f * dt);
}

static enum isd_status ex_alloc(const struct sim_prep *sp, struct ex_work *ew,
                                struct isd_diag *dg)
{
	size_t n = sp->n, m = sp->m, p = sp->p, N = n + 2 * m, NN = N * N;
	ew->N = N;
	ew->M = calloc(NN, sizeof *ew->M);
	ew->Edt = malloc(NN * sizeof *ew->Edt);
	ew->Epow = malloc(NPOW * NN * sizeof *ew->Epow);
	ew->Mn = malloc(NN * sizeof *ew->Mn);
	ew->Co = calloc(p * N, sizeof *ew->Co);
	ew->ework = malloc(isd_la_expm_work(N) * sizeof *ew->ework);
	ew->ipiv = malloc(N * sizeof *ew->ipiv);
	ew->s = calloc(N, sizeof *ew->s);
	ew->s2 = malloc(N * sizeof *ew->s2);
	ew->s3 = malloc(N * sizeof *ew->s3);
	ew->xt = calloc(n, sizeof *ew->xt);
	if (!ew->M || !ew->Edt || !ew->Epow || !ew->Mn || !ew->Co || !ew->ework || !ew->ipiv ||
	    !ew->s || !ew->s2 || !ew->s3 || !ew->xt)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate (exact): out of memory");
	enum isd_status st = isd_sim_sines_init(&ew->ss, sp, dg);
	if (st)
		return st;
	const struct isd_sim_model *md = sp->md;
	for (size_t j = 0; j < n; ++j)
		memcpy(ew->M + j * N, md->A + j * n, n * sizeof *ew->M);
	for (size_t k = 0; k < m; ++k) {
		for (size_t i = 0; i < n; ++i)
			ew->M[i + (n + 2 * k) * N] = sp->G[i + k * n];
		ew->M[(n + 2 * k) + (n + 2 * k + 1) * N] = 1.0;
	}
	for (size_t o = 0; o < p; ++o) {
		for (size_t j = 0; j < n; ++j)
			ew->Co[o + j * p] = md->C[o + j * p];
		for (size_t k = 0; k < m; ++k) {
			ew->Co[o + (n + 2 * k) * p] = sp->Cz[o + k * p];
			ew->Co[o + (n + 2 * k + 1) * p] = md->Dw[o + k * p];
		}
	}
	/* exp(M dt), and the table from exp(M dt 2^-NPOW) by squaring (as the
	 * scaling and squaring of isd_la_expm itself). */
	for (size_t i = 0; i < NN; ++i)
		ew->Mn[i] = ew->M[i] * sp->dt;
	st = isd_la_expm(N, ew->Mn, ew->Edt, ew->ework, ew->ipiv, dg);
	for (size_t i = 0; i < NN; ++i)
		ew->Mn[i] = ew->M[i] * ldexp(sp->dt, -NPOW);
	if (!st)
		st = isd_la_expm(N, ew->Mn, ew->Epow + (NPOW - 1) * NN, ew->ework, ew->ipiv, dg);
	for (int k = NPOW - 1; k > 0 && !st; --k)
		isd_la_matmul(N, ew->Epow + (size_t)k * NN, ew->Epow + (size_t)k * NN,
		              ew->Epow + (size_t)(k - 1) * NN);
	return st;
}

/* Output sample i: the augmented state's part plus entry k of the block. */
static void emit(const struct sim_prep *sp, const struct ex_work *ew, struct isd_run *run,
                 size_t i, size_t k)
{
	size_t p = sp->p, N = ew->N;
	for (size_t o = 0; o < p; ++o) {
		double a = ew->ss.acc[o * SIM_BLOCK + k];
		const double *co = ew->Co + o;
		for (size_t j = 0; j < N; ++j)
			a += co[j * p] * ew->s[j];
		run->y[o * run->n + i] = a;
	}
}

enum isd_status isd_sim_exact(const struct sim_prep *sp, const struct isd_sim_opts *o,
                              struct isd_run *run, bool *no_steady_state,
                              struct isd_diag *dg)
{
	size_t n = sp->n, m = sp->m;
	struct ex_work ew;
	memset(&ew, 0, sizeof ew);
	struct isd_progress pg;
	isd_progress_init(&pg, "simulate", "samples", (long)sp->nsamp, o->progress);
	enum isd_status st = ex_alloc(sp, &ew, dg);
	if (st)
		goto out;
	size_t i = 0, ib = 0;
	double ta = 0.0, c0[ISD_SIM_MAXIN], c1[ISD_SIM_MAXIN], wbad = 0;
	while (i < sp->nsamp) {
		double tb = ib < sp->nbrk ? sp->brk[ib] : sp->T;
		/* x~ (ew.xt) is continuous at ta: e(ta) = x~(ta) - x_p(ta) with the
		 * new piece's steady state. */
		if (!isd_sim_sines_load(&ew.ss, sp, ta, 0.5 * (ta + tb), c0, c1, &wbad)) {
			if (no_steady_state) {
				*no_steady_state = true;
				st = ISD_E_NUMERIC;
				goto out;
			}
			st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
			                "simulate (exact): the road frequency %.6g rad/s (%.6g Hz) meets "
			                "an undamped mode of the model; use the CVODE method", wbad,
			                wbad / (2 * M_PI));
			goto out;
		}
		memset(ew.s2, 0, n * sizeof *ew.s2);
		isd_sim_sines_state(&ew.ss, sp, ta, ew.s2);
		for (size_t r = 0; r < n; ++r)
			ew.s[r] = ew.xt[r] - ew.s2[r];
		for (size_t k = 0; k < m; ++k) {
			ew.s[n + 2 * k] = c0[k];
			ew.s[n + 2 * k + 1] = c1[k];
		}
		if (ib > 0)
			++run->stats.restarts;
		double tcur = ta;
		size_t kb = SIM_BLOCK;
		while (i < sp->nsamp) {
			double ti = (double)i * sp->dt;
			if (!isd_sim_in_piece(sp, ti, tb, ib))
				break;
			if (ti - tcur > sp->eps) {
				double d = ti - tcur;
				advance(&ew, fabs(d - sp->dt) <= sp->eps ? sp->dt : d, sp->dt);
				++run->stats.steps;
			}
			tcur = ti;
			if (kb == SIM_BLOCK) {
				isd_sim_sines_block(&ew.ss, sp, ti);
				kb = 0;
			}
			emit(sp, &ew, run, i, kb++);
			++i;
			if ((i & 1023) == 0) {
				if (isd_interrupt_pending()) {
					st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT,
					                "simulation interrupted at t = %.6g s", ti);
					goto out;
				}
				isd_progress_tick(&pg, (long)i, NAN);
			}
		}
		if (ib < sp->nbrk && tb - tcur > sp->eps)
			advance(&ew, tb - tcur, sp->dt);
		/* carry x~(tb) into the next piece */
		memcpy(ew.xt, ew.s, n * sizeof *ew.xt);
		isd_sim_sines_state(&ew.ss, sp, tb, ew.xt);
		ta = tb;
		++ib;
	}
out:
	isd_progress_done(&pg);
	ex_fini(&ew);
	return st;
}
