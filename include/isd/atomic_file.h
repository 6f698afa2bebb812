/* isd — files written whole or not at all, and like files: output goes to
 * a temporary file beside the target, renamed over it on success, so a
 * failure never leaves half a file.  A symbolic link is followed: its
 * target is replaced, the link stays.  An existing file keeps its
 * permissions (and, for root, its owner).  A FIFO, terminal or device is
 * written in place, never replaced: the output is kept in a temporary
 * file (in $TMPDIR, else /tmp) and copied into it on success.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_ATOMIC_FILE_H
#define ISD_ISD_ATOMIC_FILE_H

#include <stdbool.h>
#include <stdio.h>

#include "isd/diag.h"

struct isd_atomic_file {
	FILE *f;      /* write here (NULL once closed) */
	char *path;   /* the file as named, for messages (owned) */
	char *target; /* the file replaced or written: path with its links followed (owned) */
	char *tmp;    /* the temporary (owned) */
	bool copy;    /* the target is a FIFO, terminal or device: copy into it */
};

/* Open a temporary for `path`.  ISD_E_IO with the system's reason (a
 * folder, a missing folder, a socket, a loop of links). */
enum isd_status isd_atomic_open(struct isd_atomic_file *af, const char *path,
                                struct isd_diag *dg) ISD_MUST_CHECK;
/* Flush and close the temporary, leaving it in place (af->tmp holds the
 * whole output).  ISD_E_IO on a write error; af stays for
 * isd_atomic_place or isd_atomic_abort either way. */
enum isd_status isd_atomic_close(struct isd_atomic_file *af, struct isd_diag *dg) ISD_MUST_CHECK;
/* Put the closed temporary in place: renamed over the target, or copied
 * into it.  Always releases af and removes the temporary.  ISD_E_IO. */
enum isd_status isd_atomic_place(struct isd_atomic_file *af, struct isd_diag *dg) ISD_MUST_CHECK;
/* isd_atomic_close then isd_atomic_place (af released either way). */
enum isd_status isd_atomic_commit(struct isd_atomic_file *af, struct isd_diag *dg) ISD_MUST_CHECK;
/* Close and remove the temporary, release af (NULL-safe on an unopened
 * or released af). */
void isd_atomic_abort(struct isd_atomic_file *af);

#endif
