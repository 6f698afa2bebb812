/* A scratch folder for a test, and removing it again (no shell).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_SCRATCH_H
#define ISD_TESTS_SCRATCH_H

#include <dirent.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A new folder /tmp/<stem>-XXXXXX in dir (n bytes); false, with a TAP
 * "Bail out!", when it cannot be made. */
__attribute__((unused)) static bool scratch_make(char *dir, size_t n, const char *stem)
{
	snprintf(dir, n, "/tmp/%s-XXXXXX", stem);
	if (mkdtemp(dir))
		return true;
	printf("Bail out! cannot make a temporary folder\n");
	return false;
}

/* Remove path and, for a folder, all below it (links are not followed). */
__attribute__((unused)) static bool scratch_remove(const char *path)
{
	struct stat sb;
	if (lstat(path, &sb) != 0)
		return false;
	bool ok = true;
	if (S_ISDIR(sb.st_mode)) {
		DIR *d = opendir(path);
		if (!d)
			return false;
		for (struct dirent *e; (e = readdir(d));) {
			if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
				continue;
			size_t len = strlen(path) + strlen(e->d_name) + 2;
			char *sub = malloc(len);
			if (!sub) {
				ok = false;
				break;
			}
			snprintf(sub, len, "%s/%s", path, e->d_name);
			ok = scratch_remove(sub) && ok;
			free(sub);
		}
		closedir(d);
		return rmdir(path) == 0 && ok;
	}
	return unlink(path) == 0;
}

#endif
