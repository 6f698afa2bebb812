/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "show.h"

#include <stdlib.h>

void isd_show_open(struct isd_ctx *cx, struct isd_show *sh)
{
	sh->buf = NULL;
	sh->len = 0;
	sh->f = cx->page ? open_memstream(&sh->buf, &sh->len) : NULL;
	if (!sh->f) {
		free(sh->buf); /* out of memory: printed as it is */
		sh->buf = NULL;
		sh->f = cx->out;
	}
}

void isd_show_close(struct isd_ctx *cx, struct isd_show *sh)
{
	if (sh->f == cx->out)
		return;
	bool written = fclose(sh->f) == 0;
	if (written && !cx->page(cx->page_ud, sh->buf, sh->len))
		fwrite(sh->buf, 1, sh->len, cx->out);
	free(sh->buf);
	sh->buf = NULL;
	sh->f = cx->out;
}
