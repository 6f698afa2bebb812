/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/road.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "isd/refcount.h"
#include "isd/textbuf.h"

struct isd_road {
	struct isd_refcount refs; /* sweeps share roads across threads */
	enum isd_road_kind kind;
	enum isd_road_domain dom;
	size_t depth;   /* 1 for a leaf */
	size_t nterms;  /* sinusoids in the whole tree */
	double maxabs;  /* bound of |z|, m */
	/* step, bump, humps */
	double h, at, len;
	double l1, l2, L;
	long count;
	/* sines and iso8608: z = sum amp sin(2 pi f s + phase) */
	size_t n;
	double *amp, *f, *phase;
	double gd0, nmin, nmax;
	uint64_t seed;
	char cls; /* class letter, or 0 for a given Gd(n0) */
	/* profile */
	double *ps, *pz;
	enum isd_road_outside outside;
	/* sum, scale */
	struct isd_road *a, *b;
	double k;
};

static const char *const kind_names[] = {"step", "bump", "sines", "humps",
                                         "iso8608", "profile", "sum", "scale"};

const char *isd_road_kind_name(enum isd_road_kind k)
{
	return (unsigned)k < sizeof kind_names / sizeof *kind_names ? kind_names[k] : "?";
}

const char *isd_road_domain_name(enum isd_road_domain d)
{
	switch (d) {
	case ISD_ROAD_SPACE: return "space";
	case ISD_ROAD_TIME: return "time";
	case ISD_ROAD_MIXED: return "mixed";
	}
	return "?";
}

enum isd_road_kind isd_road_kind(const struct isd_road *r) { return r->kind; }
enum isd_road_domain isd_road_domain(const struct isd_road *r) { return r->dom; }
double isd_road_max_abs(const struct isd_road *r) { return r->maxabs; }
size_t isd_road_nterms(const struct isd_road *r) { return r->nterms; }

struct isd_road *isd_road_ref(struct isd_road *r)
{
	if (r)
		isd_refcount_take(&r->refs);
	return r;
}

void isd_road_unref(struct isd_road *r)
{
	/* Iterative along the `a` chain so that a long sum cannot exhaust the
	 * stack; `b` recursion is bounded by ISD_ROAD_MAXDEPTH. */
	while (r && isd_refcount_drop(&r->refs)) {
		struct isd_road *next = r->a;
		isd_road_unref(r->b);
		free(r->amp);
		free(r->f);
		free(r->phase);
		free(r->ps);
		free(r->pz);
		free(r);
		r = next;
	}
}

static enum isd_status new_road(enum isd_road_kind kind, enum isd_road_domain dom,
                                struct isd_road **out, struct isd_diag *dg)
{
	struct isd_road *r = calloc(1, sizeof *r);
	if (!r)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a road");
	isd_refcount_init(&r->refs);
	r->kind = kind;
	r->dom = dom;
	r->depth = 1;
	*out = r;
	return ISD_OK;
}

static enum isd_status check_dom(enum isd_road_domain dom, const char *what, struct isd_diag *dg)
{
	if (dom != ISD_ROAD_SPACE && dom != ISD_ROAD_TIME)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "%s: a road is given in distance or in time", what);
	return ISD_OK;
}

static const char *dom_unit(enum isd_road_domain dom) { return dom == ISD_ROAD_TIME ? "s" : "m"; }

enum isd_status isd_road_step(double h, double at, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	enum isd_status st = check_dom(dom, "step", dg);
	if (st)
		return st;
	if (!isfinite(h))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "step: height must be finite");
	if (!isfinite(at))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "step: position 'at' must be finite");
	struct isd_road *r = NULL;
	if ((st = new_road(ISD_ROAD_K_STEP, dom, &r, dg)))
		return st;
	r->h = h;
	r->at = at;
	r->maxabs = fabs(h);
	*out = r;
	return ISD_OK;
}

enum isd_status isd_road_bump(double h, double len, double at, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	enum isd_status st = check_dom(dom, "bump", dg);
	if (st)
		return st;
	if (!isfinite(h))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "bump: height must be finite");
	if (!isfinite(len) || !(len > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "bump: length must be positive and finite (got %g %s)", len,
		                  dom_unit(dom));
	if (!isfinite(at))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "bump: position 'at' must be finite");
	struct isd_road *r = NULL;
	if ((st = new_road(ISD_ROAD_K_BUMP, dom, &r, dg)))
		return st;
	r->h = h;
	r->len = len;
	r->at = at;
	r->nterms = 1; /* its cosine, on the piece inside it */
	r->maxabs = fabs(h);
	*out = r;
	return ISD_OK;
}

