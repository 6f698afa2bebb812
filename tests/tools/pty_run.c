/* pty_run — drive an interactive program through a pseudo-terminal.
 *
 *   pty_run [-t SECONDS] [-E NAME=VALUE]... [-U NAME]... SCRIPT COMMAND [ARG]...
 *
 * COMMAND runs on a fresh 80x24 pty with TERM=dumb, LC_ALL=C, HOME set to a
 * new temporary directory, ISD_HISTORY=<tmp>/history, INPUTRC=<tmp>/inputrc
 * (bracketed paste and the bell off) and XDG_STATE_HOME unset; -E and -U
 * then set or unset variables ("@TMP@" in a value stands for the directory).
 * SCRIPT holds one command per line ('#' lines and blank lines are skipped):
 *
 *   send TEXT        write TEXT to the terminal
 *   expect TEXT      wait until TEXT appears in the output after the previous
 *                    match (the output has '\r' and escape sequences removed)
 *   sleep MS         wait MS milliseconds, reading output meanwhile
 *   timeout SECONDS  how long an expect may wait (default 10)
 *   exit N           wait for the program to end with exit status N
 *                    (128 + the signal when a signal ended it)
 *   kill SIGNAL      send the program signal number SIGNAL
 *   file NAME TEXT   the file <tmp>/NAME exists and contains TEXT
 *   nofile NAME TEXT the file <tmp>/NAME exists and does not contain TEXT
 *
 * TEXT is the rest of the line after one space, with escapes \n \t \r \\ \e
 * \s (a space, for a trailing one) and \xHH (\x03 is Ctrl-C, \x04 Ctrl-D).
 * Exit status: 0 when every command succeeded, 1 on the first failure (with
 * the transcript on stderr), 99 when the test cannot run.  The whole run is
 * bounded by -t (default 60 s); the program is killed at the end if alive.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#if defined(__APPLE__) || defined(__NetBSD__) || defined(__OpenBSD__)
#include <util.h>
#elif defined(__FreeBSD__)
#include <libutil.h>
#else
#include <pty.h>
#endif

#define EXIT_FAIL 1
#define EXIT_HARD 99
#define MAX_ENV   32

struct run {
	const char *script; /* script path, for messages */
	unsigned lineno;    /* script line being run */
	int master;         /* pty master, -1 once closed */
	pid_t pid;          /* child, 0 once reaped */
	int wstatus;        /* its wait status once reaped */
	char tmp[256];      /* temporary directory */
	char *out;          /* normalised output so far */
	size_t nout, cap;
	size_t mark;     /* end of the previous match */
	int esc;         /* escape-sequence state of the normaliser */
	bool eof;        /* the pty reported end of output */
	double deadline; /* end of the whole run (monotonic seconds) */
	double expect_s; /* time allowed to one expect */
};

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Print `s` with control bytes made visible, keeping newlines. */
static void show(FILE *f, const char *s, size_t n)
{
	for (size_t i = 0; i < n; ++i) {
		unsigned char c = (unsigned char)s[i];
		if (c == '\n' || (c >= 0x20 && c != 0x7f))
			fputc(c, f);
		else
			fprintf(f, "\\x%02x", c);
	}
}

static void fail_transcript(struct run *r)
{
	fprintf(stderr, "--- output up to the last match ---\n");
	show(stderr, r->out, r->mark);
	fprintf(stderr, "\n--- output since the last match ---\n");
	show(stderr, r->out + r->mark, r->nout - r->mark);
	fprintf(stderr, "\n--- end ---\n");
}

/* Append output bytes, dropping '\r' and terminal escape sequences (CSI
 * "ESC [ ... final", OSC "ESC ] ... BEL or ESC \", other "ESC x"). */
static bool add_output(struct run *r, const char *buf, size_t n)
{
	for (size_t i = 0; i < n; ++i) {
		unsigned char c = (unsigned char)buf[i];
		switch (r->esc) {
		case 1: /* after ESC */ r->esc = c == '[' ? 2 : c == ']' ? 3 : 0; continue;
		case 2: /* CSI: parameters until a final byte */
			if (c >= 0x40 && c <= 0x7e)
				r->esc = 0;
			continue;
		case 3: /* OSC: until BEL or ESC */
			if (c == 0x07)
				r->esc = 0;
			else if (c == 0x1b)
				r->esc = 1;
			continue;
		}
		if (c == 0x1b) {
			r->esc = 1;
			continue;
		}
		if (c == '\r')
			continue;
		if (r->nout + 1 >= r->cap) {
			size_t cap = r->cap ? 2 * r->cap : 4096;
			char *o = realloc(r->out, cap);
			if (!o)
				return false;
			r->out = o;
			r->cap = cap;
		}
		r->out[r->nout++] = (char)c;
		r->out[r->nout] = '\0';
	}
	return true;
}

