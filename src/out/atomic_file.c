/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Links followed before giving up with ELOOP (Linux's own limit). */
#define MAX_LINKS 40

/* path with its last component's symbolic links followed (a link's
 * relative target read from the link's folder), malloc'd; the path itself
 * when it is not a link or does not exist.  NULL with errno on failure. */
static char *follow_links(const char *path)
{
	char *cur = strdup(path);
	for (int hop = 0; cur; ++hop) {
		struct stat sb;
		if (lstat(cur, &sb) != 0 || !S_ISLNK(sb.st_mode))
			return cur;
		if (hop == MAX_LINKS) {
			free(cur);
			errno = ELOOP;
			return NULL;
		}
		/* st_size is the link's length, 0 for some system links */
		size_t cap = sb.st_size > 0 ? (size_t)sb.st_size + 1 : 4096;
		char *link = malloc(cap);
		ssize_t n = link ? readlink(cur, link, cap) : -1;
		if (n < 0 || (size_t)n >= cap) {
			int e = n < 0 ? (link ? errno : ENOMEM) : ENAMETOOLONG;
			free(link);
			free(cur);
			errno = e;
			return NULL;
		}
		link[n] = 0;
		char *next = link;
		if (link[0] != '/') {
			const char *sl = strrchr(cur, '/');
			size_t dl = sl ? (size_t)(sl - cur) + 1 : 0;
			next = malloc(dl + (size_t)n + 1);
			if (next) {
				memcpy(next, cur, dl);
				memcpy(next + dl, link, (size_t)n + 1);
			}
			free(link);
		}
		free(cur);
		cur = next;
	}
	errno = ENOMEM;
	return NULL;
}

/* Create tmp (ending in XXXXXX, replaced by random letters) exclusively
 * with `mode` (less the umask, as for any new file).  The fd, or -1 with
 * errno. */
static int create_temp(char *tmp, mode_t mode)
{
	static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
	size_t n = strlen(tmp);
	for (int attempt = 0; attempt < 100; ++attempt) {
		unsigned char r[6];
		if (getentropy(r, sizeof r) != 0)
			return -1;
		for (size_t i = 0; i < 6; ++i)
			tmp[n - 6 + i] = letters[r[i] % (sizeof letters - 1)];
		int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
		if (fd >= 0 || errno != EEXIST)
			return fd;
	}
	errno = EEXIST;
	return -1;
}

/* A temporary in $TMPDIR (else /tmp) for output copied into a FIFO or
 * device, whose own folder may not be writable (/dev). */
static int scratch_temp(char **tmp)
{
	const char *dir = getenv("TMPDIR");
	if (!dir || !dir[0])
		dir = "/tmp";
	size_t n = strlen(dir);
	*tmp = malloc(n + 12);
	if (!*tmp) {
		errno = ENOMEM;
		return -1;
	}
	memcpy(*tmp, dir, n);
	memcpy(*tmp + n, "/isd-XXXXXX", 12);
	return mkstemp(*tmp);
}

/* The temporary beside the target: for a new file with the usual
 * permissions (0666 less the umask), for an existing one private (0600)
 * until isd_atomic_place gives it the file's own. */
static int beside_temp(const char *target, bool exists, char **tmp)
{
	size_t n = strlen(target);
	*tmp = malloc(n + 8);
	if (!*tmp) {
		errno = ENOMEM;
		return -1;
	}
	memcpy(*tmp, target, n);
	memcpy(*tmp + n, ".XXXXXX", 8);
	return create_temp(*tmp, exists ? 0600 : 0666);
}

/* Give tmp the owner (when root, for whom that is possible) and mode of
 * the file it replaces, as they are now.  0, or errno. */
static int keep_owner_mode(const char *tmp, const char *target)
{
	struct stat sb;
	if (stat(target, &sb) != 0 || !S_ISREG(sb.st_mode))
		return 0;
	/* owner first: changing it clears set-user-ID bits that chmod sets */
	if (geteuid() == 0 && chown(tmp, sb.st_uid, sb.st_gid) != 0) {
		/* not possible here (a foreign file system): the mode still carries over */
	}
	return chmod(tmp, sb.st_mode & 07777) != 0 ? errno : 0;
}

static enum isd_status fail(struct isd_atomic_file *af, const char *path, int e,
                            struct isd_diag *dg)
{
	enum isd_status st = e == ENOMEM ? isd_error_nomem(dg, ISD_LOC_NONE)
	                                 : isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s",
	                                              path, strerror(e));
	isd_atomic_abort(af);
	return st;
}

