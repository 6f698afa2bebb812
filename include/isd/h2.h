/* isd — H2 norms, stability tests and the ISO 2631-1 frequency weightings.
 *
 * ||H||_2^2 = (1/2 pi) integral over all w of |H(jw)|^2 (PHYSICS.md §1.4),
 * by two independent methods:
 *  - Åström's recursion on the polynomials (PHYSICS.md §3; Åström,
 *    Introduction to Stochastic Control Theory, 1970, ch. 5): O(n^2), no
 *    matrices; its divisors are the first column of the Routh array, so it
 *    is also the stability test;
 *  - the controllability Gramian of a realisation, A P + P A^T + B B^T = 0,
 *    ||H||^2 = C P C^T, by Bartels-Stewart (LAPACK dgees Schur form + dtrsyl).
 * An H2 norm is infinite when H has a direct feedthrough (not strictly
 * proper) or a pole on or right of the imaginary axis; both methods then
 * return INFINITY and say why in words, never NaN.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_H2_H
#define ISD_ISD_H2_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/linalg.h"
#include "isd/poly.h"
#include "isd/status.h"

enum isd_stab {
	ISD_STAB_STABLE,   /* every pole strictly in the left half plane */
	ISD_STAB_MARGINAL, /* simple poles on the imaginary axis, none to the right */
	ISD_STAB_UNSTABLE, /* a pole in the right half plane or a repeated axis pole */
};

/* The one stability decision of isd: a pole lambda is damped when its
 * damping ratio -Re(lambda)/|lambda| exceeds ISD_STAB_RTOL, on the axis
 * (undamped) when |Re(lambda)| <= ISD_STAB_RTOL |lambda|.  The damping ratio
 * is dimensionless, so the decision does not change with the units or the
 * time scale of the model (scaling every pole by any factor leaves it as it
 * is), and the poles it is applied to come from the coefficient-scaled
 * polynomials (roots) or balanced matrices (eigenvalues), where a pole's
 * error is a small multiple of the rounding unit times its own magnitude.
 * Why 1e-10: the damping ratio of an exactly undamped mode is computed as
 * noise below 2e-12 even in cars whose poles span 13 decades (a 1e-12 kg
 * body); a 1 g body on a 2 kN*s/m damper has a wheel mode of real damping
 * ratio 3.9e-10, which is resolved (its J5 matches the closed form to
 * 2e-11 with the recursion in extended precision); and below 1e-10 the
 * recursion would lose more than 10 of its digits.  Every analysis decides with this: modes (the damped column),
 * the RMS measures (isd_h2_astrom, isd_h2_lyapunov), the half, full and
 * vehicle models, explore and the optimiser's penalties through them. */
#define ISD_STAB_RTOL 1e-10

/* True when the pole re + j im is damped: Re < -ISD_STAB_RTOL |pole|.  A
 * pole at s = 0 is not damped; non-finite parts are not damped. */
bool isd_pole_damped(double re, double im);
/* True when the pole is on the imaginary axis in the sense above (neither
 * damped nor in the right half plane). */
bool isd_pole_on_axis(double re, double im);

/* A certificate, without the roots, that every root of p is damped with a
 * wide margin: p(e^(j theta) s) with sin theta = ISD_STAB_CERT_RTOL (every
 * root turned toward the imaginary axis by theta) passes the complex
 * Routh-Hurwitz test (a Sturm chain on the axis, Hermite-Biehler) in
 * extended precision, no leading coefficient of the chain cancelling below
 * ISD_H2_SUSPECT_RTOL of its terms.  Then every root's damping ratio is
 * above ISD_STAB_CERT_RTOL, 100 times ISD_STAB_RTOL, so rounding cannot
 * move it across the decision.  False says only "not certified" (marginal,
 * unstable, doubtful, or damped less than that): the roots must decide.
 * O(n^2), no allocation; isd_poly_stability tries it first. */
#define ISD_STAB_CERT_RTOL 1e-8
bool isd_poly_clearly_damped(const struct isd_poly *p);

/* Classify poles given as eigenvalues/roots (re[i], im[i], i < n) and describe
 * the verdict in words ("undamped mode at 22.36 rad/s (3.559 Hz)", "pole at
 * s = 0", "pole at s = 3+4j in the right half plane"; "" when stable). */
