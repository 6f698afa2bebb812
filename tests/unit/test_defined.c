/* SPDX-License-Identifier: GPL-3.0-or-later
 * The nan policy's net and the orderings' robustness, with values no isd
 * text can make: a nan handed to the ordering builtins is an error naming
 * the element, and a builtin that would hand the language a nan fails with
 * where it is. */
#include <math.h>
#include <string.h>

#include "builtins.h"
#include "defined.h"
#include "model_table.h"
#include "tap.h"

/* A bare evaluation context: enough for builtins on numbers and lists. */
struct bare {
	struct isd_diag dg;
	struct isd_ctx cx;
};

static void bare_init(struct bare *b)
{
	memset(b, 0, sizeof *b);
	isd_diag_clear(&b->dg);
	b->cx.dg = &b->dg;
	b->cx.digits = 6;
	b->cx.budget = -1;
}

static struct isd_value list_of(const double *x, size_t n)
{
	struct isd_list *l = isd_list_new(n);
	for (size_t i = 0; i < n; ++i)
		l->v[i] = isd_val_num(x[i], ISD_DIM_NONE);
	return isd_val_list(l);
}

/* Call the builtin `name` on one argument; the message ("" when it worked). */
static const char *call1(struct bare *b, const char *name, struct isd_value arg)
{
	struct isd_value f = {.kind = ISD_V_BUILTIN};
	f.u.bi = isd_builtin_find(name);
	struct isd_value out;
	isd_diag_clear(&b->dg);
	if (isd_call_value(&b->cx, f, &arg, 1, ISD_LOC_NONE, &out) == ISD_OK) {
		isd_val_unref(out);
		return "";
	}
	return b->dg.msg;
}

static void test_orderings(void)
{
	struct bare b;
	bare_init(&b);
	const double x[] = {3, NAN, 1};
	struct isd_value l = list_of(x, 3);
	is_str(call1(&b, "sort", l), "sort(): 'xs' element 1 is undefined (nan)", "sort refuses a nan");
	is_str(call1(&b, "argmin", l), "argmin(): 'xs' element 1 is undefined (nan)", "argmin too");
	is_str(call1(&b, "argmax", l), "argmax(): 'xs' element 1 is undefined (nan)", "argmax too");
	is_str(call1(&b, "min", l), "min(): element 1 is undefined (nan)", "min too");
	is_str(call1(&b, "max", l), "max(): element 1 is undefined (nan)", "max too");
	is_str(call1(&b, "sum", l), "sum(): an operand of '+' is undefined (nan)", "sum too");
	isd_val_unref(l);
	const double lone[] = {NAN};
	l = list_of(lone, 1);
	is_str(call1(&b, "max", l), "max(): element 0 is undefined (nan)", "a lone nan too");
	isd_val_unref(l);
}

static void test_net(void)
{
	struct bare b;
	bare_init(&b);
	const double x[] = {1, 2, NAN};
	struct isd_value l = list_of(x, 3);
	/* reverse() computes nothing: only the net stands between it and a nan */
	is_str(call1(&b, "reverse", l), "reverse(): the result is undefined (nan) at element 0",
	       "a builtin's result holding a nan is an error naming it");
	struct isd_record *r = isd_record_new(2);
	isd_record_set(r, 0, "J1", isd_val_num(1, ISD_DIM_NONE));
	isd_val_ref(l);
	isd_record_set(r, 1, "modes", l);
	struct isd_value rec = isd_val_record(r);
	char where[256];
	ok(isd_value_find_nan(rec, where, sizeof where), "a nan inside a list inside a record is found");
	is_str(where, " in field 'modes' at element 2", "and its place named");
	isd_val_unref(rec);
	isd_val_unref(l);

	struct isd_table *t = isd_table_new(3);
	double *f = isd_table_add_num(t, "f", isd_dim_make(0, 0, -1, 0, 0), "Hz", 1);
	double *zs = isd_table_add_num(t, "zs", ISD_DIM_NONE, NULL, 1);
	for (int i = 0; i < 3; ++i) {
		f[i] = i + 1;
		zs[i] = i == 1 ? NAN : 0.5;
	}
	struct isd_value tv;
	isd_val_table(t, &tv);
	ok(isd_value_find_nan(tv, where, sizeof where), "a nan in a table is found");
	is_str(where, " in column 'zs', row 1 (f = 2 Hz)", "by column and row");
	zs[1] = INFINITY;
	ok(!isd_value_find_nan(tv, where, sizeof where), "inf is no nan: an unbounded value stays");
	isd_val_unref(tv);
	struct isd_value n = isd_val_num(NAN, ISD_DIM_NONE);
	isd_diag_clear(&b.dg);
	is_int(isd_check_defined(&b.cx, n, ISD_LOC_NONE, "x(): the result"), ISD_E_NUMERIC, "a nan number fails");
	is_str(b.dg.msg, "x(): the result is undefined (nan)", "with the operation's name");
}

int main(void)
{
	test_orderings();
	test_net();
	return done_testing();
}
