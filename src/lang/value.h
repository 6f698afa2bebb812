/* isd — runtime values.  Numbers, booleans and builtins are held inline;
 * strings, lists, records, functions and model objects are reference
 * counted heap objects.  Functions borrow their arguments and return a new
 * reference (isd_val_ref / isd_val_unref).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_VALUE_H
#define ISD_LANG_VALUE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "isd/refcount.h"
#include "isd/units.h"

enum isd_vkind {
	ISD_V_NONE,    /* the result of statements with nothing to show */
	ISD_V_NUM,
	ISD_V_BOOL,
	ISD_V_STR,
	ISD_V_LIST,
	ISD_V_RECORD,
	ISD_V_FUNC,    /* user function or lambda */
	ISD_V_BUILTIN,
	ISD_V_OBJ,     /* a model object: network, vehicle, road, table, run */
};

/* The unit a number is shown in after `in` (interned in the session). */
struct isd_disp_unit {
	const char *text;
	double factor;
	struct isd_dim dim;
};

struct isd_obj;
struct isd_builtin;

struct isd_value {
	enum isd_vkind kind;
	union {
		struct {
			double x;          /* SI */
			struct isd_dim dim;
			/* An angular frequency by derivation (a square root of an
			 * angle-free inverse time squared, sqrt(k/m)), kept through
			 * scaling by plain numbers other than factors of pi (which
			 * turn radians into cycles): it converts to and from angle
			 * units without a note (angle_note.h).  Never changes x. */
			bool angular;
			const struct isd_disp_unit *disp; /* or NULL: SI */
		} q;
		bool b;
		const struct isd_builtin *bi;
		struct isd_obj *o;
	} u;
};

/* The arithmetic a model type may define (the language's + - * /). */
enum isd_op_kind { ISD_OPK_ADD, ISD_OPK_SUB, ISD_OPK_MUL, ISD_OPK_DIV };

/* Common head of heap objects. */
enum isd_okind {
	ISD_O_STR,
	ISD_O_LIST,
	ISD_O_RECORD,
	ISD_O_FUNC,
	ISD_O_MODEL, /* see struct isd_model_obj */
};

struct isd_obj {
	struct isd_refcount refs; /* sweeps share values across threads */
	enum isd_okind kind;
	uint8_t size_class;        /* where its block goes back (value_pool.h) */
	struct isd_obj *next_dead; /* while being freed: the next one to free */
};

/* A new object of `size` bytes (zeroed when `zero`) with its header set:
 * kind, one reference, its block's size class.  NULL when out of memory.
 * Every object is made here, so that freeing it knows its block. */
struct isd_obj *isd_obj_new(size_t size, enum isd_okind kind, bool zero);

struct isd_str {
	struct isd_obj h;
	size_t len;
	char s[];
};

struct isd_list {
	struct isd_obj h;
	size_t n;
	struct isd_value v[];
};

struct isd_record {
	struct isd_obj h;
	size_t n;
	char **keys;           /* each owned (unless static_keys); the array is in the record's block */
	struct isd_value *v;   /* in the record's block */
	bool static_keys;      /* the keys are the caller's, living as long as the program */
};

struct isd_node;
struct isd_env;
struct isd_func {
	struct isd_obj h;
	const char *name;               /* "fn name" or "lambda" (session arena) */
	const struct isd_param *params; /* session arena */
	size_t nparams;
	const struct isd_node *body;    /* session arena */
	struct isd_env *closure;        /* referenced; NULL: the global scope */
	bool frame_unkept;              /* no call's frame outlives it: see ast.h */
	const char *const *param_names; /* for keyword completion (owned) */
};

/* Model objects (networks, vehicles, roads, tables, runs) share one kind
 * with a vtable so the evaluator needs no knowledge of each. */
struct isd_model_type {
	const char *name; /* "network", "vehicle", "table", ... */
	void (*free)(void *p);
	/* Print for the user (top level when `top`); digits = significant digits. */
	void (*print)(FILE *out, const void *p, int digits, bool csv);
	/* `.name` access; returns ISD_E_NAME if there is no such field.  ctx is
	 * the evaluation context (struct isd_ctx *). */
	int (*field)(const void *p, const char *name, struct isd_value *out, void *ctx);
	/* Optional: len(x), x[i] and fields(x). */
	size_t (*len)(const void *p);
	int (*index)(const void *p, size_t i, struct isd_value *out, void *ctx);
	const char *(*field_name)(const void *p, size_t i); /* NULL past the end */
	/* Optional: a op b where a or b is of this type (roads add and scale).
	 * Returns ISD_E_TYPE when the operation means nothing for the type. */
	int (*binop)(enum isd_op_kind op, struct isd_value a, struct isd_value b, struct isd_value *out,
	             void *ctx);
	/* How messages name a value of this type, article included: "an air
	 * spring", "a paper road (paper_road(...))" (finer than `name`, which
	 * type() returns and several types share). */
	const char *a_name;
	/* Optional: `x in unit` for a value of this type (du: the unit, interned
	 * for the session).  Returns ISD_OK with a new value in *out;
	 * ISD_E_DIM when nothing in the value has the unit's dimension, with
	 * the reason in why[0..nwhy) ("no column of this table is frequency");
	 * ISD_E_NOMEM.  Without it, `in` refuses the type. */
	int (*in_unit)(const void *p, const struct isd_disp_unit *du, struct isd_value *out, char *why,
	               size_t nwhy);
	/* Optional: release what p holds without freeing p, for a model made
	 * by isd_val_model_alloc (p in the value's own block). */
	void (*fini)(void *p);
};

