/* Unit tests: isd_blas_single_thread (src/solve/blas_threads.c).  This
 * executable exports its own openblas_set_num_threads and
 * bli_thread_set_num_threads (built with export_dynamic), stand-ins for a
 * threaded BLAS, and counts the calls they get.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdint.h>
#include <stdlib.h>

#include "isd/blas_threads.h"
#include "tap.h"

static int openblas_calls, openblas_n = -1;
static int64_t blis_n = -1;

void openblas_set_num_threads(int n);
void bli_thread_set_num_threads(int64_t n);

void openblas_set_num_threads(int n)
{
	++openblas_calls;
	openblas_n = n;
}

void bli_thread_set_num_threads(int64_t n)
{
	blis_n = n;
}

static const char *const vars[] = {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "BLIS_NUM_THREADS",
                                   "MKL_NUM_THREADS", "OMP_NUM_THREADS"};

static void unset_all(void)
{
	for (size_t i = 0; i < sizeof vars / sizeof *vars; ++i)
		unsetenv(vars[i]);
}

int main(void)
{
	unset_all();
	int n = isd_blas_single_thread();
	is_int(n, 2, "both stand-ins found and called");
	ok(openblas_calls == 1 && openblas_n == 1, "OpenBLAS limited to 1 thread (got %d)",
	   openblas_n);
	ok(blis_n == 1, "BLIS limited to 1 thread");
	is_int(isd_blas_single_thread(), 2, "a second call does the same");
	for (size_t i = 0; i < sizeof vars / sizeof *vars; ++i) {
		unset_all();
		setenv(vars[i], "3", 1);
		int before = openblas_calls;
		ok(isd_blas_single_thread() == 0 && openblas_calls == before,
		   "%s=3 set by the user: left as it is", vars[i]);
	}
	unset_all();
	setenv("OMP_NUM_THREADS", "", 1);
	ok(isd_blas_single_thread() == 2 && openblas_n == 1, "OMP_NUM_THREADS empty: as unset");
	return done_testing();
}