/* Read one chunk of what the program wrote, waiting for it at most until
 * `until`.  Returns false on a hard error. */
static bool pump(struct run *r, double until)
{
	for (;;) {
		if (r->eof || r->master < 0)
			return true;
		double left = until - now();
		struct pollfd p = {r->master, POLLIN, 0};
		int rc = poll(&p, 1, left > 0 ? (int)(left * 1000) + 1 : 0);
		if (rc < 0 && errno == EINTR)
			continue;
		if (rc < 0) {
			perror("pty_run: poll");
			return false;
		}
		if (rc == 0)
			return true;
		char buf[4096];
		ssize_t n = read(r->master, buf, sizeof buf);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) { /* EIO on Linux once the last slave fd is closed */
			r->eof = true;
			return true;
		}
		if (!add_output(r, buf, (size_t)n)) {
			fputs("pty_run: out of memory\n", stderr);
			return false;
		}
		return true;
	}
}

/* Decode the escapes of a script TEXT into out (at least strlen(in)+1
 * bytes).  Returns the decoded length, or -1 on a bad escape. */
static long unescape(const char *in, char *out)
{
	size_t n = 0;
	for (const char *p = in; *p; ++p) {
		if (*p != '\\') {
			out[n++] = *p;
			continue;
		}
		switch (*++p) {
		case 'n': out[n++] = '\n'; break;
		case 't': out[n++] = '\t'; break;
		case 'r': out[n++] = '\r'; break;
		case 'e': out[n++] = 0x1b; break;
		case 's': out[n++] = ' '; break;
		case '\\': out[n++] = '\\'; break;
		case 'x': {
			char hex[3] = {0};
			if (!p[1] || !p[2])
				return -1;
			hex[0] = p[1];
			hex[1] = p[2];
			char *end;
			long v = strtol(hex, &end, 16);
			if (*end)
				return -1;
			out[n++] = (char)v;
			p += 2;
			break;
		}
		default: return -1;
		}
	}
	out[n] = '\0';
	return (long)n;
}

static int script_error(struct run *r, const char *msg)
{
	fprintf(stderr, "pty_run: %s:%u: %s\n", r->script, r->lineno, msg);
	return EXIT_HARD;
}

static bool reap(struct run *r, bool block)
{
	if (r->pid <= 0)
		return true;
	pid_t w = waitpid(r->pid, &r->wstatus, block ? 0 : WNOHANG);
	if (w == r->pid) {
		r->pid = 0;
		return true;
	}
	return false;
}

static int cmd_expect(struct run *r, const char *text, size_t n)
{
	double until = now() + r->expect_s;
	if (until > r->deadline)
		until = r->deadline;
	for (;;) {
		const char *hit = NULL;
		if (r->nout >= r->mark + n)
			for (size_t i = r->mark; i + n <= r->nout && !hit; ++i)
				if (memcmp(r->out + i, text, n) == 0)
					hit = r->out + i;
		if (hit) {
			r->mark = (size_t)(hit - r->out) + n;
			return 0;
		}
		if (now() >= until || r->eof) {
			fprintf(stderr, "pty_run: %s:%u: %s waiting for \"", r->script, r->lineno,
			        r->eof ? "end of output" : "timeout");
			show(stderr, text, n);
			fprintf(stderr, "\"\n");
			fail_transcript(r);
			return EXIT_FAIL;
		}
		if (!pump(r, until))
			return EXIT_HARD;
	}
}

static int cmd_exit(struct run *r, int want)
{
	double until = now() + r->expect_s;
	if (until > r->deadline)
		until = r->deadline;
	while (!reap(r, false)) {
		if (now() >= until) {
			fprintf(stderr, "pty_run: %s:%u: the program did not exit\n", r->script,
			        r->lineno);
			fail_transcript(r);
			return EXIT_FAIL;
		}
		if (!pump(r, now() + 0.05))
			return EXIT_HARD;
		if (r->eof) /* no more output: poll the child without the pty */
			usleep(10000);
	}
	pump(r, now());
	int got = WIFEXITED(r->wstatus) ? WEXITSTATUS(r->wstatus) : 128 + WTERMSIG(r->wstatus);
	if (got != want) {
		fprintf(stderr, "pty_run: %s:%u: exit status %d, want %d\n", r->script, r->lineno,
		        got, want);
		fail_transcript(r);
		return EXIT_FAIL;
	}
	return 0;
}

