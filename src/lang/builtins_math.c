/* SPDX-License-Identifier: GPL-3.0-or-later
 * Math builtins.  They respect dimensions: sqrt halves exponents, abs and
 * rounding keep them, transcendental functions want plain numbers (angles
 * are plain numbers in radians) and inverse trigonometric ones return angles.
 * Applied to a list they work element by element. */
#include <math.h>
#include <string.h>

#include "angle_note.h"
#include "builtins.h"
#include "print.h"

enum math_kind { M_KEEP, M_PLAIN, M_TO_ANGLE, M_SQRT, M_CBRT };

struct math_fn {
	const char *name;
	double (*f)(double);
	enum math_kind kind;
	double lo, hi; /* domain (inclusive) */
};

static const struct math_fn math_fns[] = {
	{"sqrt", sqrt, M_SQRT, 0, INFINITY},
	{"cbrt", cbrt, M_CBRT, -INFINITY, INFINITY},
	{"exp", exp, M_PLAIN, -INFINITY, INFINITY},
	{"log", log, M_PLAIN, 0, INFINITY},
	{"log10", log10, M_PLAIN, 0, INFINITY},
	{"sin", sin, M_PLAIN, -INFINITY, INFINITY},
	{"cos", cos, M_PLAIN, -INFINITY, INFINITY},
	{"tan", tan, M_PLAIN, -INFINITY, INFINITY},
	{"asin", asin, M_TO_ANGLE, -1, 1},
	{"acos", acos, M_TO_ANGLE, -1, 1},
	{"atan", atan, M_TO_ANGLE, -INFINITY, INFINITY},
	{"tanh", tanh, M_PLAIN, -INFINITY, INFINITY},
	{"abs", fabs, M_KEEP, -INFINITY, INFINITY},
	{"floor", floor, M_KEEP, -INFINITY, INFINITY},
	{"ceil", ceil, M_KEEP, -INFINITY, INFINITY},
	{"round", round, M_KEEP, -INFINITY, INFINITY},
};

static const struct math_fn *math_lookup(const char *name)
{
	for (size_t i = 0; i < sizeof math_fns / sizeof math_fns[0]; ++i)
		if (strcmp(math_fns[i].name, name) == 0)
			return &math_fns[i];
	return NULL;
}

static enum isd_status apply(struct isd_ctx *cx, const struct isd_call *c, const struct math_fn *m,
                             struct isd_value v, struct isd_value *out)
{
	char d[64];
	if (v.kind == ISD_V_LIST) {
		const struct isd_list *src = (const struct isd_list *)v.u.o;
		enum isd_status deep = isd_check_stack(cx, c->loc);
		if (deep != ISD_OK)
			return deep;
		struct isd_list *l = isd_list_new(src->n);
		if (!l)
			return isd_err_nomem(cx, c->loc);
		for (size_t i = 0; i < src->n; ++i) {
			enum isd_status st = apply(cx, c, m, src->v[i], &l->v[i]);
			if (st != ISD_OK) {
				isd_val_unref(isd_val_list(l));
				return st;
			}
		}
		*out = isd_val_list(l);
		return ISD_OK;
	}
	if (v.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a number or a list, got %s",
		                     isd_val_a_type_name(v));
	struct isd_dim dim = v.u.q.dim;
	double x = v.u.q.x;
	switch (m->kind) {
	case M_KEEP:
		break;
	case M_PLAIN:
	case M_TO_ANGLE:
		if (!isd_dim_is_none(dim))
			return isd_arg_error(cx, c, 0, ISD_E_DIM, "must be a plain number or an angle, got %s",
			                     isd_dim_describe(dim, d, sizeof d));
		dim = m->kind == M_TO_ANGLE ? isd_dim_make(0, 0, 0, 1, 0) : ISD_DIM_NONE;
		break;
	case M_SQRT:
	case M_CBRT:
		if (isd_dim_pow(dim, 1, m->kind == M_SQRT ? 2 : 3, &dim) != ISD_OK)
			return isd_arg_error(cx, c, 0, ISD_E_DIM, "has no %s root in whole or half powers: %s",
			                     m->kind == M_SQRT ? "square" : "cube",
			                     isd_dim_describe(v.u.q.dim, d, sizeof d));
		break;
	}
	if (isnan(x))
		return isd_arg_error(cx, c, 0, ISD_E_NUMERIC, "is undefined (nan)");
	if (!(x >= m->lo && x <= m->hi)) {
		if (m->lo == 0)
			return isd_arg_error(cx, c, 0, ISD_E_ARG, "must not be negative%s, got %g",
			                     m->f == sqrt ? "" : " or zero", x);
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "must be between %g and %g, got %g", m->lo, m->hi, x);
	}
	if ((m->f == log || m->f == log10) && x == 0)
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "must be positive, got 0");
	double r = m->f(x);
	if (isnan(r)) /* sin(inf), cos(inf), tan(inf): no value */
		return isd_arg_error(cx, c, 0, ISD_E_NUMERIC, "must be finite, got %g", x);
	if (!isfinite(r) && isfinite(x))
		return isd_arg_error(cx, c, 0, ISD_E_NUMERIC, "gives a result too large to represent");
	*out = isd_val_num(r, dim);
	out->u.q.angular = m->kind == M_SQRT && isd_sqrt_is_angular(v.u.q.dim);
	return ISD_OK;
}

