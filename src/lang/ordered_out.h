/* isd — the output of tasks run in parallel, written in task order.
 *
 * A threaded sweep evaluates its points in whatever order the threads take
 * them, but what the points print (print(), warnings) must read as a serial
 * run's: point 0's lines, then point 1's, and so on.  Each task writes into
 * buffers of its own; when it ends, every finished task at the head of the
 * order is written to the real streams.  A task that failed is the last one
 * written (a serial run stops there), so the output is exactly the serial
 * run's up to the first error.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_ORDERED_OUT_H
#define ISD_LANG_ORDERED_OUT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

struct isd_ordered_out;

/* The buffers of one running task: give `out` and `err` to its evaluation. */
struct isd_task_out {
	FILE *out, *err;
	char *out_text, *err_text;
	size_t out_len, err_len;
};

/* For tasks 0 .. n-1 writing, in order, to out and err; NULL when out of
 * memory. */
struct isd_ordered_out *isd_ordered_out_new(size_t n, FILE *out, FILE *err);
/* Open a task's buffers; false when out of memory. */
bool isd_ordered_out_begin(struct isd_task_out *t);
/* Task k has ended (failed: it stopped with an error): keep its text and
 * write every finished task at the head of the order.  Thread-safe. */
void isd_ordered_out_end(struct isd_ordered_out *o, size_t k, struct isd_task_out *t, bool failed);
/* Free the texts never written (tasks after the first failure). */
void isd_ordered_out_free(struct isd_ordered_out *o);

#endif
