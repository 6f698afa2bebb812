/* SPDX-License-Identifier: GPL-3.0-or-later
 * Every field of a model value that has the name of one of its
 * constructor's keywords re-enters that keyword: ctor(..., f = v.f) is
 * accepted (same dimension) and gives a value whose f prints as v's.  The
 * fields come from fields(v) and the keywords from the builtins table, so
 * a new field or keyword is checked without touching this file. */
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "session.h"
#include "run_src.h"
#include "tap.h"

/* A constructor call written keyword by keyword. */
struct ctor_case {
	const char *ctor;
	const char *kw[8];  /* keyword names (NULL ends) */
	const char *val[8]; /* their values as source text */
	size_t min_checked; /* at least this many fields must be keywords */
};

static const struct ctor_case cases[] = {
        {"airspring", {NULL}, {NULL}, 15},
        {"airspring", {"R", "levelled", "method"}, {"2e7 Pa*s/kg", "true", "\"df\""}, 15},
        {"airspring", {"p0", "dAe_dh"}, {"5 bar", "-0.01 m^2/m"}, 15},
        {"quarter", {"strut"}, {"parallel(spring(20 kN/m), damper(1.5 kN*s/m))"}, 5},
        {"whitenoise", {NULL}, {NULL}, 2},
        {"half",
         {"ms", "Iy", "a", "b", "strut", NULL},
         {"600 kg", "800 kg*m^2", "1.2 m", "1.4 m", "spring(20 kN/m)"},
         10},
        {"full",
         {"ms", "Ix", "Iy", "a", "b", "track", "strut", NULL},
         {"1200 kg", "400 kg*m^2", "1600 kg*m^2", "1.2 m", "1.4 m", "1.5 m", "spring(20 kN/m)"},
         6},
};

/* ctor(kw = val, ...) with keyword `sub` (if not NULL) set to `subval`
 * (replaced, or added when absent).  `drop` (if not NULL) is left out. */
static void call_text(char *buf, size_t n, const struct ctor_case *c, const char *sub,
                      const char *subval, const char *drop)
{
	size_t k = (size_t)snprintf(buf, n, "%s(", c->ctor);
	bool put = false, first = true;
	for (size_t i = 0; c->kw[i] && k < n; ++i) {
		if (drop && strcmp(c->kw[i], drop) == 0)
			continue;
		bool here = sub && strcmp(c->kw[i], sub) == 0;
		k += (size_t)snprintf(buf + k, n - k, "%s%s = %s", first ? "" : ", ", c->kw[i],
		                      here ? subval : c->val[i]);
		put = put || here;
		first = false;
	}
	if (sub && !put && k < n)
		k += (size_t)snprintf(buf + k, n - k, "%s%s = %s", first ? "" : ", ", sub, subval);
	if (k < n)
		snprintf(buf + k, n - k, ")");
}

static bool is_keyword(const struct isd_builtin *b, const char *name)
{
	for (size_t i = 0; b->params[i]; ++i)
		if (strcmp(b->params[i], name) == 0)
			return true;
	return false;
}

/* The field names of v = call, one per line of output (fields() prints a
 * list: take it apart at the quotes). */
static size_t field_names(const char *call, char names[][32], size_t max)
{
	char src[1100];
	snprintf(src, sizeof src, "v = %s\nfields(v)\n", call);
	struct run r = run_src(src);
	size_t n = 0;
	const char *p = r.out;
	while (n < max && (p = strchr(p, '"'))) {
		const char *q = strchr(p + 1, '"');
		if (!q)
			break;
		size_t len = (size_t)(q - p - 1);
		if (len < 32) {
			memcpy(names[n], p + 1, len);
			names[n++][len] = '\0';
		}
		p = q + 1;
	}
	if (!ok(r.st == 0 && n > 0, "fields(%s) lists the fields", call))
		printf("#   stderr: %s\n", r.err);
	free_run(&r);
	return n;
}

static void check_case(const struct ctor_case *c)
{
	const struct isd_builtin *b = isd_builtin_find(c->ctor);
	if (!ok(b != NULL, "%s is a builtin", c->ctor))
		return;
	char call0[1024], callf[1024], names[64][32], src[2200];
	call_text(call0, sizeof call0, c, NULL, NULL, NULL);
	size_t n = field_names(call0, names, 64), checked = 0;
	for (size_t i = 0; i < n; ++i) {
		if (!is_keyword(b, names[i]))
			continue;
		++checked;
		/* two forms of one keyword (a full car's struts, all four, and
		 * strut, one for all; an air spring's charge as load or p0):
		 * giving the field drops the other form */
		static const char *const alt[][2] = {
		        {"struts", "strut"}, {"load", "p0"}, {"p0", "load"}};
		const char *drop = NULL;
		for (size_t a = 0; a < sizeof alt / sizeof alt[0]; ++a)
			if (strcmp(names[i], alt[a][0]) == 0)
				drop = alt[a][1];
		char val[48];
		snprintf(val, sizeof val, "v.%s", names[i]);
		call_text(callf, sizeof callf, c, names[i], val, drop);
		snprintf(src, sizeof src, "v = %s\nw = %s\nv.%s\nw.%s\n", call0, callf, names[i],
		         names[i]);
		struct run r = run_src(src);
		char *mid = r.out ? strchr(r.out, '\n') : NULL;
		bool same = mid && strncmp(r.out, mid + 1, (size_t)(mid - r.out)) == 0 &&
		            strcmp(mid + 1 + (mid - r.out), "\n") == 0;
		if (!ok(r.st == 0 && !r.err[0] && same, "%s re-enters as %s(%s = v.%s)", names[i],
		        c->ctor, names[i], names[i]))
			printf("#   %s\n#   out: %s#   stderr: %s\n", callf, r.out, r.err);
		free_run(&r);
	}
	ok(checked >= c->min_checked, "%s: %zu fields are keywords (at least %zu)", call0, checked,
	   c->min_checked);
}

int main(void)
{
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i)
		check_case(&cases[i]);
	/* the derived resistance is an R: the linear spring it stands for */
	struct run r = run_src("a = airspring()\nb = airspring(R = a.RF)\n"
	                       "abs(b.tau / a.tau - 1) < 1e-12\nabs(b.K0 / a.K0 - 1) < 1e-12\n"
	                       "abs(b.c_eq / a.c_eq - 1) < 1e-12\n");
	ok(r.st == 0 && strcmp(r.out, "true\ntrue\ntrue\n") == 0,
	   "airspring(R = airspring().RF) is the same linearised spring (tau, K0, c_eq to 1e-12)");
	if (r.st)
		printf("#   stderr: %s\n", r.err);
	free_run(&r);
	return done_testing();
}
