/* SPDX-License-Identifier: GPL-3.0-or-later
 * Notes printed once per source location per run (src/lang/note_log.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "note_log.h"
#include "tap.h"

/* What print writes for loc and msg. */
static char *printed(const struct isd_note_log *log, struct isd_loc loc, const char *msg)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *f = open_memstream(&buf, &size);
	if (!f)
		return NULL;
	isd_note_log_print(log, f, loc, msg);
	fclose(f);
	return buf;
}

int main(void)
{
	struct isd_sources ss;
	isd_sources_init(&ss);
	const char *text = "T = 0.5 s\n1/T in Hz\n";
	uint32_t src = isd_sources_add(&ss, "t.isd", text, strlen(text), 1);
	ok(src == 0, "a source");

	struct isd_note_log log;
	isd_note_log_init(&log, &ss);
	struct isd_loc a = {src, 10, 9}, b = {src, 10, 3}, c = {src, 14, 2};
	ok(isd_note_log_first(&log, a), "first time at 2:1+9");
	ok(!isd_note_log_first(&log, a), "not again at the same place");
	ok(isd_note_log_first(&log, b), "a shorter span at the same offset is another place");
	ok(isd_note_log_first(&log, c), "another offset is another place");
	ok(!isd_note_log_first(&log, b) && !isd_note_log_first(&log, c), "each once");
	/* more places than the first allocation holds */
	bool all = true;
	for (uint32_t i = 0; i < 100; ++i)
		all = all && isd_note_log_first(&log, (struct isd_loc){src, i, 100});
	for (uint32_t i = 0; i < 100; ++i)
		all = all && !isd_note_log_first(&log, (struct isd_loc){src, i, 100});
	ok(all, "100 more places, each once");
	isd_note_log_reset(&log);
	ok(isd_note_log_first(&log, a), "a new run notes the place again");

	size_t len = 0;
	const char *t = isd_note_log_text(&log, a, &len);
	ok(t && len == 9 && memcmp(t, "1/T in Hz", 9) == 0, "the text at a is '1/T in Hz'");
	t = isd_note_log_text(&log, b, &len);
	ok(t && len == 3 && memcmp(t, "1/T", 3) == 0, "the text at b is '1/T'");
	ok(isd_note_log_text(&log, (struct isd_loc){src, 15, 100}, &len) == NULL,
	   "a span past the end has no text");
	ok(isd_note_log_text(&log, ISD_LOC_NONE, &len) == NULL, "no location, no text");
	ok(isd_note_log_text(NULL, a, &len) == NULL, "no log, no text");

	char *out = printed(&log, a, "the reading");
	is_str(out, "t.isd:2:1: note: the reading\n    2 | 1/T in Hz\n      | ^~~~~~~~~\n",
	       "printed with the place, the line and the caret");
	free(out);
	out = printed(NULL, a, "the reading");
	is_str(out, "note: the reading\n", "without a log: the message alone");
	free(out);
	ok(isd_note_log_first(NULL, a) && isd_note_log_first(NULL, a),
	   "without a log every note prints");

	isd_note_log_fini(&log);
	isd_sources_fini(&ss);
	return done_testing();
}
