/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/matfun.h"
#include "sim_priv.h"

void isd_sim_sines_fini(struct sim_sines *ss)
{
	free(ss->cm);
	free(ss->P);
	free(ss->w);
	free(ss->tr);
	free(ss->ti);
	free(ss->Yr);
	free(ss->Yi);
	free(ss->acc);
	free(ss->wprev);
	free(ss->br);
	free(ss->bi);
	free(ss->er);
	free(ss->ei);
	free(ss->pa);
	free(ss->pw);
	free(ss->pp);
	free(ss->c);
	free(ss->kin);
	memset(ss, 0, sizeof *ss);
}

enum isd_status isd_sim_sines_init(struct sim_sines *ss, const struct sim_prep *sp,
                                   struct isd_diag *dg)
{
	memset(ss, 0, sizeof *ss);
	size_t n = sp->n, p = sp->p, pcap = 0;
	for (size_t k = 0; k < sp->m; ++k)
		if (isd_road_nterms(sp->road[k]) > pcap)
			pcap = isd_road_nterms(sp->road[k]);
	ss->pcap = pcap + 1;
	ss->cap = pcap * sp->m + 1;
	size_t cap = ss->cap;
	ss->cm = malloc((n * n + n) * sizeof *ss->cm);
	ss->P = malloc(cap * n * sizeof *ss->P);
	ss->w = malloc(cap * sizeof *ss->w);
	ss->tr = malloc(cap * SIM_BLOCK * sizeof *ss->tr);
	ss->ti = malloc(cap * SIM_BLOCK * sizeof *ss->ti);
	ss->Yr = malloc(p * cap * sizeof *ss->Yr);
	ss->Yi = malloc(p * cap * sizeof *ss->Yi);
	ss->acc = calloc(p * SIM_BLOCK, sizeof *ss->acc);
	ss->wprev = malloc(cap * sizeof *ss->wprev);
	ss->br = malloc(cap * sizeof *ss->br);
	ss->bi = malloc(cap * sizeof *ss->bi);
	ss->er = malloc(cap * sizeof *ss->er);
	ss->ei = malloc(cap * sizeof *ss->ei);
	ss->pa = malloc(ss->pcap * sizeof *ss->pa);
	ss->pw = malloc(ss->pcap * sizeof *ss->pw);
	ss->pp = malloc(ss->pcap * sizeof *ss->pp);
	ss->c = malloc(cap * sizeof *ss->c);
	ss->kin = malloc(cap * sizeof *ss->kin);
	if (!ss->cm || !ss->P || !ss->w || !ss->tr || !ss->ti || !ss->Yr || !ss->Yi || !ss->acc ||
	    !ss->wprev || !ss->br || !ss->bi || !ss->er || !ss->ei || !ss->pa || !ss->pw ||
	    !ss->pp || !ss->c || !ss->kin) {
		isd_sim_sines_fini(ss);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "simulate: out of memory");
	}
	return ISD_OK;
}

/* The piece of every input around t_ref (sim_priv.h).  The sinusoids are
 * listed first (input, frequency, complex amplitude); when the list is the
 * previous piece's, bit for bit (sinusoids of the whole road, pieces cut
 * only by steps or kinks), the phasors are kept and ss->same says so. */
