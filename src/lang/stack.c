/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _GNU_SOURCE /* pthread_getattr_np */
#include "stack.h"

#include <stdlib.h>
#include <sys/resource.h>

#include "value_pool.h"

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

/* The main stack by its limit, for when the thread's own figures are not
 * to be had. */
static size_t main_stack_size(void)
{
	struct rlimit rl;
	if (getrlimit(RLIMIT_STACK, &rl) != 0)
		return 8u * 1024 * 1024;
	return rl.rlim_cur == RLIM_INFINITY || rl.rlim_cur > UNLIMITED_STACK ? UNLIMITED_STACK
	                                                                    : (size_t)rl.rlim_cur;
}

struct isd_stack_guard isd_stack_guard_here(void)
{
	uintptr_t here = caller_frame();
	/* What is left below this frame, from the thread's own stack: right for
	 * the main thread and for any other, whatever its size. */
	pthread_attr_t attr;
	if (pthread_getattr_np(pthread_self(), &attr) == 0) {
		void *addr;
		size_t size;
		int r = pthread_attr_getstack(&attr, &addr, &size);
		pthread_attr_destroy(&attr);
		uintptr_t lo = (uintptr_t)addr;
		if (r == 0 && here > lo && here - lo <= size) {
			size_t left = here - lo;
			if (left > UNLIMITED_STACK)
				left = UNLIMITED_STACK;
			return (struct isd_stack_guard){here, room_of(left)};
		}
	}
	return (struct isd_stack_guard){here, room_of(main_stack_size())};
}

/* What a thread of isd_thread_start's runs. */
struct thread_start {
	void *(*fn)(void *);
	void *arg;
};

/* Run the thread's function, then free the value blocks the thread kept
 * (value_pool.h): they would be lost with it. */
static void *thread_main(void *p)
{
	struct thread_start ts = *(struct thread_start *)p;
	free(p);
	void *r = ts.fn(ts.arg);
	isd_pool_drain();
	return r;
}

int isd_thread_start(pthread_t *tid, void *(*fn)(void *), void *arg)
{
	struct thread_start *ts = malloc(sizeof *ts);
	if (!ts)
		return -1;
	*ts = (struct thread_start){fn, arg};
	pthread_attr_t attr;
	int r = pthread_attr_init(&attr);
	if (r == 0) {
		r = pthread_attr_setstacksize(&attr, ISD_THREAD_STACK);
		if (r == 0)
			r = pthread_create(tid, &attr, thread_main, ts);
		pthread_attr_destroy(&attr);
	}
	if (r != 0)
		free(ts);
	return r;
}