enum isd_status isd_atomic_open(struct isd_atomic_file *af, const char *path, struct isd_diag *dg)
{
	memset(af, 0, sizeof *af);
	size_t n = strlen(path);
	if (n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write a file with an empty name");
	if (path[n - 1] == '/')
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': it names a folder", path);
	af->path = strdup(path);
	if (!af->path)
		return fail(af, path, ENOMEM, dg);
	af->target = follow_links(path);
	if (!af->target)
		return fail(af, path, errno, dg);
	struct stat sb;
	bool exists = stat(af->target, &sb) == 0;
	if (exists && S_ISDIR(sb.st_mode)) {
		isd_atomic_abort(af);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': it is a folder", path);
	}
	if (exists && S_ISSOCK(sb.st_mode)) {
		isd_atomic_abort(af);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': it is a socket", path);
	}
	af->copy = exists && !S_ISREG(sb.st_mode);
	int fd = af->copy ? scratch_temp(&af->tmp)
	                  : beside_temp(af->target, exists, &af->tmp);
	if (fd < 0) {
		int e = errno;
		free(af->tmp);
		af->tmp = NULL;
		return fail(af, path, e, dg);
	}
	af->f = fdopen(fd, "w");
	if (!af->f) {
		int e = errno;
		close(fd);
		return fail(af, path, e, dg);
	}
	return ISD_OK;
}

enum isd_status isd_atomic_close(struct isd_atomic_file *af, struct isd_diag *dg)
{
	if (!af->f)
		return ISD_OK;
	int e = 0;
	if (ferror(af->f) || fflush(af->f) != 0)
		e = errno ? errno : EIO;
	if (fclose(af->f) != 0 && !e)
		e = errno;
	af->f = NULL;
	if (e)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", af->path,
		                  strerror(e));
	return ISD_OK;
}

/* Write all n bytes of buf to fd.  0, or errno. */
static int write_all(int fd, const char *buf, size_t n)
{
	while (n) {
		ssize_t w = write(fd, buf, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return w < 0 ? errno : EIO;
		buf += w;
		n -= (size_t)w;
	}
	return 0;
}

/* Copy the file `from` into the FIFO or device `to`, which is opened as
 * it is (no truncation, no new file).  0, or errno. */
static int copy_into(const char *from, const char *to)
{
	int in = open(from, O_RDONLY | O_CLOEXEC);
	if (in < 0)
		return errno;
	int out = open(to, O_WRONLY | O_NOCTTY | O_CLOEXEC);
	if (out < 0) {
		int e = errno;
		close(in);
		return e;
	}
	int e = 0;
	for (;;) {
		char buf[8192];
		ssize_t r = read(in, buf, sizeof buf);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0)
			e = errno;
		if (r <= 0 || (e = write_all(out, buf, (size_t)r)) != 0)
			break;
	}
	if (close(out) != 0 && !e)
		e = errno;
	close(in);
	return e;
}

enum isd_status isd_atomic_place(struct isd_atomic_file *af, struct isd_diag *dg)
{
	int e = 0;
	if (af->copy)
		e = copy_into(af->tmp, af->target);
	else if ((e = keep_owner_mode(af->tmp, af->target)) == 0 && rename(af->tmp, af->target) != 0)
		e = errno;
	enum isd_status st = ISD_OK;
	if (e)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", af->path,
		                strerror(e));
	if (e || af->copy)
		unlink(af->tmp);
	free(af->tmp);
	af->tmp = NULL;
	isd_atomic_abort(af);
	return st;
}

enum isd_status isd_atomic_commit(struct isd_atomic_file *af, struct isd_diag *dg)
{
	enum isd_status st = isd_atomic_close(af, dg);
	if (st) {
		isd_atomic_abort(af);
		return st;
	}
	return isd_atomic_place(af, dg);
}

void isd_atomic_abort(struct isd_atomic_file *af)
{
	if (af->f)
		fclose(af->f);
	if (af->tmp)
		unlink(af->tmp);
	free(af->tmp);
	free(af->path);
	free(af->target);
	memset(af, 0, sizeof *af);
}
