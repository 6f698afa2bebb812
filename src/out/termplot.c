/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/numfmt.h"
#include "isd/plot.h"
#include "isd/printable.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAXTICKS 32
#define TICKLEN  24

/* Marks for series drawn at cell resolution. */
static const char ascii_marks[] = "*ox#@%&=";
/* (narrow in every terminal: no East Asian ambiguous-width shapes) */
static const char *const unicode_marks[] = {"•", "×", "∘", "+", "#", "@", "%", "="};
#define NMARKS 8

/* One axis: data range in the drawing domain (log10 of the value on a log
 * axis), its ticks and their labels. */
struct axis {
	bool log;
	double lo, hi; /* drawing domain */
	size_t nt;
	double t[MAXTICKS]; /* tick positions, drawing domain */
	char lab[MAXTICKS][TICKLEN];
	int maxlen;
};

/* 1, 2 or 5 times a power of ten, nearest to raw (> 0) on a log scale
 * (Heckbert's "nice numbers", Graphics Gems I). */
static double nice_step(double raw)
{
	double p = pow(10.0, floor(log10(raw)));
	double m = raw / p;
	return (m < 1.5 ? 1.0 : m < 3.0 ? 2.0 : m < 7.0 ? 5.0 : 10.0) * p;
}

static void put_tick(struct axis *a, double pos, double value, double step)
{
	if (a->nt == MAXTICKS)
		return;
	if (fabs(value) < 1e-9 * step)
		value = 0;
	a->t[a->nt] = pos;
	isd_fmt_double(a->lab[a->nt], TICKLEN, value, 6);
	int len = (int)strlen(a->lab[a->nt]);
	if (len > a->maxlen)
		a->maxlen = len;
	++a->nt;
}

/* Ticks for the data range [vlo, vhi] (values, > 0 on a log axis), about
 * `target` of them.  expand: widen the range to the outer ticks (y axis). */
static void make_axis(struct axis *a, bool log, double vlo, double vhi, int target, bool expand)
{
	a->log = log;
	a->nt = 0;
	a->maxlen = 0;
	if (target < 2)
		target = 2;
	if (log) {
		double lo = log10(vlo), hi = log10(vhi);
		if (hi - lo < 1e-12) {
			lo -= 0.5;
			hi += 0.5;
		}
		if (expand && hi - lo >= 1.0) {
			lo = floor(lo + 1e-9);
			hi = ceil(hi - 1e-9);
		}
		a->lo = lo;
		a->hi = hi;
		if (floor(hi + 1e-9) - ceil(lo - 1e-9) >= 1.0) {
			/* decades, every k-th so that about `target` remain */
			double k0 = ceil(lo - 1e-9), k1 = floor(hi + 1e-9);
			double every = ceil((k1 - k0 + 1) / (target + 1));
			for (double k = k0; k <= k1; k += every)
				put_tick(a, k, pow(10.0, k), pow(10.0, k));
			return;
		}
		/* less than a decade: linear ticks, placed logarithmically */
		double l = pow(10.0, lo), h = pow(10.0, hi);
		double step = nice_step((h - l) / target);
		for (double v = ceil(l / step - 1e-9) * step; v <= h * (1 + 1e-9); v += step)
			put_tick(a, log10(v), v, step);
		return;
	}
	double lo = vlo, hi = vhi;
	if (hi - lo <= 1e-12 * fmax(fabs(lo), fabs(hi))) {
		double d = lo != 0 ? fabs(lo) * 0.5 : 1.0;
		lo -= d;
		hi += d;
	}
	double step = nice_step((hi - lo) / target);
	if (expand) {
		lo = floor(lo / step + 1e-9) * step;
		hi = ceil(hi / step - 1e-9) * step;
	}
	a->lo = lo;
	a->hi = hi;
	double first = ceil(lo / step - 1e-9);
	for (double i = first; i * step <= hi + 1e-9 * step; i += 1.0)
		put_tick(a, i * step, i * step, step);
}

/* The drawing-domain value of v, or NAN when it cannot be drawn. */
static double domain(double v, bool log)
{
	if (!isfinite(v) || (log && v <= 0))
		return NAN;
	return log ? log10(v) : v;
}

/* Pixel index of drawing-domain value v on an axis of n pixels (0 at lo). */
static long pixel(const struct axis *a, double v, long n)
{
	long p = lround((v - a->lo) / (a->hi - a->lo) * (double)(n - 1));
	return p < 0 ? 0 : p >= n ? n - 1 : p;
}

