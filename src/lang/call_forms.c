/* SPDX-License-Identifier: GPL-3.0-or-later
 * The parts of binding a builtin call that concern its names: which of a
 * builtin's signatures a call uses, and naming the builtin and parameter
 * in every error the call reports. */
#include "call_forms.h"

#include <stdio.h>
#include <string.h>

#include "ast.h"

/* Whether every argument is a keyword among params. */
static bool names_all(const char *const *params, const struct isd_arg *argnodes, size_t nargs)
{
	for (size_t i = 0; i < nargs; ++i) {
		if (!argnodes || !argnodes[i].name)
			return false;
		size_t k = 0;
		while (params[k] && strcmp(params[k], argnodes[i].name) != 0)
			++k;
		if (!params[k])
			return false;
	}
	return true;
}

/* The second form of builtin `bi` that this call selects, or NULL: the
 * first positional argument, or else the keyword argument named as the
 * form's first parameter, is of the form's type (a builtin may have
 * several forms, tried in the table's order).  The forms before `first`
 * are not bi's. */
const struct isd_builtin_form *isd_builtin_form_select_from(const struct isd_builtin_form *first,
                                                            const struct isd_builtin *bi,
                                                            const struct isd_value *vals,
                                                            const struct isd_arg *argnodes,
                                                            size_t nargs)
{
	for (const struct isd_builtin_form *f = first; f->name; ++f) {
		if (f->name[0] != bi->name[0] || strcmp(f->name, bi->name) != 0)
			continue;
		bool first_given = false; /* and not of this form's type: maybe the next form's */
		for (size_t i = 0; i < nargs && !first_given; ++i) {
			const char *kw = argnodes ? argnodes[i].name : NULL;
			if ((i == 0 && !kw) || (kw && strcmp(kw, f->params[0]) == 0)) {
				if (isd_val_model_as(vals[i], f->first))
					return f;
				first_given = true;
			} else if (kw && strcmp(kw, bi->params[0]) == 0) {
				return NULL;
			}
		}
		/* no first argument: the form whose names the keywords are, so that
		 * the message is "missing argument 'run'" */
		if (!first_given && nargs > 0 && names_all(f->params, argnodes, nargs) &&
		    !names_all(bi->params, argnodes, nargs))
			return f;
	}
	return NULL;
}


/* A library's error has no location; one that begins with a parameter's
 * name in quotes ("airspring: 'n' (polytropic index) must be ...") is
 * about that argument: point it there, when the call gave it. */
static void point_at_named(struct isd_diag *dg, const struct isd_call *c, const char *text)
{
	if (dg->loc.src != ISD_SRC_NONE || text[0] != '\'')
		return;
	const char *e = strchr(text + 1, '\'');
	if (!e)
		return;
	size_t len = (size_t)(e - text - 1);
	for (size_t i = 0; i < ISD_MAX_PARAMS && c->params[i]; ++i)
		if (c->present[i] && strlen(c->params[i]) == len && strncmp(c->params[i], text + 1, len) == 0) {
			dg->loc = c->locs[i];
			dg->caret = c->locs[i].off;
			return;
		}
}

/* A message of the library (which knows no builtin) or of a builtin's own
 * plain errorf names the builtin, in place of the library's tag ("rms: the
 * window ..." becomes "rms(): the window ..."), and the parameter when the
 * error points at an argument: every error of a builtin call says which
 * builtin and, where it can, which parameter.  Errors from inside a
 * function the builtin called (a lambda's body elsewhere) keep their own
 * words, as do messages that already start with a call ("sqrt(): ..."). */
void isd_call_name_error(struct isd_diag *dg, const struct isd_call *c)
{
	if (dg->code == ISD_OK)
		return;
	const char *m = dg->msg;
	const char *p = m;
	while ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '_')
		++p;
	if (p > m && p[0] == '(')
		return;
	point_at_named(dg, c, p > m && p[0] == ':' && p[1] == ' ' ? p + 2 : m);
	bool none = dg->loc.src == ISD_SRC_NONE;
	bool inside = dg->loc.src == c->loc.src && dg->loc.off >= c->loc.off &&
	              dg->loc.off + dg->loc.len <= c->loc.off + c->loc.len;
	if (!none && !inside)
		return;
	/* strictly inside an argument: the builtin was evaluating code given
	 * in it (a lambda's body in sweep, map, minimize): the user's own error */
	for (size_t i = 0; !none && i < ISD_MAX_PARAMS && c->params[i]; ++i) {
		const struct isd_loc *a = &c->locs[i];
		if (c->present[i] && a->src == dg->loc.src && dg->loc.off >= a->off &&
		    dg->loc.off + dg->loc.len <= a->off + a->len &&
		    (dg->loc.off != a->off || dg->loc.len != a->len))
			return;
	}
	/* a library's tag ("rms: ") gives way to the builtin's name; a message
	 * about a function the builtin called ("lambda: missing argument 'b'")
	 * is kept whole */
	if (p > m && p[0] == ':' && p[1] == ' ' && strncmp(m, "lambda:", 7) != 0)
		m = p + 2;
	/* the parameter whose argument the error points at */
	const char *param = NULL;
	for (size_t i = 0; !none && i < ISD_MAX_PARAMS && c->params[i]; ++i)
		if (c->present[i] && c->locs[i].off == dg->loc.off && c->locs[i].len == dg->loc.len &&
		    strcmp(c->params[i], ISD_KWARGS) != 0)
			param = c->params[i];
	char quoted[64] = "";
	if (param) {
		snprintf(quoted, sizeof quoted, "'%s'", param);
		if (strstr(m, quoted))
			quoted[0] = '\0';
		else
			snprintf(quoted, sizeof quoted, "'%s': ", param);
	}
	/* the message as it is, shortened if need be, after the names */
	char msg[ISD_DIAG_MSG];
	int n = snprintf(msg, sizeof msg, "%s(): %s", c->bi->name, quoted);
	if (n < 0 || (size_t)n >= sizeof msg)
		return;
	size_t room = sizeof msg - (size_t)n - 1, len = strlen(m);
	memcpy(msg + n, m, len < room ? len : room);
	msg[(size_t)n + (len < room ? len : room)] = '\0';
	memcpy(dg->msg, msg, sizeof msg);
}

/* The synopsis of the other form of bi (than `form`, NULL for its own)
 * that has a parameter `name`, or NULL. */
const char *isd_builtin_form_with(const struct isd_builtin *bi, const struct isd_builtin_form *form,
                                  const char *name)
{
	if (form && names_all(bi->params, (struct isd_arg[]){{name, {0}, NULL, 0}}, 1))
		return bi->synopsis;
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		if (f != form && strcmp(f->name, bi->name) == 0 &&
		    names_all(f->params, (struct isd_arg[]){{name, {0}, NULL, 0}}, 1))
			return f->synopsis;
	return NULL;
}

