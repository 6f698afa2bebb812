/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "deflog.h"

#include <stdlib.h>
#include <string.h>

void isd_deflog_init(struct isd_deflog *log)
{
	log->v = NULL;
	log->n = log->cap = 0;
}

static void event_fini(struct isd_deflog_event *e)
{
	free(e->name);
	free(e->text);
	for (size_t i = 0; i < e->nreads; ++i)
		free(e->reads[i]);
	free(e->reads);
}

void isd_deflog_fini(struct isd_deflog *log)
{
	for (size_t i = 0; i < log->n; ++i)
		event_fini(&log->v[i]);
	free(log->v);
	isd_deflog_init(log);
}

/* The names a tree mentions that are not parameters or builtins. */
struct reads {
	char **v;
	size_t n, cap;
	bool nomem;
};

static void add_read(struct reads *r, const char *name)
{
	for (size_t i = 0; i < r->n; ++i)
		if (strcmp(r->v[i], name) == 0)
			return;
	if (r->n == r->cap) {
		size_t cap = r->cap ? r->cap * 2 : 8;
		char **v = realloc(r->v, cap * sizeof *v);
		if (!v) {
			r->nomem = true;
			return;
		}
		r->v = v;
		r->cap = cap;
	}
	if (!(r->v[r->n] = strdup(name))) {
		r->nomem = true;
		return;
	}
	++r->n;
}

/* The parser bounds the nesting of a tree, and with it this recursion. */
static void collect(struct reads *r, const struct isd_node *n)
{
	if (!n || r->nomem)
		return;
	if (n->kind == ISD_NODE_NAME && n->ref != ISD_REF_LOCAL && n->ref != ISD_REF_BUILTIN)
		add_read(r, n->str);
	collect(r, n->a);
	collect(r, n->b);
	collect(r, n->c);
	for (size_t i = 0; i < n->nargs; ++i)
		collect(r, n->args[i].value);
	for (size_t i = 0; i < n->nparams; ++i)
		collect(r, n->params[i].def);
}

static bool push(struct isd_deflog *log, struct isd_deflog_event e)
{
	if (log->n == log->cap) {
		size_t cap = log->cap ? log->cap * 2 : 32;
		struct isd_deflog_event *v = realloc(log->v, cap * sizeof *v);
		if (!v)
			return false;
		log->v = v;
		log->cap = cap;
	}
	log->v[log->n++] = e;
	return true;
}

bool isd_deflog_define(struct isd_deflog *log, const char *name, const char *prefix,
                       const char *text, size_t len, const struct isd_node *stmt)
{
	struct reads r = {0};
	collect(&r, stmt);
	struct isd_deflog_event e = {strdup(name), NULL, r.v, r.n};
	size_t np = strlen(prefix);
	if ((e.text = malloc(np + len + 1))) {
		memcpy(e.text, prefix, np);
		memcpy(e.text + np, text, len);
		e.text[np + len] = '\0';
	}
	if (r.nomem || !e.name || !e.text || !push(log, e)) {
		event_fini(&e);
		return false;
	}
	return true;
}

bool isd_deflog_clear(struct isd_deflog *log, const char *name)
{
	struct isd_deflog_event e = {strdup(name), NULL, NULL, 0};
	if (!e.name || !push(log, e)) {
		free(e.name);
		return false;
	}
	return true;
}

/* The latest event for `name` before event `before`: its index, or -1
 * when there is none or it is a clear (nothing was bound there). */
static long latest_def(const struct isd_deflog *log, const char *name, size_t before)
{
	for (size_t k = before; k-- > 0;)
		if (strcmp(log->v[k].name, name) == 0)
			return log->v[k].text ? (long)k : -1;
	return -1;
}

/* Mark what statement k needs: for each name it reads, the definition in
 * force where k runs; and, as the value read may be a function whose body
 * reads more when k calls it, that definition's reads, in force where k
 * runs too, and so on.  Newly needed statements go on *todo. */
static void mark_reads(const struct isd_deflog *log, size_t k, bool *needed, bool *seen,
                       size_t *stack, size_t *todo, size_t *ntodo)
{
	size_t nstack = 0;
	memset(seen, 0, log->n * sizeof *seen);
	stack[nstack++] = k;
	seen[k] = true;
	while (nstack) {
		const struct isd_deflog_event *q = &log->v[stack[--nstack]];
		for (size_t i = 0; i < q->nreads; ++i) {
			long d = latest_def(log, q->reads[i], k);
			if (d < 0)
				continue;
			if (!needed[d]) {
				needed[d] = true;
				todo[(*ntodo)++] = (size_t)d;
			}
			if (!seen[d]) {
				seen[d] = true;
				stack[nstack++] = (size_t)d;
			}
		}
	}
}

bool isd_deflog_write(const struct isd_deflog *log, bool (*live)(const char *name, void *ud),
                      void *ud, FILE *f)
{
	size_t n = log->n;
	bool *needed = calloc(n + 1, sizeof *needed);
	bool *seen = calloc(n + 1, sizeof *seen);
	size_t *stack = calloc(n + 1, sizeof *stack);
	size_t *todo = calloc(n + 1, sizeof *todo);
	bool ok = needed && seen && stack && todo;
	size_t ntodo = 0;
	/* the roots: the latest definition of each live name but `_` (the
	 * REPL's last value, made again only when something reads it) */
	for (size_t k = 0; ok && k < n; ++k) {
		const struct isd_deflog_event *e = &log->v[k];
		if (e->text && strcmp(e->name, "_") != 0 && latest_def(log, e->name, n) == (long)k &&
		    live(e->name, ud)) {
			needed[k] = true;
			todo[ntodo++] = k;
		}
	}
	/* each statement is marked needed once, so todo never overflows */
	while (ok && ntodo)
		mark_reads(log, todo[--ntodo], needed, seen, stack, todo, &ntodo);
	for (size_t k = 0; ok && k < n; ++k)
		if (needed[k])
			fprintf(f, "%s\n", log->v[k].text);
	/* names made on the way that the session no longer has */
	bool any = false;
	for (size_t k = 0; ok && k < n; ++k) {
		const char *name = log->v[k].name;
		if (!needed[k] || live(name, ud))
			continue;
		bool first = true; /* written once: at its first needed definition */
		for (size_t j = 0; j < k; ++j)
			first = first && !(needed[j] && strcmp(log->v[j].name, name) == 0);
		if (!first)
			continue;
		fprintf(f, "%s\"%s\"", any ? ", " : "clear(", name);
		any = true;
	}
	if (any)
		fputs(")\n", f);
	free(needed);
	free(seen);
	free(stack);
	free(todo);
	return ok;
}