static enum isd_status bi_math(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return apply(cx, c, math_lookup(c->bi->name), c->args[0], out);
}

static enum isd_status bi_atan2(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	char da[64], db[64];
	struct isd_value y = c->args[0], x = c->args[1];
	if (y.kind != ISD_V_NUM || x.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, y.kind != ISD_V_NUM ? 0 : 1, ISD_E_TYPE, "must be a number");
	if (!isd_dim_compatible(y.u.q.dim, x.u.q.dim))
		return isd_arg_error(cx, c, 1, ISD_E_DIM, "must be in the unit of 'y', got %s%s for 'y' and %s%s",
		                     isd_article(isd_dim_describe(y.u.q.dim, da, sizeof da)), da,
		                     isd_article(isd_dim_describe(x.u.q.dim, db, sizeof db)), db);
	/* the origin has no direction, nor has a point at infinity on both axes */
	double yv = y.u.q.x, xv = x.u.q.x;
	if (isnan(yv) || isnan(xv) || (yv == 0 && xv == 0) || (isinf(yv) && isinf(xv))) {
		isd_format_num(da, sizeof da, x, cx->digits);
		isd_format_num(db, sizeof db, y, cx->digits);
		return isd_errorf(cx->dg, c->loc, ISD_E_NUMERIC,
		                  "atan2(): the angle of the point (x, y) = (%s, %s) is undefined", da, db);
	}
	*out = isd_val_num(atan2(yv, xv), isd_dim_make(0, 0, 0, 1, 0));
	return ISD_OK;
}

/* The floored remainder of a by b, as Octave's mod and Python's %: the
 * result has the sign of b (or is 0), so mod(-1, 3) is 2.  Element-wise
 * when either is a list (two lists of one length pair up). */
static enum isd_status mod_of(struct isd_ctx *cx, const struct isd_call *c, struct isd_value a,
                              struct isd_value b, struct isd_value *out)
{
	char da[64], db[64];
	if (a.kind == ISD_V_LIST || b.kind == ISD_V_LIST) {
		const struct isd_list *la = a.kind == ISD_V_LIST ? (const struct isd_list *)a.u.o : NULL;
		const struct isd_list *lb = b.kind == ISD_V_LIST ? (const struct isd_list *)b.u.o : NULL;
		if (la && lb && la->n != lb->n)
			return isd_arg_error(cx, c, 1, ISD_E_ARG,
			                     "must have as many elements as 'a' (%zu), got %zu", la->n, lb->n);
		enum isd_status deep = isd_check_stack(cx, c->loc);
		if (deep != ISD_OK)
			return deep;
		size_t n = la ? la->n : lb->n;
		struct isd_list *l = isd_list_new(n);
		if (!l)
			return isd_err_nomem(cx, c->loc);
		for (size_t i = 0; i < n; ++i) {
			enum isd_status st = mod_of(cx, c, la ? la->v[i] : a, lb ? lb->v[i] : b, &l->v[i]);
			if (st != ISD_OK) {
				isd_val_unref(isd_val_list(l));
				return st;
			}
		}
		*out = isd_val_list(l);
		return ISD_OK;
	}
	if (a.kind != ISD_V_NUM || b.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, a.kind != ISD_V_NUM ? 0 : 1, ISD_E_TYPE,
		                     "must be a number or a list, got %s",
		                     isd_val_a_type_name(a.kind != ISD_V_NUM ? a : b));
	if (!isd_dim_compatible(a.u.q.dim, b.u.q.dim))
		return isd_arg_error(cx, c, 1, ISD_E_DIM, "must be in the unit of 'a', got %s%s for 'a' and %s%s",
		                     isd_article(isd_dim_describe(a.u.q.dim, da, sizeof da)), da,
		                     isd_article(isd_dim_describe(b.u.q.dim, db, sizeof db)), db);
	double x = a.u.q.x, y = b.u.q.x;
	if (y == 0 || !isfinite(x) || !isfinite(y)) {
		isd_format_num(da, sizeof da, a, cx->digits);
		isd_format_num(db, sizeof db, b, cx->digits);
		if (y == 0)
			return isd_arg_error(cx, c, 1, ISD_E_NUMERIC,
			                     "is zero: mod(%s, %s), a remainder of a division by zero, is "
			                     "undefined", da, db);
		return isd_arg_error(cx, c, isfinite(x) ? 1 : 0, ISD_E_NUMERIC,
		                     "must be finite: mod(%s, %s) is undefined", da, db);
	}
	double r = fmod(x, y);
	if (r != 0 && (r < 0) != (y < 0))
		r += y;
	if (r == y) /* -1e-300 + 3 rounds to 3: the remainder must stay below b */
		r = 0;
	*out = isd_val_num(r == 0 ? 0 : r, a.u.q.dim);
	out->u.q.disp = a.u.q.disp;
	return ISD_OK;
}

