/* SPDX-License-Identifier: GPL-3.0-or-later */
/* numdiff — compare two text files, numbers to a tolerance, text exactly.
 *
 *   numdiff [-r RTOL] [-a ATOL] EXPECTED ACTUAL
 *
 * Both files are split into tokens:
 *   - a number is what strtod() reads in decimal notation (sign, digits,
 *     fraction, exponent; inf, infinity, nan), standing alone: the byte
 *     before it and the byte after it are not letters, digits, '_', '.' or
 *     UTF-8 bytes, so `J1`, `x1e5`, `0x1f`, `information` and `1.2.3` are
 *     text, while `[1,` is '[' 1 ',';
 *   - a newline;
 *   - text: a run of other bytes up to whitespace or a number.
 * Two numbers are equal when |actual - expected| <= max(RTOL*|expected|, ATOL)
 * (defaults 1e-6 and 1e-12); inf equals only the same inf, nan only nan.
 * Text tokens must match byte for byte and newlines must match one for one.
 *
 * Whitespace: a run of spaces or tabs compares equal to any other run, so a
 * table whose columns move when a number gets wider still matches; leading
 * and trailing whitespace on a line is ignored.  Whether there is whitespace
 * between two tokens of a line still matters ("[1, 2]" differs from
 * "[1,2]", "1 2" from "12").  A missing newline at the end of a file is
 * ignored.
 *
 * Exit status: 0 same, 1 different (the first difference is reported on
 * stdout with both line numbers and tokens), 2 bad usage or unreadable file.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum tok_kind {
	TOK_TEXT,
	TOK_NUM,
	TOK_NL,
	TOK_EOF,
};

struct tok {
	enum tok_kind kind;
	const char *p; /* token text (not NUL-terminated) */
	size_t n;      /* its length in bytes */
	double v;      /* value of a TOK_NUM */
	long line;     /* 1-based line of the token */
	bool first;    /* first token of its line */
	bool space;    /* whitespace between the previous token and this one */
};

struct scan {
	const char *s; /* whole file, NUL-terminated */
	size_t len;    /* bytes, without the terminator */
	size_t pos;    /* next byte */
	long line;     /* current line */
	bool first;    /* nothing but whitespace read on this line yet */
	bool last_nl;  /* the previous token was a newline (or none yet) */
};

/* Bytes that glue a number into a word: letters, digits, '_', '.' and any
 * byte of a UTF-8 sequence (µ, ‖). */
static bool word_byte(unsigned char c)
{
	return isalnum(c) || c == '_' || c == '.' || c >= 0x80;
}

