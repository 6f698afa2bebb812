/* SPDX-License-Identifier: GPL-3.0-or-later
 * An air spring value: works as a network (its linearisation at the design
 * load) anywhere a network does, and keeps its physical parameters so that
 * simulate() can run the nonlinear model of a quarter car on it. */
#include "model_air.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/numfmt.h"
#include "model_net.h"

static void air_free(void *p)
{
	struct isd_air_obj *a = p;
	isd_net_unref(a->air);
	isd_net_unref(a->rest);
	isd_net_unref(a->lin);
	free(a);
}

static void air_print(FILE *out, const void *p, int digits, bool csv)
{
	(void)csv;
	const struct isd_air_obj *a = p;
	const struct isd_airspring_params *q = &a->p;
	char b[8][32];
	isd_fmt_double(b[0], sizeof b[0], q->Ae, digits);
	isd_fmt_double(b[1], sizeof b[1], q->V1 * 1e3, digits);
	isd_fmt_double(b[2], sizeof b[2], q->V2 * 1e3, digits);
	isd_fmt_double(b[3], sizeof b[3], q->charge == ISD_AIR_LOAD ? q->F0 : q->p0, digits);
	isd_fmt_double(b[4], sizeof b[4], q->n, digits);
	if (a->rest)
		fputs("parallel(", out);
	fprintf(out, "airspring(Ae = %s m^2, V1 = %s L, V2 = %s L, %s = %s %s, n = %s", b[0], b[1], b[2],
	        q->charge == ISD_AIR_LOAD ? "load" : "p0", b[3], q->charge == ISD_AIR_LOAD ? "N" : "Pa",
	        b[4]);
	if (q->restr == ISD_AIR_ISO6358) {
		isd_fmt_double(b[5], sizeof b[5], q->C, digits);
		isd_fmt_double(b[6], sizeof b[6], q->b, digits);
		fprintf(out, ", C = %s m^3/s/Pa, b = %s", b[5], b[6]);
	} else {
		isd_fmt_double(b[5], sizeof b[5], q->R, digits);
		fprintf(out, ", R = %s Pa*s/kg", b[5]);
	}
	fputc(')', out);
	if (a->rest) {
		fputs(", ", out);
		isd_net_fprint(out, a->rest, digits);
		fputc(')', out);
	}
}

/* Twice the exponents of kg, m, s, rad, K (struct isd_dim). */
#define DIM(m, l, t, a, k)                                          \
	{                                                           \
		{                                                   \
			2 * (m), 2 * (l), 2 * (t), 2 * (a), 2 * (k) \
		}                                                   \
	}
#define D_NONE DIM(0, 0, 0, 0, 0)
#define D_LEN  DIM(0, 1, 0, 0, 0)
#define D_PRES DIM(1, -1, -2, 0, 0) /* Pa = kg/(m s^2) */

static const struct isd_air_param params[] = {
        {"Ae", DIM(0, 2, 0, 0, 0)},
        {"dAe_dh", D_LEN}, /* m^2/m */
        {"load", DIM(1, 1, -2, 0, 0)},
        {"p0", D_PRES},
        {"V1", DIM(0, 3, 0, 0, 0)},
        {"V2", DIM(0, 3, 0, 0, 0)},
        {"n", D_NONE},
        {"pa", D_PRES},
        {"T", DIM(0, 0, 0, 0, 1)},
        {"C", DIM(-1, 4, 1, 0, 0)}, /* m^3/(s Pa) = m^4 s/kg */
        {"b", D_NONE},
        {"m", D_NONE},
        {"b_lam", D_NONE},
        {"R", DIM(0, -1, -1, 0, 0)}, /* Pa s/kg = 1/(m s) */
        {"amplitude", D_LEN},
        {"bump", D_LEN},
        {"rebound", D_LEN},
        {"p_max", D_PRES},
};
#define NPARAMS (sizeof params / sizeof params[0])

const struct isd_air_param *isd_air_param(const char *name)
{
	for (size_t i = 0; i < NPARAMS; ++i)
		if (strcmp(params[i].name, name) == 0)
			return &params[i];
	return NULL;
}

/* A parameter's value as the constructor would take it; false when the
 * set does not use it (C, b, m, b_lam for a linear resistance, R for ISO
 * 6358).  load and p0 are two forms of the charge: both read back. */
