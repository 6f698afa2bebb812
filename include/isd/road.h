/* isd — road inputs: height under a wheel as a function of distance or time.
 *
 * A road is an immutable, reference-counted value.  Constructors return a
 * road with one reference; isd_road_add() and isd_road_scale() take their
 * own references to their operands (the caller keeps its own);
 * isd_road_unref() drops one (NULL-safe) and frees the road at zero.
 *
 * Every road lives in a domain: ISD_ROAD_SPACE (height [m] against distance
 * x [m] travelled), ISD_ROAD_TIME (height [m] against time t [s]), or, for
 * a sum of the two, ISD_ROAD_MIXED.  Evaluation is always in time at a
 * speed V [m/s]: a space road is read at x = V t.  To read a space road
 * against distance, pass V = 1 and t = x (then slopes are d/dx).
 *
 * A vehicle's axles see the same road: the axle a distance l behind the
 * front one sees z(t - l/V) exactly (isd_sim_* and isd_half_* apply the
 * delay).  Before its start (x < 0 or t < 0) a road has the height of its
 * definition there: 0 for steps, bumps and humps, the sine or harmonic
 * series continued for sines and iso8608, and the profile's rule for a
 * profile.  A vehicle starts at rest in equilibrium on height 0.
 *
 * Between its breaks (isd_road_breaks) a road is smooth; on each smooth
 * piece its height is c0 + c1 (t - t0) plus a sum of sinusoids
 * (isd_road_piece), which is what the exact reference solution uses.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_ROAD_H
#define ISD_ISD_ROAD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "isd/diag.h"
#include "isd/status.h"

enum isd_road_domain {
	ISD_ROAD_SPACE = 1, /* height against distance [m] */
	ISD_ROAD_TIME = 2,  /* height against time [s] */
	ISD_ROAD_MIXED = 3, /* a sum of space and time roads */
};

enum isd_road_kind {
	ISD_ROAD_K_STEP,
	ISD_ROAD_K_BUMP,
	ISD_ROAD_K_SINES,
	ISD_ROAD_K_HUMPS,
	ISD_ROAD_K_ISO8608,
	ISD_ROAD_K_PROFILE,
	ISD_ROAD_K_SUM,
	ISD_ROAD_K_SCALE,
};

/* What a profile is outside its first and last point. */
enum isd_road_outside {
	ISD_ROAD_HOLD, /* the end heights continue (no jump at the ends) */
	ISD_ROAD_ZERO, /* height 0 (a jump at an end whose height is not 0) */
};

struct isd_road;

/* Limits that keep sizes honest (far above any sensible road). */
#define ISD_ROAD_MAXTERMS 100000  /* sinusoids in one road (sines, iso8608, sums) */
#define ISD_ROAD_MAXPOINTS 10000000 /* points of a profile */
#define ISD_ROAD_MAXDEPTH 256     /* nesting of sums and scalings */

/* ---- constructors: *out gets a new road with one reference ----
 * All return ISD_E_ARG naming the parameter for a value out of range or not
 * finite, ISD_E_NOMEM. */

