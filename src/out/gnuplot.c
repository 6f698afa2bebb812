/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/atomic_file.h"
#include "isd/numfmt.h"
#include "isd/plot.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

enum target { TARGET_GP, TARGET_PNG, TARGET_SVG };

/* Image size in pixels: a figure that reads well on a screen and a slide. */
#define PLOT_W 800
#define PLOT_H 560

/* The last path component of p (borrowed). */
static const char *leaf(const char *p)
{
	const char *s = strrchr(p, '/');
	return s ? s + 1 : p;
}

/* text as a gnuplot single-quoted string (no escapes; '' is one quote). */
static void put_single(FILE *f, const char *text)
{
	fputc('\'', f);
	for (const char *p = text; *p; ++p) {
		if (*p == '\'')
			fputc('\'', f);
		fputc(*p == '\n' ? ' ' : *p, f);
	}
	fputc('\'', f);
}

/* text as a gnuplot double-quoted string: backslash and quote escaped,
 * control characters as spaces. */
static void put_double(FILE *f, const char *text)
{
	fputc('"', f);
	for (const char *p = text; *p; ++p) {
		if (*p == '"' || *p == '\\')
			fputc('\\', f);
		fputc((unsigned char)*p < 0x20 ? ' ' : *p, f);
	}
	fputc('"', f);
}

static void put_num(FILE *f, double v)
{
	char buf[40];
	if (isfinite(v))
		isd_fmt_double(buf, sizeof buf, v, 0);
	else
		snprintf(buf, sizeof buf, "NaN");
	fputs(buf, f);
}

/* One block per series, blocks separated by two blank lines (gnuplot's
 * `index`); a comment names each block.  Non-finite values as NaN, which
 * gnuplot skips. */
static void write_data(FILE *f, const struct isd_plot_spec *s)
{
	for (size_t k = 0; k < s->nseries; ++k) {
		const struct isd_plot_series *se = &s->series[k];
		if (k)
			fputs("\n\n", f);
		fprintf(f, "# %zu: ", k);
		for (const char *p = se->name; *p; ++p)
			fputc((unsigned char)*p < 0x20 ? ' ' : *p, f);
		fputc('\n', f);
		for (size_t i = 0; i < se->n; ++i) {
			put_num(f, se->x[i]);
			fputc('\t', f);
			put_num(f, se->y[i]);
			fputc('\n', f);
		}
	}
}

/* The script: for an image, the terminal (chosen by the gnuplot that runs
 * it) and the output, which the caller may redirect by defining
 * isd_output first; then labels (never enhanced text, so "zs_phase" keeps
 * its underscore), log axes, grid and one plot element per data block. */
static void write_script(FILE *f, const struct isd_plot_spec *s, enum target tg,
                         const char *dat_leaf, const char *out_leaf)
{
	fputs("# isd plot: gnuplot script; the data is in ", f);
	fputs(dat_leaf, f);
	fputs("\nset encoding utf8\n", f);
	if (tg == TARGET_PNG) {
		fputs("if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n", f);
		fprintf(f, "\tset terminal pngcairo size %d,%d noenhanced font \"sans,11\"\n",
		        PLOT_W, PLOT_H);
		fputs("} else {\n", f);
		fprintf(f, "\tset terminal png size %d,%d noenhanced\n", PLOT_W, PLOT_H);
		fputs("}\n", f);
	} else if (tg == TARGET_SVG) {
		fprintf(f, "set terminal svg size %d,%d noenhanced font \"sans,11\"\n", PLOT_W,
		        PLOT_H);
	}
	if (tg != TARGET_GP) {
		fputs("if (!exists(\"isd_output\")) isd_output = ", f);
		put_single(f, out_leaf);
		fputs("\nset output isd_output\n", f);
	}
	const char *lab[3] = {"title", "xlabel", "ylabel"};
	const char *txt[3] = {s->title, s->xlabel, s->ylabel};
	for (int i = 0; i < 3; ++i) {
		if (!txt[i])
			continue;
		fprintf(f, "set %s ", lab[i]);
		put_double(f, txt[i]);
		fputs(" noenhanced\n", f);
	}
	if (s->logx)
		fputs("set logscale x 10\n", f);
	if (s->logy)
		fputs("set logscale y 10\n", f);
	fputs("set grid\nset autoscale xfix\n", f);
	fputs(s->nseries > 1 ? "set key top right box opaque noenhanced\n" : "set key off\n", f);
	const char *with = s->points ? "points pt 7 ps 1.5" : "lines lw 2";
	for (size_t k = 0; k < s->nseries; ++k) {
		if (k == 0) {
			fputs("plot ", f);
			put_single(f, dat_leaf);
		} else {
			fputs(", \\\n     ''", f);
		}
		fprintf(f, " index %zu using 1:2 with %s title ", k, with);
		put_double(f, s->series[k].name);
	}
	fputs("\n", f);
	if (tg != TARGET_GP)
		fputs("unset output\n", f);
}

