/* isd — the ISD full-vehicle paper's vehicle model (Li, Li & Shang 2021,
 * "Dynamic Characteristics Analysis of ISD Suspension System under
 * Different Working Conditions", Mathematics 9, 1345, section 2): body
 * with six motions (longitudinal X, lateral Y, heave zs, roll phi, pitch
 * theta, yaw psi), four unsprung masses, a network at each corner, and the
 * paper's roads (section 3).
 *
 * Corners in the paper's numbering: 1, 2 front, 3, 4 rear, 1 and 4 on one
 * side (the paper's zs1 = zs - a theta - d phi, zs4 = zs + e theta - d phi).
 * Here 1 = front-left, 2 = front-right, 3 = rear-right, 4 = rear-left; in
 * full.h's order (FL, FR, RL, RR) that is 1, 2, 4, 3.  Arrays mu, kt, ct,
 * strut and the outputs defl1..4, tyre1..4 follow the paper's numbering.
 *
 * Conventions as full.h: x forward, y left, z up; pitch theta nose-up
 * positive, roll phi right side down positive, yaw psi to the left
 * (right-handed about z).  The body's centre of mass is a behind the
 * front axle and e ahead of the rear one, the wheels d to either side:
 *     z_bi = zs + x_i theta + y_i phi,
 *     x = (a, a, -e, -e),  y = (d, -d, -d, d)          (corners 1..4).
 *
 * Kinetic energy (small motions; the linear part of the paper's matrix A).
 * The vehicle's reference point R (the vehicle's centre of mass on the
 * roll axis) lies H below the body's centre of mass and Ls behind it; the
 * frame (X, Y, psi) carries the whole vehicle (mass m, yaw inertia I about
 * R), the body rotates about R, and the body's centre of mass moves by
 *     dx = X - H theta,  dy = Y + Ls psi - H phi,  dz = zs.
 * With the body's inertia tensor J = [[Ix, 0, -Ixz], [0, Iy, 0],
 * [-Ixz, 0, Iz]] at its centre of mass and, R being the vehicle's centre
 * of mass, no first moment of the horizontal motion about R:
 *     2T = m (X'^2 + Y'^2) + I psi'^2 + ms zs'^2 + (Ix + ms H^2) phi'^2
 *          + (Iy + ms H^2) theta'^2 - 2 ms H (X' theta' + Y' phi')
 *          - 2 (Ixz + ms H Ls) phi' psi' + sum mu_i zui'^2,
 * so the mass matrix in q = (zs, theta, phi, zu1..zu4, X, Y, psi) is
 *     M = diag(ms, Iy + ms H^2, Ix + ms H^2, mu_1..4, m, m, I)
 *         + the couplings  M[X, theta] = M[Y, phi] = -ms H,
 *                          M[psi, phi] = -(Ixz + ms H Ls)
 *         + sum b_i d_i d_i^T  (strut inertance, d_i = [1, x_i, y_i, -e_i, 0, 0, 0]).
 * (The paper's printed a65 = I + ... sits in the pitch column and is
 * taken here as the yaw diagonal a66 = I.)
 *
 * Two readings of Ls.  The paper puts its origin O at the body's centre
 * of mass and measures a and e from "the centroid" (Table 1), yet its
 * heave equation ms (zs'' - Ls theta'') = FZ (its theta is nose-down) and
 * its a55 = Iy + ms H^2 + ms Ls^2 hold only if zs is measured at R, and
 * its corner heights zs -/+ a theta then measure a and e from R too.
 * Both describe one rigid body from two points (zs_at):
 *   ISD_ZS_AT_BODY (default): zs at the body's centre of mass, the axles
 *     a ahead of and e behind it; Ls enters only the horizontal offset of
 *     the centre of mass (the yaw coupling Ixz + ms H Ls); M as above.
 *   ISD_ZS_AT_R: zs at R, the axles a ahead of and e behind R, the body's
 *     centre of mass at x = Ls, so its heave is zs + Ls theta (nose-up
 *     theta) and 2T gains ms (2 Ls zs' theta' + Ls^2 theta'^2):
 *         M[zs, theta] = ms Ls,  M[theta, theta] = Iy + ms H^2 + ms Ls^2
 *     (the paper's -ms Ls and a55 with its nose-down theta).  The outputs
 *     zs and acc are R's (the paper's centroid acceleration zs''); pitch,
 *     roll, deflections and tyre loads keep their form (the corner
 *     kinematics are measured from the point zs is).  The body's centre of
 *     mass is then a - Ls behind the front axle and e + Ls ahead of the
 *     rear one (the static shares of the check use these; it must lie
 *     between the axles).
 * So ISD_ZS_AT_R with a, e is ISD_ZS_AT_BODY with a - Ls, e + Ls, its zs
 * moved by -Ls theta; with Ls = 0 the readings are one model.  The
 * default keeps the paper's stated geometry.  Generalised forces: strut forces F_i on the body
 * (-F_i on zs, -x_i F_i on theta, -y_i F_i on phi) and on the wheels, tyre
 * loads on the wheels; none on X, Y, psi: in straight running without
 * steering, tyre lateral or longitudinal forces, the longitudinal, lateral
 * and yaw motions are driven only through the inertia coupling, and with
 * the vehicle starting at rest their momenta stay zero:
 *     m X' = ms H theta',  m Y' = ms H phi',  I psi' = (Ixz + ms H Ls) phi'.
 * (m Y'' is the paper's m (u' + v w): the inertial lateral acceleration,
 * u' in the yawing frame plus the forward speed times the yaw rate.)
 * So q'' = M^-1 f (the paper's X' = A^-1 B) with f zero in the X, Y, psi
 * rows; X, Y, psi are not states (their positions feed no force) and the
 * outputs yaw, yaw_acc, lat_acc, lon_acc are read from the rows of M^-1.
 * Yaw is (Ixz + ms H Ls)/I times roll, and identical left and right roads
 * give no roll and no yaw.  With Ixz = H = Ls = 0 the model is full.h's.
 * Iz enters only the inertia check (the quadratic terms of the paper that
 * hold Iz vanish for small motions; I must hold the body's Iz).
 *
 * State space as full.h in the paper's corner order: x = [d_1..d_4,
 * delta_1..delta_4, zs', theta', phi', zu1'..zu4', strut states], inputs
 * 1..4 the corners' road (lags 0, 0, a + e, a + e; tracks 0, 1, 1, 0:
 * corners 1 and 4 on the left road, 2 and 3 on the right, which
 * isd_sim_vehicle_corners replaces by 0..3, a road per corner).  Built by
 * the rigid-body assembler (body.h) with X, Y, psi its extra coordinates.
 * All SI.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_VEHICLE_H
#define ISD_ISD_VEHICLE_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/full.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/status.h"
#include "isd/table.h"
#include "isd/tracks.h"

/* Where the heave zs is measured, and the axle distances a and e from
 * (header comment, "Two readings of Ls"). */
