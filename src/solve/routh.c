/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "routh.h"

#include <math.h>
#include <stddef.h>

#include "isd/h2.h"

/* Extended precision (64-bit significand on x86-64): a lightly damped mode
 * makes the first column cancel to ~1e-9 of its terms, which in double left
 * J5 of a 1 g body 1.4e-9 from its closed form; three more digits bring that
 * to 1e-12. */
bool isd_routh_rows(int n, long double *a, long double *rows, bool snap, double *cancel)
{
	return isd_routh_rows_alpha(n, a, rows, NULL, snap, cancel);
}

bool isd_routh_rows_alpha(int n, long double *a, long double *rows, long double *alpha_of,
                          bool snap, double *cancel)
{
	if (cancel)
		*cancel = 1.0;
	long double own[ISD_ROUTH_ROOM(ISD_POLY_MAXDEG)];
	if (!rows)
		rows = own;
	/* Routh's table: row R_0 the even coefficients a[0], a[2], ..., R_1 the
	 * odd ones, R_{j+2}[m] = R_j[m+1] - alpha_j R_{j+1}[m+1] with alpha_j =
	 * R_j[0] / R_{j+1}[0] (R_{j+1}[m+1] taken as 0 past its end): row j of
	 * floor((n - j) / 2) + 1 entries.  Each entry is computed once where it
	 * is kept (the working array a[0..k], k = n - j, of the recursion is
	 * R_j and R_{j+1} interleaved: a[2m] = R_j[m], a[2m+1] = R_{j+1}[m]). */
	long double *rj = rows, *rj1 = rows + n / 2 + 1;
	for (int m = 0; 2 * m <= n; ++m)
		rj[m] = a[2 * m];
	for (int m = 0; 2 * m + 1 <= n; ++m)
		rj1[m] = a[2 * m + 1];
	for (int k = n; k >= 1; --k) {
		if (!(rj[0] > 0.0L) || !(rj1[0] > 0.0L))
			return false;
		long double alpha = rj[0] / rj1[0];
		if (alpha_of)
			*alpha_of++ = alpha;
		long double *rj2 = rj1 + (k - 1) / 2 + 1;
		/* a'[i] for odd i: a[i+1] - alpha a[i+2] (a[k+1] taken as 0) */
		for (int i = 1; i < k; i += 2) {
			int m = (i - 1) / 2;
			long double t = i + 2 <= k ? alpha * rj1[m + 1] : 0.0L;
			long double v = rj[m + 1] - t;
			long double mag = fabsl(rj[m + 1]) + fabsl(t);
			if (snap && fabsl(v) <= ISD_H2_ROUTH_RTOL * mag)
				v = 0.0L;
			if (cancel && i == 1 && mag > 0 && (double)(fabsl(v) / mag) < *cancel)
				*cancel = (double)(fabsl(v) / mag);
			rj2[m] = v;
		}
		rj = rj1;
		rj1 = rj2;
	}
	return true;
}

long double isd_routh_b_pass(int n, const long double *rows, const long double *alpha_of,
                             long double *b)
{
	long double I = 0.0L;
	const long double *r = rows + n / 2 + 1; /* R_1 */
	for (int k = n; k >= 1; --k) {
		/* with a = R_j, R_{j+1} interleaved: a[1] = r[0], a[i+1] = r[i/2] */
		long double alpha = *alpha_of++, beta = b[0] / r[0];
		I += beta * beta / (2.0L * alpha);
		/* b'[i-1] = b[i] for odd i, b[i] - beta a[i+1] for even i: one
		 * place on, the even entries updated where they are */
		for (int i = 2; i < k; i += 2)
			b[i] -= beta * r[i / 2];
		++b;
		r += (k - 1) / 2 + 1;
	}
	return I;
}
