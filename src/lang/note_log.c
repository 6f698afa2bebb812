/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "note_log.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

/* A marked note: MARK, "src off len size\n", then the note's size bytes.
 * The record separator does not occur in isd's own text. */
#define MARK '\x1e'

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

bool isd_note_log_seen(struct isd_note_log *log, struct isd_loc loc)
{
	if (!log)
		return false;
	bool seen = false;
	pthread_mutex_lock(&log->lock);
	for (size_t i = 0; i < log->n && !seen; ++i)
		seen = same_loc(log->seen[i], loc);
	pthread_mutex_unlock(&log->lock);
	return seen;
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

void isd_note_log_print_marked(const struct isd_note_log *log, FILE *out, struct isd_loc loc,
                               const char *msg)
{
	if (!out)
		return;
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	if (m) {
		isd_note_log_print(log, m, loc, msg);
		if (fclose(m) == 0)
			fprintf(out, "%c%" PRIu32 " %" PRIu32 " %" PRIu32 " %zu\n%s", MARK, loc.src,
			        loc.off, loc.len, len, text);
	}
	free(text);
}

void isd_note_log_write(struct isd_note_log *log, FILE *out, const char *text, size_t len)
{
	const char *p = text, *end = text + len;
	while (log && p < end) {
		const char *mark = memchr(p, MARK, (size_t)(end - p));
		if (!mark)
			break;
		fwrite(p, 1, (size_t)(mark - p), out);
		const char *nl = memchr(mark, '\n', (size_t)(end - mark));
		char head[96];
		size_t hl = nl ? (size_t)(nl - mark - 1) : 0;
		struct isd_loc loc;
		size_t size;
		if (!nl || hl >= sizeof head) {
			p = mark + 1; /* not a mark of ours: leave it out */
			continue;
		}
		memcpy(head, mark + 1, hl);
		head[hl] = '\0';
		if (sscanf(head, "%" SCNu32 " %" SCNu32 " %" SCNu32 " %zu", &loc.src, &loc.off, &loc.len,
		           &size) != 4 ||
		    size > (size_t)(end - nl - 1)) {
			p = nl + 1;
			continue;
		}
		if (isd_note_log_first(log, loc))
			fwrite(nl + 1, 1, size, out);
		p = nl + 1 + size;
	}
	if (p < end)
		fwrite(p, 1, (size_t)(end - p), out);
	fflush(out);
}
