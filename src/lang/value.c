/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "value.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "env.h"
#include "value_pool.h"


struct isd_obj *isd_obj_new(size_t size, enum isd_okind kind, bool zero)
{
	uint8_t size_class;
	struct isd_obj *o = isd_pool_alloc(size, zero, &size_class);
	if (!o)
		return NULL;
	o->kind = kind;
	o->size_class = size_class;
	o->next_dead = NULL;
	isd_refcount_init(&o->refs);
	return o;
}

/* What o holds, dropped onto *dead. */
static void drop_contents(struct isd_obj *o, struct isd_obj **dead)
{
	switch (o->kind) {
	case ISD_O_STR:
		break;
	case ISD_O_LIST: {
		struct isd_list *l = (struct isd_list *)o;
		for (size_t i = 0; i < l->n; ++i)
			isd_val_drop(l->v[i], dead);
		break;
	}
	case ISD_O_RECORD: {
		struct isd_record *r = (struct isd_record *)o;
		for (size_t i = 0; i < r->n; ++i) {
			if (!r->static_keys)
				free(r->keys[i]);
			isd_val_drop(r->v[i], dead);
		}
		break; /* the arrays are in the record's own block */
	}
	case ISD_O_FUNC: {
		struct isd_func *f = (struct isd_func *)o;
		isd_env_drop(f->closure, dead);
		free((void *)f->param_names);
		break;
	}
	case ISD_O_MODEL: {
		struct isd_model_obj *m = (struct isd_model_obj *)o;
		if (m->p_inline)
			m->type->fini(m->p);
		else
			m->type->free(m->p);
		break;
	}
	}
}

void isd_obj_free_dead(struct isd_obj *dead)
{
	while (dead) {
		struct isd_obj *o = dead;
		dead = o->next_dead;
		drop_contents(o, &dead);
		isd_pool_free(o, o->size_class);
	}
}

void isd_obj_free_last(struct isd_obj *o)
{
	o->next_dead = NULL;
	isd_obj_free_dead(o);
}

bool isd_val_str(const char *s, size_t len, struct isd_value *out)
{
	if (len > SIZE_MAX - sizeof(struct isd_str) - 1)
		return false;
	struct isd_str *o = (struct isd_str *)isd_obj_new(sizeof *o + len + 1, ISD_O_STR, false);
	if (!o)
		return false;
	o->len = len;
	memcpy(o->s, s, len);
	o->s[len] = '\0';
	out->kind = ISD_V_STR;
	out->u.o = &o->h;
	return true;
}

struct isd_list *isd_list_new(size_t n)
{
	if (n > (SIZE_MAX - sizeof(struct isd_list)) / sizeof(struct isd_value))
		return NULL;
	struct isd_list *l =
	        (struct isd_list *)isd_obj_new(sizeof *l + n * sizeof(struct isd_value), ISD_O_LIST, false);
	if (!l)
		return NULL;
	l->n = n;
	for (size_t i = 0; i < n; ++i)
		l->v[i] = isd_val_none();
	return l;
}

struct isd_value isd_val_list(struct isd_list *l)
{
	struct isd_value v = {.kind = ISD_V_LIST};
	v.u.o = &l->h;
	return v;
}

struct isd_record *isd_record_new(size_t n)
{
	/* one block: the record, its values, its keys (a record is made for
	 * every rms() and every {...}: one allocation instead of three) */
	size_t m = n ? n : 1;
	if (m > (SIZE_MAX - sizeof(struct isd_record)) / (sizeof(struct isd_value) + sizeof(char *)))
		return NULL;
	struct isd_record *r = (struct isd_record *)isd_obj_new(
	        sizeof *r + m * (sizeof(struct isd_value) + sizeof(char *)), ISD_O_RECORD, true);
	if (!r)
		return NULL;
	r->n = n;
	r->v = (struct isd_value *)(r + 1);
	r->keys = (char **)(r->v + m);
	return r;
}

struct isd_record *isd_record_new_static_keys(size_t n)
{
	struct isd_record *r = isd_record_new(n);
	if (r)
		r->static_keys = true;
	return r;
}

struct isd_value isd_val_record(struct isd_record *r)
{
	struct isd_value v = {.kind = ISD_V_RECORD};
	v.u.o = &r->h;
	return v;
}

bool isd_record_set(struct isd_record *r, size_t i, const char *key, struct isd_value v)
{
	char *k = r->static_keys ? (char *)key : strdup(key);
	if (!k) {
		isd_val_unref(v);
		return false;
	}
	if (!r->static_keys)
		free(r->keys[i]);
	isd_val_unref(r->v[i]);
	r->keys[i] = k;
	r->v[i] = v;
	return true;
}

bool isd_val_model(const struct isd_model_type *type, void *p, struct isd_value *out)
{
	struct isd_model_obj *m = (struct isd_model_obj *)isd_obj_new(sizeof *m, ISD_O_MODEL, false);
	if (!m) {
		type->free(p);
		return false;
	}
	m->type = type;
	m->p = p;
	m->p_inline = false;
	out->kind = ISD_V_OBJ;
	out->u.o = &m->h;
	return true;
}

void *isd_val_model_alloc(const struct isd_model_type *type, size_t size, struct isd_value *out)
{
	/* the object after the header, aligned for any type */
	size_t head = (sizeof(struct isd_model_obj) + _Alignof(max_align_t) - 1) /
	              _Alignof(max_align_t) * _Alignof(max_align_t);
	if (size > SIZE_MAX - head)
		return NULL;
	struct isd_model_obj *m = (struct isd_model_obj *)isd_obj_new(head + size, ISD_O_MODEL, true);
	if (!m)
		return NULL;
	m->type = type;
	m->p = (unsigned char *)m + head;
	m->p_inline = true;
	out->kind = ISD_V_OBJ;
	out->u.o = &m->h;
	return m->p;
}

const char *isd_val_type_name(struct isd_value v)
{
	switch (v.kind) {
	case ISD_V_NONE: return "nothing";
	case ISD_V_NUM: return "number";
	case ISD_V_BOOL: return "boolean";
	case ISD_V_STR: return "string";
	case ISD_V_LIST: return "list";
	case ISD_V_RECORD: return "record";
	case ISD_V_FUNC:
	case ISD_V_BUILTIN: return "function";
	case ISD_V_OBJ: return ((struct isd_model_obj *)v.u.o)->type->name;
	}
	return "value";
}

const char *isd_article(const char *noun)
{
	if (strpbrk(noun, "*/^"))
		return "";
	return noun[0] && strchr("aeiouAEIOU", noun[0]) ? "an " : "a ";
}

const char *isd_val_a_type_name(struct isd_value v)
{
	switch (v.kind) {
	case ISD_V_NONE: return "nothing (a call or statement that gives no value)";
	case ISD_V_NUM: return "a number";
	case ISD_V_BOOL: return "a boolean";
	case ISD_V_STR: return "a string";
	case ISD_V_LIST: return "a list";
	case ISD_V_RECORD: return "a record";
	case ISD_V_FUNC:
	case ISD_V_BUILTIN: return "a function";
	case ISD_V_OBJ: return ((struct isd_model_obj *)v.u.o)->type->a_name;
	}
	return "a value";
}
