/* isd — how many threads a parallel builtin (sweep, explore) uses.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_THREADS_H
#define ISD_LANG_THREADS_H

#include <stddef.h>
#include <stdio.h>

enum { ISD_MAX_THREADS = 64 };

/* ISD_THREADS when it is a whole number from 1 (serial) up (above
 * ISD_MAX_THREADS: ISD_MAX_THREADS), else the cores this process may run on
 * (its affinity: mpirun binds each rank to its cores), at most
 * ISD_MAX_THREADS; then at most `tasks`, at least 1. */
size_t isd_thread_count(size_t tasks);

/* Warn on err, once at start, when ISD_THREADS is set but is not a whole
 * number from 1 to ISD_MAX_THREADS, naming it and the count used instead.
 * Silent when it is unset or valid. */
void isd_threads_check_env(FILE *err);

#endif
