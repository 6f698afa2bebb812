/* isd — a one-line progress report on stderr for long computations
 * (optimisations, sweeps, simulations).
 *
 * The line appears only when stderr is a terminal and the work has lasted
 * more than ISD_PROGRESS_DELAY seconds, is redrawn at most ISD_PROGRESS_HZ
 * times a second, and is erased by isd_progress_done(), so that short work
 * and redirected output stay silent.  Looks like
 *   minimize: 523/2000 evaluations, best 0.01234, 2.3 s
 * The struct is embedded by the caller (init/done, no allocation).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_PROGRESS_H
#define ISD_ISD_PROGRESS_H

#include <stdbool.h>

#define ISD_PROGRESS_DELAY 1.0 /* s of silence before the first line */
#define ISD_PROGRESS_HZ    5.0 /* redraws per second, at most */

struct isd_progress {
	const char *label; /* "minimize", "sweep" (borrowed, must outlive the work) */
	const char *unit;  /* what is counted: "evaluations", "points", "steps" (borrowed) */
	long total;        /* expected count, or 0 when unknown */
	double t0;         /* monotonic start time, s */
	double last;       /* time of the last redraw, s */
	bool enabled;      /* stderr is a terminal and the caller wants the line */
	bool shown;        /* a line is on screen and must be erased */
};

/* Start timing.  `label` and `unit` are borrowed; `total` is the expected
 * count or 0 if unknown; `enabled` false keeps the line off whatever stderr
 * is (quiet modes, tests). */
void isd_progress_init(struct isd_progress *pg, const char *label, const char *unit, long total,
                       bool enabled);
/* Report `done` units so far and the best value so far (NAN: no value to
 * show).  Cheap when nothing is drawn: one clock read. */
void isd_progress_tick(struct isd_progress *pg, long done, double best);
/* Erase the line if one was drawn.  Safe to call more than once. */
void isd_progress_done(struct isd_progress *pg);
/* Seconds since isd_progress_init(). */
double isd_progress_elapsed(const struct isd_progress *pg);

#endif