static bool param_value(const struct isd_airspring_params *q, const char *name, double *x)
{
	bool iso = q->restr == ISD_AIR_ISO6358;
	double p0 = q->charge == ISD_AIR_LOAD ? q->F0 / q->Ae : q->p0;
	const struct {
		const char *name;
		double v;
		bool used;
	} v[] = {
	        {"Ae", q->Ae, true},
	        {"dAe_dh", q->dAe_dh, true},
	        {"load", p0 * q->Ae, true},
	        {"p0", p0, true},
	        {"V1", q->V1, true},
	        {"V2", q->V2, true},
	        {"n", q->n, true},
	        {"pa", q->pa, true},
	        {"T", q->T, true},
	        {"C", q->C, iso},
	        {"b", q->b, iso},
	        {"m", q->m, iso},
	        {"b_lam", q->b_lam, iso},
	        {"R", q->R, !iso},
	        {"amplitude", q->amplitude, true},
	        {"bump", q->bump, true},
	        {"rebound", q->rebound, true},
	        {"p_max", q->p_max, true},
	};
	for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
		if (strcmp(v[i].name, name) == 0 && v[i].used) {
			if (q->charge == ISD_AIR_LOAD && strcmp(name, "load") == 0)
				*x = q->F0; /* as given, not through p0 */
			else
				*x = v[i].v;
			return true;
		}
	return false;
}

/* The fields after the parameters: the linearisation at the design load. */
static const char *const derived[] = {"K0",      "Kinf", "tau",    "c_eq",     "RF",     "w_star",
                                      "tan_phi", "Ps",   "method", "levelled", "network"};
#define NDERIVED (sizeof derived / sizeof derived[0])

static const char *air_field_name(const void *p, size_t i)
{
	const struct isd_air_obj *a = p;
	double x;
	for (size_t k = 0; k < NPARAMS; ++k)
		if (param_value(&a->p, params[k].name, &x) && i-- == 0)
			return params[k].name;
	return i < NDERIVED ? derived[i] : NULL;
}

static int air_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const struct isd_air_obj *a = p;
	double x;
	const struct isd_air_param *row = isd_air_param(name);
	if (row && param_value(&a->p, name, &x)) {
		*out = isd_val_num(x, row->dim);
		return ISD_OK;
	}
	if (strcmp(name, "method") == 0) {
		const char *m = a->p.lin == ISD_AIR_LIN_DF ? "df" : "secant";
		return isd_val_str(m, strlen(m), out) ? ISD_OK : ISD_E_NOMEM;
	}
	if (strcmp(name, "levelled") == 0) {
		*out = isd_val_bool(a->p.levelled);
		return ISD_OK;
	}
	if (strcmp(name, "network") == 0)
		return isd_val_net(isd_net_ref(a->lin), out) ? ISD_OK : ISD_E_NOMEM;
	struct isd_airspring_lin lin;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	bool known = false;
	for (size_t k = 0; k < NDERIVED; ++k)
		known = known || strcmp(name, derived[k]) == 0;
	if (!known)
		return ISD_E_NAME;
	if (isd_airspring_linearize(&a->p, NAN, NAN, &lin, &dg) != ISD_OK)
		return ISD_E_NUMERIC;
	static const struct isd_dim stiff = DIM(1, 0, -2, 0, 0), damp = DIM(1, 0, -1, 0, 0),
	                            time = DIM(0, 0, 1, 0, 0), rate = DIM(0, 0, -1, 1, 0);
	if (strcmp(name, "K0") == 0)
		*out = isd_val_num(lin.K0, stiff);
	else if (strcmp(name, "Kinf") == 0)
		*out = isd_val_num(lin.Kinf, stiff);
	else if (strcmp(name, "tau") == 0)
		*out = isd_val_num(lin.tau, time);
	else if (strcmp(name, "c_eq") == 0)
		*out = isd_val_num(lin.c_eq, damp);
	else if (strcmp(name, "RF") ==
	         0) /* the linear resistance R equivalent to the restriction */
		*out = isd_val_num(lin.RF, isd_air_param("R")->dim);
	else if (strcmp(name, "w_star") == 0)
		*out = isd_val_num(lin.w_star, rate);
	else if (strcmp(name, "tan_phi") == 0)
		*out = isd_val_num(lin.tan_phi, ISD_DIM_NONE);
	else
		*out = isd_val_num(lin.st.Ps, isd_air_param("p0")->dim);
	return ISD_OK;
}

const struct isd_model_type isd_type_air = {
	.name = "air spring",
	.free = air_free,
	.print = air_print,
	.field = air_field,
	.field_name = air_field_name,
	.a_name = "an air spring",
};

bool isd_val_air(struct isd_air_obj *a, struct isd_value *out)
{
	return isd_val_model(&isd_type_air, a, out);
}

struct isd_net *isd_val_as_net(struct isd_value v)
{
	struct isd_net *n = isd_val_model_as(v, &isd_type_network);
	if (n)
		return n;
	struct isd_air_obj *a = isd_val_model_as(v, &isd_type_air);
	return a ? a->lin : NULL;
}
