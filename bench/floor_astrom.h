/* The plain-C floor for one J1/J3/J5 evaluation (bench/floor_astrom.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_BENCH_FLOOR_ASTROM_H
#define ISD_BENCH_FLOOR_ASTROM_H

/* J1 [m/s^2], J3 [N], J5 [m] of bench_quarter's car and strut with inerter
 * b [kg] at speed V [m/s] on a road of roughness kappa [m^3/cycle].
 * Returns 0, or -1 when the recursion meets a non-positive Routh entry. */
int floor_astrom_j(double b, double V, double kappa, double J[3]);

#endif
