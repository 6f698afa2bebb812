/* SPDX-License-Identifier: GPL-3.0-or-later
 * Calls: binding arguments to a builtin's or a user function's parameters,
 * the call-depth and fuzzing budgets, keyword calls and constraint margins
 * for sweep and minimize. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "defined.h"
#include "call_forms.h"
#include "eval_priv.h"
#include "isd/interrupt.h"
#include "isd/suggest.h"

/* Deeper function calls than this are refused ("recursion too deep")
 * long before the C stack could overflow, sanitizers included. */
enum { MAX_CALL_DEPTH = 400 };

/* The number of entries of a NULL-terminated parameter list; *np the
 * number before its ISD_KWARGS entry (all of them when it has none). */
static size_t count_params(const char *const *params, size_t *np)
{
	size_t n = 0;
	*np = SIZE_MAX;
	for (; params[n]; ++n)
		if (*np == SIZE_MAX && isd_is_kwargs(params[n]))
			*np = n;
	if (*np == SIZE_MAX)
		*np = n;
	return n;
}

/* The shape of the parameter list a call binds to: n entries (at most
 * ISD_MAX_PARAMS), the first np before its ISD_KWARGS entry. */
struct shape {
	size_t n, np;
};

/* The shape of bi's list and of the chosen form's (the longer of the
 * two is initialised; np is the list bound's). */
static struct shape shape_of(const struct isd_builtin *bi, const struct isd_builtin_form *form)
{
	struct shape sh;
	sh.n = count_params(bi->params, &sh.np);
	if (form) {
		size_t nf = count_params(form->params, &sh.np);
		sh.n = nf > sh.n ? nf : sh.n;
	}
	if (sh.n > ISD_MAX_PARAMS)
		sh.n = ISD_MAX_PARAMS;
	return sh;
}

/* A call with no argument bound.  Every builtin call makes one, so only
 * what is read is set: the entries of the parameter lists the builtin may
 * read (its own and the chosen form's, the ISD_KWARGS entry included),
 * the extra keywords below nkw; an absent argument is read by its kind
 * (NONE) and its flags, and has the call's location. */
static void call_init(struct isd_call *c, const struct isd_builtin *bi,
                      const struct isd_builtin_form *form, size_t n, size_t nfix,
                      const struct isd_value *vals, const struct isd_arg *argnodes,
                      struct isd_loc loc)
{
	/* the positional arguments bound, then the parameters still absent */
	for (size_t i = 0; i < nfix; ++i) {
		c->args[i] = vals[i];
		c->present[i] = true;
		c->named[i] = false;
		c->locs[i] = argnodes ? argnodes[i].value->loc : loc;
	}
	for (size_t i = nfix; i < n; ++i) {
		c->args[i].kind = ISD_V_NONE;
		c->present[i] = false;
		c->named[i] = false;
		c->locs[i] = loc;
	}
	c->rest = NULL;
	c->restlocs = NULL;
	c->nrest = 0;
	c->nkw = 0;
	c->bi = bi;
	c->form = form;
	c->params = form ? form->params : bi->params;
	c->synopsis = form ? form->synopsis : bi->synopsis;
	c->loc = loc;
}

/* The parameter of c's list that keyword argument a names: the slot the
 * resolver found in the builtin's own list, else by name; np if none. */
static size_t keyword_index(const struct isd_call *c, size_t np, const struct isd_arg *a)
{
	if (a->slot && !c->form && a->slot <= np)
		return a->slot - 1u;
	size_t k = 0;
	while (k < np && strcmp(c->params[k], a->name) != 0)
		++k;
	return k;
}

/* Bind arguments to a builtin's parameters (form: the second form chosen,
 * or NULL; sh: the shape of the lists; npos: the number of leading
 * positional arguments) and call it.  Inline in both its
 * callers: passing its nine arguments on was a tenth of a builtin call. */
