/* isd — the full car: heave, pitch and roll of the body and four wheels,
 * a network at each corner, left and right road tracks.
 *
 * Corners 1..4 are front-left, front-right, rear-left, rear-right.  The
 * body's centre of mass is a behind the front axle and b ahead of the rear
 * one; the left wheels are track/2 to the left of it, the right wheels
 * track/2 to the right (one track width front and rear).  Coordinates: x
 * forward, y left, z up (ISO 8855).
 *
 * Body: heave zs of the centre of mass, pitch theta positive nose-up (as
 * the half car; ISO 8855 takes nose-down positive), roll phi positive
 * right side down (ISO 8855: right-handed about the forward x axis, which
 * lifts the left side).  The attachments move as
 *     z_bi = zs + x_i theta + y_i phi,
 *     x = (a, a, -b, -b),   y = (t/2, -t/2, t/2, -t/2),   t = track.
 * Strut forces F_i = Q_i(s) (z_bi' - zui') (extension positive), tyre
 * loads P_i = kt_i (zui - zri) + ct_i (zui' - zri'):
 *     ms zs''    = -sum F_i
 *     Iy theta'' = -sum x_i F_i = -a (F_1 + F_2) + b (F_3 + F_4)
 *     Ix phi''   = -sum y_i F_i = -(t/2) (F_1 - F_2 + F_3 - F_4)
 *     mu_i zui'' = F_i - P_i
 *     zr1 = zL(t), zr2 = zR(t), zr3 = zL(t - tau), zr4 = zR(t - tau),
 *     tau = (a + b) / V
 * with zL, zR the left and right tracks.  A strut's high-frequency
 * inertance b_inf joins the mass matrix diag(ms, Iy, Ix, mu_1..4) +
 * sum b_i d_i d_i^T, d_i = [1, x_i, y_i, -e_i].
 *
 * State space (isd_full_sim_model), relative coordinates as the half car:
 *     x = [d_1..d_4, delta_1..delta_4, zs', theta', phi', zu1'..zu4',
 *          strut states]
 * d_i = z_bi - zui, delta_i = zui - zri; the four inputs are the corners'
 * road velocities (lags 0, 0, a + b, a + b; tracks left 0, right 1).
 * Eight position states for seven degrees of freedom: the rigid body
 * keeps the warp sum s_i z_bi = 0 with s = (1, -1, -1, 1), so
 *     sum s_i (d_i + delta_i) = -sum s_i zri                     (W)
 * at all times, and the state matrix has the static warp equilibrium as
 * its null vector (a warped road held by the four struts).  Body heave,
 * pitch and roll are read from the attachments:
 *     zs    = (b (z_b1 + z_b2) + a (z_b3 + z_b4)) / (2 (a + b))
 *     pitch = (z_b1 + z_b2 - z_b3 - z_b4) / (2 (a + b))
 *     roll  = (z_b1 - z_b2 + z_b3 - z_b4) / (2 t)
 * with z_bi = d_i + delta_i + zri (exact for a rigid body).  All
 * quantities SI.  The car borrows its struts.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_FULL_H
#define ISD_ISD_FULL_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/sim.h"
#include "isd/status.h"
#include "isd/table.h"
#include "isd/tracks.h"

struct isd_full {
	double ms;                /* body mass, kg */
	double Ix;                /* body roll inertia about the centre of mass, kg*m^2 */
	double Iy;                /* body pitch inertia about the centre of mass, kg*m^2 */
	double a, b;              /* centre of mass to front / rear axle, m */
	double track;             /* distance between left and right wheels, m */
	double mu[4];             /* unsprung masses, kg (FL, FR, RL, RR) */
	double kt[4];             /* tyre stiffnesses, N/m */
	double ct[4];             /* tyre damping, N*s/m (0 allowed) */
	struct isd_net *strut[4]; /* strut networks (borrowed) */
};

enum isd_fout {
	ISD_FOUT_ZS,        /* heave of the body's centre of mass, m */
	ISD_FOUT_ACC,       /* heave acceleration, m/s^2 */
	ISD_FOUT_PITCH,     /* pitch angle, rad (nose-up positive) */
	ISD_FOUT_ROLL,      /* roll angle, rad (right side down positive) */
	ISD_FOUT_PITCH_ACC, /* pitch acceleration, rad/s^2 */
	ISD_FOUT_ROLL_ACC,  /* roll acceleration, rad/s^2 */
	ISD_FOUT_DEFL1,     /* suspension deflections z_bi - zui, m (DEFL1 + i) */
	ISD_FOUT_DEFL2,
	ISD_FOUT_DEFL3,
	ISD_FOUT_DEFL4,
	ISD_FOUT_TYRE1, /* dynamic tyre loads, N (TYRE1 + i) */
	ISD_FOUT_TYRE2,
	ISD_FOUT_TYRE3,
	ISD_FOUT_TYRE4,
	ISD_FOUT_N,
};
/* "zs", "acc", "pitch", "roll", "pitch_acc", "roll_acc", "defl1".."defl4",
 * "tyre1".."tyre4". */
const char *isd_fout_name(enum isd_fout o);

/* Masses, inertias, a, b, track and tyre stiffnesses positive and
 * finite, tyre damping >= 0 and finite, four struts present.  ISD_E_ARG
 * naming the parameter ("roll inertia Ix", "track", "mu[3]" ...). */
enum isd_status isd_full_check(const struct isd_full *car, struct isd_diag *dg) ISD_MUST_CHECK;

/* The model in the simulation form (sim.h): the states of the header
 * comment, four inputs (FL, FR lag 0; RL, RR lag a + b; tracks 0, 1, 0,
 * 1), outputs in enum isd_fout order.  Fini it afterwards. */
enum isd_status isd_full_sim_model(const struct isd_full *car, struct isd_sim_model *md,
                                   struct isd_diag *dg) ISD_MUST_CHECK;

/* Its analyses (response per road on either track, modes without the
 * warp, peaks, rms with the exact wheelbase delay and the tracks'
 * coherence) are the one linear analysis over this model (lti.h), which
 * eliminates the warp through the model's invariant (W). */

/* Simulate the full car on a pair of tracks at speed V: the left wheels
 * on tr->left, the right ones on tr->right, the rear wheels delayed by
 * (a + b)/V (isd_full_sim_model, then isd_sim_run).  ISD_E_ARG for a
 * missing track; otherwise isd_sim_run's codes. */
enum isd_status isd_sim_full(const struct isd_full *car, const struct isd_tracks *tr, double V,
                             const struct isd_sim_opts *o, struct isd_run **out,
                             struct isd_diag *dg) ISD_MUST_CHECK;

#endif
