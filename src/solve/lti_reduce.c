/* SPDX-License-Identifier: GPL-3.0-or-later
 * Eliminating a model's invariants and dropping its pure integrators
 * (lti_internal.h). */
#include "lti_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"

void isd_lti_reduced_fini(struct isd_lti_reduced *r)
{
	free(r->A);
	free(r->F);
	free(r->C);
	free(r->Dz);
	free(r->Dw);
	free(r->drift);
	memset(r, 0, sizeof *r);
}

/* Pivot states for the invariants: Gaussian elimination of L (r x n) with
 * complete pivoting; piv[i] gets the state eliminated through invariant i,
 * W = L_P^-1 L (r x n, W[:, piv] = I).  States nothing depends on (prefer[j],
 * a zero column of A: a strut without static stiffness) are taken first:
 * eliminating one leaves the other columns of A as they are, so the other
 * such states stay zero columns and are dropped as pure integrators; any
 * other pivot would mix them into a null vector of the reduced matrix.
 * False when L is rank deficient. */
static bool pivots(size_t r, size_t n, const double *L, const bool *prefer, size_t *piv, double *W)
{
	memcpy(W, L, r * n * sizeof *W);
	double big = 0;
	for (size_t i = 0; i < r * n; ++i)
		big = fmax(big, fabs(L[i]));
	for (size_t k = 0; k < r; ++k) {
		size_t pr = k, pc = 0;
		double best = -1;
		for (int pass = 0; pass < 2 && !(best > 1e-12 * big); ++pass) {
			best = -1;
			for (size_t i = k; i < r; ++i)
				for (size_t j = 0; j < n; ++j)
					if ((pass == 1 || prefer[j]) && fabs(W[i + j * r]) > best) {
						best = fabs(W[i + j * r]);
						pr = i;
						pc = j;
					}
		}
		if (!(best > 1e-12 * big))
			return false;
		for (size_t j = 0; j < n; ++j) {
			double t = W[k + j * r];
			W[k + j * r] = W[pr + j * r];
			W[pr + j * r] = t;
		}
		double d = W[k + pc * r];
		for (size_t j = 0; j < n; ++j)
			W[k + j * r] /= d;
		for (size_t i = 0; i < r; ++i) {
			double f = W[i + pc * r];
			if (i == k || f == 0.0)
				continue;
			for (size_t j = 0; j < n; ++j)
				W[i + j * r] -= f * W[k + j * r];
		}
		piv[k] = pc;
	}
	return true;
}

/* Vt = V0 (L V0)^-1 (n x r), G = L Bw (r x m). */
static enum isd_status equilibria(const struct isd_sim_model *md, double *Vt, double *G,
                                  struct isd_diag *dg)
{
	size_t n = md->n, r = md->r, m = md->m;
	double LV[ISD_SIM_MAXIN * ISD_SIM_MAXIN];
	for (size_t i = 0; i < r; ++i)
		for (size_t j = 0; j < r; ++j) {
			double s = 0;
			for (size_t l = 0; l < n; ++l)
				s += md->L[i + l * r] * md->V0[l + j * n];
			LV[j + i * r] = s; /* (L V0)^T: solve (L V0)^T Y = V0^T */
		}
	double *Y = malloc(r * n * sizeof *Y);
	if (!Y)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
	for (size_t i = 0; i < n; ++i)
		for (size_t j = 0; j < r; ++j)
			Y[j + i * r] = md->V0[i + j * n];
	enum isd_status st = isd_la_solve(r, LV, Y, n, dg);
	if (st) {
		free(Y);
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "the model's invariants have degenerate equilibria (L V0 is singular)");
	}
	for (size_t i = 0; i < n; ++i)
		for (size_t j = 0; j < r; ++j)
			Vt[i + j * n] = Y[j + i * r];
	free(Y);
	for (size_t i = 0; i < r; ++i)
		for (size_t k = 0; k < m; ++k) {
			double s = 0;
			for (size_t l = 0; l < n; ++l)
				s += md->L[i + l * r] * md->Bw[l + k * n];
			G[i + k * r] = s;
		}
	return ISD_OK;
}

/* The model without its invariants on the states `keep` (the non-pivots):
 * x = V xi + Vt c with c = L x = G z, V's pivot rows -W.  A' = S A V,
 * F = S (I - Vt L) Bw, C' = C V, Dz' = Dz + C Vt G. */