/* Shared by sines and iso8608: copies the arrays (phase NULL: zeros). */
static enum isd_status make_sines(enum isd_road_kind kind, const double *amp, const double *f,
                                  const double *phase, size_t n, enum isd_road_domain dom,
                                  struct isd_road **out, struct isd_diag *dg)
{
	struct isd_road *r = NULL;
	enum isd_status st = new_road(kind, dom, &r, dg);
	if (st)
		return st;
	r->amp = malloc(n * sizeof *r->amp);
	r->f = malloc(n * sizeof *r->f);
	r->phase = malloc(n * sizeof *r->phase);
	if (!r->amp || !r->f || !r->phase) {
		isd_road_unref(r);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a road");
	}
	r->n = r->nterms = n;
	for (size_t i = 0; i < n; ++i) {
		r->amp[i] = amp[i];
		r->f[i] = f[i];
		r->phase[i] = phase ? phase[i] : 0.0;
		r->maxabs += fabs(amp[i]);
	}
	*out = r;
	return ISD_OK;
}

enum isd_status isd_road_sines(const double *amp, const double *f, const double *phase, size_t n,
                               enum isd_road_domain dom, struct isd_road **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	enum isd_status st = check_dom(dom, "sines", dg);
	if (st)
		return st;
	if (n == 0 || n > ISD_ROAD_MAXTERMS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "sines: 1 to %d terms, not %zu",
		                  ISD_ROAD_MAXTERMS, n);
	const char *fu = dom == ISD_ROAD_TIME ? "Hz" : "cycles/m";
	for (size_t i = 0; i < n; ++i) {
		if (!isfinite(amp[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "sines: amplitude %zu must be finite", i + 1);
		if (!isfinite(f[i]) || !(f[i] > 0))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "sines: frequency %zu must be positive and finite (got %g %s)",
			                  i + 1, f[i], fu);
		if (phase && !isfinite(phase[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "sines: phase %zu must be finite",
			                  i + 1);
	}
	return make_sines(ISD_ROAD_K_SINES, amp, f, phase, n, dom, out, dg);
}

enum isd_status isd_road_sine(double amp, double f, enum isd_road_domain dom,
                              struct isd_road **out, struct isd_diag *dg)
{
	return isd_road_sines(&amp, &f, NULL, 1, dom, out, dg);
}

enum isd_status isd_road_sine_wavelength(double amp, double lambda, struct isd_road **out,
                                         struct isd_diag *dg)
{
	*out = NULL;
	if (!isfinite(lambda) || !(lambda > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "sine: wavelength must be positive and finite (got %g m)", lambda);
	double f = 1.0 / lambda;
	return isd_road_sines(&amp, &f, NULL, 1, ISD_ROAD_SPACE, out, dg);
}

enum isd_status isd_road_humps(double A, double l1, double l2, double L, long count, double at,
                               struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	if (!isfinite(A) || A == 0)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "humps: height must be finite and nonzero (got %g m)", A);
	if (!isfinite(l1) || !(l1 > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "humps: width must be positive and finite (got %g m)", l1);
	if (!isfinite(l2) || !(l2 > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "humps: gap must be positive and finite (got %g m)", l2);
	if (!isfinite(L) || !(L >= 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "humps: spacing between sets must be zero or positive and finite "
		                  "(got %g m)", L);
	if (count < 1 || count > 1000000)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "humps: 1 to 1000000 humps in a set, not %ld", count);
	if (!isfinite(at))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "humps: position 'at' must be finite");
	struct isd_road *r = NULL;
	enum isd_status st = new_road(ISD_ROAD_K_HUMPS, ISD_ROAD_SPACE, &r, dg);
	if (st)
		return st;
	r->h = A;
	r->l1 = l1;
	r->l2 = l2;
	r->L = L;
	r->count = count;
	r->at = at;
	r->maxabs = fabs(A);
	*out = r;
	return ISD_OK;
}

double isd_road_iso8608_class_gd(const char *cls)
{
	if (!cls || !cls[0] || cls[1])
		return NAN;
	int c = cls[0];
	if (c >= 'a' && c <= 'h')
		c -= 'a' - 'A';
	if (c < 'A' || c > 'H')
		return NAN;
	return 16e-6 * ldexp(1.0, 2 * (c - 'A'));
}

/* SplitMix64 (Steele, Lea & Flood 2014): a small generator with a 64-bit
 * state, fully determined by the seed, identical on every platform. */
static uint64_t splitmix64(uint64_t *s)
{
	uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
	return z ^ (z >> 31);
}

static enum isd_status iso(char cls, double gd0, uint64_t seed, double n_min, double n_max,
                           size_t N, struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	if (!isfinite(n_min) || !(n_min > 0) || !isfinite(n_max) || !(n_max > n_min))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "iso8608: need 0 < n_min < n_max (got %g and %g cycles/m)", n_min,
		                  n_max);
	if (N == 0 || N > ISD_ROAD_MAXTERMS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "iso8608: 1 to %d harmonics, not %zu",
		                  ISD_ROAD_MAXTERMS, N);
	double *v = malloc(3 * N * sizeof *v);
	if (!v)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a road");
	double *amp = v, *f = v + N, *ph = v + 2 * N;
	double lr = log(n_max / n_min) / (double)N, n0 = ISD_ISO8608_N0;
	uint64_t s = seed;
	for (size_t i = 0; i < N; ++i) {
		double lo = n_min * exp(lr * (double)i);
		double hi = i + 1 == N ? n_max : n_min * exp(lr * (double)(i + 1));
		double ni = sqrt(lo * hi);
		/* Gd(n_i) dn_i = Gd(n0) n0^2 (hi - lo) / (lo hi): the bin's exact integral. */
		double gdn = gd0 * n0 * n0 * (hi - lo) / (lo * hi);
		amp[i] = sqrt(2.0 * gdn);
		f[i] = ni;
		double u = (double)(splitmix64(&s) >> 11) * 0x1.0p-53;
		/* cos(theta + phi) = sin(theta + phi + pi/2) */
		ph[i] = 2.0 * M_PI * u + 0.5 * M_PI;
	}
	struct isd_road *r = NULL;
	enum isd_status st = make_sines(ISD_ROAD_K_ISO8608, amp, f, ph, N, ISD_ROAD_SPACE, &r, dg);
	free(v);
	if (st)
		return st;
	r->cls = cls;
	r->gd0 = gd0;
	r->seed = seed;
	r->nmin = n_min;
	r->nmax = n_max;
	*out = r;
	return ISD_OK;
}

enum isd_status isd_road_iso8608(const char *cls, uint64_t seed, double n_min, double n_max,
                                 size_t N, struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	double gd0 = isd_road_iso8608_class_gd(cls);
	if (isnan(gd0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "iso8608: road class must be one letter A to H, not '%.8s'",
		                  cls ? cls : "");
	char c = cls[0];
	if (c >= 'a')
		c = (char)(c - ('a' - 'A'));
	return iso(c, gd0, seed, n_min, n_max, N, out, dg);
}

enum isd_status isd_road_iso8608_gd(double gd0, uint64_t seed, double n_min, double n_max,
                                    size_t N, struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	if (!isfinite(gd0) || !(gd0 > 0))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "iso8608: Gd(n0) must be positive and finite (got %g m^3)", gd0);
	return iso(0, gd0, seed, n_min, n_max, N, out, dg);
}

enum isd_status isd_road_profile(const double *s, const double *z, size_t n,
                                 enum isd_road_domain dom, enum isd_road_outside outside,
                                 struct isd_road **out, struct isd_diag *dg)
{
	*out = NULL;
	enum isd_status st = check_dom(dom, "profile", dg);
	if (st)
		return st;
	if (n < 2 || n > ISD_ROAD_MAXPOINTS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "profile: 2 to %d points, not %zu", ISD_ROAD_MAXPOINTS, n);
	if (outside != ISD_ROAD_HOLD && outside != ISD_ROAD_ZERO)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "profile: unknown rule outside the "
		                  "points");
	for (size_t i = 0; i < n; ++i) {
		if (!isfinite(s[i]) || !isfinite(z[i]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "profile: point %zu is not finite", i + 1);
		if (i > 0 && !(s[i] > s[i - 1]))
			return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
			                  "profile: positions must increase, but point %zu (%g %s) does "
			                  "not come after point %zu (%g %s)", i + 1, s[i], dom_unit(dom),
			                  i, s[i - 1], dom_unit(dom));
	}
	struct isd_road *r = NULL;
	if ((st = new_road(ISD_ROAD_K_PROFILE, dom, &r, dg)))
		return st;
	r->ps = malloc(n * sizeof *r->ps);
	r->pz = malloc(n * sizeof *r->pz);
	if (!r->ps || !r->pz) {
		isd_road_unref(r);
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "out of memory for a profile");
	}
	memcpy(r->ps, s, n * sizeof *s);
	memcpy(r->pz, z, n * sizeof *z);
	r->n = n;
	r->outside = outside;
	for (size_t i = 0; i < n; ++i)
		r->maxabs = fmax(r->maxabs, fabs(z[i]));
	*out = r;
	return ISD_OK;
}

enum isd_status isd_road_add(struct isd_road *a, struct isd_road *b, struct isd_road **out,
                             struct isd_diag *dg)
{
	*out = NULL;
	if (!a || !b)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "road sum: missing road");
	size_t depth = 1 + (a->depth > b->depth ? a->depth : b->depth);
	if (depth > ISD_ROAD_MAXDEPTH)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "road sum nested deeper than %d",
		                  ISD_ROAD_MAXDEPTH);
	if (a->nterms + b->nterms > ISD_ROAD_MAXTERMS)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "road sum: more than %d sinusoids in all", ISD_ROAD_MAXTERMS);
	struct isd_road *r = NULL;
	enum isd_status st = new_road(ISD_ROAD_K_SUM, (enum isd_road_domain)(a->dom | b->dom), &r,
	                              dg);
	if (st)
		return st;
	r->a = isd_road_ref(a);
	r->b = isd_road_ref(b);
	r->depth = depth;
	r->nterms = a->nterms + b->nterms;
	r->maxabs = a->maxabs + b->maxabs;
	*out = r;
	return ISD_OK;
}