static bool blank(unsigned char c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

static bool prefix_ci(const char *s, size_t avail, const char *word)
{
	size_t n = strlen(word);
	if (avail < n)
		return false;
	for (size_t i = 0; i < n; i++)
		if (tolower((unsigned char)s[i]) != word[i])
			return false;
	return true;
}

/* Length of the decimal number that starts at s (avail bytes), 0 if none:
 * [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits], or
 * [+-] (infinity | inf | nan), case-insensitive.  A '.' directly followed
 * by another '.' is not part of the number (ranges "1..3"). */
static size_t number_len(const char *s, size_t avail)
{
	size_t i = 0, digits = 0;

	if (i < avail && (s[i] == '+' || s[i] == '-'))
		i++;
	if (prefix_ci(s + i, avail - i, "infinity"))
		return i + 8;
	if (prefix_ci(s + i, avail - i, "inf") || prefix_ci(s + i, avail - i, "nan"))
		return i + 3;
	while (i < avail && isdigit((unsigned char)s[i]))
		i++, digits++;
	if (i < avail && s[i] == '.' && !(i + 1 < avail && s[i + 1] == '.')) {
		i++;
		while (i < avail && isdigit((unsigned char)s[i]))
			i++, digits++;
	}
	if (digits == 0)
		return 0;
	if (i < avail && (s[i] == 'e' || s[i] == 'E')) {
		size_t j = i + 1;
		if (j < avail && (s[j] == '+' || s[j] == '-'))
			j++;
		if (j < avail && isdigit((unsigned char)s[j])) {
			while (j < avail && isdigit((unsigned char)s[j]))
				j++;
			i = j;
		}
	}
	return i;
}

/* Length of the standalone number at sc->pos (see the file comment), or 0. */
static size_t number_here(const struct scan *sc)
{
	size_t pos = sc->pos, n;

	if (pos > 0 && word_byte((unsigned char)sc->s[pos - 1]))
		return 0;
	n = number_len(sc->s + pos, sc->len - pos);
	if (n == 0 || (pos + n < sc->len && word_byte((unsigned char)sc->s[pos + n])))
		return 0;
	return n;
}

/* Read the next token of sc into *t.  The token points into sc->s. */
static void next_tok(struct scan *sc, struct tok *t)
{
	size_t start, n;

	t->space = false;
	while (sc->pos < sc->len && blank((unsigned char)sc->s[sc->pos])) {
		sc->pos++;
		t->space = true;
	}
	t->line = sc->line;
	t->first = sc->first;
	t->p = sc->s + sc->pos;
	t->n = 0;
	if (sc->pos >= sc->len) {
		/* A last line without its newline still ends with one. */
		if (!sc->last_nl) {
			t->kind = TOK_NL;
			sc->last_nl = true;
		} else {
			t->kind = TOK_EOF;
		}
		return;
	}
	start = sc->pos;
	if (sc->s[start] == '\n') {
		t->kind = TOK_NL;
		t->n = 1;
		sc->pos++;
		sc->line++;
		sc->first = true;
		sc->last_nl = true;
		return;
	}
	sc->first = false;
	sc->last_nl = false;
	n = number_here(sc);
	if (n > 0) {
		t->kind = TOK_NUM;
		t->n = n;
		/* The grammar above is a prefix of what strtod accepts; the bytes
		 * it may read beyond it ("1." of "1..3") do not change the value. */
		t->v = strtod(sc->s + start, NULL);
		sc->pos += n;
		return;
	}
	t->kind = TOK_TEXT;
	do
		sc->pos++;
	while (sc->pos < sc->len && sc->s[sc->pos] != '\n' &&
	       !blank((unsigned char)sc->s[sc->pos]) && number_here(sc) == 0);
	t->n = sc->pos - start;
}

/* Read the whole of file `path` into a NUL-terminated heap buffer (*len
 * bytes before the terminator).  Returns NULL, with a message on stderr,
 * when it cannot be read.  The caller frees the buffer. */
static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	char *buf = NULL;
	size_t cap = 0, n = 0;

	if (!f) {
		fprintf(stderr, "numdiff: %s: %s\n", path, strerror(errno));
		return NULL;
	}
	for (;;) {
		if (cap - n < 4096 + 1) {
			size_t ncap = cap ? 2 * cap : 8192;
			char *nbuf = realloc(buf, ncap);
			if (!nbuf) {
				fprintf(stderr, "numdiff: %s: out of memory\n", path);
				goto fail;
			}
			buf = nbuf;
			cap = ncap;
		}
		size_t got = fread(buf + n, 1, cap - n - 1, f);
		n += got;
		if (got == 0)
			break;
	}
	if (ferror(f)) {
		fprintf(stderr, "numdiff: %s: read error\n", path);
		goto fail;
	}
	fclose(f);
	buf[n] = '\0';
	*len = n;
	return buf;
fail:
	fclose(f);
	free(buf);
	return NULL;
}

static void print_tok(const char *label, const struct tok *t)
{
	printf("  %s ", label);
	switch (t->kind) {
	case TOK_NL: printf("end of line"); break;
	case TOK_EOF: printf("end of file"); break;
	default: printf("'%.*s'", (int)t->n, t->p); break;
	}
	putchar('\n');
}