/* A cell of the grid: braille dots, a mark (series + 1, 0 none) and the
 * series that drew last (for colour). */
struct cell {
	uint8_t dots;
	uint8_t mark;
	uint8_t owner;
};

struct canvas {
	struct cell *c;
	long pw, ph; /* cells */
	int sx, sy;  /* pixels per cell */
};

/* Braille dot bits by position in the 2x4 cell (Unicode U+2800 block). */
static const uint8_t braille_bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};

/* Set pixel (px, py) (0, 0 top left): a braille dot, or the cell's mark. */
static void plot_pixel(struct canvas *cv, long px, long py, size_t series, bool dots)
{
	struct cell *c = &cv->c[(py / cv->sy) * cv->pw + px / cv->sx];
	if (dots)
		c->dots |= braille_bit[py % cv->sy][px % cv->sx];
	else
		c->mark = (uint8_t)(series % NMARKS + 1);
	c->owner = (uint8_t)series;
}

/* Bresenham's line from (x0, y0) to (x1, y1), both ends included. */
static void plot_line(struct canvas *cv, long x0, long y0, long x1, long y1, size_t series,
                      bool dots)
{
	long dx = labs(x1 - x0), dy = -labs(y1 - y0);
	long stx = x0 < x1 ? 1 : -1, sty = y0 < y1 ? 1 : -1;
	long err = dx + dy;
	for (;;) {
		plot_pixel(cv, x0, y0, series, dots);
		if (x0 == x1 && y0 == y1)
			return;
		long e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			x0 += stx;
		}
		if (e2 <= dx) {
			err += dx;
			y0 += sty;
		}
	}
}

/* A line being assembled: bytes, and the column count in code points. */
struct line {
	char *b;
	size_t len, cap;
	int cols;
	int color; /* the series whose colour is on, -1 none */
};

static void put(struct line *l, const char *s, int cols)
{
	size_t n = strlen(s);
	if (l->len + n < l->cap) {
		memcpy(l->b + l->len, s, n);
		l->len += n;
		l->b[l->len] = 0;
	}
	l->cols += cols;
}

static void put_spaces(struct line *l, int n)
{
	for (; n > 0; --n)
		put(l, " ", 1);
}

/* Append text cut to at most max code points.  Text comes from scripts
 * (titles, column and run names): a control character would move the
 * cursor or start an escape sequence instead of showing, so it is shown
 * as a space, and a byte that is not UTF-8 as '?' (isd_printable_len). */
static void put_clip(struct line *l, const char *s, int max)
{
	for (int cols = 0; *s && cols < max; ++cols) {
		size_t n = isd_printable_len(s);
		if (n == 0) {
			put(l, (unsigned char)*s < 0x20 || *s == 0x7f ? " " : "?", 1);
			++s;
			continue;
		}
		if (l->len + n < l->cap) {
			memcpy(l->b + l->len, s, n);
			l->len += n;
			l->b[l->len] = 0;
		}
		l->cols += 1;
		s += n;
	}
}

/* The columns of text as put_clip shows it. */
static int text_cols(const char *s)
{
	int n = 0;
	for (; *s; ++n) {
		size_t len = isd_printable_len(s);
		s += len ? len : 1;
	}
	return n;
}

/* Print without trailing spaces, then start an empty line. */
static void flush_line(FILE *out, struct line *l)
{
	while (l->len && l->b[l->len - 1] == ' ')
		--l->len;
	fwrite(l->b, 1, l->len, out);
	fputc('\n', out);
	l->len = 0;
	l->cols = 0;
	l->b[0] = 0;
}

/* Switch the ANSI colour to series' (-1: default), emitting only changes. */
static void set_color(struct line *l, bool color, int series)
{
	if (!color || l->color == series)
		return;
	char esc[16];
	if (series < 0)
		snprintf(esc, sizeof esc, "\033[0m");
	else
		snprintf(esc, sizeof esc, "\033[%dm", 31 + series % 6);
	put(l, esc, 0);
	l->color = series;
}

/* Whether series k is drawn in braille dots (else with its mark). */
static bool uses_dots(const struct isd_plot_spec *s, size_t k, bool unicode, bool color)
{
	return unicode && (k == 0 || color || s->nseries == 1) && !s->points;
}

