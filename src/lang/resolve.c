/* SPDX-License-Identifier: GPL-3.0-or-later
 * The resolver.  The language's scopes are lexical for parameters: a call
 * frame holds the parameters of one function, its parent is the frame the
 * function (a lambda) was made in, and a function defined with fn has no
 * parent.  So where a name lives is known from the tree alone: the
 * innermost enclosing function that has a parameter of that name, at the
 * slot the frame gives it (the first of equal names, as a lookup by name
 * finds).  Names no parameter binds are global variables, builtins or
 * constants; globals are read when the name is evaluated (a function sees
 * the globals as they are when it runs), and no global can take a
 * builtin's name (assignments refuse it), so such a name is its builtin. */
#include "resolve.h"

#include <stdint.h>
#include <string.h>

#include "builtins.h"

/* The parameters of one enclosing function, innermost first. */
struct scope {
	const struct isd_param *params;
	size_t n;
	const struct scope *up;
};

static void resolve_name(struct isd_node *n, const struct scope *sc)
{
	uint32_t depth = 0;
	for (; sc; sc = sc->up, ++depth)
		for (size_t i = 0; i < sc->n; ++i)
			if (strcmp(sc->params[i].name, n->str) == 0) {
				n->ref = ISD_REF_LOCAL;
				n->depth = depth;
				n->slot = (uint32_t)i;
				return;
			}
	n->bi = isd_builtin_find(n->str);
	n->ref = n->bi ? ISD_REF_BUILTIN : ISD_REF_GLOBAL;
}

/* A call of the builtin n->a->bi by its name: the shape of the
 * builtin's parameter list and, when it has no second form (which each
 * call's arguments choose), the parameter each keyword names. */
static void shape_builtin_call(struct isd_node *n)
{
	const struct isd_builtin *bi = n->a->bi;
	size_t total = 0, np = SIZE_MAX;
	for (; bi->params[total]; ++total)
		if (np == SIZE_MAX && isd_is_kwargs(bi->params[total]))
			np = total;
	if (np == SIZE_MAX)
		np = total;
	if (total > ISD_MAX_PARAMS)
		return; /* the binder says what is wrong */
	n->bi_forms = false;
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		n->bi_forms |= strcmp(f->name, bi->name) == 0;
	n->bi_n = (uint8_t)total;
	n->bi_np = (uint8_t)np;
	n->bi_npos = 0;
	while (n->bi_npos < n->nargs && !n->args[n->bi_npos].name)
		++n->bi_npos;
	n->bi_shaped = true;
	for (size_t i = 0; i < n->nargs && !n->bi_forms; ++i)
		for (size_t k = 0; n->args[i].name && k < np; ++k)
			if (strcmp(bi->params[k], n->args[i].name) == 0) {
				n->args[i].slot = (uint16_t)(k + 1);
				break;
			}
}

/* Recursion follows the nesting the parser allows (it refuses deeper);
 * the operand chains it builds with loops (a + b + c ..., f(x).y[0] ...)
 * nest on the first operand, which this walks with a loop.  True when the
 * tree holds a lambda: only a lambda keeps (as its closure) the frame it
 * is made in, so a function whose body and defaults hold none has frames
 * that end with its calls. */
static bool resolve(struct isd_node *n, const struct scope *sc)
{
	bool lambda = false;
	while (n) {
		switch (n->kind) {
		case ISD_NODE_NAME:
			resolve_name(n, sc);
			return lambda;
		case ISD_NODE_NUM:
		case ISD_NODE_STR:
		case ISD_NODE_BOOL:
			return lambda;
		case ISD_NODE_LAMBDA:
		case ISD_NODE_FNDEF: {
			/* a lambda's frame continues the scope it is made in; fn's starts afresh */
			struct scope inner = {n->params, n->nparams, n->kind == ISD_NODE_LAMBDA ? sc : NULL};
			bool inside = false;
			for (size_t i = 0; i < n->nparams; ++i)
				inside |= resolve(n->params[i].def, &inner); /* defaults run in the new frame */
			inside |= resolve(n->a, &inner);
			n->frame_unkept = !inside;
			return lambda || n->kind == ISD_NODE_LAMBDA;
		}
		default:
			for (size_t i = 0; i < n->nargs; ++i)
				lambda |= resolve(n->args[i].value, sc);
			if (n->kind == ISD_NODE_CALL && n->a && n->a->kind == ISD_NODE_NAME) {
				resolve_name(n->a, sc);
				if (n->a->ref == ISD_REF_BUILTIN)
					shape_builtin_call(n);
			}
			lambda |= resolve(n->b, sc);
			lambda |= resolve(n->c, sc);
			n = n->a;
		}
	}
	return lambda;
}

void isd_resolve(struct isd_node *s)
{
	(void)resolve(s, NULL);
}
