/* SPDX-License-Identifier: GPL-3.0-or-later
 * Lexer, parser and evaluator tests through a session writing to memory
 * streams: values print as expected, and every bad input gives its exact
 * message at its exact position. */
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "lexer.h"
#include "parser.h"
#include "session.h"
#include "run_src.h"
#include "tap.h"

/* The value printed for src. */
static void is_out(const char *src, const char *want)
{
	struct run r = run_src_opts(src, false);
	size_t n = strlen(r.out);
	if (n && r.out[n - 1] == '\n')
		r.out[n - 1] = '\0';
	if (!is_str(r.out, want, "%s", src) || r.err[0])
		printf("#   stderr: %s\n", r.err);
	free_run(&r);
}

/* The first line of the diagnostic for src (file:line:col: error: message). */
static void is_err(const char *src, const char *want)
{
	struct run r = run_src_opts(src, false);
	char *nl = strchr(r.err, '\n');
	if (nl)
		*nl = '\0';
	is_str(r.err, want, "error for %s", src);
	ok(r.st != 0, "non-zero status for %s", src);
	free_run(&r);
}

static void test_lexer(void)
{
	struct isd_tokens t;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	const char *s = "k = 19 kN/m + 2 in mm # c\n0 .. 1 step 0.25";
	if (isd_lex(s, strlen(s), 0, &t, &dg) != ISD_OK) {
		ok(0, "lex");
		return;
	}
	enum isd_tok want[] = {ISD_TOK_NAME, ISD_TOK_ASSIGN, ISD_TOK_NUM, ISD_TOK_UNIT, ISD_TOK_PLUS,
	                       ISD_TOK_NUM, ISD_TOK_IN, ISD_TOK_UNIT, ISD_TOK_NEWLINE, ISD_TOK_NUM,
	                       ISD_TOK_DOTDOT, ISD_TOK_NUM, ISD_TOK_NAME, ISD_TOK_NUM, ISD_TOK_EOF};
	size_t nw = sizeof want / sizeof want[0];
	is_int((long)t.n, (long)nw, "token count");
	for (size_t i = 0; i < nw && i < t.n; ++i)
		is_int(t.v[i].kind, want[i], "token %zu is %s", i, isd_tok_name(want[i]));
	is_int(t.v[3].off, 7, "unit offset");
	is_int(t.v[3].len, 4, "unit 'kN/m' length");
	ok(!t.incomplete, "complete input");
	isd_tokens_fini(&t);

	const char *inc[] = {"f(1,", "[1, 2", "x = 1 +", "{a: 1,\n", "a and", NULL};
	for (size_t i = 0; inc[i]; ++i) {
		ok(isd_lex(inc[i], strlen(inc[i]), 0, &t, &dg) == ISD_OK, "lex %s", inc[i]);
		ok(t.incomplete, "incomplete: %s", inc[i]);
		isd_tokens_fini(&t);
	}
	/* a newline inside brackets does not end the statement */
	s = "f(1,\n 2)\n";
	ok(isd_lex(s, strlen(s), 0, &t, &dg) == ISD_OK, "lex %s", s);
	size_t newlines = 0;
	for (size_t i = 0; i < t.n; ++i)
		newlines += t.v[i].kind == ISD_TOK_NEWLINE;
	is_int((long)newlines, 1, "one statement end in a bracketed two-line call");
	isd_tokens_fini(&t);
	/* `19 kN / m` is a unit and a division by the name m */
	s = "19 kN / m";
	ok(isd_lex(s, strlen(s), 0, &t, &dg) == ISD_OK, "lex %s", s);
	is_int(t.v[1].kind, ISD_TOK_UNIT, "kN is a unit");
	is_int(t.v[2].kind, ISD_TOK_SLASH, "then a division");
	is_int(t.v[3].kind, ISD_TOK_NAME, "by the name m");
	isd_tokens_fini(&t);
	/* keywords after a number are not units */
	s = "1 .. 9 step 2";
	ok(isd_lex(s, strlen(s), 0, &t, &dg) == ISD_OK, "lex %s", s);
	is_int(t.v[3].kind, ISD_TOK_NAME, "step after a number is not a unit");
	isd_tokens_fini(&t);
}