/* Draw every series on the canvas: lines between consecutive drawable
 * points (a gap at a non-finite or, on a log axis, non-positive value),
 * or single points for s->points. */
static void draw_series(struct canvas *cv, const struct isd_plot_spec *s, const struct axis *ax,
                        const struct axis *ay, bool unicode, bool color)
{
	long PW = cv->pw * cv->sx, PH = cv->ph * cv->sy;
	for (size_t k = 0; k < s->nseries; ++k) {
		const struct isd_plot_series *se = &s->series[k];
		bool dots = uses_dots(s, k, unicode, color);
		long px0 = 0, py0 = 0;
		bool have = false;
		for (size_t i = 0; i < se->n; ++i) {
			double x = domain(se->x[i], s->logx), y = domain(se->y[i], s->logy);
			if (isnan(x) || isnan(y)) {
				have = false;
				continue;
			}
			long px = pixel(ax, x, PW), py = PH - 1 - pixel(ay, y, PH);
			if (have && !s->points)
				plot_line(cv, px0, py0, px, py, k, dots);
			else
				plot_pixel(cv, px, py, k, dots);
			px0 = px;
			py0 = py;
			have = true;
		}
	}
}

/* The mark of series k (ASCII or Unicode). */
static void put_mark(struct line *l, size_t k, bool unicode)
{
	if (unicode) {
		put(l, unicode_marks[k % NMARKS], 1);
	} else {
		char m[2] = {ascii_marks[k % NMARKS], 0};
		put(l, m, 1);
	}
}

/* One cell of the canvas: its mark, else its braille dots, else a space. */
static void put_cell(struct line *l, const struct cell *ce, bool unicode, bool color)
{
	if (ce->mark) {
		set_color(l, color, ce->owner);
		put_mark(l, ce->mark - 1u, unicode);
	} else if (ce->dots) {
		char u[4] = {(char)0xE2, (char)(0xA0 | (ce->dots >> 6)),
		             (char)(0x80 | (ce->dots & 0x3F)), 0};
		set_color(l, color, ce->owner);
		put(l, u, 1);
	} else {
		set_color(l, color, -1);
		put(l, " ", 1);
	}
}

/* The legend: each series' dots or mark and its name. */
static void put_legend(struct line *l, const struct isd_plot_spec *s, int margin, int width,
                       bool unicode, bool color)
{
	put_spaces(l, margin);
	for (size_t k = 0; k < s->nseries && l->cols < width; ++k) {
		if (k)
			put_spaces(l, 3);
		set_color(l, color, (int)k);
		if (uses_dots(s, k, unicode, color))
			put(l, "⠒⠒", 2);
		else
			put_mark(l, k, unicode);
		set_color(l, color, -1);
		put(l, " ", 1);
		put_clip(l, s->series[k].name, width - l->cols > 0 ? width - l->cols : 0);
	}
}

/* The range of the drawable points (lo > hi when there is none). */
static void data_range(const struct isd_plot_spec *s, double *xlo, double *xhi, double *ylo,
                       double *yhi)
{
	*xlo = *ylo = INFINITY;
	*xhi = *yhi = -INFINITY;
	for (size_t k = 0; k < s->nseries; ++k)
		for (size_t i = 0; i < s->series[k].n; ++i) {
			double x = s->series[k].x[i], y = s->series[k].y[i];
			if (isnan(domain(x, s->logx)) || isnan(domain(y, s->logy)))
				continue;
			*xlo = fmin(*xlo, x);
			*xhi = fmax(*xhi, x);
			*ylo = fmin(*ylo, y);
			*yhi = fmax(*yhi, y);
		}
}

