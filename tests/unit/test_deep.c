/* SPDX-License-Identifier: GPL-3.0-or-later
 * Input as deep or as long as a generated script may make it: long chains
 * of operators give their value, deeper nesting than the C stack allows is
 * an error naming it, values nested as deep as the script is long print
 * and free, and long number literals are read whole.  None may crash, in
 * a plain build or under the sanitizers (frames several times larger). */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "session.h"
#include "run_src.h"
#include "tap.h"

/* head, then `n` copies of rep, then tail, in a new string. */
static char *repeat(const char *head, const char *rep, size_t n, const char *tail)
{
	size_t lh = strlen(head), lr = strlen(rep), lt = strlen(tail);
	char *s = malloc(lh + n * lr + lt + 1);
	if (!s)
		abort();
	memcpy(s, head, lh);
	for (size_t i = 0; i < n; ++i)
		memcpy(s + lh + i * lr, rep, lr);
	memcpy(s + lh + n * lr, tail, lt + 1);
	return s;
}

/* src (freed) prints want and nothing on stderr. */
static void is_value(char *src, const char *want, const char *what)
{
	struct run r = run_src(src);
	size_t n = strlen(r.out);
	if (n && r.out[n - 1] == '\n')
		r.out[n - 1] = '\0';
	if (!is_str(r.out, want, "%s", what) || r.err[0])
		printf("#   stderr: %.300s\n", r.err);
	ok(r.st == 0 && r.err[0] == '\0', "%s: no error", what);
	free(r.out);
	free(r.err);
	free(src);
}

/* src (freed) fails with a message containing `msg` and prints nothing. */
static void is_refused(char *src, const char *msg, const char *what)
{
	struct run r = run_src(src);
	ok(r.st != 0, "%s: an error", what);
	if (!ok(strstr(r.err, msg) != NULL, "%s: says '%s'", what, msg))
		printf("#   stderr: %.300s\n", r.err);
	ok(strncmp(r.err, "t.isd:", 6) == 0, "%s: file:line:col", what);
	free(r.out);
	free(r.err);
	free(src);
}

enum { LONG = 20000 };

/* A left-associated chain is evaluated in a loop: as long as generated
 * scripts write them, with the right value. */
static void test_long_chains(void)
{
	is_value(repeat("1", " + 1", LONG - 1, "\n"), "20000", "a sum of 20000 terms");
	is_value(repeat("0", "+1", LONG, "\n"), "20000", "a sum of 20000 terms, no spaces");
	is_value(repeat("100000", " - 2", LONG, "\n"), "60000", "20000 subtractions");
	is_value(repeat("x = 3\nx", " * 1", LONG, "\n"), "3", "20000 products");
	is_value(repeat("1024", " / 2", 10, "\n"), "1", "divisions associate to the left");
	is_value(repeat("true", " and true", LONG, "\n"), "true", "20000 'and's");
	/* 'and' and 'or' still decide early: nosuch is never looked up */
	is_value(repeat("false", " and nosuch", LONG, "\n"), "false", "'and' stops at false");
	is_value(repeat("true", " or nosuch", LONG, "\n"), "true", "'or' stops at true");
	is_value(repeat("false", " or false", LONG, " or true\n"), "true", "20000 'or's");
	is_value(repeat("1", " + 1", LONG - 1, " == 20000\n"), "true", "a comparison of a long sum");
	is_value(repeat("[1]", " + [1]", 999, "\n"), "[1000]", "a long sum of lists");
	is_value(repeat("2 m", " + 1 m", 998, " in km\n"), "1 km", "a long sum of lengths");
	is_value(repeat("fn f(x) = x", " + 1", LONG, "\nf(1)\n"), "20001", "a long sum in a function body");
	struct run r = run_src("1 + 2 * 3 - 4 / 2 + 2^3^2\n");
	is_str(r.out, "517\n", "precedence survives the loop");
	free(r.out);
	free(r.err);
	/* an error in the middle of a chain is located at its operator */
	r = run_src("1 + 1 + \"a\" + 1\n");
	is_str(strtok(r.err, "\n"), "t.isd:1:7: error: cannot add number and string ('+' needs numbers)", "error inside a chain");
	free(r.out);
	free(r.err);
}

/* What the parser nests for is bounded: an error, never a crash. */
static void test_deep_parse(void)
{
	is_refused(repeat("2", "^1", LONG, "\n"), "nested too deeply", "20000 right-associated '^'");
	is_refused(repeat("2", "^-1", LONG, "\n"), "nested too deeply", "'^' with unary minus");
	is_refused(repeat("", "- ", LONG, "1\n"), "nested too deeply", "20000 unary minus");
	is_refused(repeat("", "not ", LONG, "true\n"), "nested too deeply", "20000 'not'");
	is_refused(repeat("", "(", LONG, "1"), "nested too deeply", "20000 '('");
	is_refused(repeat("", "[", LONG, "1"), "nested too deeply", "20000 '['");
	is_refused(repeat("", "{a: ", LONG, "1"), "nested too deeply", "20000 '{'");
	is_refused(repeat("", "x -> ", LONG, "1\n"), "nested too deeply", "20000 nested lambdas");
	is_refused(repeat("", "(a) -> ", LONG, "1\n"), "nested too deeply", "20000 nested (a) -> lambdas");
	is_refused(repeat("", "f(", LONG, "1"), "nested too deeply", "20000 nested calls");
	/* a shallow power chain still works */
	is_value(repeat("2", "^1", 50, "\n"), "2", "50 '^'");
}