/* The gnuplot program to run: a path with a '/' as given, else the first
 * executable of that name on PATH; NULL when there is none.  Result malloc'd. */
static char *find_program(const char *name)
{
	if (strchr(name, '/'))
		return access(name, X_OK) == 0 ? strdup(name) : NULL;
	const char *path = getenv("PATH");
	if (!path)
		return NULL;
	size_t nl = strlen(name);
	for (const char *p = path;;) {
		const char *e = strchr(p, ':');
		size_t dl = e ? (size_t)(e - p) : strlen(p);
		char *c = malloc(dl + nl + 3);
		if (!c)
			return NULL;
		if (dl)
			memcpy(c, p, dl);
		else
			c[dl++] = '.';
		c[dl] = '/';
		memcpy(c + dl + 1, name, nl + 1);
		struct stat sb;
		if (stat(c, &sb) == 0 && S_ISREG(sb.st_mode) && access(c, X_OK) == 0)
			return c;
		free(c);
		if (!e)
			return NULL;
		p = e + 1;
	}
}

/* Run `prog -e "isd_output='tmp_leaf'" gp_leaf` in folder dir, stderr
 * captured into err (its last line kept).  Returns the exit status (0 ok),
 * -1 when it could not be started (errno in *sys). */
static int run_gnuplot(const char *prog, const char *dir, const char *gp_leaf, const char *tmp_leaf,
                       char *err, size_t nerr, int *sys)
{
	*sys = 0;
	err[0] = 0;
	size_t n = strlen(tmp_leaf);
	char *assign = malloc(2 * n + 20);
	if (!assign) {
		*sys = ENOMEM;
		return -1;
	}
	char *q = assign + sprintf(assign, "isd_output='");
	for (const char *p = tmp_leaf; *p; ++p) {
		if (*p == '\'')
			*q++ = '\'';
		*q++ = *p;
	}
	strcpy(q, "'");
	int fds[2];
	if (pipe(fds) != 0) {
		*sys = errno;
		free(assign);
		return -1;
	}
	pid_t pid = fork();
	if (pid < 0) {
		*sys = errno;
		close(fds[0]);
		close(fds[1]);
		free(assign);
		return -1;
	}
	if (pid == 0) {
		int nul = open("/dev/null", O_RDWR);
		if (nul >= 0) {
			dup2(nul, 0);
			dup2(nul, 1);
		}
		dup2(fds[1], 2);
		close(fds[0]);
		if (chdir(dir) != 0)
			_exit(126);
		char *argv[] = {(char *)"gnuplot", (char *)"-e", assign, (char *)gp_leaf, NULL};
		execv(prog, argv);
		_exit(127);
	}
	close(fds[1]);
	size_t len = 0;
	for (;;) {
		char buf[256];
		ssize_t r = read(fds[0], buf, sizeof buf);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			break;
		for (ssize_t i = 0; i < r && len + 1 < nerr; ++i)
			err[len++] = buf[i];
	}
	err[len] = 0;
	close(fds[0]);
	free(assign);
	int wst;
	while (waitpid(pid, &wst, 0) < 0)
		if (errno != EINTR) {
			*sys = errno;
			return -1;
		}
	/* keep the last non-empty line of gnuplot's complaint: the error
	 * itself, after any warnings and the echoed command with its caret */
	size_t e = strlen(err);
	while (e && (err[e - 1] == '\n' || err[e - 1] == ' '))
		err[--e] = 0;
	char *nl = strrchr(err, '\n');
	if (nl)
		memmove(err, nl + 1, strlen(nl + 1) + 1);
	return WIFEXITED(wst) ? WEXITSTATUS(wst) : 128;
}

