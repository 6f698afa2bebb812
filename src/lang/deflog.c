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
	/* a repeat of the last one is common (x * x); others go at the end */
	if (r->n > 0 && strcmp(r->v[r->n - 1], name) == 0)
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

/* Push n on the walk's stack (NULL-safe). */
static void walk_push(struct reads *r, const struct isd_node ***stack, size_t *n, size_t *cap,
                      const struct isd_node *node)
{
	if (!node || r->nomem)
		return;
	if (*n == *cap) {
		size_t c = *cap ? *cap * 2 : 64;
		const struct isd_node **v = realloc(*stack, c * sizeof *v);
		if (!v) {
			r->nomem = true;
			return;
		}
		*stack = v;
		*cap = c;
	}
	(*stack)[(*n)++] = node;
}

/* Without recursion: a chain of 20,000 '+' is a tree as deep. */
static void collect(struct reads *r, const struct isd_node *root)
{
	const struct isd_node **stack = NULL;
	size_t n = 0, cap = 0;
	walk_push(r, &stack, &n, &cap, root);
	while (n > 0 && !r->nomem) {
		const struct isd_node *node = stack[--n];
		if (node->kind == ISD_NODE_NAME && node->ref != ISD_REF_LOCAL &&
		    node->ref != ISD_REF_BUILTIN)
			add_read(r, node->str);
		walk_push(r, &stack, &n, &cap, node->a);
		walk_push(r, &stack, &n, &cap, node->b);
		walk_push(r, &stack, &n, &cap, node->c);
		for (size_t i = 0; i < node->nargs; ++i)
			walk_push(r, &stack, &n, &cap, node->args[i].value);
		for (size_t i = 0; i < node->nparams; ++i)
			walk_push(r, &stack, &n, &cap, node->params[i].def);
	}
	free(stack);
}

