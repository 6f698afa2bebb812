/* Unit tests: the diagnostic helpers every layer shares (src/util/diag.c):
 * isd_say, the reason writer of the analyses, and isd_error_nomem, the one
 * wording of an allocation failure.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>

#include "isd/diag.h"
#include "tap.h"

int main(void)
{
	char why[16];
	memset(why, 'x', sizeof why);
	isd_say(why, sizeof why, "pole at %g", 2.5);
	is_str(why, "pole at 2.5", "isd_say formats into the buffer");

	isd_say(why, 8, "%s", "a long reason");
	is_str(why, "a long ", "isd_say truncates to n bytes with a terminating NUL");

	/* "%s" is copied without formatting: the same bytes as snprintf, at
	 * every size up to the buffer's */
	for (size_t n = 1; n <= sizeof why; ++n) {
		char want[16];
		memset(why, 'x', sizeof why);
		snprintf(want, n, "%s", "fifteen letters");
		isd_say(why, n, "%s", "fifteen letters");
		ok(memcmp(why, want, strlen(want) + 1) == 0 && (n == sizeof why || why[strlen(want) + 1] == 'x'),
		   "isd_say(\"%%s\") into %zu bytes is snprintf's \"%s\", nothing past it", n, want);
	}
	isd_say(why, sizeof why, "%s", "");
	is_str(why, "", "isd_say(\"%%s\", \"\") clears the reason");

	memset(why, 'x', sizeof why);
	isd_say(why, 0, "%s", "nothing");
	ok(why[0] == 'x', "isd_say with n = 0 writes nothing");
	isd_say(NULL, 16, "%s", "nothing");
	ok(1, "isd_say with a NULL buffer writes nothing (and does not crash)");

	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_loc at = {3, 7, 2};
	is_int(isd_error_nomem(&dg, at), ISD_E_NOMEM, "isd_error_nomem returns ISD_E_NOMEM");
	is_int(dg.code, ISD_E_NOMEM, "the sink holds ISD_E_NOMEM");
	is_str(dg.msg, "out of memory", "the one wording");
	ok(dg.loc.src == 3 && dg.loc.off == 7 && dg.loc.len == 2, "at the location given");
	is_int(isd_error_nomem(&dg, ISD_LOC_NONE), ISD_E_NOMEM, "a second report still returns the code");
	is_int(dg.loc.off, 7, "but the first error stays the one recorded");
	is_int(isd_error_nomem(NULL, ISD_LOC_NONE), ISD_E_NOMEM, "a NULL sink is allowed");
	return done_testing();
}
