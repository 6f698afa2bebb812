/* SPDX-License-Identifier: GPL-3.0-or-later
 * Element and field assignment: `x[0] = 1`, `r.a = 2`, `r.a[1] = 3`.
 * Values are immutable and shared (by other variables, closures, and the
 * threads of a sweep), so nothing is changed in place: the variable is
 * bound to a new value, a copy of the old one with the element or field
 * replaced, and whatever else held the old value still sees it unchanged.
 * Along a deeper target each container on the way is copied the same way.
 * Setting a field a record does not have adds it at the end. */
#include <stdlib.h>
#include <string.h>

#include "env.h"
#include "eval_priv.h"

/* One step of the target's path: which element or field of its container. */
struct step {
	const struct isd_node *node; /* the INDEX or FIELD node */
	size_t k;                    /* element or field position */
	const char *field;           /* a field's name, else NULL */
	struct isd_value key;        /* the string r["key"] names it by (held), or NONE */
	bool add;                    /* a field the record lacks (the last step only) */
};

/* The position step s picks in container c (borrowed); *child the value
 * there (borrowed), NONE for a field to add. */
static enum isd_status locate(struct isd_ctx *cx, struct isd_value c, struct step *s, bool last,
                              struct isd_value *child)
{
	const struct isd_node *n = s->node;
	enum isd_status st;
	*child = isd_val_none();
	s->field = NULL;
	s->add = false;
	if (n->kind == ISD_NODE_FIELD) {
		s->field = n->str;
	} else {
		struct isd_value iv;
		if ((st = isd_eval(cx, n->b, NULL, &iv)) != ISD_OK)
			return st;
		if (c.kind == ISD_V_RECORD && iv.kind == ISD_V_STR) {
			/* r["key"] = v: the field of that name (the string held until the end) */
			s->key = iv;
			s->field = ((const struct isd_str *)iv.u.o)->s;
		} else if (c.kind == ISD_V_LIST) {
			const struct isd_list *l = (const struct isd_list *)c.u.o;
			st = isd_index_of(cx, iv, n->b, l->n, &s->k);
			isd_val_unref(iv);
			if (st != ISD_OK)
				return st;
			*child = l->v[s->k];
			return ISD_OK;
		} else {
			isd_val_unref(iv);
			if (c.kind == ISD_V_STR)
				return isd_errorf(cx->dg, n->loc, ISD_E_TYPE,
				                  "the characters of a string cannot be set: join slices "
				                  "instead, s = s[:i] + \"x\" + s[i + 1:]");
			return isd_errorf(cx->dg, n->a->loc, ISD_E_TYPE,
			                  "cannot set an element of %s (only of a list, or a field of a record)",
			                  isd_val_a_type_name(c));
		}
	}
	if (c.kind != ISD_V_RECORD)
		return isd_errorf(cx->dg, n->a->loc, ISD_E_TYPE,
		                  "cannot set the field '%s' of %s (only a record's fields can be set)",
		                  s->field, isd_val_a_type_name(c));
	const struct isd_record *r = (const struct isd_record *)c.u.o;
	for (s->k = 0; s->k < r->n; ++s->k)
		if (strcmp(r->keys[s->k], s->field) == 0) {
			*child = r->v[s->k];
			return ISD_OK;
		}
	if (!last)
		return isd_errorf(cx->dg, n->loc, ISD_E_NAME,
		                  "no field '%s' in this record, so nothing inside it can be set",
		                  s->field);
	s->add = true; /* s->k == r->n: the new field goes last */
	return ISD_OK;
}

/* A copy of container c with the position of step s set to v (taken). */
static enum isd_status replaced(struct isd_ctx *cx, struct isd_value c, const struct step *s,
                                struct isd_value v, struct isd_value *out)
{
	if (c.kind == ISD_V_LIST) {
		const struct isd_list *src = (const struct isd_list *)c.u.o;
		struct isd_list *l = isd_list_new(src->n);
		if (!l) {
			isd_val_unref(v);
			return isd_err_nomem(cx, s->node->loc);
		}
		for (size_t i = 0; i < src->n; ++i) {
			l->v[i] = i == s->k ? v : src->v[i];
			if (i != s->k)
				isd_val_ref(l->v[i]);
		}
		*out = isd_val_list(l);
		return ISD_OK;
	}
	const struct isd_record *src = (const struct isd_record *)c.u.o;
	size_t n = src->n + (s->add ? 1 : 0);
	struct isd_record *r = isd_record_new(n);
	bool ok = r != NULL, v_taken = false;
	for (size_t i = 0; ok && i < n; ++i) {
		struct isd_value e = i == s->k ? v : src->v[i];
		if (i != s->k)
			isd_val_ref(e);
		v_taken |= i == s->k;
		ok = isd_record_set(r, i, i < src->n ? src->keys[i] : s->field, e);
	}
	if (!ok) {
		if (r)
			isd_val_unref(isd_val_record(r));
		if (!v_taken)
			isd_val_unref(v);
		return isd_err_nomem(cx, s->node->loc);
	}
	*out = isd_val_record(r);
	return ISD_OK;
}

enum isd_status isd_exec_update(struct isd_ctx *cx, const struct isd_node *s)
{
	size_t depth = 0;
	for (const struct isd_node *t = s->b; t->kind != ISD_NODE_NAME; t = t->a)
		++depth;
	struct step few[8];
	struct step *path = depth <= 8 ? few : malloc(depth * sizeof *path);
	struct isd_value *held = malloc((depth + 1) * sizeof *held);
	if (!path || !held) {
		if (path != few)
			free(path);
		free(held);
		return isd_err_nomem(cx, s->loc);
	}
	size_t i = depth;
	for (const struct isd_node *t = s->b; t->kind != ISD_NODE_NAME; t = t->a)
		path[--i] = (struct step){.node = t, .key = isd_val_none()}; /* path[0]: nearest the variable */
	/* the new value first, then the positions, as the target is read */
	struct isd_value v;
	enum isd_status st = isd_eval(cx, s->a, NULL, &v);
	if (st == ISD_OK && v.kind == ISD_V_NONE)
		st = isd_errorf(cx->dg, s->a->loc, ISD_E_TYPE, "this expression has no value to assign");
	const struct isd_value *root = st == ISD_OK ? isd_globals_get(cx->globals, s->str) : NULL;
	if (st == ISD_OK && !root)
		st = isd_errorf(cx->dg, s->oploc, ISD_E_NAME,
		                "cannot set a part of '%s': it has no value yet (assign it first)", s->str);
	/* held[i] is the container that step i looks into, borrowed from the
	 * variable's value (which holds them all while this runs) */
	if (st == ISD_OK)
		held[0] = *root;
	for (i = 0; st == ISD_OK && i < depth; ++i)
		st = locate(cx, held[i], &path[i], i + 1 == depth, &held[i + 1]);
	/* from the innermost out, each container copied with its part replaced */
	for (i = depth; st == ISD_OK && i-- > 0;) {
		struct isd_value c;
		st = replaced(cx, held[i], &path[i], v, &c);
		v = st == ISD_OK ? c : isd_val_none();
	}
	if (st == ISD_OK && !isd_globals_set(cx->globals, s->str, v))
		st = isd_err_nomem(cx, s->loc);
	else if (st != ISD_OK)
		isd_val_unref(v);
	for (i = 0; i < depth; ++i)
		isd_val_unref(path[i].key);
	if (path != few)
		free(path);
	free(held);
	return st;
}
