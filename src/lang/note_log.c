/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "note_log.h"

#include <stdlib.h>

void isd_note_log_init(struct isd_note_log *log, const struct isd_sources *sources)
{
	pthread_mutex_init(&log->lock, NULL);
	log->sources = sources;
	log->seen = NULL;
	log->n = log->cap = 0;
}

void isd_note_log_fini(struct isd_note_log *log)
{
	free(log->seen);
	pthread_mutex_destroy(&log->lock);
}

void isd_note_log_reset(struct isd_note_log *log)
{
	pthread_mutex_lock(&log->lock);
	log->n = 0;
	pthread_mutex_unlock(&log->lock);
}

const char *isd_note_log_text(const struct isd_note_log *log, struct isd_loc loc, size_t *len)
{
	if (!log || !log->sources || loc.src == ISD_SRC_NONE || loc.src >= log->sources->n)
		return NULL;
	const struct isd_source *s = &log->sources->v[loc.src];
	if (loc.off > s->len || loc.len > s->len - loc.off)
		return NULL;
	*len = loc.len;
	return s->text + loc.off;
}

static bool same_loc(struct isd_loc a, struct isd_loc b)
{
	return a.src == b.src && a.off == b.off && a.len == b.len;
}

/* A linear search: a run reaches few distinct noted locations (each is a
 * place in the source where a reading was ambiguous). */
bool isd_note_log_first(struct isd_note_log *log, struct isd_loc loc)
{
	if (!log)
		return true;
	bool first = true;
	pthread_mutex_lock(&log->lock);
	for (size_t i = 0; i < log->n && first; ++i)
		first = !same_loc(log->seen[i], loc);
	if (first) {
		if (log->n == log->cap) {
			size_t cap = log->cap ? 2 * log->cap : 16;
			struct isd_loc *v = realloc(log->seen, cap * sizeof *v);
			if (v) {
				log->seen = v;
				log->cap = cap;
			}
		}
		if (log->n < log->cap)
			log->seen[log->n++] = loc;
	}
	pthread_mutex_unlock(&log->lock);
	return first;
}

void isd_note_log_print(const struct isd_note_log *log, FILE *out, struct isd_loc loc,
                        const char *msg)
{
	if (!out)
		return;
	if (log && log->sources)
		isd_diag_print_note(out, log->sources, loc, msg);
	else
		fprintf(out, "note: %s\n", msg);
	fflush(out);
}
