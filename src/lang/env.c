/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "env.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void isd_globals_init(struct isd_globals *g)
{
	g->names = NULL;
	g->vals = NULL;
	g->n = g->cap = 0;
}

void isd_globals_fini(struct isd_globals *g)
{
	for (size_t i = 0; i < g->cap; ++i)
		if (g->names[i]) {
			free(g->names[i]);
			isd_val_unref(g->vals[i]);
		}
	free(g->names);
	free(g->vals);
	isd_globals_init(g);
}

static size_t hash(const char *s)
{
	size_t h = 1469598103934665603u;
	for (; *s; ++s)
		h = (h ^ (unsigned char)*s) * 1099511628211u;
	return h;
}

static size_t slot(const struct isd_globals *g, const char *name)
{
	size_t i = hash(name) & (g->cap - 1);
	while (g->names[i] && strcmp(g->names[i], name) != 0)
		i = (i + 1) & (g->cap - 1);
	return i;
}

struct isd_value *isd_globals_get(const struct isd_globals *g, const char *name)
{
	if (!g->cap)
		return NULL;
	size_t i = slot(g, name);
	return g->names[i] ? &g->vals[i] : NULL;
}

static bool grow(struct isd_globals *g)
{
	size_t cap = g->cap ? g->cap * 2 : 64;
	char **names = calloc(cap, sizeof *names);
	struct isd_value *vals = calloc(cap, sizeof *vals);
	if (!names || !vals) {
		free(names);
		free(vals);
		return false;
	}
	struct isd_globals ng = {names, vals, g->n, cap};
	for (size_t i = 0; i < g->cap; ++i)
		if (g->names[i]) {
			size_t j = slot(&ng, g->names[i]);
			names[j] = g->names[i];
			vals[j] = g->vals[i];
		}
	free(g->names);
	free(g->vals);
	*g = ng;
	return true;
}

bool isd_globals_set(struct isd_globals *g, const char *name, struct isd_value v)
{
	if ((g->n + 1) * 2 > g->cap && !grow(g)) {
		isd_val_unref(v);
		return false;
	}
	size_t i = slot(g, name);
	if (g->names[i]) {
		isd_val_unref(g->vals[i]);
		g->vals[i] = v;
		return true;
	}
	char *k = strdup(name);
	if (!k) {
		isd_val_unref(v);
		return false;
	}
	g->names[i] = k;
	g->vals[i] = v;
	++g->n;
	return true;
}

bool isd_globals_remove(struct isd_globals *g, const char *name)
{
	if (!g->cap)
		return false;
	size_t i = slot(g, name), mask = g->cap - 1;
	if (!g->names[i])
		return false;
	free(g->names[i]);
	isd_val_unref(g->vals[i]);
	g->names[i] = NULL;
	--g->n;
	/* Linear probing without tombstones: move back every later name of the
	 * run that may no longer be reached past the hole (Knuth's Algorithm R). */
	for (size_t j = (i + 1) & mask; g->names[j]; j = (j + 1) & mask) {
		size_t home = hash(g->names[j]) & mask;
		/* j stays if its home lies cyclically in (i, j] */
		bool stays = i <= j ? (i < home && home <= j) : (i < home || home <= j);
		if (stays)
			continue;
		g->names[i] = g->names[j];
		g->vals[i] = g->vals[j];
		g->names[j] = NULL;
		i = j;
	}
	return true;
}

struct isd_env *isd_env_new(struct isd_env *parent, size_t n)
{
	if (n > (SIZE_MAX - sizeof(struct isd_env)) / sizeof(struct isd_value))
		return NULL;
	struct isd_env *e = malloc(sizeof *e + n * sizeof(struct isd_value));
	if (!e)
		return NULL;
	isd_env_init(e, parent, n);
	return e;
}

void isd_env_init(struct isd_env *e, struct isd_env *parent, size_t n)
{
	isd_refcount_init(&e->refs);
	e->parent = parent;
	if (parent)
		isd_refcount_take(&parent->refs);
	e->n = n;
	e->params = NULL;
	for (size_t i = 0; i < n; ++i)
		e->vals[i] = isd_val_none();
}

void isd_env_fini(struct isd_env *e)
{
	struct isd_obj *dead = NULL;
	for (size_t i = 0; i < e->n; ++i)
		isd_val_drop(e->vals[i], &dead);
	isd_env_drop(e->parent, &dead);
	isd_obj_free_dead(dead);
}

void isd_env_drop(struct isd_env *e, struct isd_obj **dead)
{
	while (e && isd_refcount_drop(&e->refs)) {
		struct isd_env *parent = e->parent;
		for (size_t i = 0; i < e->n; ++i)
			isd_val_drop(e->vals[i], dead);
		free(e);
		e = parent;
	}
}

void isd_env_unref(struct isd_env *e)
{
	struct isd_obj *dead = NULL;
	isd_env_drop(e, &dead);
	isd_obj_free_dead(dead);
}

struct isd_value *isd_env_lookup(struct isd_env *e, const char *name)
{
	for (; e; e = e->parent)
		for (size_t i = 0; i < e->n; ++i)
			if (strcmp(e->params[i].name, name) == 0)
				return &e->vals[i];
	return NULL;
}
