/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "repl/line.h"

#include <errno.h>
#include <locale.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/select.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "isd/interrupt.h"
#include "repl/complete.h"
#include "repl/history.h"

/* Line editing through readline's callback interface (readline's
 * examples/rl-callbacktest2.c): we wait for input ourselves with pselect(),
 * so that a Ctrl-C at the prompt interrupts the wait and can drop the line,
 * and readline installs no signal handlers of its own. */
struct rl_reader {
	struct isd_line base;
	struct isd_session *s; /* completion source (borrowed) */
	FILE *in, *out, *err;
	char *hist_path;           /* NULL: history is off */
	const char *before;        /* during a read: the unfinished entry, or NULL */
	char *line;                /* the line handed over by readline */
	bool done;                 /* readline has finished the line (line NULL: EOF) */
	struct winsize ws;         /* terminal size readline was last told */
	struct isd_completion cpl; /* candidates of the completion in progress */
	size_t next;               /* next candidate for the generator */
};

/* Readline's callbacks carry no user data; this points at the one reader
 * that exists while it exists. */
static struct rl_reader *active;

static void on_line(char *line)
{
	active->line = line;
	active->done = true;
	/* Without this readline would print the next prompt at once. */
	rl_callback_handler_remove();
}

/* Readline only sizes the screen at start-up when it does not catch
 * SIGWINCH; check before each key instead of installing a handler. */
static void check_resize(struct rl_reader *r)
{
	struct winsize ws;
	if (ioctl(fileno(r->in), TIOCGWINSZ, &ws) != 0)
		return;
	if (ws.ws_row != r->ws.ws_row || ws.ws_col != r->ws.ws_col) {
		r->ws = ws;
		rl_resize_terminal();
	}
}

/* Ctrl-C at the prompt: forget the line and leave the terminal as it was
 * before the prompt, with "^C" shown at the end of what was typed. */
static void abandon_line(struct rl_reader *r)
{
	if (rl_point != rl_end) {
		rl_point = rl_end;
		rl_redisplay();
	}
	/* shown before readline's clean-up, which returns to the line's start */
	fputs("^C\n", r->out);
	fflush(r->out);
	rl_free_line_state();
	rl_callback_sigcleanup();
	rl_cleanup_after_signal();
	rl_callback_handler_remove();
	isd_interrupt_clear();
}

static enum isd_line_result edit_read(struct isd_line *ln, const char *prompt, const char *before,
                                      char **line)
{
	struct rl_reader *r = (struct rl_reader *)ln;
	int fd = fileno(r->in);
	sigset_t sigint, orig;

	*line = NULL;
	r->before = before;
	r->done = false;
	r->line = NULL;
	fflush(r->out);
	sigemptyset(&sigint);
	sigaddset(&sigint, SIGINT);
	rl_callback_handler_install(prompt, on_line);
	for (;;) {
		/* SIGINT stays blocked from the flag test until pselect() waits,
		 * so a Ctrl-C between the two cannot be missed. */
		sigprocmask(SIG_BLOCK, &sigint, &orig);
		if (isd_interrupt_pending()) {
			sigprocmask(SIG_SETMASK, &orig, NULL);
			abandon_line(r);
			r->before = NULL;
			return ISD_LINE_INTERRUPT;
		}
		fd_set fds;
		FD_ZERO(&fds);
		FD_SET(fd, &fds);
		int rc = pselect(fd + 1, &fds, NULL, NULL, NULL, &orig);
		int e = errno;
		sigprocmask(SIG_SETMASK, &orig, NULL);
		if (rc < 0 && e == EINTR)
			continue;
		if (rc < 0) {
			fprintf(r->err, "isd: cannot read the terminal: %s\n", strerror(e));
			rl_callback_handler_remove();
			r->before = NULL;
			return ISD_LINE_EOF;
		}
		/* Input and a Ctrl-C can arrive together: pselect() then reports
		 * the input and the handler runs only once SIGINT is unblocked.
		 * The Ctrl-C comes first, and readline would swallow the keys
		 * typed after it in one go. */
		if (isd_interrupt_pending())
			continue;
		check_resize(r);
		rl_callback_read_char();
		if (r->done)
			break;
	}
	r->before = NULL;
	if (isd_interrupt_pending()) {
		/* Ctrl-C while readline was finishing the line: drop it too. */
		free(r->line);
		r->line = NULL;
		fputs("^C\n", r->out);
		fflush(r->out);
		isd_interrupt_clear();
		return ISD_LINE_INTERRUPT;
	}
	if (!r->line) {
		fputc('\n', r->out); /* Ctrl-D leaves the cursor after the prompt */
		fflush(r->out);
		return ISD_LINE_EOF;
	}
	*line = r->line;
	r->line = NULL;
	return ISD_LINE_OK;
}

