/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target for the language: each input is run as a script named
 * <fuzz> in a fresh session whose output and diagnostics are discarded.
 * The evaluator must neither crash, leak nor hang on any input.  Built
 * with -fsanitize=fuzzer by scripts/fuzz, and with tests/fuzz/replay.c as
 * the fuzz_corpus_replay test of the normal suite. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "session.h"

/* Larger inputs only slow the fuzzer down without reaching new code. */
enum { FUZZ_MAX_INPUT = 64 * 1024 };
/* Function calls an input may make. */
enum { FUZZ_CALL_BUDGET = 5000 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Run `size` bytes at `data` (not NUL-terminated) through a new session.
 * Always returns 0, as libFuzzer requires; failures to set up (no
 * /dev/null, out of memory) skip the input. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size > FUZZ_MAX_INPUT)
		return 0;
	FILE *null = fopen("/dev/null", "w");
	if (!null)
		return 0;
	struct isd_session_opts opts = {
	        .out = null,
	        .err = null,
	        .csv = false,
	        .interactive = false,
	};
	struct isd_session *s = isd_session_new(&opts);
	if (s) {
		/* Legitimate programs can compute for long (an optimisation, a
		 * sweep of a million points); a budget of calls keeps each input
		 * short, so a timeout means a real hang. */
		isd_session_set_budget(s, FUZZ_CALL_BUDGET);
		/* inputs must not write files or run gnuplot on this machine */
		isd_session_forbid_files(s);
		/* Any status is fine: only crashes, leaks and hangs count. */
		enum isd_status st = isd_session_run(s, "<fuzz>", (const char *)data, size, 1);
		(void)st;
		isd_session_free(s);
	}
	fclose(null);
	return 0;
}
