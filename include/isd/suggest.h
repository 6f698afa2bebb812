/* isd — "did you mean": the known name closest to a misspelt one.
 * Every message that suggests a name (variables, builtins, constants, help
 * topics, units, keyword parameters, fields) ranks the candidates here,
 * with one rule.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_SUGGEST_H
#define ISD_ISD_SUGGEST_H

#include <stdbool.h>
#include <stddef.h>

/* Names longer than this are never compared (none is that long). */
enum { ISD_SUGGEST_MAX = 63 };

/* The optimal string alignment distance of a and b: the fewest insertions,
 * deletions, substitutions and swaps of two adjacent characters (bytes)
 * turning a into b, no substring edited twice.  "sqtr" is 1 from "sqrt"
 * (one swap), 1 from "str" (one deletion).  Longer than ISD_SUGGEST_MAX:
 * (size_t)-1. */
size_t isd_suggest_distance(const char *a, const char *b);

/* A search for the best candidate: init with the typed name, consider every
 * candidate, then read best (NULL when none is close enough).  The best one
 * is copied, so candidates may be built in a temporary buffer. */
struct isd_suggest {
	const char *typed;
	size_t typed_len;
	size_t limit;  /* largest distance accepted */
	size_t dist;   /* of the best so far */
	size_t prefix; /* characters it shares with typed at the start */
	size_t lendiff;
	bool found;
	char best[ISD_SUGGEST_MAX + 1];
};

void isd_suggest_init(struct isd_suggest *sg, const char *typed);
void isd_suggest_consider(struct isd_suggest *sg, const char *candidate);
/* The best candidate (owned by sg) or NULL. */
const char *isd_suggest_best(const struct isd_suggest *sg);

#endif
