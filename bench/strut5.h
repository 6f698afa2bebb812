/* The benchmarks' five-element strut
 *     parallel(spring(k), damper(c), series(spring(k1), inerter(b), damper(c1)))
 * rebuilt for each evaluation, as the language rebuilds it.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_BENCH_STRUT5_H
#define ISD_BENCH_STRUT5_H

#include "isd/network.h"

struct strut5 {
	double k, c, k1, c1; /* N/m, N*s/m, N/m, N*s/m */
};

static inline enum isd_status strut5_build(const struct strut5 *v, double b, struct isd_net **out,
                                           struct isd_diag *dg)
{
	struct isd_net *e[6] = {NULL}, *ser = NULL;
	enum isd_status st;
	*out = NULL;
	if ((st = isd_net_spring(v->k, &e[0], dg)) || (st = isd_net_damper(v->c, &e[1], dg)) ||
	    (st = isd_net_spring(v->k1, &e[2], dg)) || (st = isd_net_inerter(b, &e[3], dg)) ||
	    (st = isd_net_damper(v->c1, &e[4], dg)) || (st = isd_net_series(e + 2, 3, &ser, dg)))
		goto out;
	e[5] = ser;
	struct isd_net *top[3] = {e[0], e[1], ser};
	st = isd_net_parallel(top, 3, out, dg);
out:
	for (int i = 0; i < 6; ++i)
		isd_net_unref(e[i]);
	return st;
}

#endif
