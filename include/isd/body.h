/* isd — one rigid body on N struts, assembled into the linear model form
 * of lti.h.  The half car, the full car, the six-motion vehicle and the
 * quarter car are coordinate descriptions handed to this one assembler.
 *
 * The body.  k body coordinates q (heave, pitch, roll, ...) that the
 * struts move, e extra coordinates (the vehicle's X, Y, yaw) that no force
 * acts on: they couple through the mass matrix only and their
 * accelerations may be outputs.  N corners (1..ISD_SIM_MAXIN); corner i
 * attaches its strut to the body at
 *     z_bi = sum_j J_ij q_j               (its kinematic row J_i, k entries)
 * and carries an unsprung mass mu_i on a tyre kt_i, ct_i over the road
 * z_ri, which it reads lag_i metres behind the front axle from road track
 * track_i.  The strut network (borrowed) gives the force
 *     G_i = k0 d_i + c0 d_i' + C_q x_qi + b_inf d_i'',  x_qi' = A_q x_qi + B_q d_i'
 * (isd_net_realize), d_i = z_bi - zu_i.  The generalised coordinates are
 * (q, zu_1..zu_N, extra); the mass matrix is the model's base matrix over
 * (q, extra) (couplings allowed), mu_i on the wheels, plus
 * sum_i b_inf,i g_i g_i^T with g_i = (J_i, -e_i, 0) the gradient of d_i.
 * It is solved once; the generalised forces are the strut forces (without
 * inertance) on the body and wheels and the tyre loads
 * P_i = kt_i delta_i + ct_i (zu_i' - z_ri') on the wheels, none on the
 * extra coordinates.
 *
 * States (relative coordinates, so that Bz = 0 and the model is
 * stationary under white road velocity):
 *     x = [d_1..d_N, delta_1..delta_N, q_1'..q_k', zu_1'..zu_N',
 *          strut states of corner 1, ..., corner N],
 * d_i = z_bi - zu_i (suspension deflection), delta_i = zu_i - z_ri (tyre
 * deflection); input k is corner k's road.
 *
 * Invariants (lti.h).  With N > k the attachments over-determine the body:
 * every s with J^T s = 0 gives sum_i s_i z_bi = 0, so
 *     sum_i s_i (d_i + delta_i) = -sum_i s_i z_ri        at all times.
 * Each independent s (a basis of the null space of J^T, largest entry 1,
 * first non-zero entry positive) is a row of md->L (s on the d and on the
 * delta states); its column of md->V0 is the static equilibrium
 * d_i = s_i / k0_i, delta_i = s_i / kt_i when every strut in s's support
 * has static stiffness, otherwise the unit vector on the deflection of a
 * strut without it (in s's support, not used by another column).  L V0 is
 * checked to be nonsingular.  The full car's is its warp, s = (1, -1, -1,
 * 1) in FL, FR, RL, RR order; the half and quarter cars have none.
 *
 * Outputs are asked for in a small description (struct isd_body_out): a
 * body position read from the attachments, sum_i w_i z_bi with
 * z_bi = d_i + delta_i + z_ri (exact for a rigid body; the model chooses
 * the weights, e.g. heave = the mean of the attachments weighted by the
 * axle distances), the acceleration of a body or extra coordinate, a
 * deflection, a dynamic tyre load.
 *
 * A new body model is one coordinate description.  A three-axle truck in
 * the pitch plane (heave zs, pitch theta nose-up; axles L1 and L2 behind
 * the first one, the centre of mass a behind the first axle):
 *     struct isd_body b = {.who = "truck", .k = 2, .e = 0, .N = 3};
 *     b.M[0] = ms; b.M[3] = Iy;                      (2 x 2, column-major)
 *     const double x[3] = {a, a - L1, a - L2}, lag[3] = {0, L1, L2};
 *     for (int i = 0; i < 3; ++i)
 *         b.corner[i] = (struct isd_body_corner){
 *             .J = {1, x[i]}, .mu = mu[i], .kt = kt[i], .ct = ct[i],
 *             .lag = lag[i], .track = 0, .strut = strut[i]};
 *     b.p = 2; b.out = outs; b.names = names; b.dims = dims;
 * with outs = {{ISD_BODY_ACC, 0}, {ISD_BODY_DEFL, 1}} (heave
 * acceleration, middle-axle deflection): one invariant, s proportional to
 * (L2 - L1, -L2, L1), the load the tandem axles share.  A motorcycle is
 * k = 2, N = 2 (J = (1, a) and (1, -b), lags 0 and a + b, one track), the
 * half car with its own data; a single-track trailer is k = 1, N = 1.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_BODY_H
#define ISD_ISD_BODY_H

#include <stddef.h>

#include "isd/diag.h"
#include "isd/lti.h"
#include "isd/network.h"
#include "isd/quarter.h"
#include "isd/status.h"
#include "isd/units.h"

#define ISD_BODY_MAXQ 8 /* body plus extra coordinates */

