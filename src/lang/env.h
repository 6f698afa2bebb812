/* isd — variable scopes: the session's global table and call frames.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_ENV_H
#define ISD_LANG_ENV_H

#include <stdbool.h>
#include <stddef.h>

#include "ast.h"
#include "value.h"

/* Global variables: an open-addressing hash table of owned names. */
struct isd_globals {
	char **names;
	struct isd_value *vals;
	size_t n, cap; /* cap is a power of two */
};

void isd_globals_init(struct isd_globals *g);
void isd_globals_fini(struct isd_globals *g);
struct isd_value *isd_globals_get(const struct isd_globals *g, const char *name);
/* Binds name to v (takes the reference); false when out of memory (v released). */
bool isd_globals_set(struct isd_globals *g, const char *name, struct isd_value v);
/* Unbinds name, releasing its value; false when it was not bound. */
bool isd_globals_remove(struct isd_globals *g, const char *name);

/* A call frame: the parameters of one function call.  Frames are reference
 * counted because lambdas created inside a call keep theirs. */
struct isd_env {
	struct isd_refcount refs; /* sweeps share frames (closures) across threads */
	struct isd_env *parent; /* referenced; NULL: globals next */
	size_t n;
	/* The parameters' names: the function's own, in the session arena
	 * (not the function value's copy, which a frame may outlive when a
	 * closure made in it is all that is left of the call). */
	const struct isd_param *params;
	struct isd_value vals[];
};

struct isd_env *isd_env_new(struct isd_env *parent, size_t n); /* refs = 1, vals NONE */
/* A frame in storage of the caller's (room for n values), as
 * isd_env_new makes one: for a call whose frame nothing can keep. */
void isd_env_init(struct isd_env *e, struct isd_env *parent, size_t n);
/* End a frame made by isd_env_init: release its values and its parent.
 * Nothing may hold it (its count is still 1). */
void isd_env_fini(struct isd_env *e);
void isd_env_unref(struct isd_env *e); /* NULL-safe */
/* Release e without recursion: objects freed with it go on *dead (see
 * isd_val_drop). */
void isd_env_drop(struct isd_env *e, struct isd_obj **dead);
struct isd_value *isd_env_lookup(struct isd_env *e, const char *name);

#endif