static inline __attribute__((always_inline)) enum isd_status
call_builtin_shaped(struct isd_ctx *cx, const struct isd_builtin *bi,
                    const struct isd_builtin_form *form, struct shape sh,
                    const struct isd_value *vals, const struct isd_arg *argnodes, size_t nargs,
                    size_t npos, struct isd_loc loc, struct isd_value *out)
{
	struct isd_call c;
	size_t np = sh.np;
	if (npos > np && !bi->variadic) {
		struct isd_loc l = argnodes ? argnodes[np].value->loc : loc;
		if (np == 0)
			return isd_errorf(cx->dg, l, ISD_E_ARG, "%s() takes no arguments", bi->name);
		return isd_errorf(cx->dg, l, ISD_E_ARG, "%s() takes at most %zu positional argument%s (%s)",
		                  bi->name, np, np == 1 ? "" : "s", form ? form->synopsis : bi->synopsis);
	}
	call_init(&c, bi, form, sh.n, npos < np ? npos : np, vals, argnodes, loc);
	size_t nreq = c.form ? c.form->nreq : bi->nreq;
	const char *const *params = c.params;
	bool kwargs = params[np] != NULL;
	struct isd_loc restlocs_buf[8];
	struct isd_loc *restlocs = restlocs_buf;
	if (npos > np) {
		c.rest = vals + np;
		c.nrest = npos - np;
		if (c.nrest > sizeof restlocs_buf / sizeof restlocs_buf[0]) {
			restlocs = malloc(c.nrest * sizeof *restlocs);
			if (!restlocs)
				return isd_err_nomem(cx, loc);
		}
		for (size_t i = 0; i < c.nrest; ++i)
			restlocs[i] = argnodes ? argnodes[np + i].value->loc : loc;
		c.restlocs = restlocs;
	}
	enum isd_status st = ISD_OK;
	for (size_t i = npos; i < nargs && st == ISD_OK; ++i) {
		size_t k = keyword_index(&c, np, &argnodes[i]);
		if (k == np && kwargs) {
			if (c.nkw == ISD_MAX_PARAMS) {
				st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_ARG,
				                "%s() takes at most %d extra keyword arguments", bi->name,
				                ISD_MAX_PARAMS);
				break;
			}
			for (size_t j = 0; j < c.nkw; ++j)
				if (strcmp(c.kwnames[j], argnodes[i].name) == 0)
					st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_ARG,
					                "%s(): '%s' given twice", bi->name, argnodes[i].name);
			c.kwnames[c.nkw] = argnodes[i].name;
			c.kwvals[c.nkw] = vals[i];
			c.kwlocs[c.nkw++] = argnodes[i].value->loc;
		} else if (k == np) {
			char list[256] = "";
			size_t used = 0;
			struct isd_suggest sg;
			isd_suggest_init(&sg, argnodes[i].name);
			for (size_t j = 0; j < np && used < sizeof list; ++j) {
				used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", j ? ", " : "",
				                         params[j]);
				isd_suggest_consider(&sg, params[j]);
			}
			const char *other = isd_builtin_form_with(bi, c.form, argnodes[i].name);
			const char *close = isd_suggest_best(&sg);
			if (other)
				st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_NAME,
				                "%s() has no parameter '%s' (parameters: %s; '%s' is of %s)", bi->name,
				                argnodes[i].name, list, argnodes[i].name, other);
			else if (close)
				st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_NAME,
				                "%s() has no parameter '%s' (did you mean '%s'? parameters: %s)",
				                bi->name, argnodes[i].name, close, list);
			else if (np)
				st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_NAME,
				                "%s() has no parameter '%s' (parameters: %s)", bi->name,
				                argnodes[i].name, list);
			else
				st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_NAME,
				                "%s() has no parameter '%s'", bi->name, argnodes[i].name);
		} else if (c.present[k]) {
			st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_ARG,
			                "%s(): parameter '%s' given twice", bi->name, params[k]);
		} else {
			c.args[k] = vals[i];
			c.present[k] = true;
			c.named[k] = true;
			c.locs[k] = argnodes[i].value->loc;
		}
	}
	for (size_t i = 0; i < nreq && st == ISD_OK; ++i)
		if (!c.present[i])
			st = isd_errorf(cx->dg, loc, ISD_E_ARG, "%s(): missing argument '%s' (%s)", bi->name,
			                params[i], c.synopsis);
	if (st == ISD_OK) {
		*out = isd_val_none();
		st = bi->fn(cx, &c, out);
		if (cx->dg->code != ISD_OK) {
			isd_call_name_error(cx->dg, &c);
			isd_diag_default_loc(cx->dg, loc);
		} else if (st == ISD_OK && isd_interrupt_pending()) {
			st = isd_err_interrupted(cx, loc);
		}
		if (st == ISD_OK && !isd_value_plainly_defined(*out)) {
			/* the nan policy's net: no builtin hands the language a nan */
			st = isd_check_definedf(cx, *out, loc, "%s(): the result", bi->name);
		}
		if (st != ISD_OK) {
			isd_val_unref(*out);
			*out = isd_val_none();
		}
	}
	if (restlocs != restlocs_buf)
		free(restlocs);
	return st;
}