struct isd_body_corner {
	double J[ISD_BODY_MAXQ];     /* z_bi = sum_j J[j] q_j over the k body coordinates */
	double mu;                   /* unsprung mass, kg, > 0 */
	double kt;                   /* tyre stiffness, N/m, > 0 */
	double ct;                   /* tyre damping, N*s/m, >= 0 */
	double lag;                  /* m behind the front axle, >= 0 */
	unsigned track;              /* which road it reads (lti.h) */
	const struct isd_net *strut; /* borrowed */
};

enum isd_body_out_kind {
	ISD_BODY_POS,       /* sum_i w[i] z_bi: a body position from the attachments */
	ISD_BODY_ACC,       /* acceleration of body coordinate `index` */
	ISD_BODY_EXTRA_ACC, /* acceleration of extra coordinate `index` */
	ISD_BODY_DEFL,      /* suspension deflection d_i of corner `index` */
	ISD_BODY_TYRE,      /* dynamic tyre load P_i of corner `index` */
};

struct isd_body_out {
	enum isd_body_out_kind kind;
	size_t index;            /* coordinate or corner (not for ISD_BODY_POS) */
	double w[ISD_SIM_MAXIN]; /* ISD_BODY_POS: weight of each attachment */
};

struct isd_body {
	const char *who;                         /* the model, for messages ("half car") */
	size_t k;                                /* body coordinates, >= 1 */
	size_t e;                                /* extra (inertia-only) coordinates */
	double M[ISD_BODY_MAXQ * ISD_BODY_MAXQ]; /* base mass over (q, extra), leading dim k + e */
	size_t N;                                /* corners, 1..ISD_SIM_MAXIN */
	struct isd_body_corner corner[ISD_SIM_MAXIN];
	size_t p;                       /* outputs */
	const struct isd_body_out *out; /* p output descriptions (borrowed) */
	const char *const *names;       /* p names (borrowed, as the model's) */
	const struct isd_dim *dims;     /* p dimensions (borrowed) */
};

/* The model of the header comment, outputs in b->out's order, lags and
 * tracks of the corners, the invariants filled.  ISD_E_ARG for a
 * description out of range (naming b->who and the item), a body
 * coordinate no corner moves, ISD_E_NUMERIC for a singular mass matrix or
 * invariants without independent equilibria, and the errors of
 * isd_net_realize.  On failure *md is empty.  Fini it. */
enum isd_status isd_body_sim_model(const struct isd_body *b, struct isd_sim_model *md,
                                   struct isd_diag *dg) ISD_MUST_CHECK;

/* The quarter car as a body with one coordinate (heave) on one corner:
 * outputs zs (from the attachment), acc, defl, tyre (enum isd_qbout).  An
 * independent check of the assembler against the quarter car's transfer
 * functions (quarter.h). */
enum isd_qbout { ISD_QBOUT_ZS, ISD_QBOUT_ACC, ISD_QBOUT_DEFL, ISD_QBOUT_TYRE, ISD_QBOUT_N };
enum isd_status isd_quarter_body_model(const struct isd_quarter *car, struct isd_sim_model *md,
                                       struct isd_diag *dg) ISD_MUST_CHECK;

#endif
