/* isd — bound-constrained optimisation with inequality constraints, over
 * NLopt (derivative-free methods only: objectives are language code).
 *
 * The problem: minimise (or maximise) f(x) over lo_i <= x_i <= hi_i,
 * subject to g_j(x) <= 0, with x in the user's SI units.  The optimiser
 * works in a normalised space, u_i in [0, 1]:
 *   linear scale  x_i = lo_i + u_i (hi_i - lo_i)
 *   log scale     x_i = lo_i (hi_i / lo_i)^u_i
 * so that the tolerances mean the same for any units.  Log scale is chosen
 * automatically when lo_i > 0 and hi_i / lo_i >= ISD_OPTIM_LOG_RATIO.
 *
 * Methods ("auto" unless the caller names one; names case-insensitive):
 *   auto        local first: BOBYQA (COBYLA with constraints) from x0 (or
 *               the centre) and from `starts` points of a Halton sequence
 *               at screening tolerances; where their ends disagree (or
 *               none is finite or feasible) a DIRECT-L phase that stops
 *               when it gains nothing; the best end polished to xtol
 *   global      DIRECT-L global search on half the budget, then local
 *               polishing (BOBYQA, or COBYLA with constraints) from the best
 *               point and from `starts` further points of a Halton sequence
 *               (the default before auto was local first)
 *   direct      DIRECT-L (NLOPT_GN_DIRECT_L), global, deterministic
 *   crs         controlled random search (NLOPT_GN_CRS2_LM), global
 *   mlsl        multi-level single linkage with low-discrepancy points and
 *               BOBYQA as local optimiser (NLOPT_G_MLSL_LDS), global
 *   isres       improved stochastic ranking evolution (NLOPT_GN_ISRES),
 *               global, handles constraints itself
 *   cobyla      linear approximations (NLOPT_LN_COBYLA), local, handles
 *               constraints itself
 *   bobyqa      quadratic models (NLOPT_LN_BOBYQA), local
 *   neldermead  Nelder-Mead simplex (NLOPT_LN_NELDERMEAD), local
 *   sbplx       Subplex (NLOPT_LN_SBPLX), local
 *   slsqp       sequential quadratic programming (NLOPT_LD_SLSQP), local,
 *               handles constraints itself, on gradients by forward
 *               differences (step 1e-7 of each normalised range, backward on
 *               the upper bound: n evaluations a gradient, shared by the
 *               objective and the constraints): for smooth objectives, where
 *               it moves along a curved limit or onto a bound in a few steps
 *               that the derivative-free methods take hundreds of
 *               evaluations to crawl
 * Constraints with a method that cannot take them (direct, crs, mlsl,
 * bobyqa, neldermead, sbplx) go through NLopt's augmented Lagrangian
 * (NLOPT_AUGLAG, Birgin and Martinez) with that method as subsidiary: the
 * penalty weight and multipliers adapt, so no scale has to be guessed, and
 * the result converges to the constrained optimum rather than to a
 * penalised approximation of it.  A global subsidiary gets at most an
 * eighth of the budget per multiplier update.  A
 * global method on its own is only as precise as its sampling: a
 * constrained optimum on the boundary comes out within a few per cent of
 * the ranges from direct, crs or isres, within about 1e-7 from auto and
 * global, which polish with COBYLA.
 *
 * Accuracy: the search stops when a step is below xtol (a fraction of each
 * range, or of its span of ln x) or f changes by less than ftol_rel |f|.
 * Near a minimum f is quadratic, so ftol_rel = 1e-12 alone leaves about
 * sqrt(ftol_rel |f| / f'') in x, near 1e-6 relative; ftol_rel = 0 leaves
 * xtol alone in charge.
 *
 * Robustness: an objective value that is infinite or NaN (a marginally
 * stable design, say) is handed to NLopt as a finite penalty worse than any
 * value seen so far, so the search goes on; a NaN or +inf constraint value
 * counts as violated.  The reported optimum is the best point evaluated:
 * a finite objective beats a non-finite one, a feasible point an
 * infeasible one, then the lower objective (or, among infeasible points,
 * the smaller total violation).  The point reported for a run that ends
 * by itself is the one NLopt returns (with constraints, NLopt's own choice
 * between objective and violation); for a stopped run, the best by that
 * ranking; after Ctrl-C, the best point seen in any run.  A local method
 * started where f is not finite sees only penalties around it and may
 * stay there; global does not use the start.
 *
 * Reproducibility: NLopt's random generator (process-wide) is reseeded with
 * the options' seed before every NLopt run, so a problem solved twice gives
 * bit-identical results (unless maxtime stops it).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_OPTIM_H
#define ISD_ISD_OPTIM_H

#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/status.h"

#define ISD_OPTIM_MAXVAR    32    /* variables, at most */
#define ISD_OPTIM_MAXCON    64    /* inequality constraints, at most */
#define ISD_OPTIM_LOG_RATIO 100.0 /* hi/lo from which a positive range is searched in log scale */

/* Defaults of struct isd_optim_options (isd_optim_options_init). */
#define ISD_OPTIM_MAXEVAL     2000  /* objective evaluations in all */
#define ISD_OPTIM_XTOL        1e-8  /* step tolerance in the normalised space */
#define ISD_OPTIM_FTOL        1e-12 /* relative change of the objective */
/* Constraint tolerance: g_j <= ISD_OPTIM_CTOL counts as satisfied.  An
 * absolute tolerance in the constraint's own units, so constraints are best
 * written as relative margins (J5 <= 6.5 mm as J5 / 6.5 mm - 1 <= 0). */