enum isd_zs_at {
	ISD_ZS_AT_BODY, /* the body's centre of mass (Table 1, Figure 3's origin O) */
	ISD_ZS_AT_R,    /* the vehicle's reference point R (the paper's equations) */
};
/* "body", "R". */
const char *isd_zs_at_name(enum isd_zs_at z);

/* Parameters named as the paper's Table 1 (SI). */
struct isd_vehicle {
	double m;                 /* vehicle mass, kg (should be ms + sum mu) */
	double ms;                /* body (sprung) mass, kg */
	double mu[4];             /* unsprung masses, kg (corners 1..4) */
	double Ix, Iy, Iz;        /* body roll, pitch, yaw inertia at its centre of mass, kg*m^2 */
	double I;                 /* vehicle yaw inertia about R, kg*m^2 */
	double Ixz;               /* body product of inertia, kg*m^2 */
	double H;                 /* body centre of mass above the roll centre, m (>= 0) */
	double Ls;                /* vehicle centre of mass to body centre of mass, m */
	double a, e;              /* body centre of mass to front / rear axle, m */
	double d;                 /* half tread, m */
	double kt[4];             /* tyre stiffness, N/m */
	double ct[4];             /* tyre damping, N*s/m (0 allowed; the paper has none) */
	struct isd_net *strut[4]; /* strut networks (borrowed) */
	enum isd_zs_at zs_at;     /* where zs, a and e are measured (0: the body) */
};

enum isd_vout {
	ISD_VOUT_ZS,        /* heave where zs is measured (zs_at), m */
	ISD_VOUT_ACC,       /* heave acceleration, m/s^2 */
	ISD_VOUT_PITCH,     /* rad, nose-up positive */
	ISD_VOUT_ROLL,      /* rad, right side down positive */
	ISD_VOUT_PITCH_ACC, /* rad/s^2 */
	ISD_VOUT_ROLL_ACC,  /* rad/s^2 */
	ISD_VOUT_DEFL1,     /* suspension deflections z_bi - zui, m, corners 1..4 */
	ISD_VOUT_DEFL2,
	ISD_VOUT_DEFL3,
	ISD_VOUT_DEFL4,
	ISD_VOUT_TYRE1, /* dynamic tyre loads, N, corners 1..4 */
	ISD_VOUT_TYRE2,
	ISD_VOUT_TYRE3,
	ISD_VOUT_TYRE4,
	ISD_VOUT_YAW,     /* rad (left positive) */
	ISD_VOUT_YAW_ACC, /* rad/s^2 */
	ISD_VOUT_LAT_ACC, /* lateral acceleration of R, m/s^2 (left positive) */
	ISD_VOUT_LON_ACC, /* longitudinal acceleration of R, m/s^2 */
	ISD_VOUT_N,
};
/* full.h's names, then "yaw", "yaw_acc", "lat_acc", "lon_acc". */
const char *isd_vout_name(enum isd_vout o);

