/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/progress.h"

#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

/* Monotonic clock in seconds (immune to changes of the wall clock). */
static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void isd_progress_init(struct isd_progress *pg, const char *label, const char *unit, long total,
                       bool enabled)
{
	pg->label = label ? label : "working";
	pg->unit = unit ? unit : "steps";
	pg->total = total > 0 ? total : 0;
	pg->t0 = now();
	pg->last = pg->t0;
	pg->enabled = enabled && isatty(STDERR_FILENO);
	pg->shown = false;
}

double isd_progress_elapsed(const struct isd_progress *pg)
{
	return now() - pg->t0;
}

/* Redraw the line in place: carriage return, the text, then "erase to end
 * of line" so that a shorter line leaves no tail of the previous one. */
void isd_progress_tick(struct isd_progress *pg, long done, double best)
{
	if (!pg->enabled)
		return;
	double t = now();
	if (t - pg->t0 < ISD_PROGRESS_DELAY || (pg->shown && t - pg->last < 1.0 / ISD_PROGRESS_HZ))
		return;
	pg->last = t;
	pg->shown = true;
	if (pg->total > 0)
		fprintf(stderr, "\r%s: %ld/%ld %s", pg->label, done, pg->total, pg->unit);
	else
		fprintf(stderr, "\r%s: %ld %s", pg->label, done, pg->unit);
	if (!isnan(best))
		fprintf(stderr, ", best %.6g", best);
	fprintf(stderr, ", %.1f s\033[K", t - pg->t0);
	fflush(stderr);
}

void isd_progress_done(struct isd_progress *pg)
{
	if (pg->shown) {
		fputs("\r\033[K", stderr);
		fflush(stderr);
	}
	pg->shown = false;
}
