/* SPDX-License-Identifier: GPL-3.0-or-later
 * "Did you mean": optimal string alignment distance and the ranking of
 * candidates. */
#include "isd/suggest.h"

#include <string.h>

static size_t min3(size_t a, size_t b, size_t c)
{
	size_t m = a < b ? a : b;
	return m < c ? m : c;
}

/* Levenshtein's recurrence with the transposition case of Damerau,
 * restricted (optimal string alignment): d[i][j] is the distance of the
 * first i bytes of a and the first j of b.  Three rows suffice. */
size_t isd_suggest_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	if (la > ISD_SUGGEST_MAX || lb > ISD_SUGGEST_MAX)
		return (size_t)-1;
	size_t rows[3][ISD_SUGGEST_MAX + 1];
	size_t *before = rows[0], *prev = rows[1], *cur = rows[2];
	for (size_t j = 0; j <= lb; ++j)
		prev[j] = j;
	for (size_t i = 1; i <= la; ++i) {
		cur[0] = i;
		for (size_t j = 1; j <= lb; ++j) {
			size_t cost = a[i - 1] != b[j - 1];
			cur[j] = min3(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost);
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
			    before[j - 2] + 1 < cur[j])
				cur[j] = before[j - 2] + 1;
		}
		size_t *t = before;
		before = prev;
		prev = cur;
		cur = t;
	}
	return prev[lb];
}

/* How far a suggestion may be from what was typed: one edit for a name of
 * up to three characters, two for longer ones, and always fewer edits than
 * the typed name has characters (a one-letter name is no typo of another
 * one-letter name). */
void isd_suggest_init(struct isd_suggest *sg, const char *typed)
{
	memset(sg, 0, sizeof *sg);
	sg->typed = typed;
	sg->typed_len = strlen(typed);
	sg->limit = sg->typed_len <= 3 ? 1 : 2;
	if (sg->limit >= sg->typed_len)
		sg->limit = sg->typed_len ? sg->typed_len - 1 : 0;
}

/* The ranking: the smaller distance; on a tie the candidate sharing the
 * longer prefix with what was typed (people mistype the end of a word more
 * often than its start: "sqr" is sqrt rather than str); then the one closer
 * in length (a swap or a wrong letter rather than a missing or extra one);
 * then the first one considered, so the answer does not depend on anything
 * but the order of the callers' tables.  The typed name itself is no
 * suggestion. */
void isd_suggest_consider(struct isd_suggest *sg, const char *cand)
{
	size_t d = isd_suggest_distance(sg->typed, cand);
	if (d == 0 || d > sg->limit)
		return;
	size_t pre = 0;
	while (sg->typed[pre] && sg->typed[pre] == cand[pre])
		++pre;
	size_t lc = strlen(cand);
	size_t ld = lc > sg->typed_len ? lc - sg->typed_len : sg->typed_len - lc;
	if (sg->found) {
		if (d != sg->dist) {
			if (d > sg->dist)
				return;
		} else if (pre != sg->prefix) {
			if (pre < sg->prefix)
				return;
		} else if (ld >= sg->lendiff) {
			return;
		}
	}
	sg->found = true;
	sg->dist = d;
	sg->prefix = pre;
	sg->lendiff = ld;
	memcpy(sg->best, cand, lc + 1);
}

const char *isd_suggest_best(const struct isd_suggest *sg)
{
	return sg->found ? sg->best : NULL;
}
