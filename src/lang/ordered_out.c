/* isd — the output of parallel tasks in task order (see ordered_out.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ordered_out.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "note_log.h"

struct slot {
	char *out_text, *err_text; /* NULL: nothing written */
	size_t out_len, err_len;
	bool failed;
	/* set last, with release: a thread that sees it sees the fields above */
	atomic_bool done;
};

struct isd_ordered_out {
	FILE *out, *err;
	struct isd_note_log *notes; /* the session's, or NULL to pass marks on */
	size_t n;
	atomic_size_t waiting; /* tasks ended with text not yet written */
	pthread_mutex_t lock;  /* guards the fields below and the writing */
	size_t next;           /* the first task not yet written */
	bool stopped;          /* a failed task was written: write no more */
	struct slot slots[];
};

bool isd_task_out_open(struct isd_task_out *t)
{
	*t = (struct isd_task_out){0};
	t->out = open_memstream(&t->out_buf, &t->out_size);
	t->err = open_memstream(&t->err_buf, &t->err_size);
	if (t->out && t->err)
		return true;
	isd_task_out_close(t);
	return false;
}

void isd_task_out_close(struct isd_task_out *t)
{
	if (t->out)
		fclose(t->out);
	if (t->err)
		fclose(t->err);
	free(t->out_buf);
	free(t->err_buf);
	*t = (struct isd_task_out){0};
}

struct isd_ordered_out *isd_ordered_out_new(size_t n, FILE *out, FILE *err,
                                            struct isd_note_log *notes)
{
	if (n > (SIZE_MAX - sizeof(struct isd_ordered_out)) / sizeof(struct slot))
		return NULL;
	struct isd_ordered_out *o = calloc(1, sizeof *o + n * sizeof o->slots[0]);
	if (!o)
		return NULL;
	o->out = out;
	o->err = err;
	o->notes = notes;
	o->n = n;
	atomic_init(&o->waiting, 0);
	for (size_t k = 0; k < n; ++k)
		atomic_init(&o->slots[k].done, false);
	pthread_mutex_init(&o->lock, NULL);
	return o;
}

/* What the stream wrote since it was last rewound, as a new string (*text
 * NULL when nothing); then rewind it.  False when out of memory. */
static bool take(FILE *f, char **buf, char **text, size_t *len)
{
	*text = NULL;
	*len = 0;
	fflush(f); /* makes *buf hold everything written */
	long end = ftell(f);
	if (end <= 0)
		return true;
	bool ok = (*text = malloc((size_t)end)) != NULL;
	if (ok) {
		memcpy(*text, *buf, (size_t)end);
		*len = (size_t)end;
	}
	rewind(f);
	return ok;
}

/* Write every finished task at the head of the order.  Under the lock. */
static void advance(struct isd_ordered_out *o)
{
	while (!o->stopped && o->next < o->n &&
	       atomic_load_explicit(&o->slots[o->next].done, memory_order_acquire)) {
		struct slot *s = &o->slots[o->next++];
		if (s->out_text || s->err_text)
			atomic_fetch_sub_explicit(&o->waiting, 1, memory_order_relaxed);
		if (s->out_len)
			fwrite(s->out_text, 1, s->out_len, o->out);
		if (s->err_len) {
			/* the task's lines before its warnings, as on a terminal
			 * when the task runs alone */
			fflush(o->out);
			if (o->notes)
				isd_note_log_write(o->notes, o->err, s->err_text, s->err_len);
			else
				fwrite(s->err_text, 1, s->err_len, o->err);
		}
		free(s->out_text);
		free(s->err_text);
		s->out_text = s->err_text = NULL;
		o->stopped = s->failed;
	}
}

bool isd_ordered_out_end(struct isd_ordered_out *o, size_t k, struct isd_task_out *t, bool failed)
{
	struct slot *s = &o->slots[k];
	bool ok = take(t->out, &t->out_buf, &s->out_text, &s->out_len) &&
	          take(t->err, &t->err_buf, &s->err_text, &s->err_len);
	s->failed = failed || !ok;
	bool text = s->out_text || s->err_text;
	if (text)
		atomic_fetch_add_explicit(&o->waiting, 1, memory_order_relaxed);
	atomic_store_explicit(&s->done, true, memory_order_release);
	if (text || s->failed) {
		/* this task's text or failure must reach the streams: wait for
		 * the writer */
		pthread_mutex_lock(&o->lock);
		advance(o);
		pthread_mutex_unlock(&o->lock);
	} else if (atomic_load_explicit(&o->waiting, memory_order_relaxed) > 0 &&
	           pthread_mutex_trylock(&o->lock) == 0) {
		/* a silent task may unblock others' text; never wait for that
		 * (whatever is left is written by isd_ordered_out_finish) */
		advance(o);
		pthread_mutex_unlock(&o->lock);
	}
	return ok;
}

void isd_ordered_out_finish(struct isd_ordered_out *o)
{
	pthread_mutex_lock(&o->lock);
	advance(o);
	pthread_mutex_unlock(&o->lock);
}

void isd_ordered_out_free(struct isd_ordered_out *o)
{
	if (!o)
		return;
	for (size_t k = 0; k < o->n; ++k) {
		free(o->slots[k].out_text);
		free(o->slots[k].err_text);
	}
	pthread_mutex_destroy(&o->lock);
	free(o);
}
