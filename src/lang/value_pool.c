/* SPDX-License-Identifier: GPL-3.0-or-later
 * Per-thread caches of value blocks (value_pool.h): what is not inline.  A
 * block is malloc'ed at its class's full size, so a kept block serves any
 * request of its class, and free() of any block stays right. */
#include "value_pool.h"

#include <stdlib.h>

_Thread_local struct isd_pool isd_pool_here;

void *isd_pool_alloc_new(size_t size, int zero, uint8_t size_class)
{
	size_t full = size_class ? (size_t)64 << (size_class - 1) : size;
	return zero ? calloc(1, full) : malloc(full);
}

void isd_pool_free_full(void *p)
{
	free(p);
}

void isd_pool_drain(void)
{
	for (unsigned c = 0; c < ISD_POOL_CLASSES; ++c) {
		while (isd_pool_here.head[c]) {
			struct isd_pool_block *k = isd_pool_here.head[c];
			ISD_POOL_UNPOISON(k + 1, ((size_t)64 << c) - sizeof *k);
			isd_pool_here.head[c] = k->next;
			free(k);
		}
		isd_pool_here.n[c] = 0;
	}
}
