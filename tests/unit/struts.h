/* The struts the unit tests build again and again: a spring beside a
 * damper, and the full-vehicle paper's two-stage ISD strut
 * series(parallel(k1, c1), parallel(k2, b, c2)) (Li, Li & Shang 2021).
 * NULL on failure (dg says why).  Header only.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_STRUTS_H
#define ISD_TESTS_STRUTS_H

#include <stddef.h>

#include "isd/network.h"

__attribute__((unused)) static struct isd_net *strut_conventional(double k, double c,
                                                                  struct isd_diag *dg)
{
	struct isd_net *ks, *cs, *st = NULL;
	if (isd_net_spring(k, &ks, dg))
		return NULL;
	if (isd_net_damper(c, &cs, dg)) {
		isd_net_unref(ks);
		return NULL;
	}
	struct isd_net *p[] = {ks, cs};
	if (isd_net_parallel(p, 2, &st, dg))
		st = NULL;
	isd_net_unref(ks);
	isd_net_unref(cs);
	return st;
}

__attribute__((unused)) static struct isd_net *strut_two_stage(double k1, double c1, double k2,
                                                               double b, double c2,
                                                               struct isd_diag *dg)
{
	struct isd_net *e[5] = {NULL}, *s1 = NULL, *s2 = NULL, *st = NULL;
	if (!isd_net_spring(k1, &e[0], dg) && !isd_net_damper(c1, &e[1], dg) &&
	    !isd_net_spring(k2, &e[2], dg) && !isd_net_inerter(b, &e[3], dg) &&
	    !isd_net_damper(c2, &e[4], dg) && !isd_net_parallel(e, 2, &s1, dg) &&
	    !isd_net_parallel(e + 2, 3, &s2, dg)) {
		struct isd_net *s[] = {s1, s2};
		if (isd_net_series(s, 2, &st, dg))
			st = NULL;
	}
	isd_net_unref(s1);
	isd_net_unref(s2);
	for (size_t i = 0; i < 5; ++i)
		isd_net_unref(e[i]);
	return st;
}

#endif
