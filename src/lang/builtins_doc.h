/* isd — the builtins table as documentation.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_BUILTINS_DOC_H
#define ISD_LANG_BUILTINS_DOC_H

#include <stdio.h>

/* One builtin name per line. */
void isd_builtins_list_names(FILE *out);
/* The BUILTINS section of isd(7) in roff (without the .SH line). */
void isd_builtins_write_man(FILE *out);

#endif