/* Left-deep postfix chains are checked against the stack as they are
 * evaluated. */
static void test_deep_eval(void)
{
	is_refused(repeat("fn f() = f\nf", "()", LONG, "\n"), "nested too deeply to evaluate",
	           "f()()()... 20000 times");
	is_refused(repeat("r = {a: 1}\nr", ".a", LONG, "\n"), "nested too deeply to evaluate",
	           "r.a.a.a... 20000 times");
	is_refused(repeat("x = [0]\nx", "[0]", LONG, "\n"), "nested too deeply to evaluate",
	           "x[0][0]... 20000 times");
	/* a plain run after the refusals: the session is still usable */
	is_value(repeat("r = {a: {a: 5}}\nr", ".a", 2, "\n"), "5", "a short field chain");
}

/* x = [x] a hundred thousand times: a value as deep as the script is long
 * is freed without recursion; printing elides what the stack cannot follow;
 * element-wise operations refuse. */
static void test_deep_values(void)
{
	enum { DEPTH = 100000 };
	is_value(repeat("x = [1]\n", "x = [x]\n", DEPTH, "len(x)\n"), "1", "a value nested 100000 deep");
	char *src = repeat("x = [1]\n", "x = [x]\n", DEPTH, "x\n");
	struct run r = run_src(src);
	size_t n = strlen(r.out);
	ok(r.st == 0 && n > 4 && r.out[0] == '[' && strstr(r.out, "[...]") != NULL,
	   "printing it elides the depth beyond the stack");
	ok(n > 4 && strcmp(r.out + n - 4, "]]]\n") == 0, "... and closes every bracket it opened");
	size_t open = 0, close = 0;
	for (const char *p = r.out; *p; ++p)
		open += *p == '[', close += *p == ']';
	is_int((long)open, (long)close, "... as many ']' as '['");
	free(r.out);
	free(r.err);
	free(src);
	is_refused(repeat("x = [1]\n", "x = [x]\n", DEPTH, "x + 1\n"), "nested too deeply", "x + 1");
	is_refused(repeat("x = [1]\n", "x = [x]\n", DEPTH, "x in mm\n"), "nested too deeply", "x in mm");
	is_refused(repeat("x = [1]\n", "x = [x]\n", DEPTH, "sqrt(x)\n"), "nested too deeply", "sqrt(x)");
	is_refused(repeat("x = [1]\n", "x = [x]\n", DEPTH, "x == x\n"), "nested too deeply", "x == x");
	/* closures chained through their environments, freed at the end */
	is_value(repeat("fn wrap(g) = (x) -> g(x)\nh = (x) -> x\n", "h = wrap(h)\n", DEPTH, "1\n"), "1",
	         "100000 closures, each holding the last");
}

/* Sweep workers run user functions on threads of their own stack. */
static void test_threads(void)
{
	setenv("ISD_THREADS", "2", 1);
	is_refused(repeat("fn f() = f\nfn g(k) = f", "()", LONG, "\nsweep(g, k = 1 .. 8)\n"),
	           "nested too deeply to evaluate", "deep evaluation in sweep workers");
	is_value(repeat("fn g(k) = k", " + 1", LONG, "\nsum(sweep(g, k = 1 .. 8).value)\n"), "160036",
	         "long sums in sweep workers");
	unsetenv("ISD_THREADS");
}

static void *deep_on_small_stack(void *arg)
{
	(void)arg;
	is_refused(repeat("fn f() = f\nf", "()", LONG, "\n"), "nested too deeply to evaluate",
	           "f()()()... on a thread of 512 KB");
	is_value(repeat("0", "+1", LONG, "\n"), "20000", "a long sum on a thread of 512 KB");
	return NULL;
}

/* A session run on a thread whose stack is smaller than the main one's
 * measures that thread's stack, not the main stack's limit. */
static void test_small_stack(void)
{
	pthread_attr_t attr;
	pthread_t t;
	pthread_attr_init(&attr);
	pthread_attr_setstacksize(&attr, 512 * 1024);
	ok(pthread_create(&t, &attr, deep_on_small_stack, NULL) == 0, "a thread of 512 KB");
	pthread_join(t, NULL);
	pthread_attr_destroy(&attr);
}

/* Number literals are read whole however long (strtod rounds correctly). */
static void test_long_literals(void)
{
	is_value(repeat("1.1", "0", 124, "e49\n"), "1.1e49", "1.1, 124 zeros, e49");
	is_value(repeat("1", "0", 200, "\n"), "1e200", "1 and 200 zeros");
	is_value(repeat("0.", "0", 300, "15\n"), "1.5e-301", "300 zeros after the point");
	is_value(repeat("2", "0", 130, " mm\n"), "2e127 m", "a long number with a unit");
	is_value(repeat("", "0", 1000, "7\n"), "7", "1000 leading zeros");
	is_refused(repeat("1", "0", 400, "\n"), "is too large", "400 digits");
}

int main(void)
{
	test_long_chains();
	test_deep_parse();
	test_deep_eval();
	test_deep_values();
	test_threads();
	test_small_stack();
	test_long_literals();
	return done_testing();
}
