/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "repl/line.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "isd/interrupt.h"

/* The reader behind --interactive: REPL rules on a file or a pipe, so that
 * tests can drive the loop without a terminal. */
struct plain {
	struct isd_line base;
	FILE *in, *out, *err;
};

static enum isd_line_result plain_read(struct isd_line *ln, const char *prompt, const char *before,
                                       char **line)
{
	struct plain *p = (struct plain *)ln;
	char *buf = NULL;
	size_t cap = 0;

	(void)before;
	*line = NULL;
	fputs(prompt, p->out);
	fflush(p->out);
	errno = 0;
	ssize_t n = getline(&buf, &cap, p->in);
	if (n < 0) {
		free(buf);
		if (errno == EINTR && isd_interrupt_pending()) {
			clearerr(p->in);
			isd_interrupt_clear();
			fputc('\n', p->out);
			return ISD_LINE_INTERRUPT;
		}
		if (ferror(p->in))
			fprintf(p->err, "isd: cannot read input: %s\n", strerror(errno));
		else
			fputc('\n', p->out); /* as on a terminal after Ctrl-D */
		return ISD_LINE_EOF;
	}
	if (n > 0 && buf[n - 1] == '\n')
		buf[--n] = '\0';
	if (n > 0 && buf[n - 1] == '\r')
		buf[--n] = '\0';
	*line = buf;
	return ISD_LINE_OK;
}

static void plain_add_history(struct isd_line *ln, const char *entry)
{
	(void)ln;
	(void)entry;
}

static void plain_free(struct isd_line *ln)
{
	free(ln);
}

static const struct isd_line_ops plain_ops = {plain_read, plain_add_history, plain_free};

struct isd_line *isd_line_new_plain(FILE *in, FILE *out, FILE *err)
{
	struct plain *p = calloc(1, sizeof *p);
	if (!p)
		return NULL;
	p->base.ops = &plain_ops;
	p->in = in;
	p->out = out;
	p->err = err;
	return &p->base;
}