static enum isd_status bi_mod(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return mod_of(cx, c, c->args[0], c->args[1], out);
}

static const char *const p_x[] = {"x", NULL};
static const char *const p_ab[] = {"a", "b", NULL};
static const char *const p_yx[] = {"y", "x", NULL};

#define MATH(name, syn, help, ex) {name, p_x, 1, false, bi_math, syn, help, ex, "math"}

const struct isd_builtin isd_builtins_math[] = {
	MATH("sqrt", "sqrt(x)", "Square root; halves the unit's powers: sqrt(k/m) of a stiffness and a\n"
	     "mass is a frequency (show it with `in Hz`).", "sqrt(60 kN/m / 250 kg) in Hz"),
	MATH("cbrt", "cbrt(x)", "Cube root; divides the unit's powers by three.", "cbrt(8 m^3)"),
	MATH("exp", "exp(x)", "e to the power x (x a plain number).", "exp(1)"),
	MATH("log", "log(x)", "Natural logarithm of a positive plain number.", "log(10)"),
	MATH("log10", "log10(x)", "Base-10 logarithm of a positive plain number.", "log10(1000)"),
	MATH("sin", "sin(x)", "Sine; x in radians, or any angle unit (30 deg).", "sin(30 deg)"),
	MATH("cos", "cos(x)", "Cosine; x in radians or any angle unit.", "cos(pi)"),
	MATH("tan", "tan(x)", "Tangent; x in radians or any angle unit.", "tan(45 deg)"),
	MATH("asin", "asin(x)", "Inverse sine, an angle (show it `in deg`).", "asin(0.5) in deg"),
	MATH("acos", "acos(x)", "Inverse cosine, an angle.", "acos(0) in deg"),
	MATH("atan", "atan(x)", "Inverse tangent, an angle.", "atan(1) in deg"),
	{"atan2", p_yx, 2, false, bi_atan2, "atan2(y, x)",
	 "The angle of the point (x, y), from -pi to pi; y and x alike in unit.\n"
	 "Undefined (an error) at the origin and at (±inf, ±inf).",
	 "atan2(1 m, -1 m) in deg", "math"},
	MATH("tanh", "tanh(x)", "Hyperbolic tangent of a plain number.", "tanh(0.5)"),
	MATH("abs", "abs(x)", "Absolute value, unit kept.", "abs(-3 mm)"),
	MATH("floor", "floor(x)", "Largest whole number ≤ x (in SI units for a quantity).", "floor(2.7)"),
	MATH("ceil", "ceil(x)", "Smallest whole number ≥ x (in SI units for a quantity).", "ceil(2.1)"),
	{"mod", p_ab, 2, false, bi_mod, "mod(a, b)",
	 "The remainder of a divided by b, floored as in Octave and Python: it has the\n"
	 "sign of b, so mod(-1, 3) is 2.  a and b alike in unit (the result is in a's);\n"
	 "element-wise on lists.  mod(a, 0) is an error.  (`%` is the percent unit.)",
	 "mod(370 deg, 360 deg) in deg", "math"},
	MATH("round", "round(x)", "Nearest whole number, halves away from zero (SI units).", "round(2.5)"),
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
