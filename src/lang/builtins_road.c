/* SPDX-License-Identifier: GPL-3.0-or-later
 * Road builtins: step, bump, sine, sines, humps, iso8608, profile; roads
 * add, subtract and scale with the arithmetic operators.  A road is in
 * space (height against distance) unless its units say time: step(h, at =
 * 2 s), bump(h, 0.5 s), sine(a, 2 Hz). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "angle_note.h"
#include "builtins.h"
#include "choice.h"
#include "isd/road.h"
#include "model_road.h"
#include "model_table.h"

static const struct isd_dim dim_len = ISD_DIM_LENGTH;
static const struct isd_dim dim_time = ISD_DIM_TIME;
static const struct isd_dim dim_tfreq = ISD_DIM_FREQ;         /* Hz, rad/s */
static const struct isd_dim dim_sfreq = ISD_DIM_SPATIAL_FREQ; /* cycle/m */

static enum isd_status wrap(struct isd_ctx *cx, const struct isd_call *c, enum isd_status st,
                            struct isd_road *r, struct isd_value *out)
{
	if (st != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_road(r, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* A position or duration: metres (space) or seconds (time). */
static enum isd_status where(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                             enum isd_road_domain *dom, double *x)
{
	char d[64];
	struct isd_value v = c->args[i];
	if (v.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be a length or a time, got %s",
		                     isd_val_a_type_name(v));
	if (isd_dim_compatible(v.u.q.dim, dim_len))
		*dom = ISD_ROAD_SPACE;
	else if (isd_dim_compatible(v.u.q.dim, dim_time))
		*dom = ISD_ROAD_TIME;
	else
		return isd_arg_error(cx, c, i, ISD_E_DIM, "must be a length (a road in space) or a time, got %s",
		                     isd_dim_describe(v.u.q.dim, d, sizeof d));
	*x = v.u.q.x;
	return ISD_OK;
}

static enum isd_status bi_step(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	double h, at = 0;
	enum isd_road_domain dom = ISD_ROAD_SPACE;
	enum isd_status st = isd_arg_num(cx, c, 0, dim_len, &h);
	if (st == ISD_OK && c->present[1])
		st = where(cx, c, 1, &dom, &at);
	if (st != ISD_OK)
		return st;
	struct isd_road *r = NULL;
	st = isd_road_step(h, at, dom, &r, cx->dg);
	return wrap(cx, c, st, r, out);
}

static enum isd_status bi_bump(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	double h, len, at = 0;
	enum isd_road_domain dom = ISD_ROAD_SPACE, dom_at = ISD_ROAD_SPACE;
	enum isd_status st = isd_arg_num(cx, c, 0, dim_len, &h);
	if (st == ISD_OK)
		st = where(cx, c, 1, &dom, &len);
	if (st == ISD_OK && c->present[2]) {
		st = where(cx, c, 2, &dom_at, &at);
		if (st == ISD_OK && dom_at != dom)
			st = isd_arg_error(cx, c, 2, ISD_E_DIM, "must be a %s like the length",
			                   dom == ISD_ROAD_SPACE ? "distance" : "time");
	}
	if (st != ISD_OK)
		return st;
	struct isd_road *r = NULL;
	st = isd_road_bump(h, len, at, dom, &r, cx->dg);
	return wrap(cx, c, st, r, out);
}

/* A frequency in time (Hz, rad/s), in space (cycle/m), or a wavelength. */
static enum isd_status frequency(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                 struct isd_value v, enum isd_road_domain *dom, double *f,
                                 bool *wavelength)
{
	char d[64];
	*wavelength = false;
	if (v.kind != ISD_V_NUM)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be a frequency or a wavelength, got %s",
		                     isd_val_a_type_name(v));
	if (isd_dim_compatible(v.u.q.dim, dim_tfreq)) {
		isd_angle_note_arg(cx, c, i, v, dim_tfreq);
		*dom = ISD_ROAD_TIME;
		*f = v.u.q.x / (2 * M_PI); /* rad/s in SI: cycles per second */
	} else if (isd_dim_compatible(v.u.q.dim, dim_sfreq)) {
		isd_angle_note_arg(cx, c, i, v, dim_sfreq);
		*dom = ISD_ROAD_SPACE;
		*f = v.u.q.x / (2 * M_PI); /* rad/m in SI: cycles per metre */
	} else if (isd_dim_compatible(v.u.q.dim, dim_len)) {
		*dom = ISD_ROAD_SPACE;
		*f = v.u.q.x;
		*wavelength = true;
	} else {
		return isd_arg_error(cx, c, i, ISD_E_DIM,
		                     "must be a frequency in Hz (time), in cycle/m (space) or a wavelength in m, got %s",
		                     isd_dim_describe(v.u.q.dim, d, sizeof d));
	}
	if (!(*f > 0) || !isfinite(*f))
		return isd_arg_error(cx, c, i, ISD_E_ARG, "must be positive and finite");
	return ISD_OK;
}

static enum isd_status bi_sine(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	double amp = 0, f = 0;
	enum isd_road_domain dom = ISD_ROAD_SPACE;
	bool wl = false;
	enum isd_status st = isd_arg_num(cx, c, 0, dim_len, &amp);
	if (st == ISD_OK)
		st = frequency(cx, c, 1, c->args[1], &dom, &f, &wl);
	if (st != ISD_OK)
		return st;
	struct isd_road *r = NULL;
	st = wl ? isd_road_sine_wavelength(amp, f, &r, cx->dg) : isd_road_sine(amp, f, dom, &r, cx->dg);
	return wrap(cx, c, st, r, out);
}

static enum isd_status bi_sines(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	enum isd_status st;
	for (size_t i = 0; i < 2; ++i)
		if ((st = isd_arg_type(cx, c, i, ISD_V_LIST, "list")) != ISD_OK)
			return st;
	const struct isd_list *la = (const struct isd_list *)c->args[0].u.o;
	const struct isd_list *lf = (const struct isd_list *)c->args[1].u.o;
	const struct isd_list *lp = NULL;
	if (c->present[2]) {
		if ((st = isd_arg_type(cx, c, 2, ISD_V_LIST, "list")) != ISD_OK)
			return st;
		lp = (const struct isd_list *)c->args[2].u.o;
	}
	size_t n = la->n;
	if (n == 0 || lf->n != n || (lp && lp->n != n)) {
		char phase[32] = "";
		if (lp)
			snprintf(phase, sizeof phase, ", %zu", lp->n);
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
		                  "sines(): 'amp', 'freq' (and 'phase') must be non-empty lists of one length, "
		                  "got lengths %zu, %zu%s", n, lf->n, phase);
	}
	double *buf = malloc(3 * n * sizeof *buf);
	if (!buf)
		return isd_err_nomem(cx, c->loc);
	double *amp = buf, *f = buf + n, *ph = buf + 2 * n;
	enum isd_road_domain dom = ISD_ROAD_SPACE, d0 = ISD_ROAD_SPACE;
	char dn[64];
	st = ISD_OK;
	for (size_t i = 0; i < n && st == ISD_OK; ++i) {
		bool wl;
		if (la->v[i].kind != ISD_V_NUM || !isd_dim_compatible(la->v[i].u.q.dim, dim_len))
			st = isd_arg_error(cx, c, 0, ISD_E_DIM, "must hold lengths (amplitudes)");
		else if ((st = frequency(cx, c, 1, lf->v[i], &dom, &f[i], &wl)) == ISD_OK) {
			if (wl)
				f[i] = 1 / f[i];
			if (i == 0)
				d0 = dom;
			else if (dom != d0)
				st = isd_arg_error(cx, c, 1, ISD_E_DIM, "mixes frequencies in time and in space");
			amp[i] = la->v[i].u.q.x;
			ph[i] = 0;
			if (lp) {
				if (lp->v[i].kind != ISD_V_NUM || !isd_dim_is_none(lp->v[i].u.q.dim))
					st = isd_arg_error(cx, c, 2, ISD_E_DIM, "must hold angles, got %s",
					                   lp->v[i].kind == ISD_V_NUM
					                           ? isd_dim_describe(lp->v[i].u.q.dim, dn, sizeof dn)
					                           : isd_val_type_name(lp->v[i]));
				else
					ph[i] = lp->v[i].u.q.x;
			}
		}
	}
	struct isd_road *r = NULL;
	if (st == ISD_OK)
		st = isd_road_sines(amp, f, ph, n, d0, &r, cx->dg);
	free(buf);
	return wrap(cx, c, st, r, out);
}

static enum isd_status bi_humps(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	double A, l1, l2, L = 0, at = 0;
	long count = 1;
	enum isd_status st;
	if ((st = isd_arg_num(cx, c, 0, dim_len, &A)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, 1, dim_len, &l1)) != ISD_OK ||
	    (st = isd_arg_num(cx, c, 2, dim_len, &l2)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 3, dim_len, 0, &L)) != ISD_OK ||
	    (c->present[4] && (st = isd_arg_count(cx, c, 4, 1, 1000000, &count)) != ISD_OK) ||
	    (st = isd_arg_num_or(cx, c, 5, dim_len, 0, &at)) != ISD_OK)
		return st;
	struct isd_road *r = NULL;
	st = isd_road_humps(A, l1, l2, L, count, at, &r, cx->dg);
	return wrap(cx, c, st, r, out);
}

