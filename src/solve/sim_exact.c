/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/interrupt.h"
#include "isd/matfun.h"
#include "isd/progress.h"
#include "sim_priv.h"

/* The exact method (sim.h).  On a smooth piece each input is
 *     z_k(t) = p_k(t) + sum_j Im(c_j e^(j w_j t)),  p_k = c0 + c1 (t - t0),
 * the sinusoids' steady state is x_p = sum_j Im(P_j e^(j w_j t)) with
 * P_j = (j w_j I - A)^-1 G_k c_j, and e = x~ - x_p obeys
 *     [e; p; q]' = M [e; p; q],  M = [[A, G_k at p_k], [0, p_k' = q_k]],
 * advanced over the output step by exp(M dt) (once per run) and over the
 * pieces' ends by a Taylor series of exp(M delta) applied to the vector.
 * Outputs come from the augmented state and output phasors
 *     y = C e + sum_k (Cz_k p_k + Dw_k q_k) + sum_j Im(Y_j e^(j w_j t)),
 *     Y_j = C P_j + (Cz_k + j w_j Dw_k) c_j,
 * the phasor part by blocks of BLOCK samples from t_b: with
 * Z_j = Y_j e^(j w_j t_b), sample t_b + k dt gets sum_j Im(Z_j rho_jk),
 * rho_jk = e^(j w_j k dt) tabled once per set of frequencies: a product of
 * fixed length, no trigonometry and no road evaluation per sample. */
#define BLOCK 64
#define NPOW 24
struct ex_work {
	size_t N;             /* n + 2m */
	size_t cap;           /* room for sinusoids */
	double *M, *Edt;      /* N*N: M and exp(M dt) */
	double *Epow;         /* NPOW N*N: exp(M dt 2^-(k+1)), k < NPOW */
	double *Mn;           /* N*N: M scaled for the Taylor series */
	double *Co;           /* p*N: outputs of the augmented state */
	double *ework;        /* isd_la_expm_work(N) */
	int *ipiv;            /* N */
	double *s, *s2, *s3;  /* N: augmented state and scratch */
	double *y;            /* p: one sample */
	double complex *cm;   /* n*n + n: a complex solve */
	double complex *P;    /* cap * n: state phasors of the current piece */
	double *w;            /* cap: their frequencies, rad/s */
	double *tr, *ti;      /* cap * BLOCK: e^(j w_j k dt), term j at [j * BLOCK + k] */
	double *Yr, *Yi;      /* p * cap: output phasors, output o at [o * cap + j] */
	double *acc;          /* p * BLOCK: phasor part of a block of samples */
	double *br, *bi;      /* cap: e^(j w BLOCK dt) */
	double *er, *ei;      /* cap: e^(j w t) at the current block */
	double *wprev;        /* cap: the frequencies the tables were made for */
	size_t ntprev;
	size_t nt;            /* sinusoids on the current piece */
	double *pa, *pw, *pp; /* piece terms of one input */
	size_t pcap;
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
	free(ew->y);
	free(ew->cm);
	free(ew->P);
	free(ew->w);
	free(ew->tr);
	free(ew->ti);
	free(ew->acc);
	free(ew->br);
	free(ew->bi);
	free(ew->er);
	free(ew->ei);
	free(ew->wprev);
	free(ew->Yr);
	free(ew->Yi);
	free(ew->pa);
	free(ew->pw);
	free(ew->pp);
}

/* out = E s for the N x N matrix E. */
static void matvec(size_t N, const double *E, const double *s, double *out)
{
	for (size_t i = 0; i < N; ++i)
		out[i] = 0;
	for (size_t j = 0; j < N; ++j) {
		double sj = s[j];
		if (sj == 0)
			continue;
		const double *e = E + j * N;
		for (size_t i = 0; i < N; ++i)
			out[i] += e[i] * sj;
	}
}

/* s <- exp(M delta) s by its Taylor series, for ||M delta|| small (the
 * remainder of a partial step: a few terms), summed until a term no longer
 * changes the sum. */