enum isd_stab isd_stab_classify(size_t n, const double *re, const double *im, char *why,
                                size_t nwhy);
/* The same for the roots of a polynomial (certified first without them by
 * isd_poly_clearly_damped: stable, "" in why; isd_poly_stability_roots
 * goes straight to the roots).  ISD_E_ARG for a zero
 * polynomial, ISD_E_SOLVER when the root finder fails. */
enum isd_status isd_poly_stability(const struct isd_poly *p, enum isd_stab *out, char *why,
                                   size_t nwhy, struct isd_diag *dg) ISD_MUST_CHECK;
enum isd_status isd_poly_stability_roots(const struct isd_poly *p, enum isd_stab *out,
                                         char *why, size_t nwhy,
                                         struct isd_diag *dg) ISD_MUST_CHECK;

/* Routh cancellation threshold of isd_poly_hurwitz's recursion (a cross-check
 * of the root-based decision; isd_h2_astrom decides by the roots): a first-column
 * entry a1 - alpha a3 whose magnitude is below ISD_H2_ROUTH_RTOL times that
 * of its two terms is rounding noise of an exact zero (an undamped mode of a
 * model without damping in some loop), and is treated as zero. */
#define ISD_H2_ROUTH_RTOL   1e-11
/* A recursion that passes but met a first-column cancellation below
 * ISD_H2_SUSPECT_RTOL is re-checked by the roots of den (one eigenvalue
 * problem), which tell a marginal factor hidden in a product from a merely
 * lightly damped one. */
#define ISD_H2_SUSPECT_RTOL 1e-6

/* The Routh-Hurwitz test on p (leading coefficient of either sign): true
 * when every root has a negative real part.  A pass through a first-column
 * cancellation below ISD_H2_SUSPECT_RTOL is confirmed by the roots.  An
 * independent cross-check only: the analyses decide by isd_pole_damped. */
bool isd_poly_hurwitz(const struct isd_poly *p);

/* ||num/den||_2 by Åström's recursion (in extended precision).  *norm gets
 * the norm, or INFINITY with the reason in why (if not NULL): not strictly
 * proper, or a root of den not damped by isd_pole_damped (the roots say
 * whether it is marginal or unstable).  ISD_E_NUMERIC when the roots cannot
 * be resolved or the recursion fails although every root is damped.
 * Common factors of num and den should be cancelled first (a stable common
 * factor is harmless, an imaginary-axis one makes the norm infinite here).
 * ISD_E_ARG for a zero or non-finite den. */
enum isd_status isd_h2_astrom(const struct isd_poly *num, const struct isd_poly *den, double *norm,
                              char *why, size_t nwhy, struct isd_diag *dg) ISD_MUST_CHECK;

/* A denominator prepared once for several numerators (the quarter car's
 * measures share theirs): the trimmed polynomial and its frequency scale;
 * its stability verdict and the rows of its Routh array are taken on the
 * first numerator that needs them (Åström's recursion splits into the
 * denominator's rows and a numerator's pass over them).  About 21 KB: a
 * value of one thread, kept on the stack of the analysis using it. */
struct isd_h2_den {
	struct isd_poly d; /* trimmed */
	double w0;         /* frequency scale s = w0 x */
	signed char certified; /* isd_poly_clearly_damped(d), -1 until asked */
	bool decided;      /* stab, why, routh_ok and rows are set */
	enum isd_stab stab;
	bool routh_ok;
	char why[192];
	long double rows[ISD_POLY_MAXDEG * (ISD_POLY_MAXDEG + 3) / 2];
	/* What every numerator's pass would compute again: each row's
	 * alpha = a0 / a1, and the scale w0^(-1-j) of the numerator's b_j */
	long double alpha[ISD_POLY_MAXDEG], fb[ISD_POLY_MAXDEG];
};
/* ISD_E_ARG for a zero or non-finite den. */
enum isd_status isd_h2_den_prepare(const struct isd_poly *den, struct isd_h2_den *p,
                                   struct isd_diag *dg) ISD_MUST_CHECK;
