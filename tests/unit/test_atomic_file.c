/* Files behave like files: a new file gets the usual permissions, an
 * existing one keeps its own (and owner, for root), a symbolic link is
 * written through to its target and stays a link, a FIFO or terminal is
 * written in place and never replaced, a device's error is reported.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#define _XOPEN_SOURCE 700 /* posix_openpt, ptsname */
#include "isd/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "scratch.h"
#include "tap.h"

static struct isd_diag dg;
static char tmpdir[64];

static const char *in_tmp(const char *name)
{
	static char buf[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
	return buf[k];
}

/* The file's first bytes (up to 255), "" when unreadable. */
static const char *contents(const char *path)
{
	static char buf[256];
	buf[0] = 0;
	FILE *f = fopen(path, "rb");
	if (f) {
		size_t n = fread(buf, 1, sizeof buf - 1, f);
		buf[n] = 0;
		fclose(f);
	}
	return buf;
}

static void put_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

/* Write text to path through isd_atomic_file. */
static enum isd_status write_atomic(const char *path, const char *text)
{
	struct isd_atomic_file af;
	isd_diag_clear(&dg);
	enum isd_status st = isd_atomic_open(&af, path, &dg);
	if (st)
		return st;
	fputs(text, af.f);
	return isd_atomic_commit(&af, &dg);
}

/* Entries of the folder whose name has a temporary's ".XXXXXX" tail. */
static int count_temporaries(const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return -1;
	int n = 0;
	for (struct dirent *e; (e = readdir(d));) {
		const char *dot = strrchr(e->d_name, '.');
		n += dot && strlen(dot) == 7 && strcmp(dot, ".csv") != 0;
	}
	closedir(d);
	return n;
}

static mode_t mode_of(const char *path)
{
	struct stat sb;
	return stat(path, &sb) == 0 ? sb.st_mode : 0;
}

static void test_permissions(void)
{
	umask(022);
	is_int(write_atomic(in_tmp("new.csv"), "a\n"), ISD_OK, "a new file");
	is_int(mode_of(in_tmp("new.csv")) & 07777, 0644, "new file: 0666 less the umask 022");
	is_str(contents(in_tmp("new.csv")), "a\n", "new file: its contents");

	put_file(in_tmp("private.csv"), "old\n");
	chmod(in_tmp("private.csv"), 0640);
	is_int(write_atomic(in_tmp("private.csv"), "new\n"), ISD_OK, "over a 0640 file");
	is_int(mode_of(in_tmp("private.csv")) & 07777, 0640, "the file keeps its mode 0640");
	is_str(contents(in_tmp("private.csv")), "new\n", "and gets the new contents");

	put_file(in_tmp("script.csv"), "old\n");
	chmod(in_tmp("script.csv"), 0751);
	is_int(write_atomic(in_tmp("script.csv"), "new\n"), ISD_OK, "over a 0751 file");
	is_int(mode_of(in_tmp("script.csv")) & 07777, 0751, "the file keeps its mode 0751");

	if (geteuid() != 0) {
		skip("not root: the owner of another user's file");
		return;
	}
	put_file(in_tmp("theirs.csv"), "old\n");
	if (chown(in_tmp("theirs.csv"), 4321, 4322) != 0)
		printf("# chown failed\n");
	is_int(write_atomic(in_tmp("theirs.csv"), "new\n"), ISD_OK, "root over another's file");
	struct stat sb;
	ok(stat(in_tmp("theirs.csv"), &sb) == 0 && sb.st_uid == 4321 && sb.st_gid == 4322,
	   "the file keeps its owner and group");
}

static void test_links(void)
{
	mkdir(in_tmp("real"), 0777);
	put_file(in_tmp("real/data.csv"), "old\n");
	if (symlink("real/data.csv", in_tmp("link.csv")) != 0)
		printf("# symlink failed\n");
	is_int(write_atomic(in_tmp("link.csv"), "through\n"), ISD_OK, "write through a link");
	struct stat sb;
	ok(lstat(in_tmp("link.csv"), &sb) == 0 && S_ISLNK(sb.st_mode), "the link stays a link");
	is_str(contents(in_tmp("real/data.csv")), "through\n", "its target has the new contents");
	is_int(count_temporaries(in_tmp("real")), 0, "no temporary left beside the target");
	is_int(count_temporaries(tmpdir), 0, "nor beside the link");

	/* a link to a link, then a dangling link: the target is made */
	if (symlink("link.csv", in_tmp("link2.csv")) != 0 ||
	    symlink("real/made.csv", in_tmp("dangling.csv")) != 0)
		printf("# symlink failed\n");
	is_int(write_atomic(in_tmp("link2.csv"), "two\n"), ISD_OK, "through two links");
	is_str(contents(in_tmp("real/data.csv")), "two\n", "the last target has it");
	is_int(write_atomic(in_tmp("dangling.csv"), "made\n"), ISD_OK, "through a dangling link");
	ok(lstat(in_tmp("dangling.csv"), &sb) == 0 && S_ISLNK(sb.st_mode), "still a link");
	is_str(contents(in_tmp("real/made.csv")), "made\n", "the file it names is made");

	/* a loop of links: an error, not a hang */
	if (symlink("loop_b", in_tmp("loop_a")) != 0 || symlink("loop_a", in_tmp("loop_b")) != 0)
		printf("# symlink failed\n");
	is_int(write_atomic(in_tmp("loop_a"), "x\n"), ISD_E_IO, "a loop of links");
	ok(strstr(dg.msg, "loop_a") && strstr(dg.msg, "symbolic links"), "message: %s", dg.msg);

	/* a link to a device: /dev/full's error reaches the caller, the
	 * device and the link stay */
	if (symlink("/dev/full", in_tmp("full.csv")) != 0)
		printf("# symlink failed\n");
	is_int(write_atomic(in_tmp("full.csv"), "x\n"), ISD_E_IO, "through a link to /dev/full");
	ok(strstr(dg.msg, "full.csv") && strstr(dg.msg, "No space left"), "message: %s", dg.msg);
	ok(lstat(in_tmp("full.csv"), &sb) == 0 && S_ISLNK(sb.st_mode), "the link stays");
	ok(stat("/dev/full", &sb) == 0 && S_ISCHR(sb.st_mode), "/dev/full is still a device");
}

static void test_fifo(void)
{
	const char *fifo = in_tmp("pipe.csv");
	if (mkfifo(fifo, 0666) != 0) {
		skip("mkfifo failed");
		return;
	}
	char got[64];
	snprintf(got, sizeof got, "%s", in_tmp("got"));
	pid_t pid = fork();
	if (pid == 0) {
		/* the reader: copy what comes through the FIFO into a file */
		alarm(10);
		int in = open(fifo, O_RDONLY);
		int out = open(got, O_WRONLY | O_CREAT | O_TRUNC, 0644);
		char buf[256];
		ssize_t r;
		while (in >= 0 && out >= 0 && (r = read(in, buf, sizeof buf)) > 0)
			if (write(out, buf, (size_t)r) != r)
				_exit(1);
		_exit(0);
	}
	is_int(write_atomic(fifo, "down the pipe\n"), ISD_OK, "write to a FIFO with a reader");
	int wst = 0;
	waitpid(pid, &wst, 0);
	is_str(contents(got), "down the pipe\n", "the reader got it all");
	is_int(S_ISFIFO(mode_of(fifo)), 1, "the FIFO is still a FIFO");
	is_int(count_temporaries(tmpdir), 0, "no temporary left");
}

static void test_terminal(void)
{
	int master = posix_openpt(O_RDWR | O_NOCTTY);
	char *name = master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0 ? ptsname(master)
	                                                                          : NULL;
	if (!name) {
		skip("no pseudo-terminal");
		return;
	}
	char dev[64];
	snprintf(dev, sizeof dev, "%s", name);
	is_int(write_atomic(dev, "to the terminal\n"), ISD_OK, "write to a terminal (%s)", dev);
	char buf[128] = "";
	struct pollfd pf = {.fd = master, .events = POLLIN};
	ssize_t n = poll(&pf, 1, 2000) == 1 ? read(master, buf, sizeof buf - 1) : 0;
	buf[n > 0 ? n : 0] = 0;
	/* the line discipline turns \n into \r\n */
	is_str(buf, "to the terminal\r\n", "the terminal shows it");
	is_int(S_ISCHR(mode_of(dev)), 1, "the terminal is still a device");
	close(master);
}

static void test_errors(void)
{
	mkdir(in_tmp("folder.csv"), 0777);
	is_int(write_atomic(in_tmp("folder.csv"), "x"), ISD_E_IO, "a folder");
	ok(strstr(dg.msg, "it is a folder") != NULL, "message: %s", dg.msg);
	if (symlink("folder.csv", in_tmp("tofolder.csv")) != 0)
		printf("# symlink failed\n");
	is_int(write_atomic(in_tmp("tofolder.csv"), "x"), ISD_E_IO, "a link to a folder");
	ok(strstr(dg.msg, "tofolder.csv': it is a folder") != NULL, "message: %s", dg.msg);
	is_int(write_atomic(in_tmp("missing/x.csv"), "x"), ISD_E_IO, "a missing folder");
	ok(strstr(dg.msg, "No such file or directory") != NULL, "message: %s", dg.msg);
}

int main(void)
{
	signal(SIGPIPE, SIG_IGN);
	if (!scratch_make(tmpdir, sizeof tmpdir, "isd-atomic"))
		return 1;
	test_permissions();
	test_links();
	test_fifo();
	test_terminal();
	test_errors();
	int rc = done_testing();
	if (!scratch_remove(tmpdir))
		printf("# could not remove %s\n", tmpdir);
	return rc;
}