static void taylor_step(struct ex_work *ew, double delta)
{
	size_t N = ew->N;
	for (size_t i = 0; i < N * N; ++i)
		ew->Mn[i] = ew->M[i] * delta;
	memcpy(ew->s2, ew->s, N * sizeof *ew->s2);
	for (int k = 1; k < 40; ++k) {
		matvec(N, ew->Mn, ew->s2, ew->s3);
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

static void apply(struct ex_work *ew, const double *E)
{
	matvec(ew->N, E, ew->s, ew->s2);
	memcpy(ew->s, ew->s2, ew->N * sizeof *ew->s);
}

/* Advance the augmented state by 0 < delta <= dt: the stored exp(M dt)
 * for a full output step; for a partial one the binary digits of
 * delta/dt pick factors exp(M dt 2^-(k+1)) from the table, and the
 * remainder, below dt 2^-NPOW, takes a short Taylor series. */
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

/* x~(t) = e(t) + sum_j Im(P_j e^(j w_j t)) into out[0..n). */
static void state_at(const struct sim_prep *sp, const struct ex_work *ew, double t, double *out)
{
	size_t n = sp->n;
	memcpy(out, ew->s, n * sizeof *out);
	for (size_t j = 0; j < ew->nt; ++j) {
		double complex e = cexp(I * ew->w[j] * t);
		const double complex *P = ew->P + j * n;
		for (size_t i = 0; i < n; ++i)
			out[i] += cimag(P[i] * e);
	}
}

/* The piece of every input around t_ref: the polynomial exosystem values at
 * ta into s[n..], the state and output phasors of its sinusoids. */
static enum isd_status load_piece(const struct sim_prep *sp, struct ex_work *ew, double ta,
                                  double t_ref, struct isd_diag *dg)
{
	const struct isd_sim_model *md = sp->md;
	size_t n = sp->n, p = sp->p;
	ew->nt = 0;
	for (size_t k = 0; k < sp->m; ++k) {
		struct isd_road_piece pc = {.amp = ew->pa, .w = ew->pw, .phase = ew->pp};
		isd_road_piece(sp->road[k], sp->V, t_ref - sp->tau[k], &pc);
		ew->s[n + 2 * k] = pc.c0 + pc.c1 * (ta - sp->tau[k] - pc.t0);
		ew->s[n + 2 * k + 1] = pc.c1;
		for (size_t j = 0; j < pc.nterms; ++j) {
			double w = pc.w[j];
			double complex *Mc = ew->cm, *b = ew->cm + n * n;
			for (size_t c = 0; c < n; ++c)
				for (size_t r = 0; r < n; ++r)
					Mc[r + c * n] = (r == c ? I * w : 0.0) - md->A[r + c * n];
			for (size_t r = 0; r < n; ++r)
				b[r] = sp->G[r + k * n];
			if (!isd_la_csolve(n, Mc, b, 1, NULL))
				return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NUMERIC,
				                  "simulate (exact): the road frequency %.6g rad/s (%.6g Hz) "
				                  "meets an undamped mode of the model", w, w / (2 * M_PI));
			size_t q = ew->nt++;
			double complex c = pc.amp[j] * cexp(I * (pc.phase[j] - w * sp->tau[k]));
			double complex *P = ew->P + q * n;
			for (size_t r = 0; r < n; ++r)
				P[r] = c * b[r];
			for (size_t o = 0; o < p; ++o) {
				double complex Y = (sp->Cz[o + k * p] + I * w * md->Dw[o + k * p]) * c;
				for (size_t r = 0; r < n; ++r)
					Y += md->C[o + r * p] * P[r];
				ew->Yr[o * ew->cap + q] = creal(Y);
				ew->Yi[o * ew->cap + q] = cimag(Y);
			}
			ew->w[q] = w;
		}
	}
	return ISD_OK;
}

/* The tables rho_jk for the current frequencies (kept when they are the
 * previous piece's), by rotation from e^(j w dt) (64 products: rounding
 * only), and the block rotation e^(j w BLOCK dt). */
static void make_tables(const struct sim_prep *sp, struct ex_work *ew)
{
	if (ew->nt == ew->ntprev && memcmp(ew->w, ew->wprev, ew->nt * sizeof *ew->w) == 0)
		return;
	for (size_t j = 0; j < ew->nt; ++j) {
		double *tr = ew->tr + j * BLOCK, *ti = ew->ti + j * BLOCK;
		double complex r = cexp(I * ew->w[j] * sp->dt), e = 1.0;
		for (size_t k = 0; k < BLOCK; ++k) {
			tr[k] = creal(e);
			ti[k] = cimag(e);
			e *= r;
		}
		ew->br[j] = creal(e);
		ew->bi[j] = cimag(e);
	}
	memcpy(ew->wprev, ew->w, ew->nt * sizeof *ew->w);
	ew->ntprev = ew->nt;
}

/* e^(j w_j t) for every term: exactly at the first block of a piece (and
 * every 64 blocks), else rotated from the previous block. */
static void block_start(struct ex_work *ew, double t, bool exact)
{
	for (size_t j = 0; j < ew->nt; ++j) {
		if (exact) {
			double complex e = cexp(I * ew->w[j] * t);
			ew->er[j] = creal(e);
			ew->ei[j] = cimag(e);
		} else {
			double a = ew->er[j], b = ew->ei[j];
			ew->er[j] = a * ew->br[j] - b * ew->bi[j];
			ew->ei[j] = a * ew->bi[j] + b * ew->br[j];
		}
	}
}

/* acc[o][k] = sum_j Im(Y_oj e^(j w_j t) rho_jk) for k < BLOCK: the bulk of
 * the work for roads of many harmonics, compiled also for AVX2 with FMA
 * where the processor has them (the result is the same to rounding). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=haswell", "default")))
#endif
static void phasor_block(size_t p, size_t nt, size_t cap, const double *restrict Yr,
                         const double *restrict Yi, const double *restrict er,
                         const double *restrict ei, const double *restrict tab_r,
                         const double *restrict tab_i, double *restrict acc)
{
	memset(acc, 0, p * BLOCK * sizeof *acc);
	for (size_t j = 0; j < nt; ++j) {
		const double *tr = tab_r + j * BLOCK, *ti = tab_i + j * BLOCK;
		for (size_t o = 0; o < p; ++o) {
			double yr = Yr[o * cap + j], yi = Yi[o * cap + j];
			double zr = yr * er[j] - yi * ei[j], zi = yr * ei[j] + yi * er[j];
			double *a = acc + o * BLOCK;
			for (size_t k = 0; k < BLOCK; ++k)
				a[k] += zr * ti[k] + zi * tr[k];
		}
	}
}

/* Output sample i: the polynomial part from the augmented state plus the
 * phasor part (entry k of the current block). */
static void emit(const struct sim_prep *sp, struct ex_work *ew, struct isd_run *run, size_t i,
                 size_t k)
{
	size_t p = sp->p, N = ew->N;
	for (size_t o = 0; o < p; ++o) {
		double a = ew->nt ? ew->acc[o * BLOCK + k] : 0.0;
		const double *co = ew->Co + o;
		for (size_t j = 0; j < N; ++j)
			a += co[j * p] * ew->s[j];
		run->y[o * run->n + i] = a;
	}
}

static enum isd_status ex_alloc(const struct sim_prep *sp, struct ex_work *ew,
                                struct isd_diag *dg)
{
	size_t n = sp->n, m = sp->m, p = sp->p, N = n + 2 * m;
	size_t pcap = 0;
	for (size_t k = 0; k < m; ++k)
		if (isd_road_nterms(sp->road[k]) > pcap)
			pcap = isd_road_nterms(sp->road[k]);
	ew->N = N;
	ew->pcap = pcap + 1;
	ew->cap = pcap * m + 1;
	size_t cap = ew->cap;
	ew->M = calloc(N * N, sizeof *ew->M);
	ew->Edt = malloc(N * N * sizeof *ew->Edt);
	ew->Epow = malloc(NPOW * N * N * sizeof *ew->Epow);
	ew->Mn = malloc(N * N * sizeof *ew->Mn);
	ew->Co = calloc(p * N, sizeof *ew->Co);
	ew->ework = malloc(isd_la_expm_work(N) * sizeof *ew->ework);
	ew->ipiv = malloc(N * sizeof *ew->ipiv);
	ew->s = calloc(N, sizeof *ew->s);
	ew->s2 = malloc(N * sizeof *ew->s2);
	ew->s3 = malloc(N * sizeof *ew->s3);
	ew->y = malloc(p * sizeof *ew->y);
	ew->cm = malloc((n * n + n) * sizeof *ew->cm);
	ew->P = malloc(cap * n * sizeof *ew->P);
	ew->w = malloc(cap * sizeof *ew->w);
	ew->tr = malloc(cap * BLOCK * sizeof *ew->tr);
	ew->ti = malloc(cap * BLOCK * sizeof *ew->ti);
	ew->acc = malloc(p * BLOCK * sizeof *ew->acc);
	ew->br = malloc(cap * sizeof *ew->br);
	ew->bi = malloc(cap * sizeof *ew->bi);
	ew->er = malloc(cap * sizeof *ew->er);
	ew->ei = malloc(cap * sizeof *ew->ei);
	ew->wprev = malloc(cap * sizeof *ew->wprev);
	ew->Yr = malloc(p * cap * sizeof *ew->Yr);
	ew->Yi = malloc(p * cap * sizeof *ew->Yi);
	ew->pa = malloc(ew->pcap * sizeof *ew->pa);
	ew->pw = malloc(ew->pcap * sizeof *ew->pw);
	ew->pp = malloc(ew->pcap * sizeof *ew->pp);
	if (!ew->M || !ew->Edt || !ew->Epow || !ew->Mn || !ew->Co || !ew->ework || !ew->ipiv || !ew->s ||
	    !ew->s2 || !ew->s3 || !ew->y || !ew->cm || !ew->P || !ew->w || !ew->tr || !ew->ti ||
	    !ew->acc || !ew->wprev || !ew->br || !ew->bi || !ew->er || !ew->ei || !ew->Yr || !ew->Yi || !ew->pa || !ew->pw || !ew->pp)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate (exact): out of memory");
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
	/* exp(M dt) and the table, from exp(M dt 2^-NPOW) by squaring (as the
	 * scaling and squaring of isd_la_expm itself). */
	for (size_t i = 0; i < N * N; ++i)
		ew->Mn[i] = ew->M[i] * sp->dt;
	enum isd_status st = isd_la_expm(N, ew->Mn, ew->Edt, ew->ework, ew->ipiv, dg);
	for (size_t i = 0; i < N * N; ++i)
		ew->Mn[i] = ew->M[i] * ldexp(sp->dt, -NPOW);
	size_t NN = N * N;
	if (!st)
		st = isd_la_expm(N, ew->Mn, ew->Epow + (NPOW - 1) * NN, ew->ework, ew->ipiv, dg);
	for (int k = NPOW - 1; k > 0 && !st; --k)
		isd_la_matmul(N, ew->Epow + (size_t)k * NN, ew->Epow + (size_t)k * NN,
		              ew->Epow + (size_t)(k - 1) * NN);
	return st;
}

enum isd_status sim_exact(const struct sim_prep *sp, const struct isd_sim_opts *o,
                          struct isd_run *run, struct isd_diag *dg)
{
	size_t n = sp->n;
	struct ex_work ew;
	memset(&ew, 0, sizeof ew);
	struct isd_progress pg;
	isd_progress_init(&pg, "simulate", "samples", (long)sp->nsamp, o->progress);
	double *xt = malloc(n * sizeof *xt);
	enum isd_status st = xt ? ex_alloc(sp, &ew, dg)
	                        : isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory");
	if (st)
		goto out;
	memset(xt, 0, n * sizeof *xt); /* x~(0) = 0: at rest */
	size_t i = 0, ib = 0;
	double ta = 0.0;
	while (i < sp->nsamp) {
		double tb = ib < sp->nbrk ? sp->brk[ib] : sp->T;
		/* x~ is continuous at ta: e(ta) = x~(ta) - x_p(ta) on the new piece. */
		if ((st = load_piece(sp, &ew, ta, 0.5 * (ta + tb), dg)))
			goto out;
		memset(ew.s, 0, n * sizeof *ew.s);
		state_at(sp, &ew, ta, ew.s2);
		for (size_t r = 0; r < n; ++r)
			ew.s[r] = xt[r] - ew.s2[r];
		if (ib > 0)
			++run->stats.restarts;
		double tcur = ta;
		make_tables(sp, &ew);
		size_t kb = BLOCK, nblk = 0; /* position in the current block, blocks done */
		while (i < sp->nsamp) {
			double ti = (double)i * sp->dt;
			/* a sample on a break belongs to the next piece (right-continuous) */
			if (ib < sp->nbrk ? ti >= tb - sp->eps : ti > tb + sp->eps)
				break;
			if (ti - tcur > sp->eps) {
				double d = ti - tcur;
				if (fabs(d - sp->dt) <= sp->eps)
					d = sp->dt;
				advance(&ew, d, sp->dt);
				++run->stats.steps;
			}
			tcur = ti;
			if (kb == BLOCK) {
				if (ew.nt) {
					block_start(&ew, ti, nblk % 64 == 0);
					phasor_block(sp->p, ew.nt, ew.cap, ew.Yr, ew.Yi, ew.er, ew.ei, ew.tr,
					             ew.ti, ew.acc);
				}
				kb = 0;
				++nblk;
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
		state_at(sp, &ew, tb, xt);
		ta = tb;
		++ib;
	}
out:
	isd_progress_done(&pg);
	free(xt);
	ex_fini(&ew);
	return st;
}
