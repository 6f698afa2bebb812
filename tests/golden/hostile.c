/* Nothing a script says is executed: hostile strings (gnuplot backquotes,
 * macros, system(), line breaks that would start a command, quotes,
 * backslashes, option-like and pipe-like names, very long and invalid
 * UTF-8 text) go through every string parameter of plot, show, export, save and
 * folder and the column and run names they print.  Each script runs in a
 * fresh folder; afterwards that folder must hold exactly the files the
 * script asked for (a command run by gnuplot would leave another: every
 * hostile command is a `touch`), the terminal plots exactly their lines
 * with no control character, and every .gp written, run by hand with
 * gnuplot as a user would, is just as inert.
 *
 * hostile ISD: a TAP test.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../unit/scratch.h"
#include "../unit/tap.h"

static const char *isd;
static char root[64];
static bool have_gnuplot;

/* The strings, as raw bytes. */
static const char *const corpus[] = {
	"`touch pwned_bq`",
	"@isd_output @m x",
	"system(\"touch pwned_sys\")",
	"a\nsystem(\"touch pwned_nl\")\n!touch pwned_bang\nb",
	"it's '; system('touch pwned_q'); '",
	"\"; system(\"touch pwned_dq\"); \"",
	"ends in a backslash \\",
	"x \\\n!touch pwned_cont",
	"-e",
	"--persist",
	"-",
	"<touch pwned_lt",
	"|touch pwned_pipe",
	"~$HOME",
	"bad \xff\xfe utf-8 \xc2\x9b[31m C1 \x1b[31m escape\ttab \x01 \x7f",
	"caf\xc3\xa9 \xff\xfe not UTF-8, no control",
	NULL, /* the long one, made in main */
};
#define NCORPUS (sizeof corpus / sizeof corpus[0])
static const char *strings[NCORPUS];

/* text as the inside of an isd string literal. */
static void put_literal(FILE *f, const char *text)
{
	for (const char *p = text; *p; ++p) {
		if (*p == '"' || *p == '\\')
			fputc('\\', f);
		if (*p == '\n')
			fputs("\\n", f);
		else if (*p == '\t')
			fputs("\\t", f);
		else
			fputc(*p, f);
	}
}

/* Write a script from fmt, where %s is the hostile string as a string
 * literal and %k the same literal as a record key (a key written as a
 * string holds the string's text, escapes read as in any literal). */
static void write_script(const char *path, const char *fmt, const char *h)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return;
	for (const char *p = fmt; *p; ++p) {
		if (p[0] == '%' && (p[1] == 's' || p[1] == 'k')) {
			put_literal(f, h);
			++p;
		} else {
			fputc(*p, f);
		}
	}
	fclose(f);
}

/* Run argv in folder dir with stdout to out (may be NULL: /dev/null);
 * the exit status, -1 when it could not run. */
static int run_in(const char *dir, char *const argv[], const char *out)
{
	pid_t pid = fork();
	if (pid < 0)
		return -1;
	if (pid == 0) {
		int nul = open("/dev/null", O_RDWR);
		int o = out ? open(out, O_WRONLY | O_CREAT | O_TRUNC, 0644) : nul;
		if (nul < 0 || o < 0 || chdir(dir) != 0)
			_exit(126);
		dup2(nul, 0);
		dup2(o, 1);
		dup2(nul, 2);
		execvp(argv[0], argv);
		_exit(127);
	}
	int wst;
	while (waitpid(pid, &wst, 0) < 0)
		if (errno != EINTR)
			return -1;
	return WIFEXITED(wst) ? WEXITSTATUS(wst) : 128;
}

static int cmp_names(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Whether folder dir holds exactly the n names want (any order); when not,
 * the names are printed as a TAP comment. */
static bool holds_exactly(const char *dir, const char *const *want, size_t n)
{
	char *got[64];
	size_t ng = 0;
	DIR *d = opendir(dir);
	if (!d)
		return false;
	for (struct dirent *e; (e = readdir(d));)
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && ng < 64)
			got[ng++] = strdup(e->d_name);
	closedir(d);
	bool same = ng == n;
	for (size_t i = 0; same && i < n; ++i) {
		bool found = false;
		for (size_t j = 0; j < ng && !found; ++j)
			found = got[j] && strcmp(got[j], want[i]) == 0;
		same = found;
	}
	if (!same) {
		qsort(got, ng, sizeof got[0], cmp_names);
		for (size_t j = 0; j < ng; ++j)
			printf("#   in the folder: '%s'\n", got[j]);
	}
	for (size_t j = 0; j < ng; ++j)
		free(got[j]);
	return same;
}

