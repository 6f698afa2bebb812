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
		fprintf(out, ", C = %s m^3/(s*Pa), b = %s", b[5], b[6]);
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

static int air_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const struct isd_air_obj *a = p;
	struct isd_airspring_lin lin;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	if (isd_airspring_linearize(&a->p, NAN, NAN, &lin, &dg) != ISD_OK)
		return ISD_E_NUMERIC;
	const struct isd_dim k = isd_dim_make(1, 0, -2, 0, 0);
	if (strcmp(name, "K0") == 0)
		*out = isd_val_num(lin.K0, k);
	else if (strcmp(name, "Kinf") == 0)
		*out = isd_val_num(lin.Kinf, k);
	else if (strcmp(name, "tau") == 0)
		*out = isd_val_num(lin.tau, isd_dim_make(0, 0, 1, 0, 0));
	else if (strcmp(name, "c_eq") == 0)
		*out = isd_val_num(lin.c_eq, isd_dim_make(1, 0, -1, 0, 0));
	else if (strcmp(name, "RF") == 0)
		*out = isd_val_num(lin.RF, isd_dim_make(-1, -1, 0, 0, 0));
	else if (strcmp(name, "w_star") == 0)
		*out = isd_val_num(lin.w_star, isd_dim_make(0, 0, -1, 1, 0));
	else if (strcmp(name, "tan_phi") == 0)
		*out = isd_val_num(lin.tan_phi, ISD_DIM_NONE);
	else if (strcmp(name, "Ps") == 0)
		*out = isd_val_num(lin.st.Ps, isd_dim_make(1, -1, -2, 0, 0));
	else if (strcmp(name, "network") == 0)
		return isd_val_net(isd_net_ref(a->lin), out) ? ISD_OK : ISD_E_NOMEM;
	else
		return ISD_E_NAME;
	return ISD_OK;
}

const struct isd_model_type isd_type_air = {
	"air spring", air_free, air_print, air_field, NULL, NULL, NULL, NULL, "an air spring",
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
