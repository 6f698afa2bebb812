/* isd — the output of tasks run in parallel, written in task order.
 *
 * A threaded sweep evaluates its points in whatever order the threads take
 * them, but what the points print (print(), warnings) must read as a serial
 * run's: point 0's lines, then point 1's, and so on.  Each thread writes
 * into streams of its own (struct isd_task_out, reused from task to task);
 * when a task ends, what it wrote is kept in its slot and every finished
 * task at the head of the order is written to the real streams.  A task
 * that failed is the last one written (a serial run stops there), so the
 * output is exactly the serial run's up to the first error.  A task that
 * wrote nothing costs no allocation and, most of the time, no lock.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_ORDERED_OUT_H
#define ISD_LANG_ORDERED_OUT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

struct isd_ordered_out;

/* One thread's streams: give `out` and `err` to its tasks' evaluation. */
struct isd_task_out {
	FILE *out, *err;
	char *out_buf, *err_buf; /* the streams' memory */
	size_t out_size, err_size;
};

/* Open a thread's streams; false when out of memory. */
bool isd_task_out_open(struct isd_task_out *t);
void isd_task_out_close(struct isd_task_out *t);

struct isd_note_log;

/* For tasks 0 .. n-1 writing, in order, to out and err; NULL when out of
 * memory.  The tasks' marked notes go through notes (isd_note_log_write;
 * NULL: passed on marked). */
struct isd_ordered_out *isd_ordered_out_new(size_t n, FILE *out, FILE *err,
                                            struct isd_note_log *notes);
/* Task k has ended on the thread of t (failed: it stopped with an error):
 * keep what it wrote to t and write every finished task at the head of the
 * order; t is empty again for the thread's next task.  Thread-safe.  False
 * when out of memory (the task's text is lost; the caller fails it). */
bool isd_ordered_out_end(struct isd_ordered_out *o, size_t k, struct isd_task_out *t, bool failed);
/* Once every thread has ended: write what is still waiting (up to the
 * first failed task). */
void isd_ordered_out_finish(struct isd_ordered_out *o);
/* Free the texts never written (tasks after the first failure). */
void isd_ordered_out_free(struct isd_ordered_out *o);

#endif
