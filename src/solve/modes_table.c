/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/lti.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "isd/h2.h"
#include "isd/table.h"
#include "isd/units.h"

static int cmp_mode(const void *pa, const void *pb)
{
	const struct isd_mode *a = pa, *b = pb;
	if (a->real != b->real)
		return a->real ? 1 : -1;
	return (a->wn > b->wn) - (a->wn < b->wn);
}

enum isd_status isd_modes_from_eig(const double *wr, const double *wi, size_t ne, size_t skip,
                                   struct isd_mode *v, size_t cap, size_t *n, struct isd_diag *dg)
{
	size_t k = 0;
	for (size_t i = 0; i < ne; ++i) {
		if (wi[i] < 0 || i == skip)
			continue;
		if (k == cap)
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "room for %zu modes, need more", cap);
		double wn = hypot(wr[i], wi[i]);
		v[k++] = (struct isd_mode){wr[i], wi[i], wn, wn > 0 ? -wr[i] / wn : 0.0, wi[i] == 0.0,
		                           isd_pole_damped(wr[i], wi[i])};
	}
	qsort(v, k, sizeof *v, cmp_mode);
	*n = k;
	return ISD_OK;
}

enum isd_status isd_modes_table(const struct isd_mode *v, size_t n, struct isd_table **out,
                                struct isd_diag *dg)
{
	*out = NULL;
	struct isd_table *t = isd_table_new(n);
	if (!t)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a modes table");
	const struct isd_dim rad_s = isd_dim_make(0, 0, -1, 1, 0);
	char **kind = isd_table_add_str(t, "kind");
	double *w = kind ? isd_table_add_num(t, "w", rad_s, NULL, 1.0) : NULL;
	double *f = w ? isd_table_add_num(t, "f", rad_s, "Hz", 2.0 * M_PI) : NULL;
	double *z = f ? isd_table_add_num(t, "zeta", ISD_DIM_NONE, NULL, 1.0) : NULL;
	double *wd = z ? isd_table_add_num(t, "wd", rad_s, NULL, 1.0) : NULL;
	double *sg =
	        wd ? isd_table_add_num(t, "sigma", isd_dim_make(0, 0, -1, 0, 0), NULL, 1.0) : NULL;
	char **dp = sg ? isd_table_add_str(t, "damped") : NULL;
	bool ok = dp != NULL;
	for (size_t i = 0; i < n && ok; ++i) {
		kind[i] = strdup(v[i].real ? "real" : "oscillatory");
		dp[i] = strdup(v[i].damped ? "yes" : "no");
		ok = kind[i] != NULL && dp[i] != NULL;
		w[i] = f[i] = v[i].wn;
		z[i] = v[i].zeta;
		wd[i] = v[i].im;
		sg[i] = v[i].re;
	}
	if (!ok) {
		isd_table_free(t);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a modes table");
	}
	*out = t;
	return ISD_OK;
}