enum isd_status isd_road_scale(struct isd_road *a, double k, struct isd_road **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	if (!a)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "road scaling: missing road");
	if (!isfinite(k))
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "road scaling: factor must be finite");
	if (a->depth + 1 > ISD_ROAD_MAXDEPTH)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "road nested deeper than %d",
		                  ISD_ROAD_MAXDEPTH);
	struct isd_road *r = NULL;
	enum isd_status st = new_road(ISD_ROAD_K_SCALE, a->dom, &r, dg);
	if (st)
		return st;
	r->a = isd_road_ref(a);
	r->k = k;
	r->depth = a->depth + 1;
	r->nterms = a->nterms;
	r->maxabs = fabs(k) * a->maxabs;
	*out = r;
	return ISD_OK;
}

/* ---- evaluation ---- */

/* Humps: is the point x' = x - at (m) on a hump? */
static bool on_hump(const struct isd_road *r, double xr)
{
	if (xr < 0)
		return false;
	double p = r->l1 + r->l2, P = (double)r->count * p + r->L;
	double q = fmod(xr, P);
	return q < (double)r->count * p && fmod(q, p) < r->l1;
}

/* Index k of the profile segment [ps[k], ps[k+1]) holding s (0 <= k < n-1),
 * or -1 before the first point and n-1 from the last one on. */
