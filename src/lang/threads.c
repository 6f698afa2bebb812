/* isd — how many threads a parallel builtin uses (see threads.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "threads.h"

#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

size_t isd_thread_count(size_t tasks)
{
	const char *env = getenv("ISD_THREADS");
	long n;
	if (env && *env) {
		n = strtol(env, NULL, 10);
	} else {
		cpu_set_t set;
		CPU_ZERO(&set);
		n = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set)
		                                                 : sysconf(_SC_NPROCESSORS_ONLN);
	}
	if (n < 1)
		n = 1;
	if (n > ISD_MAX_THREADS)
		n = ISD_MAX_THREADS;
	if (tasks < 1)
		tasks = 1;
	return (size_t)n < tasks ? (size_t)n : tasks;
}
