/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/interrupt.h"

#include <signal.h>
#include <string.h>

static volatile sig_atomic_t pending;

void isd_interrupt_raise(void) { pending = 1; }
bool isd_interrupt_pending(void) { return pending != 0; }
void isd_interrupt_clear(void) { pending = 0; }

static void on_sigint(int sig)
{
	(void)sig;
	pending = 1;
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
