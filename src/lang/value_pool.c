/* SPDX-License-Identifier: GPL-3.0-or-later
 * Per-thread caches of value blocks (value_pool.h).  A block is malloc'ed
 * at its class's full size, so a kept block serves any request of its
 * class, and free() of any block stays right. */
#include "value_pool.h"

#include <stdlib.h>
#include <string.h>

/* The sizes kept: a network or car value's header, a record of a few
 * measures, a car's value with the car in its block. */
static const size_t class_size[] = {64, 128, 256, 512};
enum { CLASSES = sizeof class_size / sizeof class_size[0] };
/* At most this many blocks a class and thread: enough for the values one
 * evaluation of a model drops, few enough to hold little memory. */
enum { KEEP = 32 };

struct kept {
	struct kept *next;
};

/* This thread's blocks (a thread's own: no lock, nothing shared). */
static _Thread_local struct {
	struct kept *head[CLASSES];
	unsigned n[CLASSES];
} pool;

void *isd_pool_alloc(size_t size, int zero, uint8_t *size_class)
{
	for (unsigned c = 0; c < CLASSES; ++c) {
		if (size > class_size[c])
			continue;
		*size_class = (uint8_t)(c + 1);
		struct kept *k = pool.head[c];
		if (!k)
			return zero ? calloc(1, class_size[c]) : malloc(class_size[c]);
		pool.head[c] = k->next;
		--pool.n[c];
		if (zero)
			memset(k, 0, size);
		return k;
	}
	*size_class = 0;
	return zero ? calloc(1, size) : malloc(size);
}

void isd_pool_free(void *p, uint8_t size_class)
{
	if (!p)
		return;
	unsigned c = (unsigned)size_class - 1;
	if (size_class == 0 || c >= CLASSES || pool.n[c] >= KEEP) {
		free(p);
		return;
	}
	struct kept *k = p;
	k->next = pool.head[c];
	pool.head[c] = k;
	++pool.n[c];
}

void isd_pool_drain(void)
{
	for (unsigned c = 0; c < CLASSES; ++c) {
		while (pool.head[c]) {
			struct kept *k = pool.head[c];
			pool.head[c] = k->next;
			free(k);
		}
		pool.n[c] = 0;
	}
}
