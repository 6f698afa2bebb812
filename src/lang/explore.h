/* isd — explore(): the candidates, their search and their scheduling.
 *
 * builtins_explore.c reads the arguments and ranks the results;
 * explore_solve.c searches one layout (twice, to confirm its optimum);
 * explore_memo.c remembers the points its two searches evaluate;
 * explore_sched.c hands the layouts to threads and, under mpirun, to the
 * ranks as they finish; explore_checkpoint.c saves finished layouts.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_EXPLORE_H
#define ISD_LANG_EXPLORE_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>

#include "isd/diag.h"
#include "isd/layouts.h"
#include "isd/progress.h"
#include "isd/quarter.h"

enum { EXPLORE_MAX_LIMITS = 3 };

/* Two searches of a layout confirm its optimum when their objectives agree
 * to this fraction: far above the optimiser's own tolerances (which
 * decide the 6th significant digit), far below the gaps that reorder a
 * ranking. */
#define EXPLORE_CONFIRM_REL 1e-3

struct candidate {
	const struct isd_layout *layout;
	double x[ISD_LAYOUT_MAXELEM];
	double J[ISD_RMS_N];
	double f;        /* objective at the optimum (inf: none finite) */
	bool feasible;
	long evals;
	unsigned lower, upper; /* bit i: parameter i ended on that bound of its range */
	bool capped;           /* the kept search spent every evaluation of maxeval */
	bool uncertain;        /* the second search ended elsewhere */
	long reused;           /* evaluations answered from the memo (explore_memo.h);
	                          informational, so not in the record */
	/* each search's end, the first ([0], by e->method) and the confirming
	 * one ([1]): objective (inf: none finite), feasibility, evaluations;
	 * informational (bench_explore_lib measures how far apart they end),
	 * so not in the record */
	double search_f[2];
	bool search_feasible[2];
	long search_evals[2];
	bool done;
};

struct explore_checkpoint;

struct explore {
	const struct isd_quarter *car; /* template; strut replaced */
	double V, kappa, ks;
	int objective;                 /* index into isd_rms.J */
	int limit_of[EXPLORE_MAX_LIMITS]; /* measure of each limit */
	double limit[EXPLORE_MAX_LIMITS];
	size_t nlimits;
	long maxeval;
	const char *method;            /* minimize's method for each layout */
	bool no_memo;                  /* analyse every point afresh, even a repeated one
	                                  (the method before explore_memo.h: benchmarks) */
	bool seeded;                   /* the seeded search (explore_solve.c), explore's default;
	                                  false: the two searches by method and the other */
	struct candidate *cand;
	size_t n;
	/* the candidates sorted by their layout's string, for the seeds
	 * (explore_seeds.h); NULL outside isd_explore_run */
	const struct candidate **by_str;
	size_t rank, nranks;           /* MPI: this process's rank, of nranks */
	/* what the threads of this rank take, in order (explore_sched.c) */
	size_t *queue;
	size_t nqueue;
	atomic_size_t next;
	/* the candidates finished in this run, in the order they finished,
	 * under `lock` (a thread appends one once its slot is written) */
	size_t *finished;
	size_t nfinished;
	atomic_bool stop;
	pthread_mutex_t lock;
	enum isd_status err;
	struct isd_diag dg;
	struct isd_progress progress;
	long progress_total, progress_done;
	struct explore_checkpoint *checkpoint; /* NULL: none */
	struct isd_loc layouts_loc;    /* the layouts argument, or the budget's */
};

/* Search candidate cd (two searches, the better end kept); sets cd->done,
 * or on failure e->err and e->dg (the first failure) and e->stop. */
void isd_explore_solve(struct explore *e, struct candidate *cd);
/* The same, the seeded search (e->seeded) polishing the nseeds points
 * seeds (nparams values each, SI) as well. */
void isd_explore_solve_from(struct explore *e, struct candidate *cd, const double *seeds,
                            size_t nseeds);
/* All of J1, J3 and J5 finite: only such layouts rank before the others. */
bool isd_explore_bounded(const struct candidate *cd);
/* The reason of cd's first infinite measure ("J1, J3: ..."), "-" if none. */
void isd_explore_why(const struct explore *e, const struct candidate *cd, char *buf, size_t n);
/* The evaluations of each run of the seeded search: 15 % of maxeval. */
long isd_explore_run_evals(const struct explore *e);
/* The method of the confirming search. */
const char *isd_explore_second_method(const struct explore *e);
/* Parameter i's range, by its kind. */
void isd_explore_bounds(enum isd_net_kind k, double *lo, double *hi);

/* A candidate's result as EXPLORE_RECORD doubles (MPI, checkpoints). */
enum { EXPLORE_RECORD = ISD_LAYOUT_MAXELEM + ISD_RMS_N + 8 };
void isd_explore_record_pack(const struct candidate *cd, double *r);
void isd_explore_record_unpack(const double *r, struct candidate *cd);

/* Solve every candidate not yet done, on this rank's threads and (under
 * mpirun) on every rank, rank 0 handing them out as the others finish;
 * then every rank holds every result.  The seeded search goes in rounds
 * of increasing size, every rank holding a round's results before the
 * next starts: a layout's seeds come from its smaller sub-layouts.  False when the ranks could not
 * exchange them or memory ran out; *other_failed when another rank
 * failed. */
bool isd_explore_run(struct explore *e, bool *other_failed);

#endif
