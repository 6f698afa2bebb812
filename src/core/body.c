/* The rigid-body assembler of body.h: mass matrix with the struts'
 * inertances solved once, generalised forces, state and output rows.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/body.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "body_invariants.h"
#include "isd/linalg.h"

#define MAXG (ISD_BODY_MAXQ + ISD_SIM_MAXIN) /* generalised coordinates */

/* Where things sit: generalised coordinates (q, zu_1..zu_N, extra), the
 * first nb = k + N of them forced; states of body.h. */
struct layout {
	size_t N, k, e, nb, ng, n, m, p;
	size_t vel;                    /* first velocity state */
	size_t q0[ISD_SIM_MAXIN];      /* first strut state of each corner */
	size_t nq[ISD_SIM_MAXIN];      /* strut states of each corner */
	double g[ISD_SIM_MAXIN][MAXG]; /* gradient of d_i over the forced coordinates */
};

static bool finite_nonneg(double x)
{
	return isfinite(x) && x >= 0;
}

static enum isd_status check_corner(const struct isd_body *b, const char *who, size_t i,
                                    struct isd_diag *dg)
{
	const struct isd_body_corner *c = &b->corner[i];
	bool J_ok = true;
	for (size_t j = 0; j < b->k; ++j)
		J_ok = J_ok && isfinite(c->J[j]);
	if (!J_ok || !finite_nonneg(c->mu) || !(c->mu > 0) || !finite_nonneg(c->kt) ||
	    !(c->kt > 0) || !finite_nonneg(c->ct) || !finite_nonneg(c->lag))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "%s: corner %zu needs a finite kinematic row, positive finite mu "
		                  "and kt, ct and lag zero or positive and finite (got mu = %g kg, "
		                  "kt = %g N/m, ct = %g N*s/m, lag = %g m)",
		                  who, i + 1, c->mu, c->kt, c->ct, c->lag);
	if (!c->strut)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "%s: no strut network at corner %zu",
		                  who, i + 1);
	return ISD_OK;
}

/* The description is the model's own; refusing it here keeps a faulty
 * model from building a nonsense matrix. */
static enum isd_status check_body(const struct isd_body *b, const char *who, struct isd_diag *dg)
{
	if (b->k == 0 || b->k + b->e > ISD_BODY_MAXQ || b->N == 0 || b->N > ISD_SIM_MAXIN ||
	    b->p == 0 || !b->out || !b->names || !b->dims)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "%s: a body of %zu coordinates, %zu extra, %zu corners and %zu "
		                  "outputs is out of range (1..%d coordinates in all, 1..%d "
		                  "corners, at least one output)",
		                  who, b->k, b->e, b->N, b->p, ISD_BODY_MAXQ, ISD_SIM_MAXIN);
	size_t nm = b->k + b->e;
	for (size_t j = 0; j < nm * nm; ++j)
		if (!isfinite(b->M[j]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "%s: the mass matrix must be finite (entry %zu is %g)",
			                  who, j + 1, b->M[j]);
	enum isd_status st;
	for (size_t i = 0; i < b->N; ++i)
		if ((st = check_corner(b, who, i, dg)))
			return st;
	for (size_t o = 0; o < b->p; ++o) {
		const struct isd_body_out *u = &b->out[o];
		if ((unsigned)u->kind > ISD_BODY_TYRE)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "%s: output %zu has kind %d",
			                  who, o + 1, (int)u->kind);
		size_t l = u->kind == ISD_BODY_ACC         ? b->k
		           : u->kind == ISD_BODY_EXTRA_ACC ? b->e
		                                           : b->N;
		if (u->kind != ISD_BODY_POS && u->index >= l)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "%s: output %zu (%s) asks for item %zu of %zu", who,
			                  o + 1, b->names[o], u->index + 1, l);
	}
	return ISD_OK;
}

static void make_layout(const struct isd_body *b, const struct isd_net_real *re, struct layout *ly)
{
	memset(ly, 0, sizeof *ly);
	ly->N = b->N;
	ly->k = b->k;
	ly->e = b->e;
	ly->nb = b->k + b->N;
	ly->ng = ly->nb + b->e;
	ly->m = b->N;
	ly->p = b->p;
	ly->vel = 2 * b->N;
	size_t n = ly->vel + ly->nb;
	for (size_t i = 0; i < b->N; ++i) {
		ly->nq[i] = re[i].sp.n;
		ly->q0[i] = n;
		n += ly->nq[i];
		for (size_t j = 0; j < b->k; ++j)
			ly->g[i][j] = b->corner[i].J[j];
		ly->g[i][b->k + i] = -1;
	}
	ly->n = n;
}