/* Run every .gp of dir with gnuplot by hand, as `gnuplot ./name.gp` in
 * that folder. */
static void run_scripts_by_hand(const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return;
	char *names[16];
	size_t n = 0;
	for (struct dirent *e; (e = readdir(d));) {
		size_t l = strlen(e->d_name);
		if (l > 3 && strcmp(e->d_name + l - 3, ".gp") == 0 && n < 16)
			names[n++] = strdup(e->d_name);
	}
	closedir(d);
	for (size_t i = 0; i < n; ++i) {
		char arg[512];
		snprintf(arg, sizeof arg, "./%s", names[i]);
		char *argv[] = {(char *)"gnuplot", arg, NULL};
		run_in(dir, argv, NULL);
		free(names[i]);
	}
}

/* Whether text has a byte a terminal would act on: C0 other than the
 * line break, DEL, or a C1 control in UTF-8. */
static bool has_control(const char *text)
{
	for (const unsigned char *p = (const unsigned char *)text; *p; ++p)
		if ((*p < 0x20 && *p != '\n') || *p == 0x7f || (p[0] == 0xc2 && p[1] >= 0x80 && p[1] < 0xa0))
			return true;
	return false;
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	static char buf[1 << 16];
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	buf[n] = 0;
	fclose(f);
	return buf;
}

static int case_no;

/* A fresh folder for one script: root/N, the script root/N.isd. */
static void new_case(char *dir, char *script, size_t n)
{
	++case_no;
	snprintf(dir, n, "%s/%d", root, case_no);
	snprintf(script, n, "%s/%d.isd", root, case_no);
	mkdir(dir, 0777);
}

/* The strings as text: titles, column names, run names, record keys. */
static void test_text(size_t k, const char *h)
{
	char dir[128], script[128], out[128];
	new_case(dir, script, sizeof dir);
	snprintf(out, sizeof out, "%s/%d.out", root, case_no);
	write_script(script,
	             "car = quarter(strut = parallel(spring(60 kN/m), damper(2 kN*s/m)))\n"
	             "r = simulate(car, step(1 cm), 10 m/s, 0.2 s)\n"
	             "t = table({x: [1, 2, 4] m, \"%k\": [1, 3, 2] m, y: [2, 1, 1] m})\n"
	             "plot(t, \"col.png\", x = \"x\", y = \"%k\", title = \"%s\")\n"
	             "plot(t, \"two.svg\", x = \"x\", y = [\"%k\", \"y\"], title = \"%s\")\n"
	             "plot({\"%k\": r, other: r}, \"runs.png\", y = \"acc\", title = \"%s\")\n"
	             "plot({\"%k\": r}, \"one.gp\", y = [\"zs\", \"zu\"])\n"
	             "show(t, x = \"x\", y = [\"%k\", \"y\"], title = \"%s\", width = 40, height = 12, ascii = true)\n"
	             "show({\"%k\": r, other: r}, y = \"acc\", title = \"%s\", width = 50, height = 14)\n"
	             "export(t, \"t.csv\")\n"
	             "export({\"%k\": 1 m, note: \"%s\"}, \"rec.csv\")\n",
	             h);
	char *argv[] = {(char *)isd, script, NULL};
	int rc = run_in(dir, argv, out);
	is_int(rc, 0, "string %zu as text: the script runs", k);
	const char *with_images[] = {"col.png", "col.gp", "col.dat", "two.svg", "two.gp", "two.dat",
	                             "runs.png", "runs.gp", "runs.dat", "one.gp", "one.dat",
	                             "t.csv", "rec.csv"};
	const char *without[] = {"col.gp", "col.dat", "two.gp", "two.dat", "runs.gp", "runs.dat",
	                         "one.gp", "one.dat", "t.csv", "rec.csv"};
	ok(have_gnuplot ? holds_exactly(dir, with_images, 13) : holds_exactly(dir, without, 10),
	   "string %zu as text: only the files asked for", k);
	char *o = slurp(out);
	size_t lines = 0;
	for (const char *p = o; p && *p; ++p)
		lines += *p == '\n';
	is_int((long)lines, 12 + 14, "string %zu: the terminal plots are 12 + 14 lines", k);
	ok(o && !has_control(o), "string %zu: no control character reaches the terminal", k);
	if (have_gnuplot) {
		run_scripts_by_hand(dir);
		ok(holds_exactly(dir, with_images, 13), "string %zu: the .gp files run by hand are inert", k);
	} else {
		skip("gnuplot not installed: scripts by hand");
	}
}

/* Whether name can be a file name here (no '/', not too long). */
static bool plain_name(const char *h)
{
	return !strchr(h, '/') && strlen(h) < 200 && strcmp(h, "") != 0;
}

