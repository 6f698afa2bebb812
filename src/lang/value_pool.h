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
#include <string.h>

/* Under AddressSanitizer a kept block is poisoned, all but its link, until
 * it is handed out again, so a value used after its last reference is
 * dropped is still reported (as a use of poisoned memory), as it would be
 * with free().  The link stays readable: LeakSanitizer does not look
 * through poisoned memory, and a block reached only through an earlier
 * block's link would be reported lost. */
#if defined(__SANITIZE_ADDRESS__)
#define ISD_POOL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISD_POOL_ASAN 1
#endif
#endif
#ifdef ISD_POOL_ASAN
#include <sanitizer/asan_interface.h>
#define ISD_POOL_POISON(p, n)   ASAN_POISON_MEMORY_REGION((p), (n))
#define ISD_POOL_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION((p), (n))
#else
#define ISD_POOL_POISON(p, n)   ((void)(p), (void)(n))
#define ISD_POOL_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

/* The sizes kept, 64 << c bytes for class c (size_class c + 1): a network
 * or car value's header, a record of a few measures, a car's value with
 * the car in its block. */
enum { ISD_POOL_CLASSES = 4 };
/* At most this many blocks a class and thread: enough for the values one
 * evaluation of a model drops, few enough to hold little memory. */
enum { ISD_POOL_KEEP = 32 };

struct isd_pool_block {
	struct isd_pool_block *next;
};

/* One thread's blocks (its own: no lock, nothing shared). */
struct isd_pool {
	struct isd_pool_block *head[ISD_POOL_CLASSES];
	unsigned n[ISD_POOL_CLASSES];
};
extern _Thread_local struct isd_pool isd_pool_here;

/* isd_pool_alloc without a kept block: malloc'ed at the class's size. */
void *isd_pool_alloc_new(size_t size, int zero, uint8_t size_class);
/* isd_pool_free when the class keeps enough, or the block is not kept. */
void isd_pool_free_full(void *p);

/* A block of at least `size` bytes (zeroed when `zero`), or NULL when out
 * of memory.  *size_class tells isd_pool_free where it goes back: 0 for a
 * block too large to keep, which is an ordinary malloc'ed one.  Every
 * block, kept or not, may also be given to free().  Inline with
 * isd_pool_free: every value object passes here. */
static inline void *isd_pool_alloc(size_t size, int zero, uint8_t *size_class)
{
	unsigned c = 0;
	while (c < ISD_POOL_CLASSES && size > ((size_t)64 << c))
		++c;
	*size_class = c < ISD_POOL_CLASSES ? (uint8_t)(c + 1) : 0;
	struct isd_pool_block *k = c < ISD_POOL_CLASSES ? isd_pool_here.head[c] : NULL;
	if (!k)
		return isd_pool_alloc_new(size, zero, *size_class);
	ISD_POOL_UNPOISON(k + 1, ((size_t)64 << c) - sizeof *k);
	isd_pool_here.head[c] = k->next;
	--isd_pool_here.n[c];
	if (zero)
		memset(k, 0, size);
	return k;
}

/* Give back a block of isd_pool_alloc's (NULL-safe). */
static inline void isd_pool_free(void *p, uint8_t size_class)
{
	unsigned c = (unsigned)size_class - 1;
	if (!p || size_class == 0 || c >= ISD_POOL_CLASSES || isd_pool_here.n[c] >= ISD_POOL_KEEP) {
		isd_pool_free_full(p);
		return;
	}
	struct isd_pool_block *k = p;
	k->next = isd_pool_here.head[c];
	isd_pool_here.head[c] = k;
	++isd_pool_here.n[c];
	ISD_POOL_POISON(k + 1, ((size_t)64 << c) - sizeof *k);
}

/* Free every block the calling thread keeps: when a thread ends (see
 * isd_thread_start) and when a session ends. */
void isd_pool_drain(void);

#endif
