/* isd — the quarter-car model with a strut network (PHYSICS.md §1.3-1.4).
 *
 *     ms zs'' = -F,   mu zu'' = F - P,   F = strut force (Q(s) times zs' - zu'),
 *     P = kt (zu - zr) + ct (zu' - zr')   (dynamic tyre load)
 *
 * With K(s) = s Q(s) = Kn/Kd and T(s) = kt + ct s, the characteristic
 * polynomial and the responses per unit road displacement zr are
 *     Delta = ms mu s^4 Kd + (ms + mu) s^2 Kn + ms s^2 T Kd + T Kn
 *     zs   = T Kn / Delta                     [m/m]
 *     zu   = T (ms s^2 Kd + Kn) / Delta       [m/m]
 *     acc  = s^2 T Kn / Delta                 [1/s^2]   (zs'')
 *     defl = -ms s^2 T Kd / Delta             [m/m]     (zs - zu)
 *     tyre = -s^2 T (ms mu s^2 Kd + (ms + mu) Kn) / Delta   [N/m]
 * and per unit road velocity w = zr' each is divided by s.  All quantities
 * SI.  The car borrows the strut: the caller keeps it alive.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_QUARTER_H
#define ISD_ISD_QUARTER_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/freqgrid.h"
#include "isd/h2.h"
#include "isd/linalg.h"
#include "isd/lti.h"
#include "isd/network.h"
#include "isd/poly.h"
#include "isd/road.h"
#include "isd/sim.h"
#include "isd/status.h"
#include "isd/table.h"

struct isd_quarter {
	double ms;             /* sprung (body) mass, kg */
	double mu;             /* unsprung (wheel) mass, kg */
	double kt;             /* tyre stiffness, N/m */
	double ct;             /* tyre damping, N*s/m (0 allowed) */
	struct isd_net *strut; /* strut network (borrowed) */
};

enum isd_qout {
	ISD_QOUT_ZS,   /* body displacement */
	ISD_QOUT_ZU,   /* wheel displacement */
	ISD_QOUT_ACC,  /* body acceleration */
	ISD_QOUT_DEFL, /* suspension deflection zs - zu */
	ISD_QOUT_TYRE, /* dynamic tyre load */
	ISD_QOUT_N,
};
/* "zs", "zu", "acc", "defl", "tyre". */
const char *isd_qout_name(enum isd_qout o);

enum isd_road_input {
	ISD_ROAD_DISP, /* input zr [m] */
	ISD_ROAD_VEL,  /* input zr' [m/s] */
};

/* Parameter check: masses and kt positive and finite, ct >= 0 and finite,
 * a strut present.  ISD_E_ARG naming the parameter. */
