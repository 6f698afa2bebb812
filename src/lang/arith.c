/* SPDX-License-Identifier: GPL-3.0-or-later
 * Arithmetic and comparison of values, as the operators do it: numbers
 * with dimension checks, lists element by element with broadcasting,
 * strings, booleans, and model objects through their type's binop. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "angle_note.h"
#include "eval_priv.h"
#include "print.h"

/* Relative tolerance of == and != on numbers: 0.1 + 0.2 == 0.3 holds, and
 * values that differ in the 13th digit count as equal. */
static const double EQ_RTOL = 1e-12;

/* x == y within EQ_RTOL; an infinity equals only itself (the tolerance
 * scaled by inf would make 1 == inf). */
static bool nearly_equal(double x, double y)
{
	if (!isfinite(x) || !isfinite(y))
		return x == y;
	return fabs(x - y) <= EQ_RTOL * fmax(fabs(x), fabs(y));
}

static const char *op_verb(enum isd_op op)
{
	switch (op) {
	case ISD_OP_ADD: return "add";
	case ISD_OP_SUB: return "subtract";
	case ISD_OP_MUL: return "multiply";
	case ISD_OP_DIV: return "divide";
	case ISD_OP_POW: return "raise";
	default: return "compare";
	}
}

static const char *op_text(enum isd_op op)
{
	static const char *const t[] = {"+", "-", "*", "/", "^", "==", "!=", "<", "<=", ">", ">=",
	                                "and", "or", "-", "+", "not"};
	return t[op];
}

static bool is_cmp(enum isd_op op) { return op >= ISD_OP_EQ && op <= ISD_OP_GE; }

/* "a op b is undefined" with both operands as the user sees them: the
 * error for every operation without a value (inf - inf, 0 * inf, inf / inf,
 * 1 ^ inf), as division by zero is one. */
static enum isd_status undefined_op(struct isd_ctx *cx, enum isd_op op, struct isd_value a,
                                    struct isd_value b, struct isd_loc loc, uint32_t caret)
{
	char sa[96], sb[96], msg[240];
	isd_format_num(sa, sizeof sa, a, cx->digits);
	isd_format_num(sb, sizeof sb, b, cx->digits);
	bool pa = op == ISD_OP_POW && a.u.q.x < 0, pb = b.u.q.x < 0; /* (-2) ^ inf, inf + (-inf) */
	snprintf(msg, sizeof msg, "%s%s%s %s %s%s%s is undefined", pa ? "(" : "", sa, pa ? ")" : "",
	         op_text(op), pb ? "(" : "", sb, pb ? ")" : "");
	return isd_err_at(cx, loc, caret, ISD_E_NUMERIC, msg);
}

/* The powers C's pow() gives a number for but that have no value: 1 ^ inf
 * and inf ^ 0 (limits that depend on how they are approached) and a
 * negative base to an infinite power whose size grows (its sign alternates). */
static bool pow_is_undefined(double x, double y)
{
	if (isinf(y))
		return fabs(x) == 1 || (x < -1 && y > 0) || (x < 0 && x > -1 && y < 0);
	if (isinf(x))
		return y == 0;
	return false;
}

/* x ^ y for a dimensioned x needs a rational y with a small denominator. */
static bool as_fraction(double y, int *num, int *den)
{
	for (int d = 1; d <= 6; ++d) {
		double n = y * d;
		if (fabs(n - nearbyint(n)) < 1e-9 && fabs(n) < 1000) {
			*num = (int)nearbyint(n);
			*den = d;
			return true;
		}
	}
	return false;
}

/* Whether x is a small multiple of pi/2 or its inverse (pi, 2*pi, 4*pi,
 * 1/(2*pi), 1/pi, ...), a factor that turns radians into cycles. */
static bool is_pi_factor(double x)
{
	double ratio[2] = {fabs(x) / M_PI, M_PI / fabs(x)};
	for (int i = 0; i < 2; ++i) {
		double h = 2 * ratio[i], n = nearbyint(h);
		if (n >= 1 && n <= 16 && fabs(h - n) <= 1e-9 * n)
			return true;
	}
	return false;
}

/* A plain number that scales an angular frequency and leaves it one: no
 * dimension, not even an angle, and not a factor of pi (sqrt(k/m) / (2*pi)
 * and sqrt(k/m) / 2 / pi count cycles). */
static bool keeps_angle_reading(struct isd_value v)
{
	return isd_dim_eq(v.u.q.dim, ISD_DIM_NONE) && v.u.q.x != 0 && !is_pi_factor(v.u.q.x);
}

/* Whether a op b keeps the angular mark of value.h: an angular value
 * scaled by a plain number (a * 2, 2 * a, a / 2, and -a as (-1) * a). */
static bool keeps_angular(enum isd_op op, struct isd_value a, struct isd_value b)
{
	if (op == ISD_OP_MUL)
		return (a.u.q.angular && keeps_angle_reading(b)) ||
		       (b.u.q.angular && keeps_angle_reading(a));
	return op == ISD_OP_DIV && a.u.q.angular && keeps_angle_reading(b);
}