static int cmd_file(struct run *r, const char *args, bool want_found)
{
	const char *sp = strchr(args, ' ');
	if (!sp)
		return script_error(r, "file needs NAME and TEXT");
	char path[512], want[1024];
	if ((size_t)snprintf(path, sizeof path, "%s/%.*s", r->tmp, (int)(sp - args), args) >=
	            sizeof path ||
	    strlen(sp + 1) >= sizeof want)
		return script_error(r, "file: name or text too long");
	long nw = unescape(sp + 1, want);
	if (nw < 0)
		return script_error(r, "bad escape");
	FILE *f = fopen(path, "rb");
	if (!f) {
		fprintf(stderr, "pty_run: %s:%u: cannot open %s: %s\n", r->script, r->lineno, path,
		        strerror(errno));
		fail_transcript(r);
		return EXIT_FAIL;
	}
	char *buf = NULL;
	size_t n = 0, cap = 0;
	char chunk[4096];
	size_t got;
	while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
		if (n + got + 1 > cap) {
			cap = 2 * (n + got + 1);
			char *b = realloc(buf, cap);
			if (!b) {
				free(buf);
				fclose(f);
				fputs("pty_run: out of memory\n", stderr);
				return EXIT_HARD;
			}
			buf = b;
		}
		memcpy(buf + n, chunk, got);
		n += got;
	}
	fclose(f);
	bool found = false;
	for (size_t i = 0; !found && nw > 0 && i + (size_t)nw <= n; ++i)
		found = memcmp(buf + i, want, (size_t)nw) == 0;
	if (found != want_found) {
		fprintf(stderr, "pty_run: %s:%u: %s %s \"", r->script, r->lineno, path,
		        found ? "contains" : "does not contain");
		show(stderr, want, (size_t)nw);
		fprintf(stderr, "\"; it holds:\n");
		show(stderr, buf ? buf : "", n);
		fputc('\n', stderr);
	}
	free(buf);
	return found == want_found ? 0 : EXIT_FAIL;
}

/* Run one script line.  Returns 0, EXIT_FAIL or EXIT_HARD. */
static int run_line(struct run *r, char *line)
{
	size_t n = strlen(line);
	while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r'))
		line[--n] = '\0';
	if (n == 0 || line[0] == '#')
		return 0;
	char *arg = strchr(line, ' ');
	if (arg)
		*arg++ = '\0';
	else
		arg = line + n;
	char text[4096];
	if (strlen(arg) >= sizeof text)
		return script_error(r, "line too long");

	if (strcmp(line, "send") == 0) {
		long k = unescape(arg, text);
		if (k < 0)
			return script_error(r, "bad escape");
		for (long off = 0; off < k;) {
			ssize_t w = write(r->master, text + off, (size_t)(k - off));
			if (w < 0 && errno == EINTR)
				continue;
			if (w < 0) {
				fprintf(stderr, "pty_run: %s:%u: write: %s\n", r->script, r->lineno,
				        strerror(errno));
				fail_transcript(r);
				return EXIT_FAIL;
			}
			off += w;
		}
		return 0;
	}
	if (strcmp(line, "expect") == 0) {
		long k = unescape(arg, text);
		if (k <= 0)
			return script_error(r, "expect needs a text");
		return cmd_expect(r, text, (size_t)k);
	}
	if (strcmp(line, "sleep") == 0) {
		double until = now() + atof(arg) / 1000;
		while (now() < until && now() < r->deadline) {
			if (!pump(r, until < r->deadline ? until : r->deadline))
				return EXIT_HARD;
			if (r->eof)
				usleep(10000);
		}
		return 0;
	}
	if (strcmp(line, "timeout") == 0) {
		r->expect_s = atof(arg);
		return r->expect_s > 0 ? 0 : script_error(r, "timeout needs seconds");
	}
	if (strcmp(line, "exit") == 0)
		return cmd_exit(r, atoi(arg));
	if (strcmp(line, "kill") == 0) {
		if (r->pid <= 0 || kill(r->pid, atoi(arg)) != 0)
			return script_error(r, "cannot signal the program");
		return 0;
	}
	if (strcmp(line, "file") == 0)
		return cmd_file(r, arg, true);
	if (strcmp(line, "nofile") == 0)
		return cmd_file(r, arg, false);
	return script_error(r, "unknown command");
}

static void remove_tree(const char *path, int depth)
{
	struct stat st;
	if (depth > 16 || lstat(path, &st) != 0)
		return;
	if (S_ISDIR(st.st_mode)) {
		DIR *d = opendir(path);
		if (d) {
			struct dirent *e;
			while ((e = readdir(d))) {
				if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
					continue;
				char sub[1024];
				if ((size_t)snprintf(sub, sizeof sub, "%s/%s", path, e->d_name) <
				    sizeof sub)
					remove_tree(sub, depth + 1);
			}
			closedir(d);
		}
		rmdir(path);
	} else {
		unlink(path);
	}
}