enum isd_status isd_plot_term(const struct isd_plot_spec *s, FILE *out, int width, int height,
                              bool unicode, bool color, struct isd_diag *dg)
{
	if (width < 30 || height < 8)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "a terminal plot needs at least 30 columns and 8 lines (got %d x %d)",
		        width, height);
	if (width > 4000 || height > 4000)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "a terminal plot of %d x %d characters is too large", width,
		                  height);
	color = color && unicode;
	double xlo, xhi, ylo, yhi;
	data_range(s, &xlo, &xhi, &ylo, &yhi);
	if (!(xlo <= xhi))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "nothing to draw: the plot has no finite%s points",
		                  s->logx || s->logy ? " positive" : "");

	bool legend = s->nseries > 1;
	int fixed = (s->title ? 1 : 0) + (s->ylabel ? 1 : 0) + 2 + (s->xlabel ? 1 : 0) + legend;
	long ph = height - fixed;
	struct axis ax, ay;
	make_axis(&ay, s->logy, ylo, yhi, (int)(ph / 3), true);
	make_axis(&ax, s->logx, xlo, xhi, (width - 10) / 10, false);
	int margin = ay.maxlen + 2;
	int rpad = ax.maxlen / 2;
	long pw = width - margin - rpad;
	if (ph < 3 || pw < 10)
		return isd_errorf(
		        dg, ISD_LOC_NONE, ISD_E_ARG,
		        "a terminal plot of %d x %d characters leaves no room for the curve", width,
		        height);

	struct canvas cv = {NULL, pw, ph, unicode ? 2 : 1, unicode ? 4 : 1};
	cv.c = calloc((size_t)(pw * ph), sizeof *cv.c);
	struct line l = {NULL, 0, (size_t)width * 16 + 64, 0, -1};
	l.b = malloc(l.cap);
	if (!cv.c || !l.b) {
		free(cv.c);
		free(l.b);
		return isd_error_nomem(dg, ISD_LOC_NONE);
	}
	l.b[0] = 0;
	long PW = pw * cv.sx, PH = ph * cv.sy;
	draw_series(&cv, s, &ax, &ay, unicode, color);

	/* tick rows and columns in cells */
	long trow[MAXTICKS], tcol[MAXTICKS];
	for (size_t i = 0; i < ay.nt; ++i)
		trow[i] = (PH - 1 - pixel(&ay, ay.t[i], PH)) / cv.sy;
	for (size_t i = 0; i < ax.nt; ++i)
		tcol[i] = pixel(&ax, ax.t[i], PW) / cv.sx;

	if (s->title) {
		int tl = text_cols(s->title);
		int pad = margin + ((int)pw - tl) / 2;
		if (pad < 0 || pad + tl > width)
			pad = 0;
		put_spaces(&l, pad);
		put_clip(&l, s->title, width - pad);
		flush_line(out, &l);
	}
	if (s->ylabel) {
		put_clip(&l, s->ylabel, width);
		flush_line(out, &l);
	}
	for (long r = 0; r < ph; ++r) {
		const char *lab = NULL;
		for (size_t i = 0; i < ay.nt; ++i)
			if (trow[i] == r)
				lab = ay.lab[i];
		char head[TICKLEN + 4];
		snprintf(head, sizeof head, "%*s ", ay.maxlen, lab ? lab : "");
		put(&l, head, ay.maxlen + 1);
		put(&l, unicode ? (lab ? "┤" : "│") : (lab ? "+" : "|"), 1);
		for (long c = 0; c < pw; ++c)
			put_cell(&l, &cv.c[r * pw + c], unicode, color);
		set_color(&l, color, -1);
		flush_line(out, &l);
	}
	/* x axis */
	put_spaces(&l, margin - 1);
	put(&l, unicode ? "└" : "+", 1);
	for (long c = 0; c < pw; ++c) {
		bool tick = false;
		for (size_t i = 0; i < ax.nt; ++i)
			tick = tick || tcol[i] == c;
		put(&l, unicode ? (tick ? "┬" : "─") : (tick ? "+" : "-"), 1);
	}
	flush_line(out, &l);
	/* x tick labels, centred under their ticks, skipped where they would collide */
	int end = -1;
	for (size_t i = 0; i < ax.nt; ++i) {
		int len = (int)strlen(ax.lab[i]);
		int start = margin + (int)tcol[i] - len / 2;
		if (start <= end + 1 || start + len > width)
			continue;
		put_spaces(&l, start - l.cols);
		put(&l, ax.lab[i], len);
		end = start + len - 1;
	}
	flush_line(out, &l);
	if (s->xlabel) {
		int xl = text_cols(s->xlabel);
		int right = margin + (int)pw;
		put_spaces(&l, xl < right ? right - xl : 0);
		put_clip(&l, s->xlabel, width);
		flush_line(out, &l);
	}
	if (legend) {
		put_legend(&l, s, margin, width, unicode, color);
		flush_line(out, &l);
	}
	free(cv.c);
	free(l.b);
	return ISD_OK;
}
