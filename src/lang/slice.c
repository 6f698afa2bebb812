/* SPDX-License-Identifier: GPL-3.0-or-later
 * Slices: xs[a:b] is the part of a list or string from index a up to, not
 * including, index b, as in Python (isd indexes from 0 and counts
 * negative indices from the end, as Python does, so its slices follow
 * Python's too).  An end left out is the start or the end; an end beyond
 * either side is clamped to it, so xs[0:100] is all of a short list and a
 * slice that ends before it starts is empty.  Strings slice by character. */
#include <math.h>

#include "eval_priv.h"
#include "utf8.h"

/* The bound of a slice of n elements: a whole plain number, negative from
 * the end, clamped to 0 .. n; `dflt` when the bound is left out. */
static enum isd_status bound(struct isd_ctx *cx, const struct isd_node *bn, struct isd_env *env,
                             const char *what, size_t n, size_t dflt, size_t *k)
{
	*k = dflt;
	if (!bn)
		return ISD_OK;
	struct isd_value v;
	enum isd_status st = isd_eval(cx, bn, env, &v);
	if (st != ISD_OK)
		return st;
	if (v.kind != ISD_V_NUM || !isd_dim_is_none(v.u.q.dim)) {
		st = isd_errorf(cx->dg, bn->loc, ISD_E_TYPE, "the %s of a slice must be a plain number, got %s", what,
		                v.kind == ISD_V_NUM ? "a quantity with a unit" : isd_val_a_type_name(v));
		isd_val_unref(v);
		return st;
	}
	double x = v.u.q.x;
	if (isnan(x))
		return isd_errorf(cx->dg, bn->loc, ISD_E_ARG, "the %s of a slice is undefined (nan)", what);
	if (x != floor(x) && !isinf(x))
		return isd_errorf(cx->dg, bn->loc, ISD_E_ARG,
		                  "the %s of a slice must be a whole number, got %g", what, x);
	double idx = x < 0 ? x + (double)n : x;
	*k = idx <= 0 ? 0 : idx >= (double)n ? n : (size_t)idx;
	return ISD_OK;
}

enum isd_status isd_eval_slice(struct isd_ctx *cx, const struct isd_node *n, struct isd_env *env,
                               struct isd_value *out)
{
	struct isd_value a;
	enum isd_status st = isd_eval(cx, n->a, env, &a);
	if (st != ISD_OK)
		return st;
	size_t count;
	if (a.kind == ISD_V_LIST) {
		count = ((const struct isd_list *)a.u.o)->n;
	} else if (a.kind == ISD_V_STR) {
		const struct isd_str *s = (const struct isd_str *)a.u.o;
		count = isd_utf8_count(s->s, s->len);
	} else {
		st = isd_errorf(cx->dg, n->a->loc, ISD_E_TYPE, "cannot slice %s (a list or a string can be)",
		                isd_val_a_type_name(a));
		isd_val_unref(a);
		return st;
	}
	size_t lo, hi;
	if ((st = bound(cx, n->b, env, "start", count, 0, &lo)) != ISD_OK ||
	    (st = bound(cx, n->c, env, "end", count, count, &hi)) != ISD_OK) {
		isd_val_unref(a);
		return st;
	}
	if (hi < lo)
		hi = lo;
	if (a.kind == ISD_V_LIST) {
		const struct isd_list *src = (const struct isd_list *)a.u.o;
		struct isd_list *l = isd_list_new(hi - lo);
		if (!l) {
			isd_val_unref(a);
			return isd_err_nomem(cx, n->loc);
		}
		for (size_t i = lo; i < hi; ++i) {
			l->v[i - lo] = src->v[i];
			isd_val_ref(l->v[i - lo]);
		}
		*out = isd_val_list(l);
	} else {
		const struct isd_str *s = (const struct isd_str *)a.u.o;
		size_t from = isd_utf8_offset(s->s, s->len, lo);
		size_t to = from + isd_utf8_offset(s->s + from, s->len - from, hi - lo);
		if (!isd_val_str(s->s + from, to - from, out))
			st = isd_err_nomem(cx, n->loc);
	}
	isd_val_unref(a);
	return st;
}