enum isd_status isd_num_op(struct isd_ctx *cx, enum isd_op op, struct isd_value a,
                              struct isd_value b, struct isd_loc loc, uint32_t caret,
                              struct isd_value *out)
{
	char da[64], db[64], msg[200];
	double x = a.u.q.x, y = b.u.q.x;
	struct isd_dim d;
	if (isnan(x) || isnan(y)) {
		/* nothing makes a nan (see the end), but a model's result could */
		snprintf(msg, sizeof msg, "an operand of '%s' is undefined (nan)", op_text(op));
		return isd_err_at(cx, loc, caret, ISD_E_NUMERIC, msg);
	}
	switch (op) {
	case ISD_OP_ADD:
	case ISD_OP_SUB:
	case ISD_OP_EQ: case ISD_OP_NE: case ISD_OP_LT: case ISD_OP_LE: case ISD_OP_GT: case ISD_OP_GE:
		if (!isd_dim_compatible(a.u.q.dim, b.u.q.dim)) {
			isd_dim_describe(a.u.q.dim, da, sizeof da);
			isd_dim_describe(b.u.q.dim, db, sizeof db);
			const char *hint = isd_dim_mixup_hint(a.u.q.dim, b.u.q.dim);
			char h[96] = "";
			if (hint)
				snprintf(h, sizeof h, " (%s)", hint);
			if (op == ISD_OP_ADD)
				snprintf(msg, sizeof msg, "cannot add %s to %s%s", db, da, h);
			else if (op == ISD_OP_SUB)
				snprintf(msg, sizeof msg, "cannot subtract %s from %s%s", db, da, h);
			else
				snprintf(msg, sizeof msg, "cannot compare %s with %s%s", da, db, h);
			return isd_err_at(cx, loc, caret, ISD_E_DIM, msg);
		}
		break;
	default:
		break;
	}
	switch (op) {
	case ISD_OP_ADD: *out = isd_val_num(x + y, a.u.q.dim); break;
	case ISD_OP_SUB: *out = isd_val_num(x - y, a.u.q.dim); break;
	case ISD_OP_MUL:
		if (isd_dim_mul_checked(a.u.q.dim, b.u.q.dim, &d) != ISD_OK)
			return isd_err_at(cx, loc, caret, ISD_E_DIM, "unit exponent too large");
		*out = isd_val_num(x * y, d);
		break;
	case ISD_OP_DIV:
		if (isd_dim_div_checked(a.u.q.dim, b.u.q.dim, &d) != ISD_OK)
			return isd_err_at(cx, loc, caret, ISD_E_DIM, "unit exponent too large");
		if (y == 0)
			return isd_err_at(cx, loc, caret, ISD_E_NUMERIC, "division by zero");
		*out = isd_val_num(x / y, d);
		break;
	case ISD_OP_POW: {
		if (!isd_dim_is_none(b.u.q.dim)) {
			isd_dim_describe(b.u.q.dim, db, sizeof db);
			snprintf(msg, sizeof msg, "an exponent must be a plain number, not %s", db);
			return isd_err_at(cx, loc, caret, ISD_E_DIM, msg);
		}
		d = ISD_DIM_NONE;
		if (!isd_dim_eq(a.u.q.dim, ISD_DIM_NONE)) {
			int num, den;
			if (!as_fraction(y, &num, &den) || isd_dim_pow(a.u.q.dim, num, den, &d) != ISD_OK) {
				isd_dim_describe(a.u.q.dim, da, sizeof da);
				snprintf(msg, sizeof msg, "cannot raise %s to the power %g", da, y);
				return isd_err_at(cx, loc, caret, ISD_E_DIM, msg);
			}
		}
		if (x == 0 && y < 0) {
			snprintf(msg, sizeof msg, "division by zero (0 to the power %g)", y);
			return isd_err_at(cx, loc, caret, ISD_E_NUMERIC, msg);
		}
		if (pow_is_undefined(x, y))
			return undefined_op(cx, op, a, b, loc, caret);
		double r = pow(x, y);
		if (isnan(r) || (x == -INFINITY && y != nearbyint(y)))
			return isd_err_at(cx, loc, caret, ISD_E_NUMERIC,
			              "a negative number to a fractional power is not real");
		*out = isd_val_num(r, d);
		out->u.q.angular = y == 0.5 && isd_sqrt_is_angular(a.u.q.dim);
		break;
	}
	case ISD_OP_EQ: *out = isd_val_bool(nearly_equal(x, y)); break;
	case ISD_OP_NE: *out = isd_val_bool(!nearly_equal(x, y)); break;
	case ISD_OP_LT: *out = isd_val_bool(x < y); break;
	case ISD_OP_LE: *out = isd_val_bool(x <= y); break;
	case ISD_OP_GT: *out = isd_val_bool(x > y); break;
	case ISD_OP_GE: *out = isd_val_bool(x >= y); break;
	default: return isd_err_at(cx, loc, caret, ISD_E_TYPE, "bad operator");
	}
	/* inf - inf, 0 * inf, inf / inf: an error, never a nan */
	if (out->kind == ISD_V_NUM && isnan(out->u.q.x))
		return undefined_op(cx, op, a, b, loc, caret);
	if (out->kind == ISD_V_NUM && keeps_angular(op, a, b))
		out->u.q.angular = true;
	return ISD_OK;
}