/* class (argument i): one of options.c's letters, as the library reads it. */
static enum isd_status road_class_arg(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                      const char **cls)
{
	size_t k;
	enum isd_status st = isd_arg_choice(cx, c, i, &k);
	if (st == ISD_OK)
		*cls = isd_option_find(c->bi->name, c->params[i])->choices[k].value;
	return st;
}

static enum isd_status bi_iso8608(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const char *cls = "C";
	long seed = 1, count = 200;
	double nmin = 0.011 * 2 * M_PI, nmax = 2.83 * 2 * M_PI; /* rad/m in SI */
	enum isd_status st;
	if ((c->present[0] && (st = road_class_arg(cx, c, 0, &cls)) != ISD_OK) ||
	    (c->present[1] && (st = isd_arg_count(cx, c, 1, 0, 4294967295L, &seed)) != ISD_OK) ||
	    (st = isd_arg_num_or(cx, c, 2, dim_sfreq, nmin, &nmin)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 3, dim_sfreq, nmax, &nmax)) != ISD_OK ||
	    (c->present[4] && (st = isd_arg_count(cx, c, 4, 1, ISD_ROAD_MAXTERMS, &count)) != ISD_OK))
		return st;
	struct isd_road *r = NULL;
	st = isd_road_iso8608(cls, (uint64_t)seed, nmin / (2 * M_PI), nmax / (2 * M_PI), (size_t)count, &r,
	                      cx->dg);
	return wrap(cx, c, st, r, out);
}

