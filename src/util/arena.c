/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/arena.h"

#include <stdalign.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Blocks are chained newest first; a request larger than the default block
 * size gets a block of its own. */
struct isd_arena_block {
	struct isd_arena_block *prev;
	size_t cap;
	alignas(max_align_t) unsigned char data[];
};

enum { ARENA_BLOCK = 64 * 1024 };

void isd_arena_init(struct isd_arena *a)
{
	a->head = NULL;
	a->used = 0;
}

void isd_arena_fini(struct isd_arena *a)
{
	struct isd_arena_block *b = a->head;
	while (b) {
		struct isd_arena_block *prev = b->prev;
		free(b);
		b = prev;
	}
	a->head = NULL;
	a->used = 0;
}

void *isd_arena_alloc(struct isd_arena *a, size_t count, size_t size)
{
	if (size != 0 && count > SIZE_MAX / size)
		return NULL;
	size_t n = count * size;
	const size_t align = alignof(max_align_t);
	if (n > SIZE_MAX - align)
		return NULL;
	n = (n + align - 1) & ~(align - 1);
	if (n == 0)
		n = align;
	if (!a->head || a->head->cap - a->used < n) {
		size_t cap = n > ARENA_BLOCK ? n : ARENA_BLOCK;
		struct isd_arena_block *b = malloc(sizeof *b + cap);
		if (!b)
			return NULL;
		b->prev = a->head;
		b->cap = cap;
		a->head = b;
		a->used = 0;
	}
	void *p = a->head->data + a->used;
	a->used += n;
	memset(p, 0, n);
	return p;
}

char *isd_arena_strndup(struct isd_arena *a, const char *s, size_t n)
{
	char *p = isd_arena_alloc(a, n + 1, 1);
	if (p) {
		memcpy(p, s, n);
		p[n] = '\0';
	}
	return p;
}

struct isd_arena_mark isd_arena_mark(const struct isd_arena *a)
{
	return (struct isd_arena_mark){a->head, a->used};
}

/* Frees every block allocated after the mark and rewinds to it. */
void isd_arena_reset_to(struct isd_arena *a, struct isd_arena_mark m)
{
	while (a->head && a->head != m.head) {
		struct isd_arena_block *prev = a->head->prev;
		free(a->head);
		a->head = prev;
	}
	a->used = a->head ? m.used : 0;
}
