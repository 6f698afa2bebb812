/* SPDX-License-Identifier: GPL-3.0-or-later
 * The tables of accepted values (src/lang/options.c): each names a builtin
 * and one of its parameters, has distinct values each with a meaning, and
 * where the library has its own names for the set (weightings, optimiser
 * methods, road classes, places of zs, paper roads) holds exactly those. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "builtins.h"
#include "choice.h"
#include "isd/h2.h"
#include "isd/optim.h"
#include "isd/road.h"
#include "isd/vehicle.h"
#include "tap.h"

/* Whether param is a parameter of builtin b or of its second form. */
static bool has_param(const struct isd_builtin *b, const char *param)
{
	for (const char *const *p = b->params; *p; ++p)
		if (strcmp(*p, param) == 0)
			return true;
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		if (strcmp(f->name, b->name) == 0)
			for (const char *const *p = f->params; *p; ++p)
				if (strcmp(*p, param) == 0)
					return true;
	return false;
}

static size_t count(const struct isd_choice *ch)
{
	size_t n = 0;
	while (ch[n].value)
		++n;
	return n;
}

static void test_tables(void)
{
	for (const struct isd_option *o = isd_options; o->builtin; ++o) {
		const struct isd_builtin *b = isd_builtin_find(o->builtin);
		ok(b && has_param(b, o->param), "%s(%s) is a builtin's parameter", o->builtin, o->param);
		ok(isd_option_find(o->builtin, o->param) == o, "%s(%s) listed once", o->builtin, o->param);
		bool fine = count(o->choices) >= 2;
		for (size_t i = 0; o->choices[i].value; ++i) {
			fine = fine && o->choices[i].value[0] && o->choices[i].means && o->choices[i].means[0];
			for (size_t j = 0; j < i; ++j)
				fine = fine && strcmp(o->choices[i].value, o->choices[j].value) != 0;
		}
		ok(fine, "%s(%s): at least two distinct values, each with its meaning", o->builtin, o->param);
	}
	ok(!isd_option_find("rms", "car") && !isd_option_find("nosuch", "weighting"),
	   "no option for other parameters");
}

/* The table of builtin(param) holds exactly the names list (NULL-ended). */
static void same_as(const char *builtin, const char *param, const char *const *names)
{
	const struct isd_option *o = isd_option_find(builtin, param);
	if (!ok(o != NULL, "%s(%s) has a table", builtin, param))
		return;
	size_t n = 0;
	bool same = true;
	for (; names[n]; ++n)
		same = same && o->choices[n].value && strcmp(o->choices[n].value, names[n]) == 0;
	ok(same && count(o->choices) == n, "%s(%s): the library's %zu names, in its order", builtin, param,
	   n);
}

static void test_library_names(void)
{
	/* ISO 2631-1: every value is a weighting of the library and back */
	const char *w[ISD_WEIGHT_WF + 2];
	for (int i = ISD_WEIGHT_NONE; i <= ISD_WEIGHT_WF; ++i)
		w[i] = isd_weighting_name((enum isd_weighting)i);
	w[ISD_WEIGHT_WF + 1] = NULL;
	same_as("rms", "weighting", w);
	same_as("minimize", "method", isd_optim_method_names);
	same_as("maximize", "method", isd_optim_method_names);
	same_as("explore", "method", isd_optim_method_names);
	const char *z[] = {isd_zs_at_name(ISD_ZS_AT_BODY), isd_zs_at_name(ISD_ZS_AT_R), NULL};
	same_as("vehicle", "zs_at", z);
	same_as("paper_vehicle", "zs_at", z);
	const char *k[] = {isd_paper_kind_name(ISD_PAPER_PERIODIC), isd_paper_kind_name(ISD_PAPER_HUMPS),
	                   isd_paper_kind_name(ISD_PAPER_COUPLED), NULL};
	same_as("paper_road", "kind", k);
	/* road classes: each one the library reads, its Gd(n0) as it says */
	const char *cls[] = {"iso8608", "iso8608_tracks"};
	for (size_t c = 0; c < 2; ++c) {
		const struct isd_option *o = isd_option_find(cls[c], "class");
		if (!ok(o != NULL, "%s(class) has a table", cls[c]))
			continue;
		for (const struct isd_choice *ch = o->choices; ch->value; ++ch) {
			double said = NAN;
			sscanf(ch->means, "Gd(n0) = %lf", &said);
			is_rel(isd_road_iso8608_class_gd(ch->value), said, 1e-12, "%s class %s: Gd(n0) %s", cls[c],
			       ch->value, ch->means);
		}
		ok(count(o->choices) == 8, "%s: classes A to H", cls[c]);
	}
}

int main(void)
{
	test_tables();
	test_library_names();
	return done_testing();
}