static void test_parser(void)
{
	struct isd_arena a;
	isd_arena_init(&a);
	struct isd_program prog;
	const char *s = "x = 1 + 2 * 3 ^ 2\nfn f(a, b = 2) = a + b\n(a) -> a\n-2^2";
	is_int(isd_parse(&a, s, strlen(s), 0, &prog), ISD_OK, "parse four statements");
	is_int((long)prog.n, 4, "four statements");
	const struct isd_node *n = prog.stmts[0];
	is_int(n->kind, ISD_NODE_ASSIGN, "assignment");
	is_int(n->a->op, ISD_OP_ADD, "+ at the top");
	is_int(n->a->b->op, ISD_OP_MUL, "* below +");
	is_int(n->a->b->b->op, ISD_OP_POW, "^ below *");
	is_int(prog.stmts[1]->kind, ISD_NODE_FNDEF, "fn definition");
	is_int((long)prog.stmts[1]->nparams, 2, "two parameters");
	ok(prog.stmts[1]->params[1].def != NULL, "second has a default");
	is_int(prog.stmts[2]->kind, ISD_NODE_LAMBDA, "lambda");
	is_int(prog.stmts[3]->kind, ISD_NODE_UNARY, "-2^2 is -(2^2)");
	/* recovery: one error per bad statement, good ones still parsed */
	s = "1 +* 2\nx = 3\ny = )\nz = 4";
	is_int(isd_parse(&a, s, strlen(s), 0, &prog), ISD_E_SYNTAX, "syntax errors");
	is_int((long)prog.nerrors, 2, "two errors, one per bad statement");
	is_int((long)prog.n, 2, "two good statements");
	is_int(prog.errors[1].loc.off, 17, "second error at ')'");
	/* incomplete only when the input ends too soon */
	s = "f(1,\n2";
	is_int(isd_parse(&a, s, strlen(s), 0, &prog), ISD_E_INCOMPLETE, "unclosed call is incomplete");
	s = "1 +* 2\nf(";
	is_int(isd_parse(&a, s, strlen(s), 0, &prog), ISD_E_SYNTAX, "an earlier error is not incomplete");
	/* nesting limit */
	char deep[1202];
	memset(deep, '(', 600);
	deep[600] = '1';
	memset(deep + 601, ')', 600);
	deep[1201] = 0;
	is_int(isd_parse(&a, deep, strlen(deep), 0, &prog), ISD_E_SYNTAX, "600 nested parentheses refused");
	ok(strstr(prog.errors[0].msg, "nested too deeply") != NULL, "... as too deep");
	isd_arena_fini(&a);
}

