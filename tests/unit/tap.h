/* Minimal TAP producer for the unit tests (header only).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_TAP_H
#define ISD_TESTS_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int tap_n, tap_failed;
#define TAP_UNUSED __attribute__((unused))

TAP_UNUSED static void tap_result(int pass, const char *fmt, va_list ap)
{
	++tap_n;
	if (!pass)
		++tap_failed;
	printf("%s %d - ", pass ? "ok" : "not ok", tap_n);
	/* a description may hold source text: keep it on one TAP line */
	char buf[512];
	vsnprintf(buf, sizeof buf, fmt, ap);
	for (const char *p = buf; *p; ++p) {
		if (*p == '\n')
			fputs("\\n", stdout);
		else if (*p == '#')
			fputs("\\#", stdout);
		else
			putchar(*p);
	}
	putchar('\n');
}

TAP_UNUSED __attribute__((format(printf, 2, 3))) static int ok(int pass, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	tap_result(pass, fmt, ap);
	va_end(ap);
	return pass;
}

TAP_UNUSED __attribute__((format(printf, 3, 4))) static int is_int(long got, long want, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	tap_result(got == want, fmt, ap);
	va_end(ap);
	if (got != want)
		printf("#   got %ld, want %ld\n", got, want);
	return got == want;
}

TAP_UNUSED __attribute__((format(printf, 3, 4))) static int is_str(const char *got, const char *want,
                                                         const char *fmt, ...)
{
	int pass = got && want && strcmp(got, want) == 0;
	va_list ap;
	va_start(ap, fmt);
	tap_result(pass, fmt, ap);
	va_end(ap);
	if (!pass)
		printf("#   got \"%s\", want \"%s\"\n", got ? got : "(null)", want ? want : "(null)");
	return pass;
}

/* Relative comparison after GSL's gsl_test_rel: |got-want| <= rtol*|want|
 * (absolute rtol when want is 0); infinities must match exactly. */
TAP_UNUSED __attribute__((format(printf, 4, 5))) static int is_rel(double got, double want, double rtol,
                                                         const char *fmt, ...)
{
	int pass;
	if (isinf(want) || isinf(got))
		pass = got == want;
	else if (want == 0)
		pass = fabs(got) <= rtol;
	else
		pass = fabs(got - want) <= rtol * fabs(want);
	va_list ap;
	va_start(ap, fmt);
	tap_result(pass, fmt, ap);
	va_end(ap);
	if (!pass)
		printf("#   got %.17g, want %.17g (rtol %g)\n", got, want, rtol);
	return pass;
}

TAP_UNUSED static void skip(const char *why)
{
	printf("ok %d # SKIP %s\n", ++tap_n, why);
}

/* Prints the plan and returns the exit status. */
TAP_UNUSED static int done_testing(void)
{
	printf("1..%d\n", tap_n);
	return tap_failed ? 1 : 0;
}

#endif