/* Stop the program if it still runs: hang up the terminal, then SIGKILL. */
static void finish(struct run *r)
{
	if (r->master >= 0) {
		close(r->master);
		r->master = -1;
	}
	if (r->pid > 0) {
		kill(r->pid, SIGHUP);
		for (int i = 0; i < 50 && !reap(r, false); ++i)
			usleep(10000);
		if (r->pid > 0) {
			kill(r->pid, SIGKILL);
			reap(r, true);
		}
	}
	if (r->tmp[0])
		remove_tree(r->tmp, 0);
	free(r->out);
}

/* Replace "@TMP@" in `v` by the temporary directory. */
static const char *with_tmp(const struct run *r, const char *v, char *buf, size_t n)
{
	const char *at = strstr(v, "@TMP@");
	if (!at)
		return v;
	snprintf(buf, n, "%.*s%s%s", (int)(at - v), v, r->tmp, at + 5);
	return buf;
}

static int usage(void)
{
	fputs("usage: pty_run [-t SECONDS] [-E NAME=VALUE]... [-U NAME]... SCRIPT COMMAND "
	      "[ARG]...\n",
	      stderr);
	return EXIT_HARD;
}

int main(int argc, char **argv)
{
	struct run r = {.master = -1, .expect_s = 10};
	const char *setv[MAX_ENV], *unsetv[MAX_ENV];
	size_t nset = 0, nunset = 0;
	double total = 60;
	int i = 1;

	for (; i < argc && argv[i][0] == '-'; ++i) {
		if (i + 1 >= argc)
			return usage();
		if (strcmp(argv[i], "-t") == 0)
			total = atof(argv[++i]);
		else if (strcmp(argv[i], "-E") == 0 && nset < MAX_ENV && strchr(argv[i + 1], '='))
			setv[nset++] = argv[++i];
		else if (strcmp(argv[i], "-U") == 0 && nunset < MAX_ENV)
			unsetv[nunset++] = argv[++i];
		else
			return usage();
	}
	if (argc - i < 2 || total <= 0)
		return usage();
	r.script = argv[i];
	char **cmd = argv + i + 1;
	FILE *sf = fopen(r.script, "r");
	if (!sf) {
		fprintf(stderr, "pty_run: cannot open %s: %s\n", r.script, strerror(errno));
		return EXIT_HARD;
	}

	const char *base = getenv("TMPDIR");
	snprintf(r.tmp, sizeof r.tmp, "%s/pty_run.XXXXXX", base && *base ? base : "/tmp");
	if (!mkdtemp(r.tmp)) {
		fprintf(stderr, "pty_run: mkdtemp %s: %s\n", r.tmp, strerror(errno));
		fclose(sf);
		return EXIT_HARD;
	}
	char inputrc[512], hist[512];
	snprintf(inputrc, sizeof inputrc, "%s/inputrc", r.tmp);
	snprintf(hist, sizeof hist, "%s/history", r.tmp);
	FILE *rc = fopen(inputrc, "w");
	if (rc) {
		fputs("set enable-bracketed-paste off\nset bell-style none\n", rc);
		fclose(rc);
	}

	struct winsize ws = {.ws_row = 24, .ws_col = 80};
	fflush(NULL);
	r.pid = forkpty(&r.master, NULL, NULL, &ws);
	if (r.pid < 0) {
		perror("pty_run: forkpty");
		r.pid = 0;
		fclose(sf);
		finish(&r);
		return EXIT_HARD;
	}
	if (r.pid == 0) {
		char buf[1024];
		setenv("TERM", "dumb", 1);
		setenv("LC_ALL", "C", 1);
		setenv("HOME", r.tmp, 1);
		setenv("ISD_HISTORY", hist, 1);
		setenv("INPUTRC", inputrc, 1);
		unsetenv("XDG_STATE_HOME");
		for (size_t k = 0; k < nset; ++k) {
			size_t nn = (size_t)(strchr(setv[k], '=') - setv[k]);
			char name[128];
			if (nn < sizeof name) {
				memcpy(name, setv[k], nn);
				name[nn] = '\0';
				setenv(name, with_tmp(&r, setv[k] + nn + 1, buf, sizeof buf), 1);
			}
		}
		for (size_t k = 0; k < nunset; ++k)
			unsetenv(unsetv[k]);
		execvp(cmd[0], cmd);
		fprintf(stderr, "pty_run: cannot run %s: %s\n", cmd[0], strerror(errno));
		_exit(127);
	}

	r.deadline = now() + total;
	int status = 0;
	char line[8192];
	while (status == 0 && fgets(line, sizeof line, sf)) {
		++r.lineno;
		status = run_line(&r, line);
		if (status == 0 && now() >= r.deadline) {
			fprintf(stderr, "pty_run: %s:%u: the run took more than %g s\n", r.script,
			        r.lineno, total);
			fail_transcript(&r);
			status = EXIT_FAIL;
		}
	}
	fclose(sf);
	finish(&r);
	return status;
}
