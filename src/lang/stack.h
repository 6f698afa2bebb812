/* isd — how much C stack an evaluation may still use.  Input can drive the
 * evaluator, the printer and element-wise operators into recursion as deep
 * as the input is long; rather than count levels with limits that fit one
 * build's frame sizes (sanitizers make frames several times larger), each
 * recursive step asks how far the stack has grown since the thread began
 * evaluating.  The approach is PostgreSQL's check_stack_depth().
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_STACK_H
#define ISD_LANG_STACK_H

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Stack given to sweep and explore worker threads (each runs user
 * functions as deep as the main thread may). */
enum { ISD_THREAD_STACK = 8 * 1024 * 1024 };

struct isd_stack_guard {
	uintptr_t base; /* frame address where evaluation started */
	size_t room;    /* bytes below base that evaluation may use */
};

/* A guard for the calling thread's stack, based at the caller's frame:
 * call it where evaluation begins.  The room is what the thread's stack
 * has left below (pthread_getattr_np), less a reserve; the main stack's
 * limit (RLIMIT_STACK) when that is unknown. */
struct isd_stack_guard isd_stack_guard_here(void);
/* Has evaluation used up its room?  (false for a zero guard: no limit)
 * Inline: every evaluation step asks, so the question costs a compare,
 * not a call.  The frame address, not the address of a local: with ASan's
 * use-after-return detection locals may live on a heap "fake stack". */
static inline bool isd_stack_low(const struct isd_stack_guard *g)
{
#if defined(__GNUC__) || defined(__clang__)
	uintptr_t here = (uintptr_t)__builtin_frame_address(0);
#else
	uintptr_t here = (uintptr_t)&(char){0};
#endif
	/* stacks grow down on the platforms isd runs on (x86-64, AArch64) */
	return g->room && here < g->base && g->base - here > g->room;
}

/* pthread_create with a stack of ISD_THREAD_STACK bytes; 0 on success. */
int isd_thread_start(pthread_t *tid, void *(*fn)(void *), void *arg);

#endif