bool isd_sim_sines_load(struct sim_sines *ss, const struct sim_prep *sp, double ta, double t_ref,
                        double *c0, double *c1, double *w_bad)
{
	const struct isd_sim_model *md = sp->md;
	size_t n = sp->n, p = sp->p, nt = 0;
	bool same = ss->loaded;
	for (size_t k = 0; k < sp->m; ++k) {
		struct isd_road_piece pc = {.amp = ss->pa, .w = ss->pw, .phase = ss->pp};
		isd_road_piece(sp->road[k], sp->V, t_ref - sp->tau[k], &pc);
		c0[k] = pc.c0 + pc.c1 * (ta - sp->tau[k] - pc.t0);
		c1[k] = pc.c1;
		for (size_t j = 0; j < pc.nterms; ++j, ++nt) {
			double complex c = pc.amp[j] * cexp(I * (pc.phase[j] - pc.w[j] * sp->tau[k]));
			same = same && nt < ss->nt && ss->kin[nt] == k && ss->w[nt] == pc.w[j] &&
			       ss->c[nt] == c;
			ss->kin[nt] = k;
			ss->w[nt] = pc.w[j];
			ss->c[nt] = c;
		}
	}
	ss->same = same && nt == ss->nt;
	ss->loaded = true;
	ss->nt = nt;
	for (size_t q = 0; q < nt && !ss->same; ++q) {
		size_t k = ss->kin[q];
		double w = ss->w[q];
		double complex *Mc = ss->cm, *b = ss->cm + n * n;
		for (size_t col = 0; col < n; ++col)
			for (size_t r = 0; r < n; ++r)
				Mc[r + col * n] = (r == col ? I * w : 0.0) - md->A[r + col * n];
		for (size_t r = 0; r < n; ++r)
			b[r] = sp->G[r + k * n];
		if (!isd_la_csolve(n, Mc, b, 1, NULL)) {
			*w_bad = w;
			ss->loaded = false;
			return false;
		}
		double complex c = ss->c[q], *P = ss->P + q * n;
		for (size_t r = 0; r < n; ++r)
			P[r] = c * b[r];
		for (size_t o = 0; o < p; ++o) {
			double complex Y = (sp->Cz[o + k * p] + I * w * md->Dw[o + k * p]) * c;
			for (size_t r = 0; r < n; ++r)
				Y += md->C[o + r * p] * P[r];
			ss->Yr[o * ss->cap + q] = creal(Y);
			ss->Yi[o * ss->cap + q] = cimag(Y);
		}
	}
	/* The tables rho_jk, kept when the frequencies are the previous
	 * piece's; by rotation from e^(j w dt) (64 products: rounding only). */
	if (ss->nt != ss->ntprev || memcmp(ss->w, ss->wprev, ss->nt * sizeof *ss->w) != 0) {
		for (size_t j = 0; j < ss->nt; ++j) {
			double *tr = ss->tr + j * SIM_BLOCK, *ti = ss->ti + j * SIM_BLOCK;
			double complex r = cexp(I * ss->w[j] * sp->dt), e = 1.0;
			for (size_t k = 0; k < SIM_BLOCK; ++k) {
				tr[k] = creal(e);
				ti[k] = cimag(e);
				e *= r;
			}
			ss->br[j] = creal(e);
			ss->bi[j] = cimag(e);
		}
		memcpy(ss->wprev, ss->w, ss->nt * sizeof *ss->w);
		ss->ntprev = ss->nt;
	}
	ss->nblk = 0;
	return true;
}

void isd_sim_sines_state(const struct sim_sines *ss, const struct sim_prep *sp, double t,
                         double *x)
{
	size_t n = sp->n;
	for (size_t j = 0; j < ss->nt; ++j) {
		double complex e = cexp(I * ss->w[j] * t);
		const double complex *P = ss->P + j * n;
		for (size_t i = 0; i < n; ++i)
			x[i] += cimag(P[i] * e);
	}
}

/* acc[o][k] = sum_j Im(Y_oj e^(j w_j t) rho_jk) for k < SIM_BLOCK: the bulk
 * of the work for roads of many harmonics, compiled also for AVX2 with FMA
 * (x86-64-v3) and chosen at run time where the processor has them (the
 * result is the same to rounding). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
static void phasor_block(size_t p, size_t nt, size_t cap, const double *restrict Yr,
                         const double *restrict Yi, const double *restrict er,
                         const double *restrict ei, const double *restrict tab_r,
                         const double *restrict tab_i, double *restrict acc)
{
	memset(acc, 0, p * SIM_BLOCK * sizeof *acc);
	for (size_t j = 0; j < nt; ++j) {
		const double *tr = tab_r + j * SIM_BLOCK, *ti = tab_i + j * SIM_BLOCK;
		for (size_t o = 0; o < p; ++o) {
			double yr = Yr[o * cap + j], yi = Yi[o * cap + j];
			double zr = yr * er[j] - yi * ei[j], zi = yr * ei[j] + yi * er[j];
			double *a = acc + o * SIM_BLOCK;
			for (size_t k = 0; k < SIM_BLOCK; ++k)
				a[k] += zr * ti[k] + zi * tr[k];
		}
	}
}

/* e^(j w_j t) exactly at a piece's first block and every 64 blocks, else
 * rotated from the previous block by e^(j w_j SIM_BLOCK dt). */
void isd_sim_sines_block(struct sim_sines *ss, const struct sim_prep *sp, double t)
{
	if (ss->nt == 0) {
		memset(ss->acc, 0, sp->p * SIM_BLOCK * sizeof *ss->acc);
		return;
	}
	bool exact = ss->nblk % 64 == 0;
	for (size_t j = 0; j < ss->nt; ++j) {
		if (exact) {
			double complex e = cexp(I * ss->w[j] * t);
			ss->er[j] = creal(e);
			ss->ei[j] = cimag(e);
		} else {
			double a = ss->er[j], b = ss->ei[j];
			ss->er[j] = a * ss->br[j] - b * ss->bi[j];
			ss->ei[j] = a * ss->bi[j] + b * ss->br[j];
		}
	}
	++ss->nblk;
	phasor_block(sp->p, ss->nt, ss->cap, ss->Yr, ss->Yi, ss->er, ss->ei, ss->tr, ss->ti,
	             ss->acc);
}
