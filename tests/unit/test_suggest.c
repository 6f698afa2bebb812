/* SPDX-License-Identifier: GPL-3.0-or-later */
/* "Did you mean": the optimal string alignment distance against values
 * worked by hand from its definition (insertions, deletions, substitutions,
 * adjacent swaps, no substring edited twice), and the ranking rules of
 * isd/suggest.h on small candidate lists. */
#include "isd/suggest.h"
#include "isd/units.h"

#include <stdio.h>
#include <string.h>

#include "tap.h"

static void distance(const char *a, const char *b, long want)
{
	is_int((long)isd_suggest_distance(a, b), want, "distance('%s', '%s')", a, b);
	is_int((long)isd_suggest_distance(b, a), want, "distance('%s', '%s')", b, a);
}

/* The suggestion for typed among the NULL-terminated candidates. */
static const char *best_of(struct isd_suggest *sg, const char *typed, const char *const *cands)
{
	isd_suggest_init(sg, typed);
	for (; *cands; ++cands)
		isd_suggest_consider(sg, *cands);
	return isd_suggest_best(sg);
}

static void suggests(const char *typed, const char *const *cands, const char *want)
{
	struct isd_suggest sg;
	const char *got = best_of(&sg, typed, cands);
	if (want)
		is_str(got ? got : "(none)", want, "'%s' suggests '%s'", typed, want);
	else
		ok(got == NULL, "'%s' suggests nothing (got '%s')", typed, got ? got : "");
}

int main(void)
{
	distance("", "", 0);
	distance("abc", "", 3);
	distance("sqrt", "sqrt", 0);
	distance("sqtr", "sqrt", 1); /* one swap; Levenshtein says 2 */
	distance("sqtr", "str", 1);  /* one deletion */
	distance("ab", "ba", 1);
	distance("abc", "ca", 3);   /* OSA: no edit of a swapped pair (true Damerau: 2) */
	distance("kitten", "sitting", 3);
	distance("mena", "mean", 1);
	distance("quater", "quarter", 1);
	distance("hlep", "help", 1);
	distance("spirng", "spring", 1);
	distance("damepr", "damper", 1);
	char longname[ISD_SUGGEST_MAX + 2];
	memset(longname, 'a', sizeof longname - 1);
	longname[sizeof longname - 1] = '\0';
	ok(isd_suggest_distance(longname, "a") == (size_t)-1, "a name over the limit is not compared");

	static const char *const math[] = {"str", "sqrt", "sort", "sum", NULL};
	suggests("sqtr", math, "sqrt"); /* tie at 1 with str: longer prefix wins */
	suggests("sotr", math, "sort"); /* tie at 1 with str (one deletion): prefix "so" */
	suggests("sqr", math, "sqrt");  /* tie at 1 with str: prefix "sq" */
	static const char *const lens[] = {"mm", "m", NULL};
	suggests("mn", lens, "mm"); /* tie at 1, same prefix: same length wins */
	static const char *const order[] = {"ba", "ab", NULL};
	suggests("aa", order, "ab"); /* tie at 1: prefix 1 beats 0, though "ba" came first */
	static const char *const order2[] = {"xb", "xc", NULL};
	suggests("xa", order2, "xb"); /* a full tie: the first considered */
	static const char *const far[] = {"quarter", "half", "full", NULL};
	suggests("quartet", far, "quarter");
	suggests("qrtr", far, NULL); /* 3 edits from quarter: too far */
	suggests("hal", far, "half");
	suggests("hf", far, NULL); /* 2 edits, limit 1 for short names */
	static const char *const one[] = {"e", "x", NULL};
	suggests("y", one, NULL); /* no one-letter "typo" */
	static const char *const same[] = {"sqrt", NULL};
	suggests("sqrt", same, NULL); /* the name itself is no suggestion */

	/* units, with and without prefixes */
	struct isd_suggest sg;
	const char *u = isd_unit_suggest("kgg", 3, &sg);
	is_str(u ? u : "(none)", "kg", "unit 'kgg' suggests 'kg'");
	u = isd_unit_suggest("Hzz", 3, &sg);
	is_str(u ? u : "(none)", "Hz", "unit 'Hzz' suggests 'Hz'");
	u = isd_unit_suggest("kNmx", 3, &sg); /* the first 3 bytes only */
	is_str(u ? u : "(none)", "kN", "unit 'kNm' (3 bytes of 'kNmx') suggests 'kN'");
	u = isd_unit_suggest("mmm", 3, &sg);
	is_str(u ? u : "(none)", "mm", "unit 'mmm' suggests 'mm'");
	u = isd_unit_suggest("furlongs", 8, &sg);
	ok(u == NULL, "unit 'furlongs' suggests nothing");
	return done_testing();
}
