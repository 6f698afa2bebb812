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
	for (int k = n; k >= 1; --k) {
		if (!(a[0] > 0.0L) || !(a[1] > 0.0L))
			return false;
		if (rows) {
			for (int i = 0; i <= k; ++i)
				rows[i] = a[i];
			rows += k + 1;
		}
		long double alpha = a[0] / a[1];
		if (alpha_of)
			*alpha_of++ = alpha;
		/* The next row, in place: a'[i] = a[i+1] for even i,
		 * a[i+1] - alpha a[i+2] for odd i (a[k+1] taken as 0), which is a
		 * one place on with a[i+1] updated for odd i: the even entries
		 * are not moved. */
		for (int i = 1; i < k; i += 2) {
			long double t = i + 2 <= k ? alpha * a[i + 2] : 0.0L;
			long double v = a[i + 1] - t;
			long double mag = fabsl(a[i + 1]) + fabsl(t);
			if (snap && fabsl(v) <= ISD_H2_ROUTH_RTOL * mag)
				v = 0.0L;
			if (cancel && i == 1 && mag > 0 && (double)(fabsl(v) / mag) < *cancel)
				*cancel = (double)(fabsl(v) / mag);
			a[i + 1] = v;
		}
		++a;
	}
	return true;
}

long double isd_routh_b_pass(int n, const long double *rows, const long double *alpha_of,
                             long double *b)
{
	long double I = 0.0L;
	for (int k = n; k >= 1; --k) {
		const long double *a = rows;
		rows += k + 1;
		long double alpha = *alpha_of++, beta = b[0] / a[1];
		I += beta * beta / (2.0L * alpha);
		/* b'[i-1] = b[i] for odd i, b[i] - beta a[i+1] for even i: one
		 * place on, the even entries updated where they are */
		for (int i = 2; i < k; i += 2)
			b[i] -= beta * a[i + 1];
		++b;
	}
	return I;
}