static bool has_c0(const char *h)
{
	for (const unsigned char *p = (const unsigned char *)h; *p; ++p)
		if (*p < 0x20 || *p == 0x7f)
			return true;
	return false;
}

/* The strings as file names: plot's file, export's and save's file, folder's path. */
static void test_names(size_t k, const char *h)
{
	char dir[128], script[128];
	char png[256], gp[256], dat[256], csv[256];
	snprintf(png, sizeof png, "%s.png", h);
	snprintf(gp, sizeof gp, "%s.gp", h);
	snprintf(dat, sizeof dat, "%s.dat", h);
	snprintf(csv, sizeof csv, "%s.csv", h);
	const char *t = "t = table({x: [1, 2, 4] m, y: [1, 3, 2] m})\n";
	char body[512];

	new_case(dir, script, sizeof dir);
	snprintf(body, sizeof body, "%splot(t, \"%%s.png\", x = \"x\", y = \"y\")\n", t);
	write_script(script, body, h);
	char *argv[] = {(char *)isd, script, NULL};
	int rc = run_in(dir, argv, NULL);
	if (has_c0(h)) {
		/* no gnuplot script can name it: refused, nothing written */
		is_int(rc, 1, "string %zu as a plot file: refused", k);
		ok(holds_exactly(dir, NULL, 0), "string %zu as a plot file: nothing written", k);
		skip("no script to run by hand");
	} else {
		const char *want[] = {png, gp, dat};
		is_int(rc, 0, "string %zu as a plot file: plotted", k);
		ok(holds_exactly(dir, want, have_gnuplot ? 3 : 2) || holds_exactly(dir, want + 1, 2),
		   "string %zu as a plot file: only its files", k);
		run_scripts_by_hand(dir);
		ok(holds_exactly(dir, want, have_gnuplot ? 3 : 2) || holds_exactly(dir, want + 1, 2),
		   "string %zu as a plot file: its .gp run by hand is inert", k);
	}

	new_case(dir, script, sizeof dir);
	snprintf(body, sizeof body, "%sexport(t, \"%%s.csv\")\n", t);
	write_script(script, body, h);
	rc = run_in(dir, argv, NULL);
	const char *want_csv[] = {csv};
	is_int(rc, 0, "string %zu as an export file: exported", k);
	ok(holds_exactly(dir, want_csv, 1), "string %zu as an export file: only that file", k);

	new_case(dir, script, sizeof dir);
	snprintf(body, sizeof body, "%ssave(\"%%s.isd\")\n", t);
	write_script(script, body, h);
	rc = run_in(dir, argv, NULL);
	char saved[256];
	snprintf(saved, sizeof saved, "%s.isd", h);
	const char *want_saved[] = {saved};
	is_int(rc, 0, "string %zu as a save file: saved", k);
	ok(holds_exactly(dir, want_saved, 1), "string %zu as a save file: only that file", k);

	new_case(dir, script, sizeof dir);
	snprintf(body, sizeof body, "%sexport(t, folder(\"%%s\") + \"/in.csv\")\n", t);
	write_script(script, body, h);
	rc = run_in(dir, argv, NULL);
	const char *want_dir[] = {h};
	is_int(rc, 0, "string %zu as a folder: made", k);
	ok(holds_exactly(dir, want_dir, 1), "string %zu as a folder: only that folder", k);
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		printf("Bail out! usage: hostile ISD\n");
		return 1;
	}
	/* the scripts run in their own folders: the program by its full path */
	static char isd_path[4096];
	if (!realpath(argv[1], isd_path)) {
		printf("Bail out! no program '%s'\n", argv[1]);
		return 1;
	}
	isd = isd_path;
	if (!scratch_make(root, sizeof root, "isd-hostile"))
		return 1;
	have_gnuplot = system("command -v gnuplot >/dev/null 2>&1") == 0;
	/* very long: the hostile command repeated to 6000 bytes */
	static char longest[6100];
	longest[0] = 0;
	while (strlen(longest) < 6000)
		strcat(longest, "`touch pwned_long` ");
	for (size_t k = 0; k < NCORPUS; ++k)
		strings[k] = corpus[k] ? corpus[k] : longest;
	for (size_t k = 0; k < NCORPUS; ++k)
		test_text(k, strings[k]);
	for (size_t k = 0; k < NCORPUS; ++k)
		if (plain_name(strings[k]))
			test_names(k, strings[k]);
	int rc = done_testing();
	if (rc == 0 && !scratch_remove(root))
		printf("# could not remove %s\n", root);
	return rc;
}