/* Mi = M^-1 (ng x ng), M = base + wheels + sum b_inf g g^T, one solve. */
static enum isd_status mass_inverse(const struct isd_body *b, const char *who,
                                    const struct layout *ly, const struct isd_net_real *re,
                                    double *Mi, struct isd_diag *dg)
{
	size_t ng = ly->ng, nm = b->k + b->e, N = ly->N;
	double Mm[MAXG * MAXG] = {0};
	for (size_t c = 0; c < nm; ++c)
		for (size_t r = 0; r < nm; ++r) {
			size_t gr = r < b->k ? r : r + N, gc = c < b->k ? c : c + N;
			Mm[gr + ng * gc] = b->M[r + nm * c];
		}
	for (size_t i = 0; i < N; ++i)
		Mm[(b->k + i) * (ng + 1)] = b->corner[i].mu;
	for (size_t i = 0; i < N; ++i)
		for (size_t r = 0; r < ly->nb; ++r)
			for (size_t c = 0; c < ly->nb; ++c)
				Mm[r + ng * c] += re[i].b_inf * ly->g[i][r] * ly->g[i][c];
	memset(Mi, 0, ng * ng * sizeof *Mi);
	for (size_t r = 0; r < ng; ++r)
		Mi[r + ng * r] = 1.0;
	enum isd_status st = isd_la_solve(ng, Mm, Mi, ng, NULL);
	if (st == ISD_E_NUMERIC)
		return isd_errorf(dg, ISD_LOC_NONE, st, "%s: singular mass matrix", who);
	if (st) /* ng <= MAXG is in range: only memory can fail */
		return isd_errorf(dg, ISD_LOC_NONE, st, "%s: out of memory for the mass matrix",
		                  who);
	return ISD_OK;
}

/* gen[c][x]: generalised force c per unit state x (nb x n, row-major);
 * genw[c][k] per unit road velocity k.  Strut force G_i = k0 d_i +
 * c0 d_i' + C_q x_qi with d_i' = g_i . v; tyre load P_i = kt delta_i +
 * ct (zu_i' - z_ri') on wheel row k + i.  Also the kinematic rows of A and
 * Bw: d_i' = g_i . v, delta_i' = zu_i' - z_ri', x_qi' = A_q x_qi + B_q d_i'. */
static void forces(const struct isd_body *b, const struct layout *ly, const struct isd_net_real *re,
                   double *gen, double *genw, struct isd_sim_model *md)
{
	size_t n = ly->n, nb = ly->nb, VZ = ly->vel;
	double *A = md->A, *Bw = md->Bw;
	for (size_t i = 0; i < ly->N; ++i) {
		const struct isd_body_corner *cr = &b->corner[i];
		const double *dv = ly->g[i];
		size_t di = i, ti = ly->N + i, vui = VZ + b->k + i, q0 = ly->q0[i], nq = ly->nq[i];
		for (size_t c = 0; c < nb; ++c) {
			gen[c * n + di] -= dv[c] * re[i].k0;
			for (size_t cc = 0; cc < nb; ++cc)
				gen[c * n + VZ + cc] -= dv[c] * re[i].c0 * dv[cc];
			for (size_t j = 0; j < nq; ++j)
				gen[c * n + q0 + j] -= dv[c] * re[i].sp.C[j];
		}
		gen[(b->k + i) * n + ti] -= cr->kt;
		gen[(b->k + i) * n + vui] -= cr->ct;
		genw[(b->k + i) * ly->m + i] += cr->ct;
		for (size_t c = 0; c < nb; ++c)
			A[di + (VZ + c) * n] = dv[c];
		A[ti + vui * n] = 1.0;
		Bw[ti + i * n] = -1.0;
		for (size_t r = 0; r < nq; ++r) {
			for (size_t s = 0; s < nq; ++s)
				A[q0 + r + (q0 + s) * n] = re[i].sp.A[r + s * nq];
			for (size_t c = 0; c < nb; ++c)
				A[q0 + r + (VZ + c) * n] += re[i].sp.B[r] * dv[c];
		}
	}
}

/* Accelerations M^-1 f: of the forced coordinates into the velocity rows
 * of A and Bw, of the extra ones into xa (e x n) and xaw (e x m). */