enum isd_status isd_arith(struct isd_ctx *cx, enum isd_op op, struct isd_value a, struct isd_value b,
                          struct isd_loc loc, uint32_t caret, struct isd_value *out)
{
	char msg[200];
	if (a.kind == ISD_V_NUM && b.kind == ISD_V_NUM)
		return isd_num_op(cx, op, a, b, loc, caret, out);
	if (a.kind == ISD_V_LIST || b.kind == ISD_V_LIST) {
		/* element-wise, a scalar broadcast against every element */
		enum isd_status deep = isd_check_stack(cx, loc);
		if (deep != ISD_OK)
			return deep;
		struct isd_list *la = a.kind == ISD_V_LIST ? (struct isd_list *)a.u.o : NULL;
		struct isd_list *lb = b.kind == ISD_V_LIST ? (struct isd_list *)b.u.o : NULL;
		if (la && lb && la->n != lb->n) {
			snprintf(msg, sizeof msg, "lists of different lengths (%zu and %zu)", la->n, lb->n);
			return isd_err_at(cx, loc, caret, ISD_E_ARG, msg);
		}
		size_t n = la ? la->n : lb->n;
		struct isd_list *l = isd_list_new(n);
		if (!l)
			return isd_err_nomem(cx, loc);
		for (size_t i = 0; i < n; ++i) {
			enum isd_status st = isd_arith(cx, op, la ? la->v[i] : a, lb ? lb->v[i] : b, loc,
			                               caret, &l->v[i]);
			if (st != ISD_OK) {
				isd_val_unref(isd_val_list(l));
				return st;
			}
		}
		*out = isd_val_list(l);
		return ISD_OK;
	}
	if (a.kind == ISD_V_STR && b.kind == ISD_V_STR) {
		const struct isd_str *sa = (const struct isd_str *)a.u.o, *sb = (const struct isd_str *)b.u.o;
		if (op == ISD_OP_ADD) {
			char *buf = malloc(sa->len + sb->len + 1);
			if (!buf)
				return isd_err_nomem(cx, loc);
			memcpy(buf, sa->s, sa->len);
			memcpy(buf + sa->len, sb->s, sb->len);
			bool okv = isd_val_str(buf, sa->len + sb->len, out);
			free(buf);
			return okv ? ISD_OK : isd_err_nomem(cx, loc);
		}
		if (op == ISD_OP_EQ || op == ISD_OP_NE) {
			bool eq = sa->len == sb->len && memcmp(sa->s, sb->s, sa->len) == 0;
			*out = isd_val_bool(op == ISD_OP_EQ ? eq : !eq);
			return ISD_OK;
		}
	}
	if (a.kind == ISD_V_BOOL && b.kind == ISD_V_BOOL && (op == ISD_OP_EQ || op == ISD_OP_NE)) {
		*out = isd_val_bool(op == ISD_OP_EQ ? a.u.b == b.u.b : a.u.b != b.u.b);
		return ISD_OK;
	}
	/* Scaling and summing model objects (roads, ...) is up to their types. */
	if ((a.kind == ISD_V_OBJ || b.kind == ISD_V_OBJ) && op <= ISD_OP_DIV && op != ISD_OP_POW) {
		struct isd_model_obj *m = (struct isd_model_obj *)(a.kind == ISD_V_OBJ ? a.u.o : b.u.o);
		static const enum isd_op_kind kinds[] = {ISD_OPK_ADD, ISD_OPK_SUB, ISD_OPK_MUL, ISD_OPK_DIV};
		int r = m->type->binop ? m->type->binop(kinds[op], a, b, out, cx) : ISD_E_TYPE;
		if (r == ISD_E_NOMEM)
			return isd_err_nomem(cx, loc);
		if (r != ISD_OK && r != ISD_E_TYPE)
			return isd_err_at(cx, loc, caret, (enum isd_status)r, "cannot combine these");
		if (r == ISD_OK)
			return ISD_OK;
	}
	if (is_cmp(op))
		snprintf(msg, sizeof msg, "cannot compare %s with %s", isd_val_type_name(a),
		         isd_val_type_name(b));
	else if (a.kind == b.kind || op == ISD_OP_POW)
		snprintf(msg, sizeof msg, "cannot %s %ss ('%s' needs numbers)", op_verb(op),
		         isd_val_type_name(a), op_text(op));
	else
		snprintf(msg, sizeof msg, "cannot %s %s and %s ('%s' needs numbers)", op_verb(op),
		         isd_val_type_name(a), isd_val_type_name(b), op_text(op));
	return isd_err_at(cx, loc, caret, ISD_E_TYPE, msg);
}