/* Whether expected token e and actual token a are equal (see the file
 * comment); on a numeric mismatch *why says by how much. */
static bool same_tok(const struct tok *e, const struct tok *a, double rtol, double atol, char *why,
                     size_t whylen)
{
	why[0] = '\0';
	if (e->kind != a->kind)
		return false;
	if (e->kind == TOK_TEXT)
		return e->n == a->n && memcmp(e->p, a->p, e->n) == 0;
	if (e->kind != TOK_NUM)
		return true;
	if (isnan(e->v) || isnan(a->v))
		return isnan(e->v) && isnan(a->v);
	if (isinf(e->v) || isinf(a->v))
		return e->v == a->v;
	double diff = fabs(a->v - e->v), tol = fmax(rtol * fabs(e->v), atol);
	if (diff <= tol)
		return true;
	snprintf(why, whylen, "|difference| %.3g > tolerance %.3g (rtol %g, atol %g)", diff, tol,
	         rtol, atol);
	return false;
}

/* Compare the two buffers token by token; prints the first difference.
 * Returns 0 when they are the same, 1 otherwise. */
static int compare(const char *epath, struct scan *es, const char *apath, struct scan *as,
                   double rtol, double atol)
{
	struct tok e, a;
	char why[160];

	do {
		next_tok(es, &e);
		next_tok(as, &a);
		bool ok = same_tok(&e, &a, rtol, atol, why, sizeof why);
		if (ok && e.kind != TOK_NL && e.kind != TOK_EOF && !e.first && !a.first &&
		    e.space != a.space) {
			ok = false;
			snprintf(why, sizeof why,
			         "whitespace before the token: expected %s, got %s",
			         e.space ? "some" : "none", a.space ? "some" : "none");
		}
		if (!ok) {
			printf("numdiff: %s:%ld and %s:%ld differ:\n", epath, e.line, apath,
			       a.line);
			print_tok("expected", &e);
			print_tok("actual  ", &a);
			if (why[0])
				printf("  %s\n", why);
			return 1;
		}
	} while (e.kind != TOK_EOF);
	return 0;
}

/* Parse a tolerance option: a finite number >= 0 written in full. */
static bool parse_tol(const char *s, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (errno || end == s || *end || !isfinite(v) || v < 0)
		return false;
	*out = v;
	return true;
}

static int usage(void)
{
	fputs("usage: numdiff [-r RTOL] [-a ATOL] EXPECTED ACTUAL\n"
	      "Numbers equal within max(RTOL*|expected|, ATOL) (defaults 1e-6, 1e-12);\n"
	      "other text exactly; runs of spaces and tabs compare equal.\n"
	      "Exit status: 0 same, 1 different, 2 usage or I/O error.\n",
	      stderr);
	return 2;
}

int main(int argc, char **argv)
{
	double rtol = 1e-6, atol = 1e-12;
	int c, rc = 2;

	while ((c = getopt(argc, argv, "r:a:h")) != -1) {
		switch (c) {
		case 'r':
			if (!parse_tol(optarg, &rtol))
				return usage();
			break;
		case 'a':
			if (!parse_tol(optarg, &atol))
				return usage();
			break;
		default: return usage();
		}
	}
	if (argc - optind != 2)
		return usage();

	const char *epath = argv[optind], *apath = argv[optind + 1];
	size_t elen, alen;
	char *ebuf = slurp(epath, &elen);
	char *abuf = ebuf ? slurp(apath, &alen) : NULL;
	if (ebuf && abuf) {
		struct scan es = {
		        .s = ebuf, .len = elen, .line = 1, .first = true, .last_nl = true};
		struct scan as = {
		        .s = abuf, .len = alen, .line = 1, .first = true, .last_nl = true};
		rc = compare(epath, &es, apath, &as, rtol, atol);
	}
	free(ebuf);
	free(abuf);
	return rc;
}