/* Bind arguments to a builtin's parameters and call it. */
static enum isd_status call_builtin(struct isd_ctx *cx, const struct isd_builtin *bi,
                                    const struct isd_value *vals, const struct isd_arg *argnodes,
                                    size_t nargs, struct isd_loc loc, struct isd_value *out)
{
	const struct isd_builtin_form *form = isd_builtin_form_select(bi, vals, argnodes, nargs);
	size_t npos = 0;
	while (npos < nargs && !(argnodes && argnodes[npos].name))
		++npos;
	return call_builtin_shaped(cx, bi, form, shape_of(bi, form), vals, argnodes, nargs, npos, loc,
	                           out);
}

/* A call's frame on the C stack, for a function whose frames nothing keeps
 * (no lambda in its body or defaults, see ast.h) and that has at most
 * LOCAL_FRAME_SLOTS parameters: a call then allocates nothing for its
 * frame.  Each call has its own, on its own thread's stack. */
enum { LOCAL_FRAME_SLOTS = 8 };
union local_frame {
	struct isd_env env;
	unsigned char room[sizeof(struct isd_env) + LOCAL_FRAME_SLOTS * sizeof(struct isd_value)];
};

/* The end of a frame of bind_frame's. */
static void frame_end(struct isd_env *frame, union local_frame *local)
{
	if (local && frame == &local->env)
		isd_env_fini(frame);
	else
		isd_env_unref(frame);
}

/* A keyword argument `name` that no parameter of f takes, with the closest
 * parameter when one is close. */
static enum isd_status no_parameter(struct isd_ctx *cx, const struct isd_func *f, const char *name,
                                    struct isd_loc loc)
{
	struct isd_suggest sg;
	isd_suggest_init(&sg, name);
	for (size_t k = 0; k < f->nparams; ++k)
		isd_suggest_consider(&sg, f->params[k].name);
	if (isd_suggest_best(&sg))
		return isd_errorf(cx->dg, loc, ISD_E_NAME, "%s has no parameter '%s' (did you mean '%s'?)",
		                  f->name, name, isd_suggest_best(&sg));
	return isd_errorf(cx->dg, loc, ISD_E_NAME, "%s has no parameter '%s'", f->name, name);
}

/* Bind arguments to a user function's parameters (defaults evaluated in
 * the function's own scope) in a new frame: in *local when given and the
 * function's frames fit there and end with the call, else on the heap. */
static enum isd_status bind_frame(struct isd_ctx *cx, struct isd_func *f, const struct isd_value *vals,
                                  const struct isd_arg *argnodes, size_t nargs, struct isd_loc loc,
                                  union local_frame *local, struct isd_env **out)
{
	size_t np = f->nparams;
	struct isd_env *frame;
	if (local && f->frame_unkept && np <= LOCAL_FRAME_SLOTS) {
		frame = &local->env;
		isd_env_init(frame, f->closure, np);
	} else if (!(frame = isd_env_new(f->closure, np))) {
		return isd_err_nomem(cx, loc);
	}
	frame->params = f->params;
	bool given[ISD_MAX_PARAMS * 4];
	enum isd_status st = ISD_OK;
	if (np > sizeof given / sizeof given[0])
		st = isd_errorf(cx->dg, loc, ISD_E_ARG, "%s has too many parameters", f->name);
	else
		memset(given, 0, np * sizeof given[0]); /* only the parameters' entries are read */
	size_t npos = 0;
	while (st == ISD_OK && npos < nargs && !(argnodes && argnodes[npos].name))
		++npos;
	if (st == ISD_OK && npos > np)
		st = isd_errorf(cx->dg, argnodes ? argnodes[np].value->loc : loc, ISD_E_ARG,
		                "%s takes %zu argument%s, got %zu", f->name, np, np == 1 ? "" : "s", npos);
	for (size_t i = 0; st == ISD_OK && i < npos; ++i) {
		frame->vals[i] = vals[i];
		isd_val_ref(vals[i]);
		given[i] = true;
	}
	for (size_t i = npos; st == ISD_OK && i < nargs; ++i) {
		size_t k = 0;
		while (k < np && strcmp(f->params[k].name, argnodes[i].name) != 0)
			++k;
		if (k == np)
			st = no_parameter(cx, f, argnodes[i].name, argnodes[i].nameloc);
		else if (given[k])
			st = isd_errorf(cx->dg, argnodes[i].nameloc, ISD_E_ARG,
			                "%s: parameter '%s' given twice", f->name, f->params[k].name);
		else {
			frame->vals[k] = vals[i];
			isd_val_ref(vals[i]);
			given[k] = true;
		}
	}
	for (size_t i = 0; st == ISD_OK && i < np; ++i) {
		if (given[i])
			continue;
		if (!f->params[i].def) {
			st = isd_errorf(cx->dg, loc, ISD_E_ARG, "%s: missing argument '%s'", f->name,
			                f->params[i].name);
			break;
		}
		st = isd_eval(cx, f->params[i].def, frame, &frame->vals[i]);
	}
	if (st == ISD_OK && cx->depth >= MAX_CALL_DEPTH)
		st = isd_errorf(cx->dg, loc, ISD_E_ARG, "recursion too deep (more than %d nested calls)",
		                MAX_CALL_DEPTH);
	if (st != ISD_OK) {
		frame_end(frame, local);
		return st;
	}
	*out = frame;
	return ISD_OK;
}