static void accelerations(const struct layout *ly, const double *Mi, const double *gen,
                          const double *genw, struct isd_sim_model *md, double *xa, double *xaw)
{
	size_t n = ly->n, m = ly->m, nb = ly->nb, ng = ly->ng;
	for (size_t r = 0; r < ng; ++r) {
		double *row = r < nb ? md->A + ly->vel + r : xa + (r - nb);
		size_t inc = r < nb ? n : ly->e;
		double *roww = r < nb ? md->Bw + ly->vel + r : xaw + (r - nb);
		for (size_t x = 0; x < n; ++x) {
			double s = 0;
			for (size_t c = 0; c < nb; ++c)
				s += Mi[r + ng * c] * gen[c * n + x];
			row[x * inc] = s;
		}
		for (size_t k = 0; k < m; ++k) {
			double s = 0;
			for (size_t c = 0; c < nb; ++c)
				s += Mi[r + ng * c] * genw[c * m + k];
			roww[k * inc] = s;
		}
	}
}

/* Output rows of the description; z_bi = d_i + delta_i + z_ri. */
static void outputs(const struct isd_body *b, const struct layout *ly, const double *xa,
                    const double *xaw, struct isd_sim_model *md)
{
	size_t n = ly->n, p = ly->p, N = ly->N, e = ly->e;
	double *A = md->A, *Bw = md->Bw, *C = md->C, *Dz = md->Dz, *Dw = md->Dw;
	for (size_t o = 0; o < p; ++o) {
		const struct isd_body_out *u = &b->out[o];
		size_t j = u->index, row = ly->vel + j;
		switch (u->kind) {
		case ISD_BODY_POS:
			for (size_t i = 0; i < N; ++i) {
				C[o + i * p] = C[o + (N + i) * p] = u->w[i];
				Dz[o + i * p] = u->w[i];
			}
			break;
		case ISD_BODY_ACC:
			for (size_t x = 0; x < n; ++x)
				C[o + x * p] = A[row + x * n];
			for (size_t k = 0; k < N; ++k)
				Dw[o + k * p] = Bw[row + k * n];
			break;
		case ISD_BODY_EXTRA_ACC:
			for (size_t x = 0; x < n; ++x)
				C[o + x * p] = xa[j + x * e];
			for (size_t k = 0; k < N; ++k)
				Dw[o + k * p] = xaw[j + k * e];
			break;
		case ISD_BODY_DEFL: C[o + j * p] = 1.0; break;
		case ISD_BODY_TYRE:
			C[o + (N + j) * p] = b->corner[j].kt;
			C[o + (ly->vel + b->k + j) * p] = b->corner[j].ct;
			Dw[o + j * p] = -b->corner[j].ct;
			break;
		}
	}
}

enum isd_status isd_body_sim_model(const struct isd_body *b, struct isd_sim_model *md,
                                   struct isd_diag *dg)
{
	memset(md, 0, sizeof *md);
	const char *who = b->who ? b->who : "body";
	enum isd_status st = check_body(b, who, dg);
	if (st)
		return st;
	struct isd_net_real re[ISD_SIM_MAXIN];
	memset(re, 0, sizeof re);
	double *buf = NULL;
	struct layout ly;
	for (size_t i = 0; i < b->N && !st; ++i)
		st = isd_net_realize(b->corner[i].strut, &re[i], dg);
	if (st)
		goto out;
	make_layout(b, re, &ly);
	if ((st = isd_sim_model_alloc(md, ly.n, ly.p, ly.m, dg)))
		goto out;
	double Mi[MAXG * MAXG];
	if ((st = mass_inverse(b, who, &ly, re, Mi, dg)))
		goto out;
	size_t ngen = ly.nb * ly.n, ngw = ly.nb * ly.m, nxa = ly.e * ly.n, nxw = ly.e * ly.m;
	buf = calloc(ngen + ngw + nxa + nxw + 1, sizeof *buf);
	if (!buf) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "%s: out of memory", who);
		goto out;
	}
	double *gen = buf, *genw = gen + ngen, *xa = genw + ngw, *xaw = xa + nxa;
	forces(b, &ly, re, gen, genw, md);
	accelerations(&ly, Mi, gen, genw, md, xa, xaw);
	outputs(b, &ly, xa, xaw, md);
	double k0[ISD_SIM_MAXIN];
	for (size_t i = 0; i < b->N; ++i) {
		md->lag[i] = b->corner[i].lag;
		md->track[i] = b->corner[i].track;
		k0[i] = re[i].k0;
	}
	md->names = b->names;
	md->dims = b->dims;
	st = isd_body_invariants(b, who, k0, md, dg);
out:
	free(buf);
	for (size_t i = 0; i < b->N && i < ISD_SIM_MAXIN; ++i)
		isd_net_real_fini(&re[i]);
	if (st)
		isd_sim_model_fini(md);
	return st;
}
