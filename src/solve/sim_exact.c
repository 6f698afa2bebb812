/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "isd/matfun.h"
#include "isd/progress.h"
#include "sim_priv.h"

/* Workspace of the exact method, allocated once per run. */
struct ex_work {
	size_t N;               /* n + 2m: state and polynomial exosystem */
	double *M;              /* N*N augmented matrix */
	double *Edt;            /* exp(M dt) */
	double *Ep;             /* exp(M delta) for a partial step */
	double *Md;             /* M delta */
	double *ework;          /* isd_la_expm_work(N) */
	int *ipiv;              /* N */
	double *s, *s2;         /* N: augmented state and scratch */
	double *xt;             /* n: x~ at a sample */
	double complex *cm;     /* n*n + n: complex solve */
	double complex *ph;     /* n * nt: steady-state phasors of the sinusoids */
	double *w;              /* nt: their frequencies, rad/s */
	size_t nt, cap;         /* sinusoids on the current piece, room */
	double *pa, *pw, *pp;   /* piece terms of one input (cap entries) */
};

static void ex_fini(struct ex_work *ew)
{
	free(ew->M);
	free(ew->Edt);
	free(ew->Ep);
	free(ew->Md);
	free(ew->ework);
	free(ew->ipiv);
	free(ew->s);
	free(ew->s2);
	free(ew->xt);
	free(ew->cm);
	free(ew->ph);
	free(ew->w);
	free(ew->pa);
	free(ew->pw);
	free(ew->pp);
}

/* s <- E s for the N x N matrix E. */
static void matvec(size_t N, const double *E, double *s, double *tmp)
{
	for (size_t i = 0; i < N; ++i)
		tmp[i] = 0;
	for (size_t j = 0; j < N; ++j) {
		double sj = s[j];
		if (sj == 0)
			continue;
		for (size_t i = 0; i < N; ++i)
			tmp[i] += E[i + j * N] * sj;
	}
	memcpy(s, tmp, N * sizeof *s);
}

/* Advance the augmented state by delta (dt: the stored exponential). */
static enum isd_status advance(struct ex_work *ew, double delta, double dt, struct isd_diag *dg)
{
	size_t N = ew->N;
	if (delta == dt) {
		matvec(N, ew->Edt, ew->s, ew->s2);
		return ISD_OK;
	}
	for (size_t i = 0; i < N * N; ++i)
		ew->Md[i] = ew->M[i] * delta;
	enum isd_status st = isd_la_expm(N, ew->Md, ew->Ep, ew->ework, ew->ipiv, dg);
	if (!st)
		matvec(N, ew->Ep, ew->s, ew->s2);
	return st;
}

/* x~(t) = e(t) + sum of Im(phasor e^(jwt)). */
static void state_at(const struct sim_prep *sp, struct ex_work *ew, double t)
{
	size_t n = sp->n;
	memcpy(ew->xt, ew->s, n * sizeof *ew->xt);
	for (size_t j = 0; j < ew->nt; ++j) {
		double complex e = cexp(I * ew->w[j] * t);
		const double complex *P = ew->ph + j * n;
		for (size_t i = 0; i < n; ++i)
			ew->xt[i] += cimag(P[i] * e);
	}
}

/* The piece of every input around t_ref: the polynomial exosystem values at
 * ta into s[n..], and the sinusoids' phasors (jwI - A)^-1 G_k a e^(j psi). */
static enum isd_status load_piece(const struct sim_prep *sp, struct ex_work *ew, double ta,
                                  double t_ref, struct isd_diag *dg)
{
	size_t n = sp->n;
	ew->nt = 0;
	for (size_t k = 0; k < sp->m; ++k) {
		struct isd_road_piece pc = {.amp = ew->pa, .w = ew->pw, .phase = ew->pp};
		isd_road_piece(sp->road[k], sp->V, t_ref - sp->tau[k], &pc);
		ew->s[n + 2 * k] = pc.c0 + pc.c1 * (ta - sp->tau[k] - pc.t0);
		ew->s[n + 2 * k + 1] = pc.c1;
		for (size_t j = 0; j < pc.nterms; ++j) {
			double w = pc.w[j];
			double complex *M = ew->cm, *b = ew->cm + n * n;
			for (size_t c = 0; c < n; ++c)
				for (size_t r = 0; r < n; ++r)
					M[r + c * n] = (r == c ? I * w : 0.0) - sp->md->A[r + c * n];
			for (size_t r = 0; r < n; ++r)
				b[r] = sp->G[r + k * n];
			if (!isd_la_csolve(n, M, b, 1, NULL))
				return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
				                  "simulate (exact): the road frequency %.6g rad/s (%.6g Hz) "
				                  "meets an undamped mode of the model", w, w / (2 * M_PI));
			double complex c = pc.amp[j] * cexp(I * (pc.phase[j] - w * sp->tau[k]));
			double complex *P = ew->ph + ew->nt * n;
			for (size_t r = 0; r < n; ++r)
				P[r] = c * b[r];
			ew->w[ew->nt++] = w;
		}
	}
	return ISD_OK;
}

