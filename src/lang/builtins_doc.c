/* SPDX-License-Identifier: GPL-3.0-or-later
 * The builtins table as documentation: `isd --list-builtins` (one name per
 * line) and `isd --man-builtins` (the roff of isd(7)'s BUILTINS section,
 * which scripts/genman splices into man/isd.7 and a test keeps in step). */
#include <string.h>

#include "builtins.h"
#include "builtins_doc.h"

void isd_builtins_list_names(FILE *out)
{
	for (size_t i = 0; isd_builtin_at(i); ++i)
		fprintf(out, "%s\n", isd_builtin_at(i)->name);
}

/* roff-escape: backslashes, and a leading '.' or '\'' on a line. */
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
		else
			fputc(*s, out);
		bol = *s == '\n';
	}
}

void isd_builtins_write_man(FILE *out)
{
	const char *topic = NULL;
	for (size_t i = 0; isd_builtin_by_topic(i); ++i) {
		const struct isd_builtin *b = isd_builtin_by_topic(i);
		if (!topic || strcmp(topic, b->topic) != 0) {
			topic = b->topic;
			fputs(".SS ", out);
			roff(out, topic);
			fputc('\n', out);
		}
		fputs(".TP\n.B ", out);
		roff(out, b->synopsis);
		fputc('\n', out);
		roff(out, b->help);
		fputs("\n.br\nExample:\n.B ", out);
		roff(out, b->example);
		fputc('\n', out);
		/* a second signature's own example */
		for (const struct isd_builtin_form *f = isd_builtin_forms; f->name; ++f)
			if (strcmp(f->name, b->name) == 0) {
				fputs(".br\nExample:\n.B ", out);
				roff(out, f->example);
				fputc('\n', out);
			}
	}
}