#define ISD_OPTIM_CTOL        1e-8
#define ISD_OPTIM_STARTS_AUTO 3 /* extra local starts of "auto" */
#define ISD_OPTIM_SEED        20240601UL
/* An optimum counts as on a bound of its box when it lies within this
 * fraction of the range (in the scale searched: x, or ln x) of it.  Far
 * above the step tolerance xtol (1e-8 by default), so a search that
 * converged onto the bound counts, and far below any distance at which an
 * interior optimum could be told from the bound at all; the bounded local
 * methods (BOBYQA, COBYLA, and "auto" and "global", which end with them)
 * end exactly on a bound they press against.  DIRECT-L, CRS2 and ISRES on
 * their own sample the box only so finely and may stop short of it. */
#define ISD_OPTIM_BOUND_TOL   1e-6

enum isd_optim_scale {
	ISD_OPTIM_SCALE_AUTO = 0, /* log when lo > 0 and hi/lo >= ISD_OPTIM_LOG_RATIO */
	ISD_OPTIM_SCALE_LIN,
	ISD_OPTIM_SCALE_LOG,
};

/* Objective: *val = f(x), x[0..n-1] in SI.  Return ISD_OK, or an error
 * status (recorded by the callback in its own sink) that aborts the
 * optimisation and is returned by isd_optim_solve().  An infinite or NaN
 * *val with ISD_OK is not an error. */
typedef enum isd_status (*isd_objective_fn)(const double *x, double *val, void *ud);
/* Constraints: g[0..m-1] = g_j(x), all at once; feasible when every
 * g_j <= 0.  Same status rules as the objective. */
typedef enum isd_status (*isd_constraints_fn)(const double *x, double *g, void *ud);

struct isd_optim_var {
	const char *name; /* for messages ("b"), or NULL (borrowed) */
	double lo, hi;    /* bounds, SI, finite, lo < hi */
	enum isd_optim_scale scale;
};

struct isd_optim_problem {
	size_t n;                        /* variables, 1..ISD_OPTIM_MAXVAR */
	const struct isd_optim_var *var; /* n bounds (borrowed) */
	const double *x0;                /* start of local methods, SI, or NULL for the
	                                     centre of the normalised box (borrowed) */
	isd_objective_fn f;
	size_t m;             /* constraints, 0..ISD_OPTIM_MAXCON */
	isd_constraints_fn g; /* NULL when m == 0 */
	void *ud;             /* passed to f and g */
	bool maximize;        /* maximise f instead */
};

struct isd_optim_options {
	const char *method; /* see above; NULL means "auto" (borrowed) */
	long maxeval;       /* objective evaluations in all, >= 1 */
	double xtol;        /* step tolerance in the normalised space, 0 <= xtol < 1 */
	double ftol_rel;    /* relative objective tolerance, >= 0 */
	double maxtime;     /* s of wall time, 0 for no limit */
	int starts;         /* extra local starts; -1: ISD_OPTIM_STARTS_AUTO for "auto",
	                       0 for the other methods; ignored by global methods */
	double ctol;        /* constraint tolerance, >= 0 */
	unsigned long seed; /* for NLopt's random generator */
	bool progress;      /* progress line on stderr when it is a terminal */
	const char *label;  /* progress label, NULL: "minimize"/"maximize" (borrowed) */
	double initial_step; /* first step of a local method named by `method` from x0,
	                        in the normalised space, 0 < step < 1; 0: NLopt's default
	                        (a quarter of each range), which leaps out of a basin far
	                        smaller than the box */
};

struct isd_optim_result {
	size_t n, m;
	double x[ISD_OPTIM_MAXVAR]; /* the optimum, SI */
	double f;                   /* objective at x, true sign (NaN if no point was tried) */
	double g[ISD_OPTIM_MAXCON]; /* constraint values at x, as returned */
	enum isd_optim_scale scale[ISD_OPTIM_MAXVAR]; /* scale used: LIN or LOG */
	long nevals;                                  /* objective evaluations */
	bool finite;       /* f is finite (false: none of the points tried was) */
	bool feasible;     /* every g_j <= ctol (true when m == 0) */
	bool interrupted;  /* stopped by Ctrl-C: x is the best point so far */
	/* where x_i ended: -1 on its lower bound, +1 on its upper bound, 0
	 * inside the box (ISD_OPTIM_BOUND_TOL) */
	signed char bound[ISD_OPTIM_MAXVAR];
	bool maxeval_hit;  /* every evaluation of maxeval was spent: the last run was cut short */
	int nlopt_code;    /* NLopt result of the run that found x */
	char result[80];   /* that result in words ("converged: step below xtol") */
	char method[160];  /* what ran ("auto: BOBYQA from 4 starts") */
	char message[256]; /* one-line summary, warnings included */
};

/* The method names, NULL-terminated, for help and completion. */
extern const char *const isd_optim_method_names[];

/* Fill *o with the defaults above. */
void isd_optim_options_init(struct isd_optim_options *o);

/* Solve problem *p with options *o (NULL: defaults) into *r.
 * Returns ISD_OK (also when the budget ran out or no feasible point was
 * found: see r->feasible, r->result, r->message);
 *   ISD_E_ARG        bad problem or options (r is cleared);
 *   ISD_E_INTERRUPT  Ctrl-C (isd_interrupt_pending()): r holds the best point
 *                    so far and r->interrupted; the flag is left set;
 *   ISD_E_NUMERIC    the objective was not finite at any point tried;
 *   ISD_E_SOLVER     NLopt failed (its message in dg);
 *   the callback's status when f or g failed.
 * On every status but ISD_E_ARG, r describes the best point seen.  Not
 * reentrant with respect to NLopt's random generator (see above). */
enum isd_status isd_optim_solve(const struct isd_optim_problem *p,
                                const struct isd_optim_options *o, struct isd_optim_result *r,
                                struct isd_diag *dg) ISD_MUST_CHECK;

#endif