/* Completion entry generator: hands readline the precomputed candidates,
 * one malloc'ed copy per call. */
static char *next_candidate(const char *text, int state)
{
	struct rl_reader *r = active;
	(void)text;
	if (state == 0)
		r->next = 0;
	if (r->next >= r->cpl.n)
		return NULL;
	return strdup(r->cpl.v[r->next++]);
}

/* The entry so far and the current line up to byte `end`, joined by '\n'
 * (malloc'ed, caller frees; NULL when out of memory); *off is where the
 * current line starts in it. */
static char *entry_text(const struct rl_reader *r, size_t end, size_t *off)
{
	size_t nb = r->before ? strlen(r->before) + 1 : 0;
	char *full = malloc(nb + end + 1);
	if (!full)
		return NULL;
	if (nb) {
		memcpy(full, r->before, nb - 1);
		full[nb - 1] = '\n';
	}
	memcpy(full + nb, rl_line_buffer, end);
	full[nb + end] = '\0';
	*off = nb;
	return full;
}

/* rl_completion_word_break_hook: inside a string only the quote delimits
 * the word, so that "out/run.csv" stays whole (readline would otherwise
 * skip one break character right after the quote). */
static char *word_breaks(void)
{
	static char quote_only[] = "\"";
	size_t off;
	char *full = entry_text(active, (size_t)rl_point, &off);
	bool in = full && isd_complete_in_string(full, off + (size_t)rl_point);
	free(full);
	return in ? quote_only : NULL;
}

/* rl_attempted_completion_function: run the completion logic on the whole
 * entry up to the cursor; inside a string let readline complete file
 * names. */
static char **attempt_completion(const char *text, int start, int end)
{
	struct rl_reader *r = active;
	size_t off;

	rl_attempted_completion_over = 1;
	rl_completion_append_character = '\0';
	isd_completion_fini(&r->cpl);
	char *full = entry_text(r, (size_t)end, &off);
	if (!full)
		return NULL;
	enum isd_status st =
	        isd_complete(r->s, full, off + (size_t)start, off + (size_t)end, &r->cpl);
	free(full);
	if (st != ISD_OK) {
		isd_completion_fini(&r->cpl);
		return NULL;
	}
	if (r->cpl.kind == ISD_CPL_FILE) {
		rl_attempted_completion_over = 0;
		rl_completion_append_character = ' ';
		return NULL;
	}
	if (r->cpl.n == 0)
		return NULL;
	return rl_completion_matches(text, next_candidate);
}

static void edit_add_history(struct isd_line *ln, const char *entry)
{
	struct rl_reader *r = (struct rl_reader *)ln;
	if (!isd_history_add(r->hist_path, entry, r->err)) {
		free(r->hist_path); /* one warning, not one per entry */
		r->hist_path = NULL;
	}
}

static void edit_free(struct isd_line *ln)
{
	struct rl_reader *r = (struct rl_reader *)ln;
	if (r->hist_path)
		isd_history_save(r->hist_path, r->err);
	clear_history();
	free(r->hist_path);
	isd_completion_fini(&r->cpl);
	rl_attempted_completion_function = NULL;
	rl_completion_word_break_hook = NULL;
	active = NULL;
	free(r);
}

static const struct isd_line_ops edit_ops = {edit_read, edit_add_history, edit_free};

struct isd_line *isd_line_new_readline(struct isd_session *s, FILE *in, FILE *out, FILE *err)
{
	if (active)
		return NULL;
	struct rl_reader *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	r->base.ops = &edit_ops;
	r->s = s;
	r->in = in;
	r->out = out;
	r->err = err;
	if (ioctl(fileno(in), TIOCGWINSZ, &r->ws) != 0)
		memset(&r->ws, 0, sizeof r->ws);
	active = r;

	/* Readline needs the character type of the user's locale for UTF-8
	 * input such as µ; numbers keep the C locale (LC_NUMERIC untouched). */
	setlocale(LC_CTYPE, "");
	rl_readline_name = "isd";
	rl_instream = in;
	rl_outstream = out;
	rl_catch_signals = 0;
	rl_catch_sigwinch = 0;
	rl_change_environment = 0;
	rl_attempted_completion_function = attempt_completion;
	rl_completion_word_break_hook = word_breaks;
	rl_basic_word_break_characters = ISD_COMPLETE_BREAKS;
	rl_completer_word_break_characters = ISD_COMPLETE_BREAKS;
	rl_completer_quote_characters = "\"";

	r->hist_path = isd_history_path(err);
	if (r->hist_path)
		isd_history_load(r->hist_path, err);
	return &r->base;
}
