/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/gp_text.h"

#include <string.h>

#include "isd/printable.h"

/* The characters of text, control characters as spaces, bytes that are
 * not UTF-8 as '?', a quote doubled when `quoted`.  Returns the last
 * character written (0: none). */
static char put_inert(FILE *f, const char *text, bool quoted)
{
	char last = 0;
	for (const char *p = text; *p;) {
		size_t n = isd_printable_len(p);
		if (n == 0) {
			unsigned char b = (unsigned char)*p;
			last = b < 0x20 || b == 0x7f ? ' ' : '?';
			fputc(last, f);
			++p;
			continue;
		}
		if (quoted && *p == '\'')
			fputc('\'', f);
		fwrite(p, 1, n, f);
		last = p[n - 1];
		p += n;
	}
	return last;
}

void isd_gp_put_text(FILE *f, const char *text)
{
	fputc('\'', f);
	put_inert(f, text, true);
	fputc('\'', f);
}

bool isd_gp_file_ok(const char *path)
{
	if (!path[0])
		return false;
	for (const unsigned char *p = (const unsigned char *)path; *p; ++p)
		if (*p < 0x20 || *p == 0x7f)
			return false;
	return true;
}

void isd_gp_put_file(FILE *f, const char *path)
{
	fputc('\'', f);
	if (path[0] != '/')
		fputs("./", f);
	/* the bytes as they are (a file name need not be UTF-8): inside single
	 * quotes only the quote itself means anything */
	for (const char *p = path; *p; ++p) {
		if (*p == '\'')
			fputc('\'', f);
		fputc(*p, f);
	}
	fputc('\'', f);
}

void isd_gp_put_comment(FILE *f, const char *lead, const char *text)
{
	fputs("# ", f);
	fputs(lead, f);
	if (put_inert(f, text, false) == '\\')
		fputc(' ', f);
	fputc('\n', f);
}
