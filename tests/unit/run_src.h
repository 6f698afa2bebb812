/* Running a script in a fresh session with its output captured, for the
 * unit tests of the language.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_RUN_SRC_H
#define ISD_TESTS_RUN_SRC_H

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "session.h"

struct run {
	char *out, *err; /* what the script printed (malloc'd) */
	int st;          /* the session's status */
};

/* src run as "t.isd" (csv: as with --csv); free_run() the result. */
static inline struct run run_src_opts(const char *src, bool csv)
{
	struct run r = {0};
	size_t no, ne;
	FILE *out = open_memstream(&r.out, &no), *err = open_memstream(&r.err, &ne);
	struct isd_session_opts o = {out, err, csv, false};
	struct isd_session *s = isd_session_new(&o);
	r.st = (int)isd_session_run(s, "t.isd", src, strlen(src), 1);
	isd_session_free(s);
	fclose(out);
	fclose(err);
	return r;
}

static inline struct run run_src(const char *src) { return run_src_opts(src, false); }

static inline void free_run(struct run *r)
{
	free(r->out);
	free(r->err);
}

#endif