/* isd_poly_clearly_damped on the prepared denominator, asked once. */
bool isd_h2_den_clearly_damped(struct isd_h2_den *p);
/* isd_h2_astrom(num, den) for the den prepared in p: the same numbers, bit
 * for bit. */
enum isd_status isd_h2_astrom_den(struct isd_h2_den *p, const struct isd_poly *num,
                                  double *norm, char *why, size_t nwhy,
                                  struct isd_diag *dg) ISD_MUST_CHECK;

/* ||C (sI - A)^-1 B + D||_2 for one input and one output (A n x n
 * column-major, B n, C 1 x n) through the Lyapunov equation
 * A P + P A^T + B B^T = 0 solved by Bartels-Stewart on the Schur form of the
 * diagonally balanced A.  Infinite (with why) when D != 0 or when A has an
 * eigenvalue with real part >= -ISD_STAB_RTOL |lambda| that the input
 * excites and the output sees.  Such modes that are not excited (trailing
 * part of U^T B below ISD_H2_DEFLATE_RTOL of its norm, with the stable
 * eigenvalues ordered first) or not seen (leading part of C U negligible with
 * them ordered first) are deflated, so a non-minimal model is fine: stable
 * extra modes never change the norm.  ISD_E_ARG, ISD_E_NOMEM, ISD_E_SOLVER. */
#define ISD_H2_DEFLATE_RTOL 1e-8
enum isd_status isd_h2_lyapunov(size_t n, const double *A, const double *B, const double *C,
                                double D, double *norm, char *why, size_t nwhy,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* Output `out` of ss through isd_h2_lyapunov. */
enum isd_status isd_h2_ss(const struct isd_ss *ss, size_t out, double *norm, char *why, size_t nwhy,
                          struct isd_diag *dg) ISD_MUST_CHECK;

/* ISO 2631-1 frequency weightings (PHYSICS.md §5, after ISO 2631-1:1997 and
 * its Amd 1:2010 as implemented in two public codes that agree):
 *     H = H_h H_l H_t H_s   (band-limiting high/low pass, a-v transition,
 *                            upward step), s in rad/s.
 * Wk vertical whole-body, Wd horizontal, Wc seat-back, We rotational,
 * Wj head, Wf motion sickness. */
enum isd_weighting {
	ISD_WEIGHT_NONE,
	ISD_WEIGHT_WK,
	ISD_WEIGHT_WD,
	ISD_WEIGHT_WC,
	ISD_WEIGHT_WE,
	ISD_WEIGHT_WJ,
	ISD_WEIGHT_WF,
};
/* "none", "Wk", "Wd", "Wc", "We", "Wj", "Wf". */
const char *isd_weighting_name(enum isd_weighting w);
/* By name as above (case-sensitive); false when unknown. */
bool isd_weighting_from_name(const char *name, enum isd_weighting *out);
/* The weighting as a rational function of s (dimensionless gain), with the
 * band-limiting filters (8th order for Wk) or without them (4th order).
 * ISD_WEIGHT_NONE gives 1.  ISD_E_ARG for an unknown value. */
enum isd_status isd_weighting_rat(enum isd_weighting w, bool band_limit, struct isd_rat *out,
                                  struct isd_diag *dg) ISD_MUST_CHECK;
/* The same weighting as a cascade of second-order sections
 *     (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0),  a0 > 0, a1 > 0,
 * in the order H_h, H_l, H_t, H_s (the factors a weighting has; each
 * normalised to a monic denominator, so their product is
 * isd_weighting_rat's).  A time-domain filter is built from these rather
 * than from the expanded polynomials, whose coefficients span twenty
 * decades for Wk.  Returns the number of sections (0 for
 * ISD_WEIGHT_NONE or an unknown value). */
#define ISD_WEIGHT_MAXSECTIONS 4
struct isd_wsection {
	double b2, b1, b0; /* numerator */
	double a1, a0;     /* denominator s^2 + a1 s + a0 */
};
size_t isd_weighting_sections(enum isd_weighting w, bool band_limit,
                              struct isd_wsection sec[ISD_WEIGHT_MAXSECTIONS]);

#endif