static void test_values(void)
{
	is_out("1 + 2", "3");
	is_out("7.9 Hz in rad/s", "49.6372 rad/s");
	is_out("digits(10); 7.9 Hz in rad/s", "49.63716393 rad/s");
	is_out("1 Hz == 2*pi rad/s", "true");
	is_out("1 cycle == 2*pi rad", "true");
	is_out("19 kN/m", "19000 N/m");
	is_out("0.897 kN*s/m", "897 N*s/m");
	is_out("2436 kg*m^2", "2436 kg*m^2");
	is_out("65 km/h in m/s", "18.0556 m/s");
	is_out("10 cm + 5 mm", "0.105 m");
	is_out("10 cm + 5 mm in mm", "105 mm");
	is_out("5e-7 m^3", "5e-7 m^3");
	is_out("3 deg in rad", "0.0523599 rad");
	is_out("45 %", "0.45");
	is_out("1 bar in kPa", "100 kPa");
	is_out("sqrt(60 kN/m / 250 kg) in Hz", "2.46562 Hz");
	is_out("sqrt(4 m^2)", "2 m");
	is_out("2 m * 3 m", "6 m^2");
	is_out("(3 m)^2 / 9 m", "1 m");
	is_out("1 / 2 s", "0.5 s^-1");
	is_out("-2^2", "-4");
	is_out("2^3^2", "512");
	is_out("0.1 + 0.2 == 0.3", "true");
	is_out("1 kg < 2 kg and not (3 > 4)", "true");
	is_out("true or 1/0 == 1", "true"); /* short-circuit */
	is_out("if(1 > 2, 1/0, 7)", "7");   /* only the chosen branch */
	is_out("[1, 2, 3] * 2 kg", "[2 kg, 4 kg, 6 kg]");
	is_out("[1, 2] + [10, 20]", "[11, 22]");
	is_out("[1 m, 2 m] in cm", "[100 cm, 200 cm]");
	is_out("len(0 .. 1 step 0.25)", "5");
	is_out("0 .. 1 step 0.25", "[0, 0.25, 0.5, 0.75, 1]");
	is_out("0 .. 1 points 3", "[0, 0.5, 1]");
	is_out("5 .. 1 step -2", "[5, 3, 1]");
	is_out("points = 3; 0 .. 4 points points", "[0, 2, 4]");
	is_out("type(step(1 cm)); len(0 .. 1 step 0.5)", "road\n3");
	is_out("3 .. 1", "[]");
	is_out("xs = [4, 5, 6]; xs[0] + xs[-1]", "10");
	is_out("sum([1 mm, 2 mm, 3 mm]) in mm", "6 mm");
	is_out("mean([1, 2, 3, 4])", "2.5");
	is_out("min([3, 1, 2])", "1");
	is_out("max(2 cm, 15 mm)", "0.02 m");
	is_out("map((b) -> 2 * b, [100 kg, 200 kg])", "[200 kg, 400 kg]");
	is_out("map(x -> x^2, 1 .. 3)", "[1, 4, 9]");
	is_out("filter((x) -> x > 2, 1 .. 5)", "[3, 4, 5]");
	is_out("sort([3, 1, 2])", "[1, 2, 3]");
	is_out("r = {J1: 1.2 m/s^2, J5: 10 mm}; r.J5 in mm", "10 mm");
	is_out("{J1: 1.2 m/s^2, J5: 10 mm}", "{J1: 1.2 m/s^2, J5: 0.01 m}");
	is_out("{a: 1}[\"a\"]", "1");
	is_out("[{a: 1}, {a: 2 m}].a", "[1, 2 m]");
	is_out("fn sq(x) = x^2; sq(3 m)", "9 m^2");
	is_out("fn f(a, b = 2 kg) = a + b; f(1 kg) + f(1 kg, b = 3 kg)", "7 kg");
	is_out("fn fact(n) = if(n <= 1, 1, n * fact(n - 1)); fact(10)", "3628800");
	is_out("fn adder(k) = (x) -> x + k; add2 = adder(2); add2(5)", "7");
	is_out("\"a\" + \"b\"", "ab");
	is_out("[\"a\", true]", "[\"a\", true]");
	is_out("len(\"abc\")", "3");
	/* `++` is an error only where a statement ends: x++1 is x + (+1) */
	is_out("x = 1; x++1", "2");
	is_out("x = 2; x--1", "3");
	/* characters, not bytes; a stray byte counts as one */
	is_out("len(\"h\xc3\xa9llo\")", "5");
	is_out("len(\"\xe2\x82\xac\")", "1");
	is_out("len(\"a\xff" "b\xc3\")", "4");
	is_out("len(\"\xe0\x80\x80\")", "3"); /* overlong: three stray bytes */
	is_out("\"x\xe2\x82\xacy\"[1] == \"\xe2\x82\xac\"", "true");
	is_out("type(19 kN/m)", "number");
	is_out("str(3 kg) + \"!\"", "3 kg!");
	is_out("abs(-3 mm) in mm", "3 mm");
	is_out("sin(30 deg)", "0.5");
	is_out("asin(0.5) in deg", "30 deg");
	is_out("atan2(1 m, -1 m) in deg", "135 deg");
	is_out("floor(2.7) + ceil(2.1) + round(2.5)", "8");
	is_out("log10(1000)", "3");
	is_out("1e6", "1000000");
	is_out("1e6 N", "1e6 N");
	is_out("len(0 .. 999999)", "1000000");
	is_out("-0", "0");
	is_out("inf", "inf");
	is_out("2*pi rad/s in Hz", "1 Hz");
	is_out("(1 + 2) kg", "3 kg");
	is_out("d = 5; d mm", "0.005 m");
	is_out("logspace(1 rad/s, 100 rad/s, 3)", "[1 rad/s, 10 rad/s, 100 rad/s]");
	is_out("fields({J1: 1, J3: 2})", "[\"J1\", \"J3\"]");
	is_out("1 .. 3 step 1 == [1, 2, 3]", "[true, true, true]");
	is_out("x = 1\n\n# comment\nx + 1 # trailing", "2");
	is_out("print(1,\n 2) ; ", "1 2");
	/* `in` on a table converts the columns of exactly that dimension (the
	 * table's conversion slot of its model type); 1 rad/s = 1/(2 pi) Hz */
	is_out("t = table({w: [1 rad/s, 2 rad/s], x: [1 m, 2 m], n: [\"a\", \"b\"]}); (t in Hz).w",
	       "[0.159155 Hz, 0.31831 Hz]");
	is_out("t = table({w: [1 rad/s, 2 rad/s], x: [1 m, 2 m]}); (t in mm).x", "[1000 mm, 2000 mm]");
	is_out("t = table({w: [1 rad/s, 2 rad/s], x: [1 m, 2 m]}); (t in mm).w", "[1 rad/s, 2 rad/s]");
}

