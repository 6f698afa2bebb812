/* isd — the processes of an MPI run.
 *
 * An isd built with -Dmpi=enabled and started under mpirun runs the same
 * script in every rank; the work that splits (explore's candidates) splits
 * by rank and is summed back, so that every rank holds the whole answer and
 * rank 0 prints it.  Without MPI, or outside mpirun, there is one rank.
 * Only the main thread calls these.
 *
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#ifndef ISD_RANKS_H
#define ISD_RANKS_H

#include <stdbool.h>
#include <stddef.h>

/* Start MPI (when built with it).  Call once, first thing in main. */
void isd_ranks_init(int *argc, char ***argv);
/* Stop MPI.  Call once, last thing in main. */
void isd_ranks_finalize(void);

/* This process's rank, 0-based, and the number of ranks (1 without MPI). */
int isd_rank(void);
int isd_rank_count(void);

/* Replace v[0..n) in every rank by its sum over the ranks.  False (v
 * unchanged) if the communication failed. */
bool isd_ranks_sum(double *v, size_t n);

#endif
