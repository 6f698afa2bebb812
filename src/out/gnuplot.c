/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/atomic_file.h"
#include "isd/gp_text.h"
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
		char lead[32];
		snprintf(lead, sizeof lead, "%zu: ", k);
		isd_gp_put_comment(f, lead, se->name);
		for (size_t i = 0; i < se->n; ++i) {
			put_num(f, se->x[i]);
			fputc('\t', f);
			put_num(f, se->y[i]);
			fputc('\n', f);
		}
	}
}

/* The script: for an image, the terminal (chosen by the gnuplot that runs
 * it) and the output; then labels (never enhanced text, so "zs_phase"
 * keeps its underscore), log axes, grid and one plot element per data
 * block.  The data file and the output are variables, isd_data and
 * isd_output, that whoever runs the script may define first (isd does, to
 * draw from and into its temporaries); by default the files beside the
 * script.  Every string goes through gp_text. */
static void write_script(FILE *f, const struct isd_plot_spec *s, enum target tg,
                         const char *dat_leaf, const char *out_leaf)
{
	isd_gp_put_comment(f, "isd plot: gnuplot script; the data is in ", dat_leaf);
	fputs("set encoding utf8\n", f);
	fputs("if (!exists(\"isd_data\")) isd_data = ", f);
	isd_gp_put_file(f, dat_leaf);
	fputc('\n', f);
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
		isd_gp_put_file(f, out_leaf);
		fputs("\nset output isd_output\n", f);
	}
	const char *lab[3] = {"title", "xlabel", "ylabel"};
	const char *txt[3] = {s->title, s->xlabel, s->ylabel};
	for (int i = 0; i < 3; ++i) {
		if (!txt[i])
			continue;
		fprintf(f, "set %s ", lab[i]);
		isd_gp_put_text(f, txt[i]);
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
		fputs(k == 0 ? "plot isd_data" : ", \\\n     ''", f);
		fprintf(f, " index %zu using 1:2 with %s title ", k, with);
		isd_gp_put_text(f, s->series[k].name);
	}
	fputs("\n", f);
	if (tg != TARGET_GP)
		fputs("unset output\n", f);
}

/* The gnuplot program to run: a path with a '/' as given, else the first
 * executable of that name in an absolute folder of PATH (never the
 * current folder, where scripts write their files); NULL when there is
 * none.  Result malloc'd. */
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
		if (dl && p[0] == '/') {
			char *c = malloc(dl + nl + 2);
			if (!c)
				return NULL;
			memcpy(c, p, dl);
			c[dl] = '/';
			memcpy(c + dl + 1, name, nl + 1);
			struct stat sb;
			if (stat(c, &sb) == 0 && S_ISREG(sb.st_mode) && access(c, X_OK) == 0)
				return c;
			free(c);
		}
		if (!e)
			return NULL;
		p = e + 1;
	}
}

/* The -e argument that points the script at the temporaries:
 * isd_data = 'dat'; isd_output = 'out' (malloc'd, NULL when out of memory). */
