/* SPDX-License-Identifier: GPL-3.0-or-later
 * The resolver: each name of a parsed tree is told the frame and slot of
 * the parameter it reads, or that it is a builtin or a global.  The golden
 * cases lang/scopes, repl/redefine and threads/scopes check that programs
 * give the same values; this checks that the fast paths are the ones taken
 * (a tree left unresolved would give the same values, more slowly). */
#include <string.h>

#include "builtins.h"
#include "isd/arena.h"
#include "parser.h"
#include "resolve.h"
#include "tap.h"

/* The first NAME node called `name` in the tree (depth first, a before b). */
static const struct isd_node *find_name(const struct isd_node *n, const char *name)
{
	if (!n)
		return NULL;
	if (n->kind == ISD_NODE_NAME && strcmp(n->str, name) == 0)
		return n;
	const struct isd_node *r = find_name(n->a, name);
	if (!r)
		r = find_name(n->b, name);
	if (!r)
		r = find_name(n->c, name);
	for (size_t i = 0; !r && i < n->nargs; ++i)
		r = find_name(n->args[i].value, name);
	for (size_t i = 0; !r && i < n->nparams; ++i)
		r = find_name(n->params[i].def, name);
	return r;
}

/* The statement s parsed and resolved (one statement). */
static struct isd_node *resolved(struct isd_arena *a, const char *s)
{
	struct isd_program prog;
	if (isd_parse(a, s, strlen(s), 0, &prog) != ISD_OK || prog.n != 1)
		return NULL;
	isd_resolve(prog.stmts[0]);
	return prog.stmts[0];
}

static void is_local(const struct isd_node *t, const char *name, long depth, long slot)
{
	const struct isd_node *n = find_name(t, name);
	if (!ok(n && n->ref == ISD_REF_LOCAL, "%s is a parameter", name))
		return;
	is_int(n->depth, depth, "%s: %ld frame(s) up", name, depth);
	is_int(n->slot, slot, "%s: slot %ld", name, slot);
}

static void is_ref(const struct isd_node *t, const char *name, enum isd_name_ref ref, const char *what)
{
	const struct isd_node *n = find_name(t, name);
	ok(n && n->ref == ref, "%s is %s", name, what);
	if (n && ref == ISD_REF_BUILTIN)
		ok(n->bi == isd_builtin_find(name), "%s: the builtin of that name", name);
}

/* A call of a builtin by its name knows the shape of the builtin's
 * parameter list and the parameter each keyword names (p_quarter is
 * ms, mu, kt, strut, ct); a builtin with second forms (rms) leaves its
 * keywords to each call, and a callee that is a parameter gets no shape. */
static void call_shapes(struct isd_arena *a)
{
	const struct isd_node *t = resolved(a, "quarter(250 kg, ct = 1 N*s/m, strut = s, mu = 30 kg)");
	if (!ok(t && t->kind == ISD_NODE_CALL && t->bi_shaped, "quarter(...): shaped"))
		return;
	is_int(t->bi_n, 5, "quarter: 5 parameters");
	is_int(t->bi_np, 5, "quarter: all before any ISD_KWARGS");
	is_int(t->bi_npos, 1, "one positional argument");
	ok(!t->bi_forms, "quarter has no second form");
	is_int(t->args[0].slot, 0, "a positional argument has no slot");
	is_int(t->args[1].slot, 5, "ct: slot 1 + 4");
	is_int(t->args[2].slot, 4, "strut: slot 1 + 3");
	is_int(t->args[3].slot, 2, "mu: slot 1 + 1");
	t = resolved(a, "quarter(strut = s, nosuch = 1)");
	ok(t && t->bi_shaped && t->args[1].slot == 0, "an unknown keyword: no slot (the binder's error)");
	t = resolved(a, "rms(car = c)");
	ok(t && t->bi_shaped && t->bi_forms && t->args[0].slot == 0,
	   "rms: second forms, keywords bound per call");
	t = resolved(a, "(quarter) -> quarter(ms = 1 kg)");
	ok(t && t->a && t->a->kind == ISD_NODE_CALL && !t->a->bi_shaped && t->a->args[0].slot == 0,
	   "a parameter named quarter: not the builtin's shape");
	t = resolved(a, "q(ms = 1 kg)");
	ok(t && !t->bi_shaped && t->args[0].slot == 0, "a global callee: no shape");
}

int main(void)
{
	struct isd_arena a;
	isd_arena_init(&a);
	/* frames: this function's, then the ones the lambdas were made in */
	const struct isd_node *t = resolved(&a, "fn f(a, b) = (c) -> (b) -> a + b + c + g + sqrt(c)");
	ok(t != NULL, "parsed");
	is_local(t, "a", 2, 0);
	is_local(t, "b", 0, 0); /* the innermost b, not f's */
	is_local(t, "c", 1, 0);
	is_ref(t, "g", ISD_REF_GLOBAL, "a global");
	is_ref(t, "sqrt", ISD_REF_BUILTIN, "a builtin");
	/* a parameter named like a builtin is the parameter, in its body and defaults */
	t = resolved(&a, "fn h(x, sqrt = x * 2, len = sqrt) = sqrt(x) + len");
	is_local(t, "sqrt", 0, 1);
	is_local(t, "len", 0, 2);
	is_local(t, "x", 0, 0);
	/* a parameter hides the outer one of the same name, in every use */
	t = resolved(&a, "(y) -> (x, y) -> y * y");
	is_local(t, "y", 0, 1);
	/* `if` taken by a parameter is not the special form's name */
	t = resolved(&a, "fn k(if) = if(true, 1, 2)");
	is_local(t, "if", 0, 0);
	t = resolved(&a, "if(true, 1, 2)");
	is_ref(t, "if", ISD_REF_BUILTIN, "the builtin");
	/* top level: no frame */
	t = resolved(&a, "z = w + pi");
	is_ref(t, "w", ISD_REF_GLOBAL, "a global");
	is_ref(t, "pi", ISD_REF_GLOBAL, "not a parameter (a constant)");
	/* a left chain longer than any recursion would allow */
	char *chain = isd_arena_alloc(&a, 200003, 1);
	strcpy(chain, "u");
	for (size_t i = 1; i < 50000; ++i)
		memcpy(chain + 4 * i - 3, " + u", 5);
	t = resolved(&a, chain);
	ok(t && t->kind == ISD_NODE_BINARY, "50000-term sum parsed");
	const struct isd_node *leaf = t;
	while (leaf && leaf->kind == ISD_NODE_BINARY)
		leaf = leaf->a;
	ok(leaf && leaf->ref == ISD_REF_GLOBAL, "its first term resolved");
	call_shapes(&a);
	isd_arena_fini(&a);
	return done_testing();
}