/* Evaluate a user function's body in a frame of its arguments. */
static enum isd_status call_func(struct isd_ctx *cx, struct isd_func *f, const struct isd_value *vals,
                                 const struct isd_arg *argnodes, size_t nargs, struct isd_loc loc,
                                 struct isd_value *out)
{
	union local_frame local;
	struct isd_env *frame;
	enum isd_status st = bind_frame(cx, f, vals, argnodes, nargs, loc, &local, &frame);
	if (st == ISD_OK) {
		++cx->depth;
		st = isd_eval(cx, f->body, frame, out);
		--cx->depth;
		frame_end(frame, &local);
	}
	if (st != ISD_OK && st != ISD_E_INTERRUPT)
		isd_diag_notef(cx->dg, loc, "in this call to %s", f->name);
	return st;
}

enum isd_status isd_ctx_charge(struct isd_ctx *cx, double calls, struct isd_loc loc)
{
	if (cx->budget < 0)
		return ISD_OK;
	if (!(calls < (double)cx->budget)) {
		cx->budget = 0;
		return isd_errorf(cx->dg, loc, ISD_E_ARG, "evaluation budget exhausted");
	}
	cx->budget -= (long)calls;
	return ISD_OK;
}

/* What every call checks and charges first: an interrupt, the budget. */
static inline enum isd_status call_enter(struct isd_ctx *cx, struct isd_loc loc)
{
	if (isd_interrupt_pending())
		return isd_err_interrupted(cx, loc);
	if (cx->budget == 0)
		return isd_errorf(cx->dg, loc, ISD_E_ARG, "evaluation budget exhausted");
	if (cx->budget > 0)
		--cx->budget;
	return ISD_OK;
}

enum isd_status isd_call_builtin_node(struct isd_ctx *cx, const struct isd_node *n,
                                      const struct isd_value *vals, struct isd_value *out)
{
	enum isd_status st = call_enter(cx, n->loc);
	if (st != ISD_OK)
		return st;
	const struct isd_builtin *bi = n->a->bi;
	if (!n->bi_shaped)
		return call_builtin(cx, bi, vals, n->args, n->nargs, n->loc, out);
	const struct isd_builtin_form *form =
	        n->bi_forms ? isd_builtin_form_select(bi, vals, n->args, n->nargs) : NULL;
	struct shape sh = {n->bi_n, n->bi_np};
	if (form)
		sh = shape_of(bi, form);
	return call_builtin_shaped(cx, bi, form, sh, vals, n->args, n->nargs, n->bi_npos, n->loc, out);
}

enum isd_status isd_call_any(struct isd_ctx *cx, struct isd_value f, const struct isd_value *vals,
                                const struct isd_arg *argnodes, size_t nargs, struct isd_loc loc,
                                struct isd_value *out)
{
	enum isd_status st = call_enter(cx, loc);
	if (st != ISD_OK)
		return st;
	if (f.kind == ISD_V_BUILTIN)
		return call_builtin(cx, f.u.bi, vals, argnodes, nargs, loc, out);
	if (f.kind == ISD_V_FUNC)
		return call_func(cx, (struct isd_func *)f.u.o, vals, argnodes, nargs, loc, out);
	return isd_errorf(cx->dg, loc, ISD_E_TYPE, "cannot call %s", isd_val_a_type_name(f));
}

enum isd_status isd_call_value(struct isd_ctx *cx, struct isd_value f, const struct isd_value *args,
                               size_t nargs, struct isd_loc loc, struct isd_value *out)
{
	return isd_call_any(cx, f, args, NULL, nargs, loc, out);
}

/* Keyword arguments without syntax: each reported at the call's location. */
static enum isd_status named_args(struct isd_ctx *cx, const char *const *names, size_t n,
                                  struct isd_loc loc, struct isd_node *dummy, struct isd_arg *args)
{
	if (n > ISD_MAX_PARAMS * 4)
		return isd_errorf(cx->dg, loc, ISD_E_ARG, "too many arguments");
	memset(dummy, 0, sizeof *dummy);
	dummy->loc = loc;
	for (size_t i = 0; i < n; ++i)
		args[i] = (struct isd_arg){names[i], loc, dummy, 0};
	return ISD_OK;
}

