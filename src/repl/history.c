/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "repl/history.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <readline/history.h>

#include "isd/atomic_file.h"

/* Multi-line entries survive the file only with timestamps: readline then
 * joins the lines between two "#<seconds>" lines into one item. */
static void configure(void)
{
	history_comment_char = '#';
	history_write_timestamps = 1;
	history_multiline_entries = 1;
}

/* Create `dir` and its missing parents with mode 0700 (the XDG base
 * directory rule).  Returns 0, or -1 with errno set. */
static int make_dirs(char *dir)
{
	for (char *p = dir + 1;; ++p) {
		if (*p != '/' && *p != '\0')
			continue;
		char keep = *p;
		*p = '\0';
		int rc = mkdir(dir, 0700);
		int e = errno;
		*p = keep;
		if (rc != 0 && e != EEXIST) {
			errno = e;
			return -1;
		}
		if (keep == '\0')
			return 0;
	}
}

/* malloc'ed a + b + c, or NULL. */
static char *concat3(const char *a, const char *b, const char *c)
{
	size_t na = strlen(a), nb = strlen(b), nc = strlen(c);
	char *s = malloc(na + nb + nc + 1);
	if (s) {
		memcpy(s, a, na);
		memcpy(s + na, b, nb);
		memcpy(s + na + nb, c, nc + 1);
	}
	return s;
}

char *isd_history_path(FILE *err)
{
	const char *env = getenv("ISD_HISTORY");
	if (env && *env) {
		char *p = concat3(env, "", "");
		if (!p)
			fprintf(err, "isd: warning: out of memory; history is off\n");
		return p;
	}
	/* XDG: a relative $XDG_STATE_HOME is invalid and ignored. */
	const char *xdg = getenv("XDG_STATE_HOME");
	const char *home = getenv("HOME");
	char *dir;
	if (xdg && xdg[0] == '/') {
		dir = concat3(xdg, "/isd", "");
	} else if (home && *home) {
		dir = concat3(home, "/.local/state/isd", "");
	} else {
		fprintf(err, "isd: warning: neither ISD_HISTORY nor HOME is set; history is off\n");
		return NULL;
	}
	if (!dir) {
		fprintf(err, "isd: warning: out of memory; history is off\n");
		return NULL;
	}
	if (make_dirs(dir) != 0) {
		fprintf(err, "isd: warning: cannot create '%s': %s; history is off\n", dir,
		        strerror(errno));
		free(dir);
		return NULL;
	}
	char *path = concat3(dir, "/history", "");
	free(dir);
	if (!path)
		fprintf(err, "isd: warning: out of memory; history is off\n");
	return path;
}

void isd_history_load(const char *path, FILE *err)
{
	configure();
	int e = read_history(path);
	if (e != 0 && e != ENOENT)
		fprintf(err, "isd: warning: cannot read history '%s': %s\n", path, strerror(e));
}

static bool is_blank(const char *s)
{
	for (; *s; ++s)
		if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
			return false;
	return true;
}

/* Write the newest item to the end of the file as soon as it is entered,
 * so that a session that dies (a signal, a crash) loses at most the entry
 * being typed.  readline appends only to an existing file; the first item
 * of a new file creates it. */
static bool append_newest(const char *path, FILE *err)
{
	int e = append_history(1, path);
	if (e == ENOENT)
		e = write_history(path);
	if (e != 0)
		fprintf(err, "isd: warning: cannot write history '%s': %s; history is off\n", path,
		        strerror(e));
	return e == 0;
}

bool isd_history_add(const char *path, const char *entry, FILE *err)
{
	configure();
	if (is_blank(entry))
		return true;
	HIST_ENTRY *prev =
	        history_length > 0 ? history_get(history_base + history_length - 1) : NULL;
	if (prev && prev->line && strcmp(prev->line, entry) == 0)
		return true;
	add_history(entry);
	return !path || append_newest(path, err);
}

void isd_history_save(const char *path, FILE *err)
{
	configure();
	/* The file already holds every item (each was appended when entered),
	 * and perhaps those of other sessions appended meanwhile: read it back
	 * and keep its last ISD_HISTORY_MAX items, whole entries only. */
	clear_history();
	int e = read_history(path);
	if (e != 0 && e != ENOENT) {
		fprintf(err, "isd: warning: cannot read history '%s': %s\n", path, strerror(e));
		return;
	}
	stifle_history(ISD_HISTORY_MAX);
	/* through a temporary, like every file isd writes: a link is written
	 * through, the file keeps its permissions, a failure leaves it whole */
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_atomic_file af;
	if (isd_atomic_open(&af, path, &dg) != ISD_OK) {
		fprintf(err, "isd: warning: history not saved: %s\n", dg.msg);
		return;
	}
	if (isd_atomic_close(&af, &dg) != ISD_OK) {
		isd_atomic_abort(&af);
		fprintf(err, "isd: warning: history not saved: %s\n", dg.msg);
		return;
	}
	e = write_history(af.tmp);
	if (e != 0) {
		isd_atomic_abort(&af);
		fprintf(err, "isd: warning: cannot write history '%s': %s\n", path, strerror(e));
		return;
	}
	if (isd_atomic_place(&af, &dg) != ISD_OK)
		fprintf(err, "isd: warning: history not saved: %s\n", dg.msg);
}
