/* The unit tests' independent references for a network's admittance:
 * the tree evaluated directly at complex s (parallel branches add, series
 * ones add inverses, a bridge by its two node equations solved with
 * pivoting, all in extended precision; no use of the library's rational
 * arithmetic or of the bridge formula of network.h), the library's
 * rational function evaluated at s, the largest relative difference of two admittances along the imaginary
 * axis, and bit-for-bit equality of polynomials.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_NET_REFERENCE_H
#define ISD_TESTS_NET_REFERENCE_H

#include <complex.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "isd/network.h"
#include "isd/poly.h"

/* Solve the complex 2 x 2 system A x = b by elimination with pivoting. */
__attribute__((unused)) static void ref_solve2(long double complex A[2][2],
                                               long double complex b[2], long double complex x[2])
{
	if (cabsl(A[1][0]) > cabsl(A[0][0])) {
		for (int j = 0; j < 2; ++j) {
			long double complex t = A[0][j];
			A[0][j] = A[1][j];
			A[1][j] = t;
		}
		long double complex t = b[0];
		b[0] = b[1];
		b[1] = t;
	}
	long double complex m = A[1][0] / A[0][0];
	A[1][1] -= m * A[0][1];
	b[1] -= m * b[0];
	x[1] = b[1] / A[1][1];
	x[0] = (b[0] - A[0][1] * x[1]) / A[0][0];
}

/* The tree at s in extended precision.  A bridge's terminal current
 * y_a (1 - v_p) + y_b (1 - v_q) cancels when the inner nodes move almost
 * with terminal 1, and the nodal solve itself loses digits near a branch
 * resonance: in double both cost up to 1e-12 on random bridges, more than
 * the polynomial form under test, whose error they would be blamed for.
 * In long double they are below 1e-15. */
__attribute__((unused)) static long double complex ref_tree_ld(const struct isd_net *n,
                                                               long double complex s)
{
	size_t nk = isd_net_nkids(n);
	switch (isd_net_kind(n)) {
	case ISD_NET_SPRING: return isd_net_value(n) / s;
	case ISD_NET_DAMPER: return isd_net_value(n);
	case ISD_NET_INERTER: return isd_net_value(n) * s;
	case ISD_NET_PARALLEL: {
		long double complex q = 0;
		for (size_t i = 0; i < nk; ++i)
			q += ref_tree_ld(isd_net_kid(n, i), s);
		return q;
	}
	case ISD_NET_SERIES: {
		long double complex z = 0;
		for (size_t i = 0; i < nk; ++i)
			z += 1.0L / ref_tree_ld(isd_net_kid(n, i), s);
		return 1.0L / z;
	}
	case ISD_NET_BRIDGE: {
		long double complex y[ISD_NET_BRIDGE_ARMS];
		for (size_t i = 0; i < ISD_NET_BRIDGE_ARMS; ++i)
			y[i] = ref_tree_ld(isd_net_kid(n, i), s);
		/* branches a: 1-p, b: 1-q, c: p-2, d: q-2, e: p-q; terminal 1 at
		 * velocity 1, terminal 2 at rest; unknowns vp, vq.  KCL at p:
		 * y_a (1 - vp) = y_c vp + y_e (vp - vq); at q likewise */
		long double complex A[2][2] = {{y[0] + y[2] + y[4], -y[4]}, {-y[4], y[1] + y[3] + y[4]}};
		long double complex b[2] = {y[0], y[1]}, v[2];
		ref_solve2(A, b, v);
		return y[0] * (1 - v[0]) + y[1] * (1 - v[1]);
	}
	case ISD_NET_ADMITTANCE: break;
	}
	return NAN;
}

/* The admittance of the tree at s (NAN for a strut given by its
 * admittance alone: it has no tree), rounded once to double. */
__attribute__((unused)) static double complex eval_tree(const struct isd_net *n, double complex s)
{
	return (double complex)ref_tree_ld(n, (long double complex)s);
}

__attribute__((unused)) static double complex eval_rat(const struct isd_rat *r, double complex s)
{
	double re, im;
	isd_rat_eval(r, creal(s), cimag(s), &re, &im);
	return re + I * im;
}

/* The largest |a(jw) - b(jw)| / |b(jw)| over points + 1 frequencies spaced
 * evenly in log from 0.1 to 1000 rad/s. */
__attribute__((unused)) static double max_rel_over(const struct isd_rat *a, const struct isd_rat *b,
                                                   int points)
{
	double worst = 0;
	for (int i = 0; i <= points; ++i) {
		double complex s = I * pow(10.0, -1 + 4.0 * i / points);
		double complex x = eval_rat(a, s), y = eval_rat(b, s);
		double e = cabs(x - y) / cabs(y);
		worst = e > worst ? e : worst;
	}
	return worst;
}

/* True when a and b hold the same coefficients, bit for bit. */
__attribute__((unused)) static bool same_poly(const struct isd_poly *a, const struct isd_poly *b)
{
	if (a->deg != b->deg)
		return false;
	for (int i = 0; i <= a->deg; ++i)
		if (memcmp(&a->c[i], &b->c[i], sizeof a->c[i]))
			return false;
	return true;
}

#endif
