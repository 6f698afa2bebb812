/* SPDX-License-Identifier: GPL-3.0-or-later
 * The builtins table as documentation: `isd --list-builtins` (one name per
 * line) and `isd --man-builtins` (the roff of isd(7)'s BUILTINS section,
 * which scripts/genman splices into man/isd.7 and a test keeps in step). */
#include <string.h>

#include "builtins.h"
#include "builtins_doc.h"
#include "choice.h"

void isd_builtins_list_names(FILE *out)
{
	for (size_t i = 0; isd_builtin_at(i); ++i)
		fprintf(out, "%s\n", isd_builtin_at(i)->name);
}

/* roff-escape: backslashes, minus signs, double quotes (which delimit a
 * macro's arguments: `.B if(c, "a", "b")` would lose them), and a leading
 * '.' or '\'' on a line. */
static void roff(FILE *out, const char *s)
{
	bool bol = true;
	for (; *s; ++s) {
		if (bol && (*s == '.' || *s == '\''))
			fputs("\\&", out);
		if (*s == '\\')
			fputs("\\e", out);
		else if (*s == '-')
			fputs("\\-", out);
		else if (*s == '"')
			fputs("\\(dq", out);
		else
			fputc(*s, out);
		bol = *s == '\n';
	}
}

/* An example as a display of its own (.EX, no filling): rendered verbatim,
 * spaces and all, so that it can be copied into isd. */
static void example(FILE *out, const char *code)
{
	fputs(".br\nExample:\n.EX\n", out);
	roff(out, code);
	fputs("\n.EE\n", out);
}

struct man_section {
	FILE *out;
	const char *topic; /* of the builtin before */
};

/* One builtin's entry, under a .SS heading when its topic begins. */
static void man_entry(const struct isd_builtin *b, void *ud)
{
	struct man_section *m = ud;
	FILE *out = m->out;
	if (!m->topic || strcmp(m->topic, b->topic) != 0) {
		m->topic = b->topic;
		fputs(".SS ", out);
		roff(out, m->topic);
		fputc('\n', out);
	}
	fputs(".TP\n.B ", out);
	roff(out, b->synopsis);
	fputc('\n', out);
	roff(out, b->help);
	fputc('\n', out);
	isd_options_man(out, b, roff);
	example(out, b->example);
	/* a second signature's own example */
	for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
		if (strcmp(f->name, b->name) == 0)
			example(out, f->example);
}

void isd_builtins_write_man(FILE *out)
{
	struct man_section m = {out, NULL};
	isd_builtins_each_by_topic(man_entry, &m);
}