static long profile_seg(const struct isd_road *r, double s)
{
	if (s < r->ps[0])
		return -1;
	if (s >= r->ps[r->n - 1])
		return (long)r->n - 1;
	size_t lo = 0, hi = r->n - 1; /* ps[lo] <= s < ps[hi] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (r->ps[mid] <= s)
			lo = mid;
		else
			hi = mid;
	}
	return (long)lo;
}

/* Height and derivative d/ds of a leaf at s, on the piece holding s_ref
 * (the derivative of sinusoids only when `slope`). */
static void leaf_eval(const struct isd_road *r, double s, double s_ref, double *z, double *dz,
                      bool slope)
{
	*z = *dz = 0;
	switch (r->kind) {
	case ISD_ROAD_K_STEP:
		*z = s_ref >= r->at ? r->h : 0.0;
		break;
	case ISD_ROAD_K_BUMP:
		if (s_ref >= r->at && s_ref < r->at + r->len) {
			double w = 2.0 * M_PI / r->len, th = w * (s - r->at);
			*z = 0.5 * r->h * (1.0 - cos(th));
			*dz = 0.5 * r->h * w * sin(th);
		}
		break;
	case ISD_ROAD_K_SINES:
	case ISD_ROAD_K_ISO8608:
		if (!slope) {
			for (size_t i = 0; i < r->n; ++i)
				*z += r->amp[i] * sin(2.0 * M_PI * r->f[i] * s + r->phase[i]);
			break;
		}
		for (size_t i = 0; i < r->n; ++i) {
			double w = 2.0 * M_PI * r->f[i], th = w * s + r->phase[i];
			*z += r->amp[i] * sin(th);
			*dz += r->amp[i] * w * cos(th);
		}
		break;
	case ISD_ROAD_K_HUMPS:
		*z = on_hump(r, s_ref - r->at) ? r->h : 0.0;
		break;
	case ISD_ROAD_K_PROFILE: {
		long k = profile_seg(r, s_ref);
		if (k < 0) {
			*z = r->outside == ISD_ROAD_HOLD ? r->pz[0] : 0.0;
		} else if ((size_t)k >= r->n - 1) {
			*z = r->outside == ISD_ROAD_HOLD ? r->pz[r->n - 1] : 0.0;
		} else {
			double sl = (r->pz[k + 1] - r->pz[k]) / (r->ps[k + 1] - r->ps[k]);
			*z = r->pz[k] + sl * (s - r->ps[k]);
			*dz = sl;
		}
		break;
	}
	case ISD_ROAD_K_SUM:
	case ISD_ROAD_K_SCALE:
		break;
	}
}

void isd_road_eval(const struct isd_road *r, double V, double t, double t_ref, double *z,
                   double *zdot)
{
	double k = 1.0, zs = 0, ds = 0;
	/* Walk the `a` chain iteratively; recurse into `b` of sums. */
	for (;;) {
		if (r->kind == ISD_ROAD_K_SCALE) {
			k *= r->k;
			r = r->a;
			continue;
		}
		if (r->kind == ISD_ROAD_K_SUM) {
			double zb, db = 0;
			isd_road_eval(r->b, V, t, t_ref, &zb, zdot ? &db : NULL);
			zs += k * zb;
			ds += k * db;
			r = r->a;
			continue;
		}
		double v = r->dom == ISD_ROAD_SPACE ? V : 1.0, zl, dl;
		leaf_eval(r, v * t, v * t_ref, &zl, &dl, zdot != NULL);
		zs += k * zl;
		ds += k * dl * v;
		break;
	}
	*z = zs;
	if (zdot)
		*zdot = ds;
}

double isd_road_height(const struct isd_road *r, double V, double t)
{
	double z, dz;
	isd_road_eval(r, V, t, t, &z, &dz);
	return z;
}

/* ---- breaks ---- */

struct brk_sink {
	struct isd_road_break *v;
	size_t cap, n;
};

static bool put(struct brk_sink *s, double t, enum isd_road_break_kind kind)
{
	if (s->n >= ISD_ROAD_MAXBREAKS)
		return false;
	if (s->n < s->cap) {
		s->v[s->n].t = t;
		s->v[s->n].kind = kind;
	}
	++s->n;
	return true;
}

/* Hump edges in [s0, s1] (m): set N starts at at + N P, hump j of a set
 * covers [start + j p, start + j p + l1). */
static void hump_breaks(const struct isd_road *r, double v, double s0, double s1,
                        struct brk_sink *sk)
{
	double p = r->l1 + r->l2, P = (double)r->count * p + r->L;
	if (s1 - r->at < 0)
		return;
	double N = floor(fmax(s0 - r->at, 0.0) / P);
	for (;; N += 1.0) {
		double base = r->at + N * P;
		if (base > s1)
			return;
		for (long j = 0; j < r->count; ++j) {
			double e0 = base + (double)j * p, e1 = e0 + r->l1;
			if (e0 > s1)
				return;
			if (e0 >= s0 && !put(sk, e0 / v, ISD_BREAK_HEIGHT))
				return;
			if (e1 >= s0 && e1 <= s1 && !put(sk, e1 / v, ISD_BREAK_HEIGHT))
				return;
		}
	}
}

/* Breaks of one leaf in [s0, s1] (domain units), reported at times s / v. */
static void leaf_breaks(const struct isd_road *r, double v, double s0, double s1,
                        struct brk_sink *sk)
{
	switch (r->kind) {
	case ISD_ROAD_K_STEP:
		if (r->at >= s0 && r->at <= s1)
			put(sk, r->at / v, ISD_BREAK_HEIGHT);
		break;
	case ISD_ROAD_K_BUMP:
		if (r->at >= s0 && r->at <= s1)
			put(sk, r->at / v, ISD_BREAK_CURVATURE);
		if (r->at + r->len >= s0 && r->at + r->len <= s1)
			put(sk, (r->at + r->len) / v, ISD_BREAK_CURVATURE);
		break;
	case ISD_ROAD_K_HUMPS:
		hump_breaks(r, v, s0, s1, sk);
		break;
	case ISD_ROAD_K_PROFILE: {
		long k = profile_seg(r, s0);
		size_t i = k < 0 ? 0 : (size_t)k;
		if (k >= 0 && r->ps[i] < s0)
			++i;
		for (; i < r->n && r->ps[i] <= s1; ++i) {
			bool end = i == 0 || i == r->n - 1;
			enum isd_road_break_kind kind =
				end && r->outside == ISD_ROAD_ZERO && r->pz[i] != 0 ? ISD_BREAK_HEIGHT
				                                                    : ISD_BREAK_SLOPE;
			if (!put(sk, r->ps[i] / v, kind))
				return;
		}
		break;
	}
	default:
		break;
	}
}

static void collect(const struct isd_road *r, double V, double t0, double t1,
                    struct brk_sink *sk)
{
	while (r->kind == ISD_ROAD_K_SUM || r->kind == ISD_ROAD_K_SCALE) {
		if (r->kind == ISD_ROAD_K_SUM)
			collect(r->b, V, t0, t1, sk);
		r = r->a;
	}
	double v = r->dom == ISD_ROAD_SPACE ? V : 1.0;
	leaf_breaks(r, v, v * t0, v * t1, sk);
}

static int cmp_break(const void *pa, const void *pb)
{
	const struct isd_road_break *a = pa, *b = pb;
	return (a->t > b->t) - (a->t < b->t);
}

size_t isd_road_breaks(const struct isd_road *r, double V, double t0, double t1,
                       struct isd_road_break *v, size_t cap)
{
	if (!(t1 >= t0) || !isfinite(t0) || !isfinite(t1))
		return 0;
	if (r->dom & ISD_ROAD_SPACE && !(V > 0 && isfinite(V)))
		return 0;
	struct brk_sink sk = {v, cap, 0};
	collect(r, V, t0, t1, &sk);
	if (sk.n > cap || sk.n == 0)
		return sk.n;
	qsort(v, sk.n, sizeof *v, cmp_break);
	size_t m = 0;
	for (size_t i = 0; i < sk.n; ++i) {
		if (m > 0 && v[i].t == v[m - 1].t) {
			if (v[i].kind > v[m - 1].kind)
				v[m - 1].kind = v[i].kind;
			continue;
		}
		v[m++] = v[i];
	}
	return m;
}

/* ---- smooth pieces ---- */

/* Add k times the piece of r around t_ref: value c0 and slope c1 at t_ref. */
static void piece_rec(const struct isd_road *r, double V, double t_ref, double k,
                      struct isd_road_piece *pc, double *c0, double *c1)
{
	while (r->kind == ISD_ROAD_K_SUM || r->kind == ISD_ROAD_K_SCALE) {
		if (r->kind == ISD_ROAD_K_SCALE) {
			k *= r->k;
		} else {
			piece_rec(r->b, V, t_ref, k, pc, c0, c1);
		}
		r = r->a;
	}
	double v = r->dom == ISD_ROAD_SPACE ? V : 1.0, s = v * t_ref;
	switch (r->kind) {
	case ISD_ROAD_K_BUMP:
		if (s >= r->at && s < r->at + r->len) {
			/* h/2 - h/2 cos(w (s - at)) = h/2 + h/2 sin(w v t - w at - pi/2) */
			double w = 2.0 * M_PI / r->len;
			*c0 += k * 0.5 * r->h;
			pc->amp[pc->nterms] = k * 0.5 * r->h;
			pc->w[pc->nterms] = w * v;
			pc->phase[pc->nterms] = -w * r->at - 0.5 * M_PI;
			++pc->nterms;
		}
		break;
	case ISD_ROAD_K_SINES:
	case ISD_ROAD_K_ISO8608:
		for (size_t i = 0; i < r->n; ++i) {
			pc->amp[pc->nterms] = k * r->amp[i];
			pc->w[pc->nterms] = 2.0 * M_PI * r->f[i] * v;
			pc->phase[pc->nterms] = r->phase[i];
			++pc->nterms;
		}
		break;
	default: {
		double z, dz;
		leaf_eval(r, s, s, &z, &dz, true);
		*c0 += k * z;
		*c1 += k * dz * v;
		break;
	}
	}
}

void isd_road_piece(const struct isd_road *r, double V, double t_ref, struct isd_road_piece *pc)
{
	pc->nterms = 0;
	pc->t0 = t_ref;
	pc->c0 = pc->c1 = 0;
	piece_rec(r, V, t_ref, 1.0, pc, &pc->c0, &pc->c1);
}

/* ---- description ---- */


static void describe(struct isd_textbuf *b, const struct isd_road *r, int dg)
{
	const char *u = dom_unit(r->dom);
	const char *fu = r->dom == ISD_ROAD_TIME ? "Hz" : "cycles/m";
	switch (r->kind) {
	case ISD_ROAD_K_STEP:
		isd_textbuf_printf(b, "step(%.*g m at %.*g %s)", dg, r->h, dg, r->at, u);
		break;
	case ISD_ROAD_K_BUMP:
		isd_textbuf_printf(b, "bump(%.*g m, length %.*g %s at %.*g %s)", dg, r->h, dg, r->len, u, dg,
		          r->at, u);
		break;
	case ISD_ROAD_K_SINES:
		if (r->n == 1 && r->phase[0] == 0) {
			isd_textbuf_printf(b, "sine(%.*g m, %.*g %s)", dg, r->amp[0], dg, r->f[0], fu);
			break;
		}
		isd_textbuf_printf(b, "sines(");
		for (size_t i = 0; i < r->n && i < 4; ++i) {
			isd_textbuf_printf(b, "%s%.*g m at %.*g %s", i ? ", " : "", dg, r->amp[i], dg, r->f[i], fu);
			if (r->phase[i] != 0)
				isd_textbuf_printf(b, " phase %.*g rad", dg, r->phase[i]);
		}
		if (r->n > 4)
			isd_textbuf_printf(b, ", ... %zu terms in all", r->n);
		isd_textbuf_printf(b, ")");
		break;
	case ISD_ROAD_K_HUMPS:
		isd_textbuf_printf(b, "humps(%.*g m high, %.*g m wide, %.*g m apart, %ld per set, sets %.*g m "
		          "apart", dg, r->h, dg, r->l1, dg, r->l2, r->count, dg, r->L);
		if (r->at != 0)
			isd_textbuf_printf(b, ", from %.*g m", dg, r->at);
		isd_textbuf_printf(b, ")");
		break;
	case ISD_ROAD_K_ISO8608:
		if (r->cls)
			isd_textbuf_printf(b, "iso8608(class %c, ", r->cls);
		else
			isd_textbuf_printf(b, "iso8608(");
		isd_textbuf_printf(b, "Gd(n0) %.*g m^3, %.*g..%.*g cycles/m, %zu harmonics, seed %llu)", dg,
		          r->gd0, dg, r->nmin, dg, r->nmax, r->n, (unsigned long long)r->seed);
		break;
	case ISD_ROAD_K_PROFILE:
		isd_textbuf_printf(b, "profile(%zu points, %.*g..%.*g %s, %s outside)", r->n, dg, r->ps[0], dg,
		          r->ps[r->n - 1], u, r->outside == ISD_ROAD_HOLD ? "ends held" : "zero");
		break;
	case ISD_ROAD_K_SUM:
		isd_textbuf_printf(b, "sum(");
		describe(b, r->a, dg);
		isd_textbuf_printf(b, ", ");
		describe(b, r->b, dg);
		isd_textbuf_printf(b, ")");
		break;
	case ISD_ROAD_K_SCALE:
		isd_textbuf_printf(b, "%.*g * ", dg, r->k);
		describe(b, r->a, dg);
		break;
	}
}

size_t isd_road_snprint(char *buf, size_t n, const struct isd_road *r, int digits)
{
	struct isd_textbuf b = {buf, n, 0};
	if (n > 0)
		buf[0] = '\0';
	describe(&b, r, digits);
	if (n > 0)
		buf[b.len < n ? b.len : n - 1] = '\0';
	return b.len;
}
