/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/interrupt.h"

#include <signal.h>
#include <stdatomic.h>
#include <string.h>

/* Set by the SIGINT handler on whichever thread takes the signal and read
 * by every sweep and explore worker: a volatile sig_atomic_t is only safe
 * within one thread, so the flag is a lock-free atomic, which C17 allows
 * in a signal handler.  Relaxed: it publishes nothing but itself. */
static atomic_bool pending;
_Static_assert(ATOMIC_BOOL_LOCK_FREE == 2, "the SIGINT flag must be lock-free");

void isd_interrupt_raise(void) { atomic_store_explicit(&pending, true, memory_order_relaxed); }
bool isd_interrupt_pending(void) { return atomic_load_explicit(&pending, memory_order_relaxed); }
void isd_interrupt_clear(void) { atomic_store_explicit(&pending, false, memory_order_relaxed); }

static void on_sigint(int sig)
{
	(void)sig;
	isd_interrupt_raise();
}

void isd_interrupt_install(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_sigint;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;
	sigaction(SIGINT, &sa, NULL);
}