static int by_text(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sort r's names and drop the repeats. */
static void unique(struct reads *r)
{
	if (r->n < 2)
		return;
	qsort(r->v, r->n, sizeof *r->v, by_text);
	size_t k = 1;
	for (size_t i = 1; i < r->n; ++i) {
		if (strcmp(r->v[i], r->v[k - 1]) == 0)
			free(r->v[i]);
		else
			r->v[k++] = r->v[i];
	}
	r->n = k;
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

static bool define_one(struct isd_deflog *log, const char *name, const char *prefix,
                       const char *text, size_t len, const struct isd_node *stmt, bool same_stmt)
{
	struct reads r = {0};
	collect(&r, stmt);
	unique(&r);
	struct isd_deflog_event e = {strdup(name), NULL, r.v, r.n, same_stmt};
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

bool isd_deflog_define(struct isd_deflog *log, const char *name, const char *prefix,
                       const char *text, size_t len, const struct isd_node *stmt)
{
	return define_one(log, name, prefix, text, len, stmt, false);
}

bool isd_deflog_define_all(struct isd_deflog *log, const char *const *names, size_t n,
                           const char *text, size_t len, const struct isd_node *stmt)
{
	size_t start = log->n;
	for (size_t i = 0; i < n; ++i)
		if (!define_one(log, names[i], "", text, len, stmt, i > 0)) {
			while (log->n > start) /* all of them or none */
				event_fini(&log->v[--log->n]);
			return false;
		}
	return true;
}

bool isd_deflog_clear(struct isd_deflog *log, const char *name)
{
	struct isd_deflog_event e = {strdup(name), NULL, NULL, 0, false};
	if (!e.name || !push(log, e)) {
		free(e.name);
		return false;
	}
	return true;
}

/* The events sorted by name, then by when they happened: the events of a
 * name are a run of `order`, and the one in force at any point is found
 * by two binary searches. */
struct slot {
	const char *name;
	size_t k; /* the event */
};

struct index {
	const struct isd_deflog *log;
	struct slot *order;
};

static int by_name_then_time(const void *a, const void *b)
{
	const struct slot *x = a, *y = b;
	int c = strcmp(x->name, y->name);
	return c ? c : (x->k > y->k) - (x->k < y->k);
}

/* The definition of `name` in force just before event `before`: its
 * index, or -1 when there is none or the latest event is a clear. */
static long latest_def(const struct index *ix, const char *name, size_t before)
{
	const struct isd_deflog *log = ix->log;
	/* the first event of the name, then the last of them before `before` */
	size_t lo = 0, hi = log->n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (strcmp(ix->order[mid].name, name) < 0)
			lo = mid + 1;
		else
			hi = mid;
	}
	size_t first = lo;
	hi = log->n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (ix->order[mid].k < before && strcmp(ix->order[mid].name, name) == 0)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo == first)
		return -1;
	size_t k = ix->order[lo - 1].k;
	return log->v[k].text ? (long)k : -1;
}

/* Mark what statement k needs: for each name it reads, the definition in
 * force where k runs; and, as the value read may be a function whose body
 * reads more when k calls it, that definition's reads, in force where k
 * runs too, and so on.  Newly needed statements go on *todo.  seen[d] ==
 * k + 1 marks the definitions already followed for k. */
static void mark_reads(const struct index *ix, size_t k, bool *needed, size_t *seen,
                       size_t *stack, size_t *todo, size_t *ntodo)
{
	const struct isd_deflog *log = ix->log;
	size_t nstack = 0;
	stack[nstack++] = k;
	seen[k] = k + 1;
	while (nstack) {
		const struct isd_deflog_event *q = &log->v[stack[--nstack]];
		for (size_t i = 0; i < q->nreads; ++i) {
			long d = latest_def(ix, q->reads[i], k);
			if (d < 0)
				continue;
			if (!needed[d]) {
				needed[d] = true;
				todo[(*ntodo)++] = (size_t)d;
			}
			if (seen[d] != k + 1) {
				seen[d] = k + 1;
				stack[nstack++] = (size_t)d;
			}
		}
	}
}

bool isd_deflog_write(const struct isd_deflog *log, bool (*live)(const char *name, void *ud),
                      void *ud, FILE *f)
{
	size_t n = log->n;
	struct index ix = {log, malloc((n + 1) * sizeof *ix.order)};
	bool *needed = calloc(n + 1, sizeof *needed);
	size_t *seen = calloc(n + 1, sizeof *seen);
	size_t *stack = calloc(n + 1, sizeof *stack);
	size_t *todo = calloc(n + 1, sizeof *todo);
	bool ok = ix.order && needed && seen && stack && todo;
	size_t ntodo = 0;
	for (size_t k = 0; ok && k < n; ++k)
		ix.order[k] = (struct slot){log->v[k].name, k};
	if (ok)
		qsort(ix.order, n, sizeof *ix.order, by_name_then_time);
	/* the roots: the latest definition of each live name but `_` (the
	 * REPL's last value, made again only when something reads it) */
	for (size_t k = 0; ok && k < n; ++k) {
		const struct isd_deflog_event *e = &log->v[k];
		if (e->text && strcmp(e->name, "_") != 0 && latest_def(&ix, e->name, n) == (long)k &&
		    live(e->name, ud)) {
			needed[k] = true;
			todo[ntodo++] = k;
		}
	}
	/* each statement is marked needed once, so todo never overflows; a
	 * statement that defined several names is needed for all of them when
	 * needed for one (it runs whole), and written once, at its first */
	while (ok && ntodo) {
		while (ntodo)
			mark_reads(&ix, todo[--ntodo], needed, seen, stack, todo, &ntodo);
		for (size_t k = 0; k < n; ++k) {
			if (!needed[k] || !(log->v[k].same_stmt || (k + 1 < n && log->v[k + 1].same_stmt)))
				continue;
			size_t first = k, last = k;
			while (log->v[first].same_stmt)
				--first;
			while (last + 1 < n && log->v[last + 1].same_stmt)
				++last;
			for (size_t j = first; j <= last; ++j)
				if (!needed[j]) {
					needed[j] = true;
					todo[ntodo++] = j;
				}
		}
	}
	for (size_t k = 0; ok && k < n; ++k)
		if (needed[k] && !log->v[k].same_stmt)
			fprintf(f, "%s\n", log->v[k].text);
	/* names made on the way that the session no longer has, each once: at
	 * the first event of its run in `order` that is needed */
	bool any = false;
	for (size_t i = 0; ok && i < n; ++i) {
		const char *name = ix.order[i].name;
		bool first_of_name = i == 0 || strcmp(ix.order[i - 1].name, name) != 0;
		if (!first_of_name || live(name, ud))
			continue;
		bool made = false;
		for (size_t j = i; j < n && strcmp(ix.order[j].name, name) == 0; ++j)
			made = made || needed[ix.order[j].k];
		if (!made)
			continue;
		fprintf(f, "%s\"%s\"", any ? ", " : "clear(", name);
		any = true;
	}
	if (any)
		fputs(")\n", f);
	free(ix.order);
	free(needed);
	free(seen);
	free(stack);
	free(todo);
	return ok;
}