/* Static sag above this is warned about [m]. */
#define ISD_VEHICLE_SAG_WARN  0.15
/* Relative mismatch of m and ms + sum mu that is warned about. */
#define ISD_VEHICLE_MASS_RTOL 1e-6
#define ISD_VEHICLE_MAXWARN   8

/* What isd_vehicle_check found short of a refusal. */
struct isd_vehicle_report {
	double mass_sum;    /* ms + sum mu, kg */
	double sag[4];      /* static sag per corner, m (INFINITY without static stiffness) */
	double k_static[4]; /* static stiffness of each strut, N/m */
	double roll_eff;    /* roll inertia left to the body, kg*m^2 (see the check) */
	size_t nwarn;
	char warn[ISD_VEHICLE_MAXWARN][200];
};

/* Check the data.  Refused (ISD_E_ARG, naming the parameter): a mass,
 * inertia (Ix, Iy, Iz, I), a, e, d or kt not positive and finite, H < 0,
 * Ls or Ixz not finite, ct < 0, a missing strut, an unknown zs_at, with
 * ISD_ZS_AT_R a body centre of mass not between the axles (Ls not in
 * (-e, a)); an indefinite body
 * inertia tensor, with the message
 *   "vehicle: the body inertia is indefinite: Ix Iz < Ixz^2 (Ix = 521
 *    kg*m^2, Iz = 2120 kg*m^2, Ixz = 1165 kg*m^2)";
 * a mass matrix M (header comment) that is not positive definite
 * (Cholesky), naming Ix, I, Ixz, H, Ls, m.  Warned in rep (may be NULL):
 * m != ms + sum mu (relative ISD_VEHICLE_MASS_RTOL: m only weighs the
 * longitudinal and lateral motions, so a mismatch is a data error but not
 * a contradiction; the model uses m as given), I < Iz, a static sag above
 * ISD_VEHICLE_SAG_WARN (gravity is left out of the linear model: the sag
 * does not change the dynamics but shows a strut that could not carry the
 * car).  Body shares: ms e/(2 (a + e)) at a front corner, ms a/(2 (a + e))
 * at a rear one (ISD_ZS_AT_R: e + Ls and a - Ls), g = 9.80665 m/s^2.  rep->roll_eff is the roll inertia
 * left to the body once the free lateral and yaw motions take their share
 * (the Schur complement of M),
 *     Ix + ms H^2 - (ms H)^2/m - (Ixz + ms H Ls)^2/I,
 * negative for the printed Table 1 (about -53 kg*m^2: a roll mode that
 * grows exponentially), 516 kg*m^2 for the corrected set.  rep->roll_eff
 * and rep->mass_sum are filled once the parameters are finite, also when
 * the inertia is refused; the rest of rep only on success. */
