/* isd — output that may be long (help pages, values shown at the prompt):
 * gathered, then handed to the session's pager when it has one (the REPL
 * at a terminal), else printed as it is.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_SHOW_H
#define ISD_LANG_SHOW_H

#include <stddef.h>
#include <stdio.h>

#include "eval.h"

struct isd_show {
	FILE *f;   /* write the output here */
	char *buf; /* gathered output when paging may happen, else NULL */
	size_t len;
};

/* Start: sh->f is a buffer when cx has a pager, else cx->out itself. */
void isd_show_open(struct isd_ctx *cx, struct isd_show *sh);
/* Finish: the gathered output goes to the pager, or to cx->out when the
 * pager declines it (it fits the screen, or there is none). */
void isd_show_close(struct isd_ctx *cx, struct isd_show *sh);

#endif
