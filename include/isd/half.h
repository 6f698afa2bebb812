/* isd — the half car: pitch-plane model with a network at each axle
 * (PHYSICS.md §7).
 *
 * Body: heave zs of the centre of mass and pitch theta (positive nose-up:
 * the front attachment rises; ISO 8855 takes nose-down positive); the
 * attachments move as z_bf = zs + a theta, z_br = zs - b theta.  Wheels
 * zuf, zur.  Strut forces F_i = Q_i(s) (z_bi' - z_ui') (extension
 * positive), tyre loads P_i = kt_i (zui - zri) + ct_i (zui' - zri'):
 *     ms zs''       = -F_f - F_r
 *     Iy theta''    = -a F_f + b F_r
 *     mu_f zuf''    = F_f - P_f,    mu_r zur'' = F_r - P_r
 *     zrr(t) = zrf(t - tau),  tau = (a + b) / V.
 * A strut's high-frequency inertance b_inf enters the mass matrix
 * diag(ms, Iy, mu_f, mu_r) + b_f d_f d_f^T + b_r d_r d_r^T with
 * d_f = [1, a, -1, 0], d_r = [1, -b, 0, -1].
 *
 * The state space (isd_half_sim_model) uses relative coordinates, so that
 * it is stationary under white road velocity (PHYSICS.md §7):
 *     x = [d_f, d_r, delta_f, delta_r, zs', theta', zuf', zur', strut states]
 * d_i = z_bi - z_ui (suspension deflections), delta_i = z_ui - z_ri (tyre
 * deflections); inputs are the front and rear road velocities; zs and
 * pitch take the road heights directly (Dz).  All quantities SI.  The car
 * borrows its struts.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_HALF_H
#define ISD_ISD_HALF_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/status.h"
#include "isd/table.h"

struct isd_half {
	double ms;               /* body mass, kg */
	double Iy;               /* body pitch inertia about the centre of mass, kg*m^2 */
	double a, b;             /* centre of mass to front / rear axle, m */
	double mu_f, mu_r;       /* unsprung masses, kg */
	double kt_f, kt_r;       /* tyre stiffnesses, N/m */
	double ct_f, ct_r;       /* tyre damping, N*s/m (0 allowed) */
	struct isd_net *strut_f; /* front strut (borrowed) */
	struct isd_net *strut_r; /* rear strut (borrowed) */
};

enum isd_hout {
	ISD_HOUT_ZS,        /* heave of the body's centre of mass, m */
	ISD_HOUT_PITCH,     /* pitch angle, rad (nose-up positive) */
	ISD_HOUT_ACC,       /* heave acceleration, m/s^2 */
	ISD_HOUT_PITCH_ACC, /* pitch acceleration, rad/s^2 */
	ISD_HOUT_DEFL_F,    /* front suspension deflection z_bf - zuf, m */
	ISD_HOUT_DEFL_R,    /* rear suspension deflection, m */
	ISD_HOUT_TYRE_F,    /* front dynamic tyre load, N */
	ISD_HOUT_TYRE_R,    /* rear dynamic tyre load, N */
	ISD_HOUT_N,
};
/* "zs", "pitch", "acc", "pitch_acc", "defl_f", "defl_r", "tyre_f", "tyre_r". */
const char *isd_hout_name(enum isd_hout o);

/* Masses, inertia, a, b, tyre stiffnesses positive and finite, tyre
 * damping >= 0 and finite, both struts present.  ISD_E_ARG naming the
 * parameter. */
enum isd_status isd_half_check(const struct isd_half *car, struct isd_diag *dg) ISD_MUST_CHECK;

/* The model in the simulation form (sim.h): the states of the header
 * comment, two inputs (front, rear: lag a + b), outputs in enum isd_hout
 * order.  Fini it afterwards. */
enum isd_status isd_half_sim_model(const struct isd_half *car, struct isd_sim_model *md,
                                   struct isd_diag *dg) ISD_MUST_CHECK;

/* Its analyses (response, modes, peaks, rms with the wheelbase's exact
 * delay, PHYSICS.md §7) are the one linear analysis over this model
 * (lti.h). */

/* Simulate the half car on one road (both axles, the rear delayed) at
 * speed V: isd_half_sim_model, then isd_sim_run (sim.h). */
enum isd_status isd_sim_half(const struct isd_half *car, const struct isd_road *road, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg) ISD_MUST_CHECK;

#endif
