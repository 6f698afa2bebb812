/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/atomic_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum isd_status isd_atomic_open(struct isd_atomic_file *af, const char *path, struct isd_diag *dg)
{
	af->f = NULL;
	af->path = af->tmp = NULL;
	size_t n = strlen(path);
	if (n == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write a file with an empty name");
	if (path[n - 1] == '/')
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': it names a folder", path);
	struct stat sb;
	if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': it is a folder", path);
	af->path = strdup(path);
	af->tmp = malloc(n + 8);
	if (!af->path || !af->tmp) {
		isd_atomic_abort(af);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory");
	}
	memcpy(af->tmp, path, n);
	memcpy(af->tmp + n, ".XXXXXX", 8);
	int fd = mkstemp(af->tmp);
	if (fd < 0) {
		int e = errno;
		free(af->tmp);
		af->tmp = NULL;
		isd_atomic_abort(af);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", path, strerror(e));
	}
	/* mkstemp makes the file 0600; give it the usual permissions */
	mode_t mask = umask(0);
	umask(mask);
	fchmod(fd, 0666 & ~mask);
	af->f = fdopen(fd, "w");
	if (!af->f) {
		int e = errno;
		close(fd);
		isd_atomic_abort(af);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", path, strerror(e));
	}
	return ISD_OK;
}

enum isd_status isd_atomic_commit(struct isd_atomic_file *af, struct isd_diag *dg)
{
	int e = 0;
	if (ferror(af->f) || fflush(af->f) != 0)
		e = errno ? errno : EIO;
	if (fclose(af->f) != 0 && !e)
		e = errno;
	af->f = NULL;
	if (!e && rename(af->tmp, af->path) != 0)
		e = errno;
	enum isd_status st = ISD_OK;
	if (e) {
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_IO, "cannot write '%s': %s", af->path, strerror(e));
		unlink(af->tmp);
	}
	free(af->tmp);
	free(af->path);
	af->tmp = af->path = NULL;
	return st;
}

void isd_atomic_abort(struct isd_atomic_file *af)
{
	if (af->f)
		fclose(af->f);
	if (af->tmp)
		unlink(af->tmp);
	free(af->tmp);
	free(af->path);
	af->f = NULL;
	af->tmp = af->path = NULL;
}
