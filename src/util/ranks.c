/* isd — the processes of an MPI run (see include/isd/ranks.h).
 *
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#include "isd/ranks.h"

#include <limits.h>
#include <stdlib.h>

#ifdef ISD_HAVE_MPI
#include <mpi.h>

/* MPI needs no per-process state of ours: MPI_COMM_WORLD is it. */
static bool running(void)
{
	int init = 0, fin = 0;
	MPI_Initialized(&init);
	MPI_Finalized(&fin);
	return init && !fin;
}

/* Started by mpirun (Open MPI, or a PMI launcher: MPICH, Slurm's srun)?
 * Outside one, MPI's singleton start-up costs about half a second for a
 * single rank: not worth it for every REPL and script. */
static bool launched(void)
{
	return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_SIZE") ||
	       getenv("PMI_RANK");
}

void isd_ranks_init(int *argc, char ***argv)
{
	if (!launched())
		return;
	/* threads (sweep, explore) never call MPI: FUNNELED is enough */
	int provided;
	MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
}

void isd_ranks_finalize(void)
{
	if (running())
		MPI_Finalize();
}

int isd_rank(void)
{
	int r = 0;
	if (running())
		MPI_Comm_rank(MPI_COMM_WORLD, &r);
	return r;
}

int isd_rank_count(void)
{
	int n = 1;
	if (running())
		MPI_Comm_size(MPI_COMM_WORLD, &n);
	return n;
}

bool isd_ranks_sum(double *v, size_t n)
{
	if (isd_rank_count() == 1)
		return true;
	if (n > INT_MAX)
		return false;
	return MPI_Allreduce(MPI_IN_PLACE, v, (int)n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD) == MPI_SUCCESS;
}

#else

void isd_ranks_init(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
}

void isd_ranks_finalize(void) {}
int isd_rank(void) { return 0; }
int isd_rank_count(void) { return 1; }

bool isd_ranks_sum(double *v, size_t n)
{
	(void)v;
	(void)n;
	return true;
}

#endif