enum isd_status isd_call_named(struct isd_ctx *cx, struct isd_value f, const char *const *names,
                               const struct isd_value *vals, size_t n, struct isd_loc loc,
                               struct isd_value *out)
{
	struct isd_node dummy;
	struct isd_arg args[ISD_MAX_PARAMS * 4];
	enum isd_status st = named_args(cx, names, n, loc, &dummy, args);
	return st != ISD_OK ? st : isd_call_any(cx, f, vals, args, n, loc, out);
}

enum isd_status isd_call_margin(struct isd_ctx *cx, struct isd_value g, const char *const *names,
                                const struct isd_value *vals, size_t n, struct isd_loc loc,
                                double *margin, struct isd_value *shown)
{
	struct isd_node dummy;
	struct isd_arg args[ISD_MAX_PARAMS * 4];
	enum isd_status st = named_args(cx, names, n, loc, &dummy, args);
	if (st != ISD_OK)
		return st;
	struct isd_func *f = g.kind == ISD_V_FUNC ? (struct isd_func *)g.u.o : NULL;
	const struct isd_node *body = f ? f->body : NULL;
	bool cmp = body && body->kind == ISD_NODE_BINARY &&
	           (body->op == ISD_OP_LE || body->op == ISD_OP_LT || body->op == ISD_OP_GE ||
	            body->op == ISD_OP_GT);
	struct isd_value v;
	if (!cmp) {
		/* g(x) <= 0, or a boolean (0 when true, 1 when false) */
		if ((st = isd_call_any(cx, g, vals, args, n, loc, &v)) != ISD_OK)
			return st;
		if (v.kind == ISD_V_NUM) {
			*margin = v.u.q.x;
			*shown = v;
			return ISD_OK;
		}
		if (v.kind == ISD_V_BOOL) {
			*margin = v.u.b ? 0 : 1;
			*shown = v;
			return ISD_OK;
		}
		st = isd_errorf(cx->dg, loc, ISD_E_TYPE,
		                "a constraint must give a number (<= 0 when met) or a comparison, got %s",
		                isd_val_a_type_name(v));
		isd_val_unref(v);
		return st;
	}
	/* lhs <= rhs as the relative margin lhs/rhs - 1 (rhs - lhs scaled when
	 * rhs is 0), so that the optimiser's tolerance means the same in any unit */
	struct isd_env *frame;
	if ((st = bind_frame(cx, f, vals, args, n, loc, NULL, &frame)) != ISD_OK)
		return st;
	struct isd_value lhs = isd_val_none(), rhs = isd_val_none();
	++cx->depth;
	st = isd_eval(cx, body->a, frame, &lhs);
	if (st == ISD_OK)
		st = isd_eval(cx, body->b, frame, &rhs);
	--cx->depth;
	isd_env_unref(frame);
	if (st == ISD_OK && (lhs.kind != ISD_V_NUM || rhs.kind != ISD_V_NUM))
		st = isd_errorf(cx->dg, body->loc, ISD_E_TYPE, "a constraint compares numbers, got %s and %s",
		                isd_val_a_type_name(lhs), isd_val_a_type_name(rhs));
	if (st == ISD_OK) {
		struct isd_value dummyv;
		st = isd_num_op(cx, body->op, lhs, rhs, body->loc, body->oploc.off, &dummyv);
	}
	if (st == ISD_OK) {
		double a = lhs.u.q.x, b = rhs.u.q.x;
		double d = (body->op == ISD_OP_LE || body->op == ISD_OP_LT) ? a - b : b - a;
		double scale = fabs(b) > 0 ? fabs(b) : (fabs(a) > 0 ? fabs(a) : 1);
		if (a == b) /* inf <= inf too: met, on the boundary */
			*margin = 0;
		else if (isinf(b)) /* x <= inf: lhs/rhs - 1 is -1 (met), x >= inf +1 */
			*margin = copysign(1, d);
		else if (isinf(a)) /* an unbounded lhs misses or meets any finite bound by inf */
			*margin = copysign(INFINITY, d);
		else
			*margin = d / scale;
		*shown = lhs;
	}
	isd_val_unref(lhs);
	isd_val_unref(rhs);
	if (st != ISD_OK)
		isd_diag_notef(cx->dg, loc, "in this constraint");
	return st;
}
