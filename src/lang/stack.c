/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "stack.h"

#include <sys/resource.h>

/* Kept free below the room for what runs after the check says "low": the
 * error message, its formatting, unwinding.  Generous, as sanitizer builds
 * need several times the frames of a plain one. */
enum { RESERVE_MIN = 1024 * 1024 };

/* A main stack without a limit is taken to be this large. */
static const size_t UNLIMITED_STACK = 256u * 1024 * 1024;

/* The frame address, not the address of a local: with ASan's
 * use-after-return detection locals may live on a heap "fake stack". */
#if defined(__GNUC__) || defined(__clang__)
#define FRAME_ADDRESS() ((uintptr_t)__builtin_frame_address(0))
#else
#define FRAME_ADDRESS() ((uintptr_t)&(char){0})
#endif

static size_t room_of(size_t size)
{
	size_t reserve = size / 4 > RESERVE_MIN ? size / 4 : RESERVE_MIN;
	return size > 2 * reserve ? size - reserve : size / 2;
}

/* noinline so the frame is the caller's neighbour, not merged away. */
__attribute__((noinline)) static uintptr_t caller_frame(void) { return FRAME_ADDRESS(); }

struct isd_stack_guard isd_stack_guard_main(void)
{
	struct rlimit rl;
	size_t size = 8u * 1024 * 1024;
	if (getrlimit(RLIMIT_STACK, &rl) == 0)
		size = rl.rlim_cur == RLIM_INFINITY || rl.rlim_cur > UNLIMITED_STACK ? UNLIMITED_STACK
		                                                                    : (size_t)rl.rlim_cur;
	return (struct isd_stack_guard){caller_frame(), room_of(size)};
}

struct isd_stack_guard isd_stack_guard_thread(void)
{
	return (struct isd_stack_guard){caller_frame(), room_of(ISD_THREAD_STACK)};
}

bool isd_stack_low(const struct isd_stack_guard *g)
{
	if (!g->room)
		return false;
	uintptr_t here = caller_frame();
	/* the stack grows down on every platform isd runs on; either way the
	 * distance is what counts */
	uintptr_t used = here < g->base ? g->base - here : here - g->base;
	return used > g->room;
}

int isd_thread_start(pthread_t *tid, void *(*fn)(void *), void *arg)
{
	pthread_attr_t attr;
	if (pthread_attr_init(&attr) != 0)
		return -1;
	int r = pthread_attr_setstacksize(&attr, ISD_THREAD_STACK);
	if (r == 0)
		r = pthread_create(tid, &attr, fn, arg);
	pthread_attr_destroy(&attr);
	return r;
}