static void test_csv(void)
{
	struct run r = run_src_opts("{J1: 1.5 m/s^2, J3: 500 N, name: \"a,b\"}", true);
	is_str(r.out, "J1 [m/s^2],J3 [N],name\n1.5,500,\"a,b\"\n", "record as CSV");
	free_run(&r);
}

/* Bad input: the exact message and position of each. */
static void test_errors(void)
{
	is_err("x = 3 furlongs", "t.isd:1:7: error: unknown unit 'furlongs'");
	is_err("19 kN/m + 153 kg", "t.isd:1:9: error: cannot add mass to stiffness");
	is_err("1 m - 1 s", "t.isd:1:5: error: cannot subtract time from length");
	is_err("1 kg < 2", "t.isd:1:6: error: cannot compare mass with number");
	is_err("3 kg in m", "t.isd:1:1: error: cannot convert mass to m (a length)");
	is_err("t = table({x: [1 m]}); t in kg", "t.isd:1:24: error: no column of this table is mass");
	is_err("spring(1 N/m) in m", "t.isd:1:1: error: cannot convert a network to a unit");
	is_err("2 m ^ 0.3", "t.isd:1:5: error: cannot raise length to the power 0.3");
	is_err("2 ^ 1 m", "t.isd:1:3: error: an exponent must be a plain number, not length");
	is_err("1 +", "t.isd:1:4: error: unexpected end of input after an operator");
	is_err("(1, 2", "t.isd:1:3: error: expected ')', found ','");
	is_err("x = (1 +\n 2", "t.isd:1:5: error: '(' is never closed");
	is_err("[1, 2", "t.isd:1:1: error: '[' is never closed");
	is_err("1 2", "t.isd:1:3: error: expected end of statement, found number '2'");
	is_err("x = )", "t.isd:1:5: error: expected an expression, found ')'");
	is_err("\"abc", "t.isd:1:1: error: unterminated string");
	is_err("3 @ 4", "t.isd:1:3: error: unexpected character '@'");
	is_err("3 ! 4", "t.isd:1:3: error: unexpected '!' (use 'not' or '!=')");
	is_err("\"\\q\"", "t.isd:1:2: error: unknown escape '\\q' (use \\\" \\\\ \\n or \\t)");
	is_err("x = 1e400", "t.isd:1:5: error: number '1e400' is too large");
	is_err("in mm", "t.isd:1:1: error: expected an expression, found 'in'");
	is_err("x.1", "t.isd:1:2: error: expected end of statement, found number '.1'");
	is_err("fn (x) = x", "t.isd:1:4: error: expected a function name after 'fn', found '('");
	is_err("fn f(x, x) = x", "t.isd:1:9: error: parameter 'x' appears twice");
	is_err("fn f(a = 1, b) = a", "t.isd:1:13: error: parameter 'b' needs a default value: it follows one that has one");
	is_err("{a: 1, a: 2}", "t.isd:1:8: error: field 'a' appears twice");
	is_err("[a = 1]", "t.isd:1:2: error: a list holds values, not 'name = value' (use a record: {name: value})");
	is_err("f(a = 1, 2)", "t.isd:1:10: error: positional argument after keyword argument 'a'");
	is_err("foo(1)", "t.isd:1:1: error: unknown name 'foo'");
	is_err("sqr(2)", "t.isd:1:1: error: unknown name 'sqr' (did you mean 'sqrt'?)");
	is_err("3 kN / m", "t.isd:1:8: error: unknown name 'm' (as a unit, write it right after the number, without spaces: 3 kN/m)");
	is_err("sqrt(3 kg, 2)", "t.isd:1:12: error: sqrt() takes at most 1 positional argument (sqrt(x))");
	is_err("sqrt(y = 3)", "t.isd:1:6: error: sqrt() has no parameter 'y' (parameters: x)");
	is_err("sqrt()", "t.isd:1:1: error: sqrt(): missing argument 'x' (sqrt(x))");
	is_err("sqrt(-1)", "t.isd:1:6: error: sqrt(): 'x' must not be negative, got -1");
	is_err("sin(1 m)", "t.isd:1:5: error: sin(): 'x' must be a plain number or an angle, got length");
	is_err("log(0)", "t.isd:1:5: error: log(): 'x' must be positive, got 0");
	is_err("exp(1000)", "t.isd:1:5: error: exp(): 'x' gives a result too large to represent");
	is_err("1/0", "t.isd:1:2: error: division by zero");
	is_err("[1,2] + [1,2,3]", "t.isd:1:7: error: lists of different lengths (2 and 3)");
	is_err("[1,2][5]", "t.isd:1:7: error: index 5 is out of range for 2 elements");
	is_err("[1,2][0.5]", "t.isd:1:7: error: an index must be a whole number, got 0.5");
	is_err("[1,2][1 m]", "t.isd:1:7: error: an index must be a plain number, got a quantity with a unit");
	is_err("3[0]", "t.isd:1:1: error: cannot index a number");
	is_err("{a: 1}.b", "t.isd:1:8: error: no field 'b' in this record (fields: a)");
	is_err("(3).b", "t.isd:1:5: error: a number has no fields (asked for '.b')");
	is_err("[{a: 1}, 2].a", "t.isd:1:13: error: a number has no fields (asked for '.a')");
	is_err("[1, 2].len", "t.isd:1:8: error: a list has no fields (asked for '.len'); on a list of records, .len would read each record's field");
	is_err("\"a\" * 2", "t.isd:1:5: error: cannot multiply string and number ('*' needs numbers)");
	is_err("-\"a\"", "t.isd:1:1: error: cannot negate a string");
	is_err("not 3", "t.isd:1:5: error: 'not' needs a boolean, got a number");
	is_err("1 and true", "t.isd:1:1: error: 'and' needs a boolean, got a number");
	is_err("if(1, 2, 3)", "t.isd:1:4: error: if(): 'condition' must be a boolean, got a number");
	is_err("if(true, 2)", "t.isd:1:1: error: if(): missing argument 'else' (if(condition, then, else))");
	is_err("3(1)", "t.isd:1:1: error: a number cannot be called like a function");
	is_err("fn f(x) = x; f(1, 2)", "t.isd:1:19: error: f takes 1 argument, got 2");
	is_err("fn f(x) = x; f(y = 2)", "t.isd:1:16: error: f has no parameter 'y'");
	is_err("fn f(x) = x; f()", "t.isd:1:14: error: f: missing argument 'x'");
	is_err("fn f(n) = f(n + 1); f(1)", "t.isd:1:11: error: recursion too deep (more than 400 nested calls)");
	is_err("sqrt = 3", "t.isd:1:1: error: cannot assign to 'sqrt': it is a builtin function");
	is_err("pi = 3", "t.isd:1:1: error: cannot assign to the constant 'pi'");
	is_err("0 .. 1e12", "t.isd:1:1: error: this range has 1000000000001 elements, more than the limit of 1000000");
	is_err("0 .. 1 step 0", "t.isd:1:13: error: the step must be finite and not zero");
	is_err("0 m .. 1 kg", "t.isd:1:5: error: a range from length to mass");
	is_err("0 .. 1 points 0", "t.isd:1:15: error: 'points' needs a whole number ≥ 1");
	is_err("mean([])", "t.isd:1:6: error: mean(): 'xs' is empty: it has no mean");
	is_err("min()", "t.isd:1:1: error: min() of nothing: give a non-empty list or values");
	is_err("max(1 kg, 2 m)", "t.isd:1:11: error: max(): cannot compare length with mass");
	is_err("map(3, [1])", "t.isd:1:5: error: map(): 'f' must be a function, got a number");
	is_err("map((a, b) -> a, [1])", "t.isd:1:1: error: map(): lambda: missing argument 'b'");
	is_err("digits(30)", "t.isd:1:8: error: digits(): 'n' must be a whole number from 1 to 17, got 30");
	{
		/* a keyword's help is its statement's topic */
		struct run r = run_src_opts("help(\"for\")", false);
		ok(strncmp(r.out, "Statements and operators\n", 25) == 0 && strstr(r.out, "for x in xs"),
		   "help(\"for\") shows the syntax topic");
		free_run(&r);
	}
	is_err("help(\"nothing\")", "t.isd:1:6: error: help(): 'name' names no builtin or topic: 'nothing' (help() lists them)");
	is_err("x = print(1)", "t.isd:1:5: error: this expression has no value to assign");
	is_err("x = 1\ny = x + 1 kg", "t.isd:2:7: error: cannot add mass to number");
	is_err("fn g(x) = x + 1 m\ng(1 s)", "t.isd:1:13: error: cannot add length to time");
}