static enum isd_status bi_profile(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	/* in options.c's order: "hold", "zero" */
	static const enum isd_road_outside outsides[] = {ISD_ROAD_HOLD, ISD_ROAD_ZERO};
	const char *path;
	size_t outside = 0;
	enum isd_status st = isd_arg_str(cx, c, 0, &path);
	if (st == ISD_OK && c->present[1])
		st = isd_arg_choice(cx, c, 1, &outside);
	if (st != ISD_OK)
		return st;
	enum isd_road_outside o = outsides[outside];
	struct isd_road *r = NULL;
	st = isd_road_profile_read(path, o, &r, cx->dg);
	if (st == ISD_E_IO && cx->dg->loc.src == ISD_SRC_NONE) {
		cx->dg->loc = c->locs[0];
		cx->dg->caret = c->locs[0].off;
	}
	return wrap(cx, c, st, r, out);
}

/* sample(road, speed, duration, dt): the road as a table of t [s], the
 * distance x [m] and the height z [m] under the front wheel. */
static enum isd_status bi_sample(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_road *r = isd_val_model_as(c->args[0], &isd_type_road);
	if (!r)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a road in space (step, bump, sine, ...), got %s",
		                     isd_val_a_type_name(c->args[0]));
	double V, T, dt;
	enum isd_status st;
	if ((st = isd_arg_num_or(cx, c, 1, isd_dim_make(0, 1, -1, 0, 0), 10, &V)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 2, dim_time, 10, &T)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 3, dim_time, 1e-3, &dt)) != ISD_OK)
		return st;
	if (!(V > 0) || !(T > 0) || !(dt > 0) || !isfinite(V) || !isfinite(T) || !isfinite(dt))
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG, "sample(): speed, duration and dt must be positive");
	double nf = floor(T / dt + 1e-9) + 1;
	if (nf > 10000000)
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG, "sample(): %.0f samples, more than the limit of 10000000", nf);
	if ((st = isd_ctx_charge(cx, nf / 1000, c->loc)) != ISD_OK)
		return st;
	size_t n = (size_t)nf;
	struct isd_table *t = isd_table_new(n);
	double *tc = t ? isd_table_add_num(t, "t", dim_time, NULL, 1) : NULL;
	double *xc = tc ? isd_table_add_num(t, "x", dim_len, NULL, 1) : NULL;
	double *zc = xc ? isd_table_add_num(t, "z", dim_len, NULL, 1) : NULL;
	if (!zc) {
		isd_table_free(t);
		return isd_err_nomem(cx, c->loc);
	}
	for (size_t i = 0; i < n; ++i) {
		tc[i] = (double)i * dt;
		xc[i] = V * tc[i];
		zc[i] = isd_road_height(r, V, tc[i]);
	}
	return isd_val_table(t, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_tracks(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_road *l = isd_val_model_as(c->args[0], &isd_type_road);
	struct isd_road *r = isd_val_model_as(c->args[1], &isd_type_road);
	if (!l || !r)
		return isd_arg_error(cx, c, l ? 1 : 0, ISD_E_TYPE, "must be a road in space (step, bump, sine, ...), got %s",
		                     isd_val_a_type_name(c->args[l ? 1 : 0]));
	struct isd_tracks t;
	enum isd_status st = isd_tracks_init(&t, l, r, cx->dg);
	if (st != ISD_OK)
		return st;
	return isd_val_tracks(&t, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* iso8608_tracks(class, seed, coherence, n_min, n_max, count): a left and
 * right pair of ISO 8608 roads whose cross-spectrum is coherence times the
 * PSD (0: independent, 1: one road under both). */
static enum isd_status bi_iso_tracks(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const char *cls = "C";
	long seed = 1, count = 200;
	double rho = 0, nmin = 0.011 * 2 * M_PI, nmax = 2.83 * 2 * M_PI;
	enum isd_status st;
	if ((c->present[0] && (st = road_class_arg(cx, c, 0, &cls)) != ISD_OK) ||
	    (c->present[1] && (st = isd_arg_count(cx, c, 1, 0, 4294967295L, &seed)) != ISD_OK) ||
	    (st = isd_arg_num_or(cx, c, 2, ISD_DIM_NONE, 0, &rho)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 3, dim_sfreq, nmin, &nmin)) != ISD_OK ||
	    (st = isd_arg_num_or(cx, c, 4, dim_sfreq, nmax, &nmax)) != ISD_OK ||
	    (c->present[5] && (st = isd_arg_count(cx, c, 5, 1, ISD_ROAD_MAXTERMS, &count)) != ISD_OK))
		return st;
	double gd = isd_road_iso8608_class_gd(cls);
	if (!(rho >= -1 && rho <= 1))
		return isd_arg_error(cx, c, 2, ISD_E_ARG, "must be between -1 and 1, got %g", rho);
	struct isd_tracks t;
	st = isd_tracks_iso8608(gd, (uint64_t)seed, nmin / (2 * M_PI), nmax / (2 * M_PI), (size_t)count, rho, &t,
	                        cx->dg);
	if (st != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_tracks(&t, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static const char *const p_tracks[] = {"left", "right", NULL};
static const char *const p_iso_tracks[] = {"class", "seed", "coherence", "n_min", "n_max", "count", NULL};
static const char *const p_step[] = {"h", "at", NULL};
static const char *const p_sample[] = {"road", "speed", "duration", "dt", NULL};
static const char *const p_bump[] = {"h", "length", "at", NULL};
static const char *const p_sine[] = {"amp", "freq", NULL};
static const char *const p_sines[] = {"amp", "freq", "phase", NULL};
static const char *const p_humps[] = {"height", "width", "gap", "spacing", "count", "at", NULL};
static const char *const p_iso[] = {"class", "seed", "n_min", "n_max", "count", NULL};
static const char *const p_profile[] = {"file", "outside", NULL};

const struct isd_builtin isd_builtins_road[] = {
        {"step", p_step, 1, false, bi_step, "step(h, at = 0 m)",
         "A step of height h at distance `at` (or at a time: at = 2 s).", "step(10 cm)", "roads"},
        {"bump", p_bump, 2, false, bi_bump, "bump(h, length, at = 0 m)",
         "A cosine bump z = h/2 (1 - cos(2 pi x / length)) over `length` from `at`:\n"
         "height and slope continuous, curvature jumping at its ends.  length and\n"
         "at in m (a road in space) or in s (in time).",
         "bump(5 cm, 1 m)", "roads"},
        {"sine", p_sine, 2, false, bi_sine, "sine(amp, freq)",
         "amp sin(2 pi f x): freq in Hz (or rad/s) gives a road in time, in\n"
         "cycle/m a road in space; a length is the wavelength.",
         "sine(1 cm, 2 Hz)", "roads"},
        {"sines", p_sines, 2, false, bi_sines, "sines(amp = [...], freq = [...], phase = [...])",
         "A sum of sinusoids amp[i] sin(2 pi f[i] x + phase[i]), all in time or all\n"
         "in space (as sine()); phases in rad or deg, default 0.",
         "sines(amp = [1 cm, 5 mm], freq = [1 Hz, 3 Hz])", "roads"},
        {"humps", p_humps, 3, false, bi_humps,
         "humps(height, width, gap, spacing = 0 m, count = 1, at = 0 m)",
         "Consecutive speed-control humps (the ISD full-vehicle paper, section 3):\n"
         "sets of `count` rectangular humps of `height` and `width` with `gap` of\n"
         "flat road between them, each set followed by `spacing` of flat road.\n"
         "Heights jump at every edge (the integrator restarts there).",
         "humps(5 cm, 0.5 m, 0.5 m, spacing = 6 m)", "roads"},
        {"iso8608", p_iso, 0, false, bi_iso8608,
         "iso8608(class = \"C\", seed = 1, n_min = 0.011 cycle/m, n_max = 2.83 cycle/m, count = "
         "200)",
         "An ISO 8608 random road of class \"A\" to \"H\" (geometric mean Gd(n0) of the\n"
         "class, n0 = 0.1 cycle/m, one-sided PSD Gd(n0) (n/n0)^-2) by harmonic\n"
         "superposition of `count` cosines over [n_min, n_max] with random phases;\n"
         "the same seed gives the same road everywhere.",
         "iso8608(class = \"B\", seed = 7)", "roads"},
        {"profile", p_profile, 1, false, bi_profile, "profile(file, outside = \"hold\")",
         "A measured road from a CSV file, linearly interpolated; outside its\n"
         "range the end heights are held, or 0 with outside = \"zero\".  Without a\n"
         "header, distance,height lines in metres.  A header as export() writes\n"
         "it (\"x [mm],z [mm]\", # comments allowed) gives each column's unit,\n"
         "converted to SI (a plain name: metres); the height is the last column,\n"
         "the position the first other length column (a distance), else the first\n"
         "time column (a time road): so export(sample(road), f) reads back.\n"
         "A bad line or unit is an error naming the line, column and unit.",
         "export(table({x: [0, 10] m, z: [0, 1] cm}), \"road.csv\"); profile(\"road.csv\")",
         "roads"},
        {"tracks", p_tracks, 2, false, bi_tracks, "tracks(left, right)",
         "Two roads, one under each side of a full car.", "tracks(bump(5 cm, 1 m), step(0 m))",
         "roads"},
        {"iso8608_tracks", p_iso_tracks, 0, false, bi_iso_tracks,
         "iso8608_tracks(class = \"C\", seed = 1, coherence = 0, n_min, n_max, count = 200)",
         "A left and right pair of ISO 8608 roads: the right is coherence times the\n"
         "left plus sqrt(1 - coherence^2) times an independent road of the same\n"
         "class, so their cross-spectrum is coherence times the PSD (a frequency-\n"
         "independent coherence; 0: independent, 1: one road under both).",
         "iso8608_tracks(class = \"B\", coherence = 0.5)", "roads"},
        {"sample", p_sample, 1, false, bi_sample,
         "sample(road, speed = 10 m/s, duration = 10 s, dt = 1 ms)",
         "The road under the front wheel at `speed` as a table of t, the distance\n"
         "travelled x and the height z, to print, plot or export.",
         "sample(humps(1.5 cm, 0.5 m, 0.5 m, spacing = 6 m), 20 m/s, 1 s, dt = 0.1 s)", "roads"},
        {NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
