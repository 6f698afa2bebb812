/* isd — Ctrl-C.  A SIGINT handler only raises a flag; long computations poll
 * it (sweeps, optimisations, simulations, the evaluator's loops) and return
 * ISD_E_INTERRUPT.  This flag is the one piece of process-wide state: a
 * signal handler cannot reach a session.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_INTERRUPT_H
#define ISD_ISD_INTERRUPT_H

#include <stdbool.h>

void isd_interrupt_raise(void);  /* async-signal-safe */
bool isd_interrupt_pending(void);
void isd_interrupt_clear(void);
/* Install a SIGINT handler that calls isd_interrupt_raise() (no SA_RESTART). */
void isd_interrupt_install(void);

#endif