/* Every builtin has help text and an example, and its topic has a page. */
static void test_help_table(void)
{
	size_t n = 0;
	for (size_t i = 0; isd_builtin_at(i); ++i, ++n) {
		const struct isd_builtin *b = isd_builtin_at(i);
		bool topic = false;
		for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
			topic = topic || strcmp(t->name, b->topic) == 0;
		ok(b->help && b->help[0] && b->example && b->example[0] && b->synopsis, "%s has help", b->name);
		ok(topic, "topic '%s' of %s has a help page", b->topic, b->name);
		ok(isd_builtin_find(b->name) == b, "%s is found by name", b->name);
		size_t np = 0;
		while (b->params[np])
			++np;
		ok(np <= ISD_MAX_PARAMS && b->nreq <= np, "%s has %zu parameters (at most %d)", b->name, np,
		   ISD_MAX_PARAMS);
	}
	ok(n > 50, "the table has %zu builtins", n);
}

/* help("units") names every unit of the table, as a word of its text. */
static void test_help_units(void)
{
	const char *text = NULL;
	for (const struct isd_help_topic *t = isd_help_topics; t->name; ++t)
		if (strcmp(t->name, "units") == 0)
			text = t->text;
	ok(text != NULL, "help has a units topic");
	for (const char *const *u = isd_unit_names(); text && *u; ++u) {
		size_t n = strlen(*u);
		bool found = false;
		for (const char *p = strstr(text, *u); p && !found; p = strstr(p + 1, *u))
			found = (p == text || p[-1] == ' ' || p[-1] == '\n') &&
			        (p[n] == ' ' || p[n] == ',' || p[n] == '\n' || p[n] == '.');
		ok(found, "help(\"units\") names the unit %s", *u);
	}
}

int main(void)
{
	test_help_table();
	test_help_units();
	test_lexer();
	test_parser();
	test_values();
	test_csv();
	test_errors();
	return done_testing();
}
