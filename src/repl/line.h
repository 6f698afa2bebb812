/* isd — line input for the REPL: GNU readline on a terminal
 * (line_readline.c), plain getline for --interactive (line_plain.c).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_REPL_LINE_H
#define ISD_REPL_LINE_H

#include <stdio.h>

struct isd_session;
struct isd_line;

enum isd_line_result {
	ISD_LINE_OK,        /* a line was read */
	ISD_LINE_EOF,       /* end of input (Ctrl-D on an empty line) */
	ISD_LINE_INTERRUPT, /* Ctrl-C: the line being typed was dropped */
};

struct isd_line_ops {
	enum isd_line_result (*read)(struct isd_line *ln, const char *prompt, const char *before,
	                             char **line);
	void (*add_history)(struct isd_line *ln, const char *entry);
	void (*free)(struct isd_line *ln);
};

/* A reader: each implementation embeds this first and fills in the ops. */
struct isd_line {
	const struct isd_line_ops *ops;
};

/* Both readers expect the SIGINT handler of isd/interrupt.h to be installed
 * (no SA_RESTART), so that Ctrl-C ends a wait for input. */

/* Line editing on the terminal `in`/`out` with history, and completion
 * drawn from session `s` (borrowed; it must outlive the reader).  GNU readline is a single global
 * editor, so at most one such reader may exist at a time.  NULL when out of
 * memory. */
struct isd_line *isd_line_new_readline(struct isd_session *s, FILE *in, FILE *out, FILE *err);

/* Lines from `in` with prompts written to `out`: no editing, no history. */
struct isd_line *isd_line_new_plain(FILE *in, FILE *out, FILE *err);

/* Write `prompt` and read one line, without its newline, into *line
 * (malloc'ed, the caller frees; NULL unless ISD_LINE_OK).  `before` is the
 * unfinished entry so far (earlier lines joined by '\n', or NULL), which
 * completion reads to know the context.  On ISD_LINE_INTERRUPT the reader
 * has ended the screen line (readline echoes "^C" first) and cleared the
 * interrupt flag. */
static inline enum isd_line_result isd_line_read(struct isd_line *ln, const char *prompt,
                                                 const char *before, char **line)
{
	return ln->ops->read(ln, prompt, before, line);
}

/* Record a finished entry (one item, even over several lines). */
static inline void isd_line_add_history(struct isd_line *ln, const char *entry)
{
	ln->ops->add_history(ln, entry);
}

/* Save history (readline) and restore the terminal; NULL-safe. */
static inline void isd_line_free(struct isd_line *ln)
{
	if (ln)
		ln->ops->free(ln);
}

#endif