enum isd_status isd_vehicle_check(const struct isd_vehicle *v, struct isd_vehicle_report *rep,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

/* The paper's Table 1 with its two-stage ISD struts, k1 || c1 in series
 * with k2 || b || c2 (isd = true), or the passive struts k1 || c1 (isd =
 * false), made here (*v owns one reference to each strut: release with
 * isd_vehicle_fini).  corrected = false: the data as printed (refused by
 * isd_vehicle_check: Ix Iz < Ixz^2).  corrected = true:
 *   Ixz = 116.5 kg*m^2 instead of 1165 (taken as a misplaced decimal point:
 *       a product of inertia a fifth of Ix is typical of a passenger car,
 *       and 1165 makes the body's inertia indefinite);
 *   m = ms + sum mu = 1662 kg instead of 1500 (the printed m is less than
 *       its parts).
 * Everything else as printed, no tyre damping.  The printed struts keep
 * their large static sag (warned by the check).  ISD_E_NOMEM. */
enum isd_status isd_vehicle_paper_data(struct isd_vehicle *v, bool corrected, bool isd,
                                       struct isd_diag *dg) ISD_MUST_CHECK;
/* Drop the strut references of isd_vehicle_paper_data (NULL-safe). */
void isd_vehicle_fini(struct isd_vehicle *v);

/* The same car as full.h's (corners permuted, b = e, track = 2 d, struts
 * borrowed), ignoring m, I, Iz, Ixz, H, Ls; with ISD_ZS_AT_R the axles are
 * placed from the body's centre of mass (a - Ls, e + Ls), so that heave
 * and pitch are the same body's (full.h's zs is at its centre of mass). */
void isd_vehicle_to_full(const struct isd_vehicle *v, struct isd_full *car);

/* The model in the simulation form (sim.h, header comment), outputs in
 * enum isd_vout order; refused data as isd_vehicle_check.  Fini it. */
enum isd_status isd_vehicle_sim_model(const struct isd_vehicle *v, struct isd_sim_model *md,
                                      struct isd_diag *dg) ISD_MUST_CHECK;

/* Its analyses are the one linear analysis over this model (lti.h). */

/* Simulate on a pair of tracks (corners 1, 4 on tr->left; 2, 3 on
 * tr->right), rear corners delayed by (a + e)/V. */
enum isd_status isd_sim_vehicle(const struct isd_vehicle *v, const struct isd_tracks *tr, double V,
                                const struct isd_sim_opts *o, struct isd_run **out,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* The same with one road per corner (1..4), the rear ones still delayed
 * by (a + e)/V (isd_paper_roads builds such a set). */
enum isd_status isd_sim_vehicle_corners(const struct isd_vehicle *v,
                                        struct isd_road *const roads[4], double V,
                                        const struct isd_sim_opts *o, struct isd_run **out,
                                        struct isd_diag *dg) ISD_MUST_CHECK;

/* ---- the paper's roads (section 3) ----
 * Fitting periodic excitation (3.1), a road in time under the front wheel:
 *     z(t) = A1 sin(w1 t) + A2 sin(w2 t),  A1 = A2 = 0.03 m,  w1 = 7.9,
 *     w2 = 20.3 + 10 = 30.3,
 * the paper's "Hz" read as rad/s (default: 1.26 and 4.82 Hz, body and
 * wheel-hop range; at 7.9 and 30.3 Hz a 3 cm road would accelerate the
 * wheel at about 1000 m/s^2), or literally as Hz (hz = true).  The rear
 * wheels see the front's road delayed by (a + e)/V (default), or,
 * literally (phase = true), A1 sin(w1 t + dt) + A2 sin(w2 t + dt) with
 * dt = (a + e)/V added to the argument in radians (the paper prints
 * (a + b)/v, b being its inertance symbol: taken as e).
 * Consecutive speed-control humps (3.2): isd_road_humps(A, l1, l2, L,
 * count, 0) with A = 0.015 m, l1 = l2 = 0.5 m, L = 6 m and count = 3 (the
 * paper gives no count), in space, the rear delayed by (a + e)/V (the
 * paper's rear formula advances the front's square wave by (a + b)/v
 * inside the front's windows; only the delay is physical and offered).
 * Coupled excitation (3.3): the sum of the two (the paper's front input
 * x_r + x_l during a set of humps and x_l between them is that sum).
 * Left and right: identical tracks give no roll and no yaw (the paper
 * reports both, so its tracks differ, but it does not say how).
 *   ISD_PSIDE_LEFT (default): the road under the left wheels (1, 4), the
 *       right track flat: a one-sided unevenness or speed cushion;
 *   ISD_PSIDE_BOTH: the same road under both tracks (literal; no roll);
 *   ISD_PSIDE_SHIFT: the right track is the left one `shift` metres
 *       further along the road (reached shift/V later). */
enum isd_paper_kind { ISD_PAPER_PERIODIC, ISD_PAPER_HUMPS, ISD_PAPER_COUPLED };
enum isd_paper_side { ISD_PSIDE_LEFT, ISD_PSIDE_BOTH, ISD_PSIDE_SHIFT };
struct isd_paper_road {
	double A1, A2, w1, w2; /* m, m, rad/s (Hz when hz) */
	bool hz;               /* literal: w1, w2 in Hz */
	bool phase;            /* literal: the rear delay as a phase */
	double A, l1, l2, L;   /* humps: m */
	long count;            /* humps in a set */
	enum isd_paper_side side;
	double shift; /* ISD_PSIDE_SHIFT: m, >= 0 */
};
/* The defaults above (side LEFT, shift 0). */
void isd_paper_road_init(struct isd_paper_road *p);
/* "periodic", "humps", "coupled". */
const char *isd_paper_kind_name(enum isd_paper_kind k);
/* The four corner roads (1..4) for isd_sim_vehicle_corners at speed V > 0
 * for a vehicle with wheelbase wb = a + e > 0: roads[i] gets a new
 * reference (unref each; on failure all are NULL).  A rear road that the
 * model will delay by wb/V is built ahead by as much where the literal
 * phase reading asks for no delay (sines continue before t = 0, so this
 * is exact).  ISD_E_ARG naming the parameter, ISD_E_NOMEM. */
enum isd_status isd_paper_roads(const struct isd_paper_road *p, enum isd_paper_kind kind, double wb,
                                double V, struct isd_road *roads[4],
                                struct isd_diag *dg) ISD_MUST_CHECK;

#endif
