/* The floor for one J1/J3/J5 evaluation: Åström's recursion in double on
 * transfer functions written out by hand, no isd code.  The car and strut
 * are bench_quarter's rms loop: ms = 250 kg, mu = 35 kg, kt = 150 kN/m,
 * ct = 0, strut parallel(spring(k), damper(c), series(spring(k1),
 * inerter(b), damper(c1))) with k = 40 kN/m, c = 1500 N*s/m, k1 = 12 kN/m,
 * c1 = 800 N*s/m.
 *
 * The series branch's admittance is 1/(s/k1 + 1/(b s) + 1/c1), so the strut's
 * K(s) = s Q(s) = Kn/Kd with
 *     Kd = k1 c1 + k1 b s + b c1 s^2,
 *     Kn = (k + c s) Kd + k1 b c1 s^2,
 * and with T = kt (PHYSICS.md §1.3, isd/quarter.h)
 *     Delta = ms mu s^4 Kd + (ms + mu) s^2 Kn + ms kt s^2 Kd + kt Kn.
 * Per unit road velocity: body acceleration s kt Kn / Delta, tyre load
 * -s kt (ms mu s^2 Kd + (ms + mu) Kn) / Delta, deflection -ms s kt Kd / Delta.
 * J = 2 pi sqrt(V kappa) ||H||_2 (PHYSICS.md §1.4), ||H||_2^2 by the
 * recursion of PHYSICS.md §3.1.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "floor_astrom.h"

#include <math.h>

enum { N = 6 }; /* the degree of Delta */

/* ||B/A||_2^2 with A = a[0] s^N + ... + a[N] (descending), B = b[0] s^(N-1)
 * + ... + b[N-1]; a and b are overwritten.  -1 when A is not Hurwitz. */
static double astrom(double *a, double *b)
{
	double I = 0.0;
	for (int k = N; k >= 1; --k) {
		if (!(a[0] > 0.0) || !(a[1] > 0.0))
			return -1.0;
		double alpha = a[0] / a[1], beta = b[0] / a[1];
		I += beta * beta / (2.0 * alpha);
		/* A_{k-1} = A_k - alpha s A~_k, B_{k-1} = B_k - beta A~_k, shifted down */
		for (int i = 0; i < k; ++i)
			a[i] = i % 2 == 0 || i + 2 > k ? a[i + 1] : a[i + 1] - alpha * a[i + 2];
		/* a[i] for even i is now the old a[i + 1], the term B's update needs */
		for (int i = 1; i < k; ++i)
			b[i - 1] = i % 2 == 1 ? b[i] : b[i] - beta * a[i];
	}
	return I;
}

int floor_astrom_j(double b, double V, double kappa, double J[3])
{
	const double ms = 250, mu = 35, kt = 150e3, k = 40e3, c = 1500, k1 = 12e3, c1 = 800;
	const double d0 = k1 * c1, d1 = k1 * b, d2 = b * c1;
	const double n0 = k * d0, n1 = k * d1 + c * d0, n2 = k * d2 + c * d1 + k1 * b * c1,
	             n3 = c * d2;
	const double M = ms + mu, P = ms * mu;
	/* Delta, descending: s^6 ... s^0 */
	const double A[N + 1] = {P * d2,
	                         M * n3 + P * d1,
	                         M * n2 + ms * kt * d2 + P * d0,
	                         kt * n3 + M * n1 + ms * kt * d1,
	                         kt * n2 + M * n0 + ms * kt * d0,
	                         kt * n1,
	                         kt * n0};
	/* numerators, descending from s^5 (each has the factor s: last entry 0) */
	const double B[3][N] = {
	        {0, kt * n3, kt * n2, kt * n1, kt * n0, 0},
	        {-kt * P * d2, -kt * (M * n3 + P * d1), -kt * (M * n2 + P * d0), -kt * M * n1,
	         -kt * M * n0, 0},
	        {0, 0, -ms * kt * d2, -ms * kt * d1, -ms * kt * d0, 0},
	};
	double g = 2.0 * M_PI * sqrt(V * kappa);
	for (int m = 0; m < 3; ++m) {
		double a[N + 1], bb[N];
		for (int i = 0; i <= N; ++i)
			a[i] = A[i];
		for (int i = 0; i < N; ++i)
			bb[i] = B[m][i];
		double I = astrom(a, bb);
		if (I < 0)
			return -1;
		J[m] = g * sqrt(I);
	}
	return 0;
}
