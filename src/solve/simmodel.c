/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/lti.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/linalg.h"
#include "isd/matfun.h"

enum isd_status isd_sim_model_alloc(struct isd_sim_model *md, size_t n, size_t p, size_t m,
                                    struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	if (n == 0 || n > ISD_LA_MAXN || p == 0 || p > 4096 || m == 0 || m > ISD_SIM_MAXIN)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "simulation model of %zu states, %zu outputs and %zu inputs is out "
		                  "of range", n, p, m);
	md->A = calloc(n * n, sizeof *md->A);
	md->Bz = calloc(n * m, sizeof *md->Bz);
	md->Bw = calloc(n * m, sizeof *md->Bw);
	md->C = calloc(p * n, sizeof *md->C);
	md->Dz = calloc(p * m, sizeof *md->Dz);
	md->Dw = calloc(p * m, sizeof *md->Dw);
	if (!md->A || !md->Bz || !md->Bw || !md->C || !md->Dz || !md->Dw) {
		isd_sim_model_fini(md);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
	}
	md->n = n;
	md->p = p;
	md->m = m;
	return ISD_OK;
}

enum isd_status isd_sim_model_invariants(struct isd_sim_model *md, size_t r, struct isd_diag *dg)
{
	if (r == 0 || r > ISD_SIM_MAXIN || md->r != 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "a model with %zu invariants is out of range", r);
	md->L = calloc(r * md->n, sizeof *md->L);
	md->V0 = calloc(md->n * r, sizeof *md->V0);
	if (!md->L || !md->V0) {
		free(md->L);
		free(md->V0);
		md->L = md->V0 = NULL;
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a model");
	}
	md->r = r;
	return ISD_OK;
}

void isd_sim_model_fini(struct isd_sim_model *md)
{
	if (!md)
		return;
	free(md->A);
	free(md->Bz);
	free(md->Bw);
	free(md->C);
	free(md->Dz);
	free(md->Dw);
	free(md->L);
	free(md->V0);
	memset(md, 0, sizeof *md);
}

size_t isd_sim_model_freq_work(size_t n) { return 2 * (n * n + n); }

size_t isd_sim_model_tracks(const struct isd_sim_model *md)
{
	size_t nt = 1;
	for (size_t k = 0; k < md->m; ++k)
		if (md->track[k] + 1 > nt)
			nt = md->track[k] + 1;
	return nt;
}

bool isd_sim_model_delayed(const struct isd_sim_model *md)
{
	for (size_t k = 0; k < md->m; ++k)
		if (md->lag[k] != 0.0)
			return true;
	return false;
}

bool isd_sim_model_freq(const struct isd_sim_model *md, double V, double w, double *re,
                        double *im, double *work)
{
	size_t n = md->n, p = md->p, m = md->m;
	double complex *M = (double complex *)work, *b = M + n * n;
	double complex jw = I * w, ds[ISD_SIM_MAXIN];
	for (size_t k = 0; k < m; ++k)
		ds[k] = md->lag[k] > 0 ? cexp(-jw * md->lag[k] / V) : 1.0;
	for (size_t j = 0; j < n; ++j)
		for (size_t i = 0; i < n; ++i)
			M[i + j * n] = (i == j ? jw : 0.0) - md->A[i + j * n];
	for (size_t i = 0; i < n; ++i) {
		double complex s = 0;
		for (size_t k = 0; k < m; ++k)
			s += (md->Bz[i + k * n] + jw * md->Bw[i + k * n]) * ds[k];
		b[i] = s;
	}
	if (!isd_la_csolve(n, M, b, 1, NULL))
		return false;
	for (size_t o = 0; o < p; ++o) {
		double complex s = 0;
		for (size_t j = 0; j < n; ++j)
			s += md->C[o + j * p] * b[j];
		for (size_t k = 0; k < m; ++k)
			s += (md->Dz[o + k * p] + jw * md->Dw[o + k * p]) * ds[k];
		re[o] = creal(s);
		im[o] = cimag(s);
		if (!isfinite(re[o]) || !isfinite(im[o]))
			return false; /* an overflow or a pole hit: never a nan gain */
	}
	return true;
}
