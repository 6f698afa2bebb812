/* SPDX-License-Identifier: GPL-3.0-or-later
 * isd's data folder: the environment, the build tree or the install. */
#include "datadir.h"

#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Set by meson (src/meson.build). */
#ifndef ISD_INSTALL_DATADIR
#error "ISD_INSTALL_DATADIR must name the installed data folder"
#endif
#ifndef ISD_SOURCE_ROOT
#error "ISD_SOURCE_ROOT must name the source tree"
#endif
#ifndef ISD_BUILD_ROOT
#error "ISD_BUILD_ROOT must name the build tree"
#endif

/* Whether the running executable lies inside the build tree it was built
 * in.  Both paths are resolved, so links and ".." do not matter; without
 * /proc (not Linux) the answer is no and the installed folder is used. */
static bool running_from_build(void)
{
	char exe[PATH_MAX], root[PATH_MAX];
	if (!realpath("/proc/self/exe", exe) || !realpath(ISD_BUILD_ROOT, root))
		return false;
	size_t n = strlen(root);
	return strncmp(exe, root, n) == 0 && exe[n] == '/';
}

const char *isd_data_path(const char *rel, char *buf, size_t n)
{
	const char *dir = getenv("ISD_DATADIR");
	if (!dir || !*dir)
		dir = running_from_build() ? ISD_SOURCE_ROOT : ISD_INSTALL_DATADIR;
	int len = snprintf(buf, n, "%s/%s", dir, rel);
	return len >= 0 && (size_t)len < n ? buf : NULL;
}