/* Render the image through a temporary beside path, renamed over path on
 * success.  ISD_E_IO when gnuplot fails. */
static enum isd_status render(const char *prog, const char *path, const char *gp_path,
                              struct isd_diag *dg)
{
	size_t n = strlen(path);
	char *tmp = malloc(n + 8), *dir = malloc(n + 2);
	if (!tmp || !dir) {
		free(tmp);
		free(dir);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory");
	}
	memcpy(tmp, path, n);
	memcpy(tmp + n, ".XXXXXX", 8);
	const char *sl = strrchr(path, '/');
	if (sl) {
		size_t dl = (size_t)(sl - path);
		memcpy(dir, path, dl ? dl : 1);
		dir[dl ? dl : 1] = 0;
	} else {
		strcpy(dir, ".");
	}
	enum isd_status st = ISD_OK;
	int fd = mkstemp(tmp);
	if (fd < 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", path,
		                strerror(errno));
		goto out;
	}
	mode_t mask = umask(0);
	umask(mask);
	fchmod(fd, 0666 & ~mask);
	close(fd);
	char err[400];
	int sys;
	int rc = run_gnuplot(prog, dir, leaf(gp_path), leaf(tmp), err, sizeof err, &sys);
	struct stat sb;
	if (rc < 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot run gnuplot for '%s': %s", path,
		                strerror(sys));
	} else if (rc != 0 || stat(tmp, &sb) != 0 || sb.st_size == 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "gnuplot could not draw '%s'%s%s", path,
		                err[0] ? ": " : "", err);
	} else if (rename(tmp, path) != 0) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", path,
		                strerror(errno));
	}
	if (st)
		unlink(tmp);
out:
	free(tmp);
	free(dir);
	return st;
}

enum isd_status isd_plot_write_gnuplot(const struct isd_plot_spec *s, const char *path,
                                       const char *gnuplot, bool *rendered, struct isd_diag *dg)
{
	if (rendered)
		*rendered = false;
	const char *dot = strrchr(leaf(path), '.');
	enum target tg;
	if (dot && strcasecmp(dot, ".png") == 0)
		tg = TARGET_PNG;
	else if (dot && strcasecmp(dot, ".svg") == 0)
		tg = TARGET_SVG;
	else if (dot && strcasecmp(dot, ".gp") == 0)
		tg = TARGET_GP;
	else
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "cannot plot to '%s': the file must end in .png, .svg or .gp",
		                  path);
	if (dot == leaf(path))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "cannot plot to '%s': the file needs a name before '%s'", path,
		                  dot);
	if (s->nseries == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "nothing to plot: the plot has no series");
	size_t nb = (size_t)(dot - path);
	char *gp = malloc(nb + 4), *dat = malloc(nb + 5);
	if (!gp || !dat) {
		free(gp);
		free(dat);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory");
	}
	memcpy(gp, path, nb);
	memcpy(gp + nb, ".gp", 4);
	memcpy(dat, path, nb);
	memcpy(dat + nb, ".dat", 5);

	struct isd_atomic_file fd, fg;
	enum isd_status st = isd_atomic_open(&fd, dat, dg);
	if (st)
		goto out;
	st = isd_atomic_open(&fg, gp, dg);
	if (st) {
		isd_atomic_abort(&fd);
		goto out;
	}
	write_data(fd.f, s);
	write_script(fg.f, s, tg, leaf(dat), leaf(path));
	st = isd_atomic_commit(&fd, dg);
	if (st) {
		isd_atomic_abort(&fg);
		goto out;
	}
	st = isd_atomic_commit(&fg, dg);
	if (st || tg == TARGET_GP || (gnuplot && !gnuplot[0]))
		goto out;
	char *prog = find_program(gnuplot ? gnuplot : "gnuplot");
	if (!prog)
		goto out;
	st = render(prog, path, gp, dg);
	free(prog);
	if (!st && rendered)
		*rendered = true;
out:
	free(gp);
	free(dat);
	return st;
}
