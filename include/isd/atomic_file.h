/* isd — files written whole or not at all: output goes to a temporary file
 * in the target's folder, which is renamed over the target on success, so a
 * failure never leaves half a file.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_ATOMIC_FILE_H
#define ISD_ISD_ATOMIC_FILE_H

#include <stdio.h>

#include "isd/diag.h"

struct isd_atomic_file {
	FILE *f;     /* write here */
	char *path;  /* the target (owned) */
	char *tmp;   /* the temporary (owned) */
};

/* Open a temporary beside `path`.  ISD_E_IO with the system's reason. */
enum isd_status isd_atomic_open(struct isd_atomic_file *af, const char *path,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* Flush, close and rename over the target; on any failure the temporary is
 * removed and ISD_E_IO returned.  Always releases af. */
enum isd_status isd_atomic_commit(struct isd_atomic_file *af, struct isd_diag *dg) ISD_MUST_CHECK;
/* Close and remove the temporary (NULL-safe on an unopened af). */
void isd_atomic_abort(struct isd_atomic_file *af);

#endif
