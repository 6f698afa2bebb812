/* SPDX-License-Identifier: GPL-3.0-or-later
 * One BLAS thread (isd/blas_threads.h): each threaded BLAS's own setter,
 * found with dlsym in the objects already loaded. */
#define _GNU_SOURCE /* RTLD_DEFAULT */
#include "isd/blas_threads.h"

#include <dlfcn.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

/* The variables through which the user sets a BLAS's thread count. */
static const char *const user_vars[] = {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS",
                                        "BLIS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS"};

/* The setters taking an int by value: OpenBLAS (and GotoBLAS's old name,
 * which OpenBLAS keeps) and MKL's C name (its lower-case names include the
 * Fortran ones, which take a pointer). */
static const char *const int_setters[] = {"openblas_set_num_threads", "goto_set_num_threads",
                                          "MKL_Set_Num_Threads"};

int isd_blas_single_thread(void)
{
	for (size_t i = 0; i < sizeof user_vars / sizeof *user_vars; ++i) {
		const char *v = getenv(user_vars[i]);
		if (v && *v)
			return 0;
	}
	int called = 0;
	for (size_t i = 0; i < sizeof int_setters / sizeof *int_setters; ++i) {
		void *sym = dlsym(RTLD_DEFAULT, int_setters[i]);
		if (!sym)
			continue;
		/* POSIX makes a function pointer from dlsym's object pointer this way */
		void (*set)(int);
		*(void **)&set = sym;
		set(1);
		++called;
	}
	/* BLIS takes a dim_t, int64_t in its default builds. */
	void *sym = dlsym(RTLD_DEFAULT, "bli_thread_set_num_threads");
	if (sym) {
		void (*set)(int64_t);
		*(void **)&set = sym;
		set(1);
		++called;
	}
	return called;
}
