/* isd — bump allocator for tokens, AST nodes and session names.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_ARENA_H
#define ISD_ISD_ARENA_H

#include <stddef.h>

struct isd_arena_block;
struct isd_arena {
	struct isd_arena_block *head; /* newest block */
	size_t used;                  /* bytes used in head */
};
struct isd_arena_mark {
	struct isd_arena_block *head;
	size_t used;
};

void isd_arena_init(struct isd_arena *a);
void isd_arena_fini(struct isd_arena *a);
/* Zeroed, aligned memory, or NULL when out of memory or size overflows. */
void *isd_arena_alloc(struct isd_arena *a, size_t count, size_t size);
char *isd_arena_strndup(struct isd_arena *a, const char *s, size_t n);
struct isd_arena_mark isd_arena_mark(const struct isd_arena *a);
void isd_arena_reset_to(struct isd_arena *a, struct isd_arena_mark m);

#define ISD_ANEW(a, T) ((T *)isd_arena_alloc((a), 1, sizeof(T)))
#define ISD_ANEWN(a, T, n) ((T *)isd_arena_alloc((a), (n), sizeof(T)))

#endif