enum isd_status isd_quarter_check(const struct isd_quarter *car,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

/* The polynomials of the header comment. */
struct isd_quarter_tf {
	struct isd_poly Kn, Kd;          /* strut K = s Q = Kn/Kd, normalised (Kd monic) */
	struct isd_poly T;               /* kt + ct s */
	struct isd_poly delta;           /* Delta(s) */
	struct isd_poly num[ISD_QOUT_N]; /* per unit road displacement: num / Delta */
};
enum isd_status isd_quarter_tf(const struct isd_quarter *car, struct isd_quarter_tf *tf,
                               struct isd_diag *dg) ISD_MUST_CHECK;
/* One output as a normalised rational function per unit road displacement
 * or velocity (common factors with Delta cancelled). */
enum isd_status isd_quarter_tf_out(const struct isd_quarter_tf *tf, enum isd_qout o,
                                   enum isd_road_input in, struct isd_rat *out,
                                   struct isd_diag *dg) ISD_MUST_CHECK;

/* The physical model, road-velocity input, outputs in enum isd_qout order;
 * states [zr, zs, zs', zu, zu', strut states] (zr' = w).  The strut's
 * high-frequency inertance b_inf couples the masses in the mass matrix
 * [[ms + b_inf, -b_inf], [-b_inf, mu + b_inf]].  It is not minimal: zr is a
 * pure integrator that the relative outputs do not see, and a strut without
 * static stiffness leaves an unexcited drift (see isd_quarter_ss).  Built
 * from the same equations in relative coordinates [zs - zu, zu - zr, zs',
 * zu', strut states], which the RMS and minimal realisations use. */
enum isd_status isd_quarter_ss_physical(const struct isd_quarter *car, struct isd_ss *ss,
                                        struct isd_diag *dg) ISD_MUST_CHECK;
/* A minimal realisation from road displacement or road velocity to the
 * outputs outs[0..nout).  The order is the McMillan degree of the
 * polynomial transfer vector (common factors of Delta and every numerator
 * removed); the physical model is reduced by isd_ss_minreal, and if its
 * rank decisions give another order (a nearly uncontrollable mode next to
 * an exactly uncontrollable one) the cancelled transfer vector is realised
 * in controller form instead.  With a displacement input an output with a
 * direct term per unit road velocity (the tyre load when ct > 0; the
 * acceleration when ct > 0 and the strut has an inerter across it) has no
 * state-space form: ISD_E_NUMERIC.  ss must be empty; fini it afterwards. */
enum isd_status isd_quarter_ss(const struct isd_quarter *car, enum isd_road_input in,
                               const enum isd_qout *outs, size_t nout, struct isd_ss *ss,
                               struct isd_diag *dg) ISD_MUST_CHECK;

/* Stability of the car: the Routh test on Delta after cancelling the factors
 * common to Delta and every output (which no road input excites), and the
 * eigenvalues of the minimal realisation; the two must agree. */
struct isd_quarter_stab {
	enum isd_stab verdict;
	double max_re;    /* largest real part of a pole, 1/s */
	char reason[192]; /* "" when stable; else in words */
};
enum isd_status isd_quarter_stability(const struct isd_quarter *car, struct isd_quarter_stab *out,
                                      struct isd_diag *dg) ISD_MUST_CHECK;
/* Delta without the factors common to it and the zs, zu and defl
 * numerators: its roots are the poles of every response. */
enum isd_status isd_quarter_pole_poly(const struct isd_quarter *car, struct isd_poly *G,
                                      struct isd_diag *dg) ISD_MUST_CHECK;

/* RMS measures under white road velocity of two-sided PSD 4 pi^2 kappa V
 * (PHYSICS.md §1.4): J = 2 pi sqrt(V kappa) ||T||_2 with T from road
 * velocity.  J1 body acceleration [m/s^2], J3 dynamic tyre load [N], J5
 * suspension deflection [m], and with a weighting aw, the weighted body
 * acceleration 2 pi sqrt(V kappa) ||W T1||_2 [m/s^2] (band-limited W). */
enum isd_rms_measure { ISD_RMS_J1, ISD_RMS_J3, ISD_RMS_J5, ISD_RMS_AW, ISD_RMS_N };
struct isd_rms {
	double J[ISD_RMS_N];          /* finite, or INFINITY with a reason; J[ISD_RMS_AW]
	                                 is NAN when no weighting was asked for */
	char reason[ISD_RMS_N][160];  /* "" when finite */
	enum isd_weighting weighting; /* the weighting used for aw */
};
/* Fast path: Åström's recursion on the polynomials.  V [m/s] > 0, kappa
 * [m^3/cycle] > 0.  ISD_E_ARG for bad parameters. */
enum isd_status isd_quarter_rms(const struct isd_quarter *car, double V, double kappa,
                                enum isd_weighting weighting, struct isd_rms *out,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* The same measures through Lyapunov equations on minimal realisations of
 * the physical model (and the weighting cascaded in state space). */
enum isd_status isd_quarter_rms_lyapunov(const struct isd_quarter *car, double V, double kappa,
                                         enum isd_weighting weighting, struct isd_rms *out,
                                         struct isd_diag *dg) ISD_MUST_CHECK;

/* ---- frequency response (src/core/quarter_freq.c) ---- */

/* Magnitude and phase of every output per unit road displacement at the
 * frequencies w[0..n) [rad/s, finite, >= 0]: mag[o][i], phase[o][i] (either
 * may be NULL to skip).  Phase in radians, H(jw) = |H| e^(j phase), so a
 * lagging output has a negative phase; unwrapped along the given order of
 * frequencies, starting in (-pi, pi].  1/Delta once a point for all the
 * outputs asked for, Horner's rule on the even and odd parts of each
 * polynomial, the phase from its increments between points; no allocation. */
enum isd_status isd_quarter_freq(const struct isd_quarter_tf *tf, const double *w, size_t n,
                                 double *const mag[ISD_QOUT_N], double *const phase[ISD_QOUT_N],
                                 struct isd_diag *dg) ISD_MUST_CHECK;
/* The response as a table with columns w [rad/s], f [rad/s shown in Hz],
 * then for each output <out> (magnitude per unit road displacement: zs, zu,
 * defl dimensionless, acc 1/s^2, tyre N/m) and <out>_phase [rad shown in
 * deg], then the road-velocity gains acc_v [1/s], defl_v [s], tyre_v
 * [N*s/m].  *out is a new table (isd_table_free). */
enum isd_status isd_quarter_response(const struct isd_quarter *car, const double *w, size_t n,
                                     struct isd_table **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* The same with only the outputs o where want[o] (want NULL: all), their
 * phases, and the road-velocity gains of those of acc, defl, tyre asked
 * for; the others are not computed. */
enum isd_status isd_quarter_response_of(const struct isd_quarter *car, const double *w, size_t n,
                                        const bool want[ISD_QOUT_N], struct isd_table **out,
                                        struct isd_diag *dg) ISD_MUST_CHECK;

/* ---- modes and resonance peaks (src/core/quarter_modes.c) ---- */

/* Modes sorted: oscillatory pairs by wn, then real poles by wn.  v needs
 * room for the model order (at most ISD_POLY_MAXDEG); *n gets the count. */
enum isd_status isd_quarter_poles(const struct isd_quarter *car, struct isd_mode *v, size_t cap,
                                  size_t *n, struct isd_diag *dg) ISD_MUST_CHECK;
/* Table: kind ("oscillatory" / "real"), w [rad/s] (natural frequency, for a
 * real pole its magnitude), f [Hz], zeta, wd [rad/s] (damped frequency, 0
 * for real poles), sigma [1/s] (real part). */
enum isd_status isd_quarter_modes(const struct isd_quarter *car, struct isd_table **out,
                                  struct isd_diag *dg) ISD_MUST_CHECK;
/* Resonance peaks: local maxima in w > 0 of |output / zr|.  |H(jw)|^2 =
 * P(w^2)/R(w^2) with real polynomials P, R; maxima are sign changes of
 * P'R - PR' found on a log grid (ISD_PEAK_GRID points per decade from 1e-3
 * times the smallest to 1e3 times the largest pole magnitude, plus the
 * damped frequencies of the poles) and refined by bisection to
 * ISD_PEAK_RTOL relative in w. */
#define ISD_PEAK_GRID 400
#define ISD_PEAK_RTOL 1e-12
enum isd_status isd_quarter_peaks(const struct isd_quarter *car, enum isd_qout o,
                                  struct isd_peak *v, size_t cap, size_t *n,
                                  struct isd_diag *dg) ISD_MUST_CHECK;
/* Table: w [rad/s], f [Hz], gain (output's unit per metre). */
enum isd_status isd_quarter_peaks_table(const struct isd_quarter *car, enum isd_qout o,
                                        struct isd_table **out, struct isd_diag *dg) ISD_MUST_CHECK;

/* ---- linear model form and simulation (src/core/quarter_sim.c) ---- */

/* The quarter car in the one linear model form (lti.h): the physical model of
 * isd_quarter_ss_physical (states zr, zs, zs', zu, zu', strut states; road
 * velocity input into Bw and Dw), one input, outputs zs, zu, acc, defl,
 * tyre in enum isd_qout order.  The strut's realisation (isd_net_realize)
 * handles networks with massless internal nodes exactly. */
enum isd_status isd_quarter_sim_model(const struct isd_quarter *car, struct isd_sim_model *md,
                                      struct isd_diag *dg) ISD_MUST_CHECK;

/* Thin wrapper: build the model, simulate it on one road (sim.h), free
 * the model. */
enum isd_status isd_sim_quarter(const struct isd_quarter *car, const struct isd_road *road,
                                double V, const struct isd_sim_opts *o, struct isd_run **out,
                                struct isd_diag *dg) ISD_MUST_CHECK;

#endif
