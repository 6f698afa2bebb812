/* isd — the blocks of short-lived values: every J evaluation in the
 * language makes and drops a handful of small objects (a network value per
 * element, a car, a record of measures), and malloc's own caches miss for
 * most of them.  Each thread keeps the blocks its values freed, a few per
 * size, and hands them out again; nothing is shared between threads, so
 * a value made on one thread and freed on another only moves a block from
 * one thread's cache to the other's (or to free()).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_VALUE_POOL_H
#define ISD_LANG_VALUE_POOL_H

#include <stddef.h>
#include <stdint.h>

/* A block of at least `size` bytes (zeroed when `zero`), or NULL when out
 * of memory.  *size_class tells isd_pool_free where it goes back: 0 for a
 * block too large to keep, which is an ordinary malloc'ed one.  Every
 * block, kept or not, may also be given to free(). */
void *isd_pool_alloc(size_t size, int zero, uint8_t *size_class);
/* Give back a block of isd_pool_alloc's (NULL-safe). */
void isd_pool_free(void *p, uint8_t size_class);
/* Free every block the calling thread keeps: when a thread ends (see
 * isd_thread_start) and when a session ends. */
void isd_pool_drain(void);

#endif
