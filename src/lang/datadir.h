/* isd — where isd's own data (examples, editor files) is.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_DATADIR_H
#define ISD_LANG_DATADIR_H

#include <stddef.h>

/* The path of `rel` (such as "examples/tour.isd") in isd's data folder,
 * written to buf (n bytes); NULL when it does not fit.  The folder is
 *   $ISD_DATADIR when set and not empty (for a relocated install, or an
 *   install under meson's --destdir),
 *   else the source tree when this isd is the one in its build folder (an
 *   uninstalled build: /proc/self/exe lies in the build root),
 *   else the folder meson installs into (prefix/datadir/isd).
 * The file itself is not looked at: the caller opens it and reports. */
const char *isd_data_path(const char *rel, char *buf, size_t n);

#endif