struct isd_model_obj {
	struct isd_obj h;
	const struct isd_model_type *type;
	void *p;
	bool p_inline; /* p is in this block (isd_val_model_alloc): type->fini */
};

static inline struct isd_value isd_val_none(void) { return (struct isd_value){.kind = ISD_V_NONE}; }
static inline struct isd_value isd_val_num(double x, struct isd_dim d)
{
	struct isd_value v = {.kind = ISD_V_NUM};
	v.u.q.x = x;
	v.u.q.dim = d;
	v.u.q.angular = false;
	v.u.q.disp = NULL;
	return v;
}
static inline struct isd_value isd_val_bool(bool b)
{
	struct isd_value v = {.kind = ISD_V_BOOL};
	v.u.b = b;
	return v;
}

/* Whether v is a counted heap object (numbers, booleans, builtins are
 * not).  Inline with ref and unref: every argument and result passes here. */
static inline bool isd_val_counted(struct isd_value v)
{
	return v.kind == ISD_V_STR || v.kind == ISD_V_LIST || v.kind == ISD_V_RECORD ||
	       v.kind == ISD_V_FUNC || v.kind == ISD_V_OBJ;
}
static inline void isd_val_ref(struct isd_value v)
{
	if (isd_val_counted(v))
		isd_refcount_take(&v.u.o->refs);
}
/* Free an object whose last reference was just dropped, and what it held. */
void isd_obj_free_last(struct isd_obj *o);
static inline void isd_val_unref(struct isd_value v)
{
	if (isd_val_counted(v) && isd_refcount_drop(&v.u.o->refs))
		isd_obj_free_last(v.u.o);
}
/* Releasing without recursion, for values nested as deep as a script is
 * long: isd_val_drop releases one reference and, when it was the last,
 * puts the object on the list *dead instead of freeing it; isd_obj_free_dead
 * frees a list, adding what each object held as it goes. */
static inline void isd_val_drop(struct isd_value v, struct isd_obj **dead)
{
	if (isd_val_counted(v) && isd_refcount_drop(&v.u.o->refs)) {
		v.u.o->next_dead = *dead;
		*dead = v.u.o;
	}
}
void isd_obj_free_dead(struct isd_obj *dead);

/* Constructors return false when out of memory (out is then untouched). */
bool isd_val_str(const char *s, size_t len, struct isd_value *out);
struct isd_list *isd_list_new(size_t n); /* elements ISD_V_NONE; refs = 1 */
struct isd_value isd_val_list(struct isd_list *l); /* takes the reference */
struct isd_record *isd_record_new(size_t n);
struct isd_value isd_val_record(struct isd_record *r);
bool isd_record_set(struct isd_record *r, size_t i, const char *key, struct isd_value v); /* takes v */
/* A record whose keys isd_record_set keeps as given, not copied: for keys
 * that are string literals (rms()'s "J1", "J3", "J5", "why"). */
struct isd_record *isd_record_new_static_keys(size_t n);
/* Wraps a model object (takes ownership of p; frees it with type->free on failure). */
bool isd_val_model(const struct isd_model_type *type, void *p, struct isd_value *out);
/* A model value whose object, `size` bytes zeroed, is in the value's own
 * block (one allocation for both), for a type with `fini`: the object, or
 * NULL when out of memory.  Release it with isd_val_unref(*out) as any
 * value, also before the object is filled in (fini then sees zeros). */
void *isd_val_model_alloc(const struct isd_model_type *type, size_t size, struct isd_value *out);
/* The model pointer if v is of that type, else NULL.  Inline: every
 * builtin asks it of its arguments. */
static inline void *isd_val_model_as(struct isd_value v, const struct isd_model_type *type)
{
	if (v.kind != ISD_V_OBJ)
		return NULL;
	struct isd_model_obj *m = (struct isd_model_obj *)v.u.o;
	return m->type == type ? m->p : NULL;
}

/* "number", "list", "network", ... */
const char *isd_val_type_name(struct isd_value v);
/* The kind with its article, for messages ("got %s"): "a number", "an air
 * spring", and for no value "nothing (a call or statement with no value)". */
const char *isd_val_a_type_name(struct isd_value v);
/* "a " or "an " for a noun (by its first letter; a unit formula such as
 * "kg*m^2" takes none). */
const char *isd_article(const char *noun);

#endif
