/* isd — the Routh array in extended precision, shared by the stability
 * certificates (stability.c) and Åström's H2 recursion (h2_astrom.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_SOLVE_ROUTH_H
#define ISD_SOLVE_ROUTH_H

#include <stdbool.h>

/* Room for every row of a degree-n array, n <= ISD_POLY_MAXDEG (more than
 * Routh's table of isd_routh_rows needs). */
#define ISD_ROUTH_ROOM(n) ((size_t)(n) * ((size_t)(n) + 3) / 2)

/* The Routh array of the descending coefficients a[0..n] (a[0] > 0; a is
 * not changed), the first column of which is Åström's divisors (PHYSICS.md
 * §3.1).  With `snap`, first-column entries that are rounding noise of an
 * exact cancellation (below ISD_H2_ROUTH_RTOL of their terms) become 0.
 * rows (if not NULL, ISD_ROUTH_ROOM(n) entries) gets Routh's table, rows
 * R_0 (a's even coefficients), R_1 (the odd ones), ..., R_n of
 * floor((n - j) / 2) + 1 entries one after the other, which is what a
 * numerator's pass (isd_routh_b_pass) reads.  *cancel (if not NULL) gets the smallest ratio
 * |a1 - alpha a3| / (|a1| + |alpha a3|) met in the first column, how close
 * to marginal the array came.  False when an entry is not positive. */
bool isd_routh_rows(int n, long double *a, long double *rows, bool snap, double *cancel);
/* The same, with each row's alpha = a0 / a1 in alpha_of[0..n-1] (if not
 * NULL; the rows' order), which isd_routh_b_pass takes. */
bool isd_routh_rows_alpha(int n, long double *a, long double *rows, long double *alpha_of,
                          bool snap, double *cancel);

/* Åström's integral (1/2 pi) int |b(jw)/a(jw)|^2 dw for the descending
 * numerator b[0..n-1] (overwritten) over the rows that isd_routh_rows
 * stored for a, and their alpha[k] = a0 / a1 (row k = 0 the first, of
 * length n + 1: the same for every numerator, so computed once). */
long double isd_routh_b_pass(int n, const long double *rows, const long double *alpha,
                             long double *b);

struct isd_poly;
/* isd_poly_clearly_damped on a trimmed p whose frequency scale w0 (the
 * geometric mean of the roots' magnitudes, |p0/pn|^(1/n)) is known. */
bool isd_stab_certify(const struct isd_poly *p, double w0);
/* isd_stab_certify in its three steps, for a caller that needs the scaled
 * coefficients too (Åström's recursion starts from the same numbers):
 * whether p and w0 can be certified at all (degree >= 1, no root at s = 0,
 * finite ends, w0 > 0 finite); c[i] = p_i w0^(i - n) / p_n, ascending, in
 * extended precision (true when all are finite); the certificate on them. */
bool isd_stab_certify_can(const struct isd_poly *p, double w0);
bool isd_stab_scale_monic(const struct isd_poly *p, double w0, long double *c);
bool isd_stab_certify_scaled(int n, const long double *c);

#endif