static enum isd_status eliminate(const struct isd_sim_model *md, struct isd_lti_reduced *r,
                                 size_t *keep, size_t *nk, struct isd_diag *dg)
{
	size_t n = md->n, ri = md->r, m = md->m, p = md->p;
	size_t piv[ISD_SIM_MAXIN] = {0};
	double *W = malloc(ri * n * sizeof *W), *Vt = malloc(n * ri * sizeof *Vt);
	double G[ISD_SIM_MAXIN * ISD_SIM_MAXIN];
	enum isd_status st = ISD_OK;
	if (!W || !Vt) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
		goto out;
	}
	bool *prefer = calloc(n, sizeof *prefer);
	if (!prefer) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
		goto out;
	}
	for (size_t j = 0; j < n; ++j) {
		bool zero = true;
		for (size_t i = 0; i < n && zero; ++i)
			zero = md->A[i + j * n] == 0.0;
		prefer[j] = zero;
	}
	bool found = pivots(ri, n, md->L, prefer, piv, W);
	free(prefer);
	if (!found) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                "the model's invariants are dependent");
		goto out;
	}
	if ((st = equilibria(md, Vt, G, dg)))
		goto out;
	bool *is_piv = calloc(n, sizeof *is_piv);
	if (!is_piv) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
		goto out;
	}
	for (size_t i = 0; i < ri; ++i)
		is_piv[piv[i]] = true;
	*nk = 0;
	for (size_t j = 0; j < n; ++j)
		if (!is_piv[j])
			keep[(*nk)++] = j;
	free(is_piv);
	size_t nr = *nk;
	for (size_t jj = 0; jj < nr; ++jj) {
		size_t j = keep[jj];
		for (size_t ii = 0; ii < nr; ++ii) {
			double s = md->A[keep[ii] + j * n];
			for (size_t i = 0; i < ri; ++i)
				s -= md->A[keep[ii] + piv[i] * n] * W[i + j * ri];
			r->A[ii + jj * nr] = s;
		}
		for (size_t o = 0; o < p; ++o) {
			double s = md->C[o + j * p];
			for (size_t i = 0; i < ri; ++i)
				s -= md->C[o + piv[i] * p] * W[i + j * ri];
			r->C[o + jj * p] = s;
		}
	}
	for (size_t k = 0; k < m; ++k) {
		for (size_t ii = 0; ii < nr; ++ii) {
			double s = md->Bw[keep[ii] + k * n];
			for (size_t i = 0; i < ri; ++i)
				s -= Vt[keep[ii] + i * n] * G[i + k * ri];
			r->F[ii + k * nr] = s;
		}
		for (size_t o = 0; o < p; ++o) {
			double s = md->Dz[o + k * p];
			for (size_t i = 0; i < ri; ++i) {
				double cv = 0;
				for (size_t l = 0; l < n; ++l)
					cv += md->C[o + l * p] * Vt[l + i * n];
				s += cv * G[i + k * ri];
			}
			r->Dz[o + k * p] = s;
		}
	}
out:
	free(W);
	free(Vt);
	return st;
}

/* Without invariants: the model's own matrices. */
static void copy_plain(const struct isd_sim_model *md, struct isd_lti_reduced *r)
{
	size_t n = md->n, m = md->m, p = md->p;
	memcpy(r->A, md->A, n * n * sizeof *r->A);
	memcpy(r->F, md->Bw, n * m * sizeof *r->F);
	memcpy(r->C, md->C, p * n * sizeof *r->C);
	memcpy(r->Dz, md->Dz, p * m * sizeof *r->Dz);
}

/* Drop states nothing depends on (a zero column), repeatedly: each is a
 * pure integrator of its inputs, with a pole at s = 0 that no stationary
 * measure has.  Outputs that read one drift. */
static void drop_integrators(struct isd_lti_reduced *r)
{
	size_t n = r->n, p = r->p, m = r->m;
	bool changed = true;
	while (changed && n > 0) {
		changed = false;
		for (size_t j = 0; j < n; ++j) {
			bool zero = true;
			for (size_t i = 0; i < n && zero; ++i)
				zero = r->A[i + j * n] == 0.0;
			if (!zero)
				continue;
			for (size_t o = 0; o < p; ++o)
				r->drift[o] |= r->C[o + j * p] != 0.0;
			/* remove row and column j */
			size_t w = 0;
			for (size_t c = 0; c < n; ++c)
				for (size_t i = 0; i < n; ++i)
					if (c != j && i != j)
						r->A[w++] = r->A[i + c * n];
			w = 0;
			for (size_t k = 0; k < m; ++k)
				for (size_t i = 0; i < n; ++i)
					if (i != j)
						r->F[w++] = r->F[i + k * n];
			memmove(r->C + j * p, r->C + (j + 1) * p, (n - j - 1) * p * sizeof *r->C);
			--n;
			changed = true;
			break;
		}
	}
	r->n = n;
}

enum isd_status isd_lti_reduce(const struct isd_sim_model *md, struct isd_lti_reduced *r,
                               struct isd_diag *dg)
{
	memset(r, 0, sizeof *r);
	size_t n = md->n, m = md->m, p = md->p;
	for (size_t i = 0; i < n * m; ++i)
		if (md->Bz[i] != 0.0)
			return isd_errorf(
			        dg, ISD_LOC_NONE, ISD_E_ARG,
			        "the analyses take models driven by road velocity only (Bz = 0)");
	r->A = malloc(n * n * sizeof *r->A);
	r->F = malloc(n * m * sizeof *r->F);
	r->C = malloc(p * n * sizeof *r->C);
	r->Dz = malloc(p * m * sizeof *r->Dz);
	r->Dw = malloc(p * m * sizeof *r->Dw);
	r->drift = calloc(p, sizeof *r->drift);
	size_t *keep = malloc(n * sizeof *keep);
	enum isd_status st = ISD_OK;
	if (!r->A || !r->F || !r->C || !r->Dz || !r->Dw || !r->drift || !keep)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
	r->p = p;
	r->m = m;
	if (r->Dw)
		memcpy(r->Dw, md->Dw, p * m * sizeof *r->Dw);
	size_t nk = n;
	if (!st && md->r > 0)
		st = eliminate(md, r, keep, &nk, dg);
	else if (!st)
		copy_plain(md, r);
	free(keep);
	if (st) {
		isd_lti_reduced_fini(r);
		return st;
	}
	r->n = nk;
	drop_integrators(r);
	return ISD_OK;
}