/* Height h [m] from `at` on (at in m or s by domain): z = 0 before, h after. */
enum isd_status isd_road_step(double h, double at, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* A cosine bump of height h [m] and length len > 0 (m or s) starting at `at`:
 *     z = h/2 (1 - cos(2 pi (x - at) / len))  for at <= x <= at + len, else 0,
 * so height and slope are continuous and the curvature jumps at both ends. */
enum isd_status isd_road_bump(double h, double len, double at, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* z = amp sin(2 pi f x): f > 0 in Hz (time) or cycles/m (space). */
enum isd_status isd_road_sine(double amp, double f, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* The same in space, given the wavelength lambda > 0 [m] (f = 1/lambda). */
enum isd_status isd_road_sine_wavelength(double amp, double lambda, struct isd_road **out,
                                         struct isd_diag *dg) ISD_MUST_CHECK;
/* z = sum of amp[i] sin(2 pi f[i] x + phase[i]) for i < n (phase may be
 * NULL: all 0; radians).  1 <= n <= ISD_ROAD_MAXTERMS; f[i] > 0. */
enum isd_status isd_road_sines(const double *amp, const double *f, const double *phase, size_t n,
                               enum isd_road_domain dom, struct isd_road **out,
                               struct isd_diag *dg) ISD_MUST_CHECK;

/* Consecutive speed-control humps, the ISD full-vehicle paper's §3.2 (Li,
 * Li & Shang 2021): sets of `count` rectangular humps of height A [m] and
 * width l1 [m], separated within a set by l2 [m] of flat road, the sets
 * following each other every count (l1 + l2) + L metres, the first hump
 * starting at `at` [m]:
 *     x' = x - at,  P = count (l1 + l2) + L,  r = x' mod P,
 *     z = A  when x' >= 0, r < count (l1 + l2) and (r mod (l1 + l2)) < l1,
 *     z = 0  otherwise.
 * The paper writes the front input as A/2 (square(2 pi v t/(l1 + l2),
 * 100 l1/(l1 + l2)) + 1) during a set (N (T1 + T2) <= t < N (T1 + T2) + T1)
 * and 0 between sets, T2 = L/v.  Its text gives neither the number of humps
 * in a set nor T1; reading T1 = count (l1 + l2)/v, our formula is the
 * paper's whenever L is a multiple of l1 + l2 (its values: 6 m and 0.5 +
 * 0.5 m) and otherwise restarts the square wave at each set, so that every
 * set is whole.  Heights jump at every hump edge.
 * A finite and nonzero; l1, l2 > 0; L >= 0; count >= 1. */
enum isd_status isd_road_humps(double A, double l1, double l2, double L, long count, double at,
                               struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;

/* ISO 8608 random road (PHYSICS.md §4) by harmonic superposition:
 *     z(x) = sum_i A_i cos(2 pi n_i x + phi_i),  A_i = sqrt(2 Gd(n_i) dn_i),
 *     Gd(n) = Gd(n0) (n / n0)^-2,  n0 = 0.1 cycles/m  (one-sided PSD, m^3),
 * with N bins geometrically spaced over [n_min, n_max] cycles/m, n_i the
 * geometric centre of bin i and dn_i its width, and phi_i uniform in
 * [0, 2 pi) from a local generator seeded by `seed` (the same seed gives the
 * same road on every platform).  Since n_i^2 = n_lo n_hi, Gd(n_i) dn_i is
 * the exact integral of Gd over the bin: the variance sum A_i^2 / 2 equals
 * the integral of Gd over [n_min, n_max].  Log spacing resolves every
 * decade with few harmonics and makes the profile aperiodic.
 * Class "A".."H" (one letter, either case) uses the class's geometric mean
 * Gd(n0) = 16e-6 * 4^k m^3 (A: k = 0 ... H: k = 7).
 * 0 < n_min < n_max; 1 <= N <= ISD_ROAD_MAXTERMS. */
enum isd_status isd_road_iso8608(const char *cls, uint64_t seed, double n_min, double n_max,
                                 size_t N, struct isd_road **out,
                                 struct isd_diag *dg) ISD_MUST_CHECK;
/* The same with Gd(n0) [m^3] > 0 given directly. */
enum isd_status isd_road_iso8608_gd(double gd0, uint64_t seed, double n_min, double n_max,
                                    size_t N, struct isd_road **out,
                                    struct isd_diag *dg) ISD_MUST_CHECK;
/* Gd(n0) [m^3] of a class letter, or NAN for anything else. */
double isd_road_iso8608_class_gd(const char *cls);
#define ISD_ISO8608_N0 0.1 /* cycles/m */

/* A measured profile: heights z[i] [m] at positions s[i] (m or s by
 * domain), strictly increasing, n >= 2, linearly interpolated; outside
 * [s[0], s[n-1]] by `outside`.  The arrays are copied.  Slopes jump at every
 * interior point. */
enum isd_status isd_road_profile(const double *s, const double *z, size_t n,
                                 enum isd_road_domain dom, enum isd_road_outside outside,
                                 struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;
/* Read a profile from CSV text: numbers separated by a comma, semicolon,
 * tab or spaces, blank lines and lines starting with '#' ignored, CRLF
 * accepted.  The first other line, when it is not numbers, is a header as
 * isd_table_fprint_csv writes it: fields "name [unit]" (units as
 * isd_unit_parse reads them; a plain "name" is metres), and then every
 * line has one number per field.  The height is the last column (a
 * length); the position is the first other column that is a length (a
 * space road), else the first that is a time (a time road).  Values are
 * converted to SI (v times the unit's factor: exact for SI units).
 * Without a header: "distance,height" in metres.  `name` is used in
 * messages: "road.csv:7: expected two numbers, got 'abc'", "road.csv:1:10:
 * column 2 'z [furlong]': unknown unit 'furlong'".  ISD_E_IO for bad
 * content or a file that cannot be read, never a crash (NUL bytes, huge
 * lines, binary data are reported as such). */
enum isd_status isd_road_profile_parse(const char *name, const char *text, size_t len,
                                       enum isd_road_outside outside, struct isd_road **out,
                                       struct isd_diag *dg) ISD_MUST_CHECK;
enum isd_status isd_road_profile_read(const char *path, enum isd_road_outside outside,
                                      struct isd_road **out, struct isd_diag *dg) ISD_MUST_CHECK;

/* a + b (any domains: a space road plus a time road is MIXED) and k a
 * (k finite).  ISD_E_ARG for nesting deeper than ISD_ROAD_MAXDEPTH or more
 * than ISD_ROAD_MAXTERMS sinusoids in all. */
enum isd_status isd_road_add(struct isd_road *a, struct isd_road *b, struct isd_road **out,
                             struct isd_diag *dg) ISD_MUST_CHECK;
enum isd_status isd_road_scale(struct isd_road *a, double k, struct isd_road **out,
                               struct isd_diag *dg) ISD_MUST_CHECK;

struct isd_road *isd_road_ref(struct isd_road *r); /* NULL-safe; returns r */
void isd_road_unref(struct isd_road *r);           /* NULL-safe */

enum isd_road_kind isd_road_kind(const struct isd_road *r);
enum isd_road_domain isd_road_domain(const struct isd_road *r);
/* "step", "bump", "sines", "humps", "iso8608", "profile", "sum", "scale". */
const char *isd_road_kind_name(enum isd_road_kind k);
/* "space", "time", "mixed". */
const char *isd_road_domain_name(enum isd_road_domain d);
/* An upper bound of |z| over all x [m] (used to scale tolerances). */
double isd_road_max_abs(const struct isd_road *r);
/* Number of sinusoids (an upper bound for isd_road_piece). */
size_t isd_road_nterms(const struct isd_road *r);

/* ---- evaluation ---- */

/* Height z [m] and its time derivative zdot [m/s] at time t [s] and speed V
 * [m/s] (V is only read for space components; it must then be > 0).  t_ref
 * selects the smooth piece: the formula of the piece containing t_ref is
 * used (evaluated at t), so that an integrator working on [t_a, t_b] can ask
 * for the left limit at t_b by passing a t_ref inside the interval.  Pass
 * t_ref = t for the plain value; at a jump that is the value after it (the
 * road is right-continuous).  zdot may be NULL (then the slopes of
 * sinusoids are not computed).  No allocation; safe for any finite t. */
void isd_road_eval(const struct isd_road *r, double V, double t, double t_ref, double *z,
                   double *zdot);
/* The plain height at t: isd_road_eval with t_ref = t. */
double isd_road_height(const struct isd_road *r, double V, double t);

enum isd_road_break_kind {
	ISD_BREAK_CURVATURE = 0, /* second derivative jumps (bump ends) */
	ISD_BREAK_SLOPE = 1,     /* slope jumps (profile points) */
	ISD_BREAK_HEIGHT = 2,    /* height jumps (steps, hump edges) */
};
struct isd_road_break {
	double t;                     /* s */
	enum isd_road_break_kind kind; /* the strongest at that time */
};
/* The breaks in [t0, t1] at speed V, sorted, equal times merged (keeping
 * the strongest kind).  Writes min(total, cap) to v and returns the total,
 * so a call with cap 0 sizes v (a sum's total may overcount by the merged
 * duplicates).  Stops counting at ISD_ROAD_MAXBREAKS. */
#define ISD_ROAD_MAXBREAKS 100000000
size_t isd_road_breaks(const struct isd_road *r, double V, double t0, double t1,
                       struct isd_road_break *v, size_t cap);

/* The smooth piece of the road around t_ref at speed V:
 *     z(t) = c0 + c1 (t - t0) + sum_j amp[j] sin(w[j] t + phase[j]),  j < nterms,
 * valid between the breaks on either side of t_ref.  The term arrays need
 * isd_road_nterms(r) entries (the caller allocates them once). */
struct isd_road_piece {
	double t0;     /* s */
	double c0;     /* m */
	double c1;     /* m/s */
	size_t nterms;
	double *amp;   /* m */
	double *w;     /* rad/s */
	double *phase; /* rad */
};
void isd_road_piece(const struct isd_road *r, double V, double t_ref, struct isd_road_piece *pc);

/* The road in words, values in SI with %.*g: "step(0.1 m at 0 m)",
 * "iso8608(class C, Gd(n0) 0.000256 m^3, 0.011..2.83 cycles/m, 200 harmonics,
 * seed 1)", "sum(sines(...), humps(...))".  snprintf semantics. */
size_t isd_road_snprint(char *buf, size_t n, const struct isd_road *r, int digits);

#endif
