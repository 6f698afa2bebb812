/* isd — how many threads a parallel builtin (sweep, explore) uses.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_THREADS_H
#define ISD_LANG_THREADS_H

#include <stddef.h>

enum { ISD_MAX_THREADS = 64 };

/* ISD_THREADS if set (1 = serial), else the cores this process may run on
 * (its affinity: mpirun binds each rank to its cores), at most
 * ISD_MAX_THREADS and at most `tasks`, at least 1. */
size_t isd_thread_count(size_t tasks);

#endif