static char *temp_assignments(const char *dat, const char *out)
{
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	if (!f)
		return NULL;
	fputs("isd_data = ", f);
	isd_gp_put_file(f, dat);
	fputs("; isd_output = ", f);
	isd_gp_put_file(f, out);
	if (fclose(f) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

/* Run `prog -e ASSIGN SCRIPT`, the script named so that it cannot be read
 * as an option ("./" before a relative name), stderr captured into err
 * (its last line kept).  Returns the exit status (0 ok), -1 when it could
 * not be started (errno in *sys). */
static int run_gnuplot(const char *prog, const char *assign, const char *script, char *err,
                       size_t nerr, int *sys)
{
	*sys = 0;
	err[0] = 0;
	size_t n = strlen(script);
	char *arg = malloc(n + 3);
	if (!arg) {
		*sys = ENOMEM;
		return -1;
	}
	snprintf(arg, n + 3, "%s%s", script[0] == '/' ? "" : "./", script);
	int fds[2];
	if (pipe(fds) != 0) {
		*sys = errno;
		free(arg);
		return -1;
	}
	pid_t pid = fork();
	if (pid < 0) {
		*sys = errno;
		close(fds[0]);
		close(fds[1]);
		free(arg);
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
		char *argv[] = {(char *)"gnuplot", (char *)"-e", (char *)assign, arg, NULL};
		execv(prog, argv);
		_exit(127);
	}
	close(fds[1]);
	free(arg);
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

/* Draw the image into its temporary img->tmp from the script and data
 * temporaries.  ISD_E_IO when gnuplot fails or draws nothing. */
static enum isd_status render(const char *prog, const char *path, const struct isd_atomic_file *gp,
                              const struct isd_atomic_file *dat, const struct isd_atomic_file *img,
                              struct isd_diag *dg)
{
	const char *tmps[3] = {gp->tmp, dat->tmp, img->tmp};
	for (int i = 0; i < 3; ++i)
		if (!isd_gp_file_ok(tmps[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "cannot plot to '%s': a temporary's name (after a link, or in TMPDIR) holds a control character, which gnuplot cannot be given",
			                  path);
	char *assign = temp_assignments(dat->tmp, img->tmp);
	if (!assign)
		return isd_error_nomem(dg, ISD_LOC_NONE);
	char err[400];
	int sys;
	int rc = run_gnuplot(prog, assign, gp->tmp, err, sizeof err, &sys);
	free(assign);
	struct stat sb;
	if (rc < 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot run gnuplot for '%s': %s", path,
		                  strerror(sys));
	/* gnuplot names the script it read, the temporary: name the file */
	char *at = strstr(err, gp->tmp);
	size_t nt = strlen(gp->tmp), np = strlen(gp->path);
	if (at && strlen(err) - nt + np < sizeof err) {
		memmove(at + np, at + nt, strlen(at + nt) + 1);
		memcpy(at, gp->path, np);
	}
	if (rc != 0 || stat(img->tmp, &sb) != 0 || sb.st_size == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "gnuplot could not draw '%s'%s%s", path,
		                  err[0] ? ": " : "", err);
	return ISD_OK;
}

/* Which target the extension of path asks for; ISD_E_ARG for another one,
 * a name that is only an extension, or one gnuplot cannot be given. */
static enum isd_status target_of(const char *path, enum target *tg, struct isd_diag *dg)
{
	const char *dot = strrchr(leaf(path), '.');
	if (dot && strcasecmp(dot, ".png") == 0)
		*tg = TARGET_PNG;
	else if (dot && strcasecmp(dot, ".svg") == 0)
		*tg = TARGET_SVG;
	else if (dot && strcasecmp(dot, ".gp") == 0)
		*tg = TARGET_GP;
	else
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "cannot plot to '%s': the file must end in .png, .svg or .gp",
		                  path);
	if (dot == leaf(path))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "cannot plot to '%s': the file needs a name before '%s'", path,
		                  dot);
	if (!isd_gp_file_ok(path))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "cannot plot to '%s': a gnuplot script cannot name a file with a control character (a line break, a tab) in its name",
		                  path);
	return ISD_OK;
}

enum isd_status isd_plot_write_gnuplot(const struct isd_plot_spec *s, const char *path,
                                       const char *gnuplot, bool *rendered, struct isd_diag *dg)
{
	if (rendered)
		*rendered = false;
	enum target tg = TARGET_GP;
	enum isd_status st = target_of(path, &tg, dg);
	if (st)
		return st;
	if (s->nseries == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "nothing to plot: the plot has no series");
	size_t nb = (size_t)(strrchr(leaf(path), '.') - path);
	char *gp_path = malloc(nb + 4), *dat_path = malloc(nb + 5);
	char *prog = NULL;
	if (tg != TARGET_GP && !(gnuplot && !gnuplot[0]))
		prog = find_program(gnuplot ? gnuplot : "gnuplot");
	if (!gp_path || !dat_path) {
		free(gp_path);
		free(dat_path);
		free(prog);
		return isd_error_nomem(dg, ISD_LOC_NONE);
	}
	memcpy(gp_path, path, nb);
	memcpy(gp_path + nb, ".gp", 4);
	memcpy(dat_path, path, nb);
	memcpy(dat_path + nb, ".dat", 5);

	/* The files change together or not at all: all three are written to
	 * temporaries (the image drawn from the script and data temporaries)
	 * and put in place only when every one succeeded.  Three renames are
	 * not one operation: they go data, script, image, so that should the
	 * system fail one, the image on disk is never newer than the script
	 * and data beside it. */
	struct isd_atomic_file dat = {0}, gp = {0}, img = {0};
	if ((st = isd_atomic_open(&dat, dat_path, dg)) != ISD_OK ||
	    (st = isd_atomic_open(&gp, gp_path, dg)) != ISD_OK ||
	    (prog && (st = isd_atomic_open(&img, path, dg)) != ISD_OK))
		goto out;
	write_data(dat.f, s);
	write_script(gp.f, s, tg, leaf(dat_path), leaf(path));
	if ((st = isd_atomic_close(&dat, dg)) != ISD_OK || (st = isd_atomic_close(&gp, dg)) != ISD_OK)
		goto out;
	if (prog && ((st = isd_atomic_close(&img, dg)) != ISD_OK ||
	             (st = render(prog, path, &gp, &dat, &img, dg)) != ISD_OK))
		goto out;
	if ((st = isd_atomic_place(&dat, dg)) != ISD_OK || (st = isd_atomic_place(&gp, dg)) != ISD_OK ||
	    (prog && (st = isd_atomic_place(&img, dg)) != ISD_OK))
		goto out;
	if (prog && rendered)
		*rendered = true;
out:
	isd_atomic_abort(&dat);
	isd_atomic_abort(&gp);
	isd_atomic_abort(&img);
	free(prog);
	free(gp_path);
	free(dat_path);
	return st;
}
