/* isd — the output of parallel tasks in task order (see ordered_out.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "ordered_out.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>

struct slot {
	char *out_text, *err_text;
	size_t out_len, err_len;
	bool done, failed;
};

struct isd_ordered_out {
	FILE *out, *err;
	size_t n;
	pthread_mutex_t lock; /* guards the fields below */
	size_t next;          /* the first task not yet written */
	bool stopped;         /* a failed task was written: write no more */
	struct slot slots[];
};

struct isd_ordered_out *isd_ordered_out_new(size_t n, FILE *out, FILE *err)
{
	if (n > (SIZE_MAX - sizeof(struct isd_ordered_out)) / sizeof(struct slot))
		return NULL;
	struct isd_ordered_out *o = calloc(1, sizeof *o + n * sizeof o->slots[0]);
	if (!o)
		return NULL;
	o->out = out;
	o->err = err;
	o->n = n;
	pthread_mutex_init(&o->lock, NULL);
	return o;
}

bool isd_ordered_out_begin(struct isd_task_out *t)
{
	*t = (struct isd_task_out){0};
	t->out = open_memstream(&t->out_text, &t->out_len);
	t->err = open_memstream(&t->err_text, &t->err_len);
	if (t->out && t->err)
		return true;
	if (t->out)
		fclose(t->out);
	if (t->err)
		fclose(t->err);
	free(t->out_text);
	free(t->err_text);
	*t = (struct isd_task_out){0};
	return false;
}

/* Write a finished task's texts to the real streams and release them. */
static void write_slot(struct isd_ordered_out *o, struct slot *s)
{
	if (s->out_len)
		fwrite(s->out_text, 1, s->out_len, o->out);
	if (s->err_len) {
		/* the task's lines before its warnings, as on a terminal when
		 * the task runs alone */
		fflush(o->out);
		fwrite(s->err_text, 1, s->err_len, o->err);
	}
	free(s->out_text);
	free(s->err_text);
	s->out_text = s->err_text = NULL;
}

void isd_ordered_out_end(struct isd_ordered_out *o, size_t k, struct isd_task_out *t, bool failed)
{
	/* closing a memstream makes its text and length final */
	fclose(t->out);
	fclose(t->err);
	pthread_mutex_lock(&o->lock);
	struct slot *s = &o->slots[k];
	*s = (struct slot){t->out_text, t->err_text, t->out_len, t->err_len, true, failed};
	while (!o->stopped && o->next < o->n && o->slots[o->next].done) {
		struct slot *head = &o->slots[o->next++];
		write_slot(o, head);
		o->stopped = head->failed;
	}
	pthread_mutex_unlock(&o->lock);
	*t = (struct isd_task_out){0};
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