enum isd_status sim_exact(const struct sim_prep *sp, const struct isd_sim_opts *o,
                          struct isd_run *run, struct isd_diag *dg)
{
	size_t n = sp->n, m = sp->m, N = n + 2 * m;
	struct ex_work ew = {.N = N};
	struct isd_progress pg;
	enum isd_status st = ISD_OK;
	isd_progress_init(&pg, "simulate", "samples", (long)sp->nsamp, o->progress);
	size_t cap = 0;
	for (size_t k = 0; k < m; ++k)
		cap = isd_road_nterms(sp->road[k]) > cap ? isd_road_nterms(sp->road[k]) : cap;
	size_t ntot = cap * m + 1;
	ew.cap = cap + 1;
	ew.M = calloc(N * N, sizeof *ew.M);
	ew.Edt = malloc(N * N * sizeof *ew.Edt);
	ew.Ep = malloc(N * N * sizeof *ew.Ep);
	ew.Md = malloc(N * N * sizeof *ew.Md);
	ew.ework = malloc(isd_la_expm_work(N) * sizeof *ew.ework);
	ew.ipiv = malloc(N * sizeof *ew.ipiv);
	ew.s = calloc(N, sizeof *ew.s);
	ew.s2 = malloc(N * sizeof *ew.s2);
	ew.xt = malloc(n * sizeof *ew.xt);
	ew.cm = malloc((n * n + n) * sizeof *ew.cm);
	ew.ph = malloc(ntot * n * sizeof *ew.ph);
	ew.w = malloc(ntot * sizeof *ew.w);
	ew.pa = malloc(ew.cap * sizeof *ew.pa);
	ew.pw = malloc(ew.cap * sizeof *ew.pw);
	ew.pp = malloc(ew.cap * sizeof *ew.pp);
	if (!ew.M || !ew.Edt || !ew.Ep || !ew.Md || !ew.ework || !ew.ipiv || !ew.s || !ew.s2 ||
	    !ew.xt || !ew.cm || !ew.ph || !ew.w || !ew.pa || !ew.pw || !ew.pp) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate (exact): out of memory");
		goto out;
	}
	/* M = [[A, G_k at p_k], [0, p_k' = q_k]] */
	for (size_t j = 0; j < n; ++j)
		memcpy(ew.M + j * N, sp->md->A + j * n, n * sizeof *ew.M);
	for (size_t k = 0; k < m; ++k) {
		for (size_t i = 0; i < n; ++i)
			ew.M[i + (n + 2 * k) * N] = sp->G[i + k * n];
		ew.M[(n + 2 * k) + (n + 2 * k + 1) * N] = 1.0;
	}
	for (size_t i = 0; i < N * N; ++i)
		ew.Md[i] = ew.M[i] * sp->dt;
	if ((st = isd_la_expm(N, ew.Md, ew.Edt, ew.ework, ew.ipiv, dg)))
		goto out;

	memset(ew.xt, 0, n * sizeof *ew.xt);
	sim_output(sp, 0.0, ew.xt, run, 0);
	size_t i = 1, ib = 0;
	double ta = 0.0;
	while (i < sp->nsamp) {
		double tb = ib < sp->nbrk ? sp->brk[ib] : sp->T;
		/* x~ is continuous at ta: e(ta) = x~(ta) - x_p(ta) with the new
		 * piece's particular solution x_p (s holds x~(ta), no phasors). */
		memcpy(ew.s2, ew.s, n * sizeof *ew.s2);
		if ((st = load_piece(sp, &ew, ta, 0.5 * (ta + tb), dg)))
			goto out;
		memset(ew.s, 0, n * sizeof *ew.s);
		state_at(sp, &ew, ta);
		for (size_t r = 0; r < n; ++r)
			ew.s[r] = ew.s2[r] - ew.xt[r];
		if (ib > 0)
			++run->stats.restarts;
		double tcur = ta;
		while (i < sp->nsamp) {
			double ti = (double)i * sp->dt;
			if (ti > tb + sp->eps)
				break;
			if (ti - tcur > sp->eps) {
				double d = ti - tcur;
				/* a full grid step when the piece started on the grid */
				if (fabs(d - sp->dt) <= sp->eps)
					d = sp->dt;
				if ((st = advance(&ew, d, sp->dt, dg)))
					goto out;
				tcur = ti;
				++run->stats.steps;
			}
			state_at(sp, &ew, ti);
			sim_output(sp, ti, ew.xt, run, i);
			++i;
			if ((i & 255) == 0) {
				if (isd_interrupt_pending()) {
					st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_INTERRUPT,
					                "simulation interrupted at t = %.6g s", ti);
					goto out;
				}
				isd_progress_tick(&pg, (long)i, NAN);
			}
		}
		if (ib < sp->nbrk && tb - tcur > sp->eps) {
			if ((st = advance(&ew, tb - tcur, sp->dt, dg)))
				goto out;
		}
		/* carry x~(tb) into the next piece */
		state_at(sp, &ew, tb);
		memcpy(ew.s, ew.xt, n * sizeof *ew.s);
		ew.nt = 0;
		ta = tb;
		++ib;
	}
out:
	isd_progress_done(&pg);
	ex_fini(&ew);
	return st;
}
