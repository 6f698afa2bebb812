/* Unit tests of roads: every constructor against its closed form, the
 * paper's hump formula, ISO 8608 scaling and spectrum, profiles and their
 * CSV reader, sums, breaks and smooth pieces.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "isd/road.h"
#include "tap.h"

static struct isd_diag dg;

/* Central difference of the height at t with step h (on the piece of t). */
static double num_slope(const struct isd_road *r, double V, double t, double h)
{
	double zp, zm, d;
	isd_road_eval(r, V, t + h, t, &zp, &d);
	isd_road_eval(r, V, t - h, t, &zm, &d);
	return (zp - zm) / (2 * h);
}

static void test_step(void)
{
	struct isd_road *r;
	isd_diag_clear(&dg);
	is_int(isd_road_step(0.1, 2.5, ISD_ROAD_SPACE, &r, &dg), ISD_OK, "step in space");
	double V = 10.0, z, dz;
	is_rel(isd_road_height(r, V, 0.2), 0.0, 0, "step: 0 before (x = 2 m)");
	is_rel(isd_road_height(r, V, 0.25), 0.1, 0, "step: h at x = at (right-continuous)");
	is_rel(isd_road_height(r, V, 0.3), 0.1, 0, "step: h after");
	isd_road_eval(r, V, 0.25, 0.2, &z, &dz);
	is_rel(z, 0.0, 0, "step: left limit at the edge through t_ref");
	struct isd_road_break b[4];
	size_t n = isd_road_breaks(r, V, 0, 1, b, 4);
	is_int((long)n, 1, "step: one break in [0, 1] s");
	is_rel(b[0].t, 0.25, 1e-15, "step: break at at/V");
	is_int(b[0].kind, ISD_BREAK_HEIGHT, "step: the break is a height jump");
	is_int((long)isd_road_breaks(r, V, 0.3, 1, b, 4), 0, "step: no break after it");
	is_int(isd_road_domain(r), ISD_ROAD_SPACE, "step: space domain");
	char buf[128];
	isd_road_snprint(buf, sizeof buf, r, 6);
	is_str(buf, "step(0.1 m at 2.5 m)", "step: description");
	isd_road_unref(r);

	is_int(isd_road_step(NAN, 0, ISD_ROAD_TIME, &r, &dg), ISD_E_ARG, "step: NaN height rejected");
	ok(r == NULL && strstr(dg.msg, "height") != NULL, "step: message names the height (%s)",
	   dg.msg);
}

static void test_bump(void)
{
	struct isd_road *r;
	double h = 0.08, len = 0.4, at = 1.0;
	is_int(isd_road_bump(h, len, at, ISD_ROAD_TIME, &r, &dg), ISD_OK, "bump in time");
	is_rel(isd_road_height(r, 0, at + len / 2), h, 1e-15, "bump: height h at its middle");
	is_rel(isd_road_height(r, 0, at + len / 4), h / 2, 1e-14, "bump: h/2 at a quarter");
	is_rel(isd_road_height(r, 0, at - 0.1), 0, 0, "bump: 0 before");
	is_rel(isd_road_height(r, 0, at + len + 0.1), 0, 0, "bump: 0 after");
	double z, dz;
	isd_road_eval(r, 0, at + 0.1, at + 0.1, &z, &dz);
	/* closed form h pi/len sin(2 pi 0.1/len) */
	is_rel(dz, h * M_PI / len * sin(2 * M_PI * 0.1 / len), 1e-14, "bump: slope closed form");
	is_rel(dz, num_slope(r, 0, at + 0.1, 1e-6), 1e-8, "bump: slope = central difference");
	struct isd_road_break b[4];
	size_t n = isd_road_breaks(r, 0, 0, 10, b, 4);
	is_int((long)n, 2, "bump: two breaks");
	ok(n == 2 && b[0].t == at && b[1].t == at + len && b[0].kind == ISD_BREAK_CURVATURE,
	   "bump: breaks at both ends, curvature only");
	isd_road_unref(r);
	is_int(isd_road_bump(0.1, 0, 0, ISD_ROAD_SPACE, &r, &dg), ISD_E_ARG,
	       "bump: zero length rejected");
}

static void test_sines(void)
{
	struct isd_road *r, *w;
	/* in time: 1.5 Hz */
	is_int(isd_road_sine(0.02, 1.5, ISD_ROAD_TIME, &r, &dg), ISD_OK, "sine in Hz");
	double t = 0.37, z, dz;
	isd_road_eval(r, 123.0, t, t, &z, &dz);
	is_rel(z, 0.02 * sin(2 * M_PI * 1.5 * t), 1e-15, "sine (time): height, speed ignored");
	is_rel(dz, 0.02 * 2 * M_PI * 1.5 * cos(2 * M_PI * 1.5 * t), 1e-14, "sine (time): slope");
	is_int((long)isd_road_breaks(r, 1, 0, 100, NULL, 0), 0, "sine: no breaks");
	isd_road_unref(r);
	/* in space by wavelength: 4 m at 20 m/s is 5 Hz */
	is_int(isd_road_sine_wavelength(0.01, 4.0, &w, &dg), ISD_OK, "sine by wavelength");
	isd_road_eval(w, 20.0, t, t, &z, &dz);
	is_rel(z, 0.01 * sin(2 * M_PI * 5.0 * t), 1e-14, "sine (space): 4 m at 20 m/s is 5 Hz");
	is_rel(dz, 0.01 * 2 * M_PI * 5.0 * cos(2 * M_PI * 5.0 * t), 1e-13,
	       "sine (space): time slope includes the speed");
	isd_road_unref(w);
	/* several with phases */
	double amp[] = {0.03, 0.01}, f[] = {0.5, 2.0}, ph[] = {0.3, -1.1};
	is_int(isd_road_sines(amp, f, ph, 2, ISD_ROAD_SPACE, &r, &dg), ISD_OK, "sines");
	double x = 3.3;
	is_rel(isd_road_height(r, 1, x),
	       0.03 * sin(2 * M_PI * 0.5 * x + 0.3) + 0.01 * sin(2 * M_PI * 2.0 * x - 1.1), 1e-15,
	       "sines: height against distance with V = 1");
	is_rel(isd_road_max_abs(r), 0.04, 1e-15, "sines: bound of |z|");
	isd_road_unref(r);
	double bad = -1;
	is_int(isd_road_sines(amp, &bad, NULL, 1, ISD_ROAD_TIME, &r, &dg), ISD_E_ARG,
	       "sines: negative frequency rejected");
}

/* MATLAB square(theta, duty): +1 for the first duty % of each period. */
static double square(double th, double duty)
{
	double q = fmod(th, 2 * M_PI);
	if (q < 0)
		q += 2 * M_PI;
	return q < 2 * M_PI * duty / 100 ? 1.0 : -1.0;
}

static void test_humps(void)
{
	/* The paper's values: A 0.015 m, l1 = l2 = 0.5 m, L = 6 m, v = 70 km/h. */
	double A = 0.015, l1 = 0.5, l2 = 0.5, L = 6.0, v = 70 / 3.6;
	long count = 3;
	struct isd_road *r;
	is_int(isd_road_humps(A, l1, l2, L, count, 0.0, &r, &dg), ISD_OK, "humps");
	double T1 = (double)count * (l1 + l2) / v, T2 = L / v;
	int bad = 0, nt = 0;
	for (double t = 0.0001; t < 3.0; t += 0.000731) {
		double ph = fmod(t, T1 + T2);
		double want = ph < T1 ? A / 2 * (square(2 * M_PI * v / (l1 + l2) * t,
		                                        100 * l1 / (l1 + l2)) + 1)
		                      : 0.0;
		/* skip points within 1e-9 s of an edge, where rounding decides */
		double xs = fmod(v * t, 1.0);
		if (fabs(xs) < 1e-7 || fabs(xs - 0.5) < 1e-7 || fabs(1 - xs) < 1e-7)
			continue;
		++nt;
		if (isd_road_height(r, v, t) != want)
			++bad;
	}
	ok(bad == 0 && nt > 4000, "humps: equal to the paper's square-wave formula at %d times "
	   "(%d differ)", nt, bad);
	/* breaks over one set period: 2 count edges */
	struct isd_road_break b[64];
	double P = (T1 + T2);
	size_t n = isd_road_breaks(r, v, 0.5 * P, 1.5 * P - 1e-9, b, 64);
	is_int((long)n, 2 * count, "humps: 2 count edges per set period");
	int jumps = 0;
	for (size_t i = 0; i < n && i < 64; ++i) {
		double zl, zr, d, eps = 1e-6;
		isd_road_eval(r, v, b[i].t, b[i].t - eps, &zl, &d);
		isd_road_eval(r, v, b[i].t, b[i].t + eps, &zr, &d);
		jumps += fabs(zr - zl) == A && b[i].kind == ISD_BREAK_HEIGHT;
	}
	is_int(jumps, (long)n, "humps: the height jumps by A at every break");
	is_rel(isd_road_height(r, v, -0.1), 0, 0, "humps: 0 before the start (rear axle)");
	char buf[160];
	isd_road_snprint(buf, sizeof buf, r, 4);
	is_str(buf, "humps(0.015 m high, 0.5 m wide, 0.5 m apart, 3 per set, sets 6 m apart)",
	       "humps: description");
	isd_road_unref(r);
	is_int(isd_road_humps(A, l1, l2, L, 0, 0, &r, &dg), ISD_E_ARG, "humps: count 0 rejected");
}

/* In-place radix-2 FFT (n a power of two). */
static void fft(double complex *x, size_t n)
{
	for (size_t i = 1, j = 0; i < n; ++i) {
		size_t bit = n >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j ^= bit;
		if (i < j) {
			double complex t = x[i];
			x[i] = x[j];
			x[j] = t;
		}
	}
	for (size_t len = 2; len <= n; len <<= 1) {
		double complex wl = cexp(-2.0 * M_PI * I / (double)len);
		for (size_t i = 0; i < n; i += len) {
			double complex w = 1;
			for (size_t k = 0; k < len / 2; ++k) {
				double complex u = x[i + k], v = x[i + k + len / 2] * w;
				x[i + k] = u + v;
				x[i + k + len / 2] = u - v;
				w *= wl;
			}
		}
	}
}

static void test_iso(void)
{
	struct isd_road *r, *r2, *r3;
	is_rel(isd_road_iso8608_class_gd("A"), 16e-6, 1e-15, "iso8608: class A Gd(n0) = 16e-6");
	is_rel(isd_road_iso8608_class_gd("c"), 256e-6, 1e-15, "iso8608: class c = C = 256e-6");
	is_rel(isd_road_iso8608_class_gd("H"), 262144e-6, 1e-15, "iso8608: class H = 262144e-6");
	ok(isnan(isd_road_iso8608_class_gd("I")) && isnan(isd_road_iso8608_class_gd("AB")),
	   "iso8608: other names are not classes");
	double nmin = 0.011, nmax = 2.83;
	size_t N = 400;
	is_int(isd_road_iso8608("C", 42, nmin, nmax, N, &r, &dg), ISD_OK, "iso8608 class C");
	/* Variance: with A_i = sqrt(2 Gd dn) the sum A_i^2/2 is the integral of Gd
	 * = Gd(n0) n0^2 (1/nmin - 1/nmax): exact up to rounding (1e-12). */
	double amp[400], w[400], ph[400];
	struct isd_road_piece pc = {.amp = amp, .w = w, .phase = ph};
	isd_road_piece(r, 1.0, 0.0, &pc);
	is_int((long)pc.nterms, (long)N, "iso8608: N harmonics");
	double var = 0;
	for (size_t i = 0; i < pc.nterms; ++i)
		var += amp[i] * amp[i] / 2;
	double want = 256e-6 * 0.01 * (1 / nmin - 1 / nmax);
	is_rel(var, want, 1e-12, "iso8608: sum A_i^2/2 = integral of Gd over [n_min, n_max]");
	/* Reproducible for a seed, different for another. */
	is_int(isd_road_iso8608("C", 42, nmin, nmax, N, &r2, &dg), ISD_OK, "iso8608 again");
	is_int(isd_road_iso8608("C", 43, nmin, nmax, N, &r3, &dg), ISD_OK, "iso8608 other seed");
	ok(isd_road_height(r, 1, 17.3) == isd_road_height(r2, 1, 17.3) &&
	   isd_road_height(r, 1, 17.3) != isd_road_height(r3, 1, 17.3),
	   "iso8608: same seed same road, other seed other road");
	isd_road_unref(r2);
	isd_road_unref(r3);

	/* Spectrum: Hann-windowed periodogram of 2^16 samples at 0.1 m (6.5 km,
	 * Nyquist 5 cycles/m); band powers over octaves against the integral of
	 * the class line.  Harmonics are 1.4 % apart, far more than the window's
	 * main lobe (3e-4 cycles/m), so cross terms are small; a harmonic on a
	 * band edge can move up to one harmonic's power between bands: 5 %. */
	size_t M = 1u << 16;
	double dx = 0.1;
	double complex *x = malloc(M * sizeof *x);
	double sw2 = 0;
	for (size_t j = 0; j < M; ++j) {
		double hw = 0.5 - 0.5 * cos(2 * M_PI * (double)j / (double)M);
		x[j] = hw * isd_road_height(r, 1, (double)j * dx);
		sw2 += hw * hw;
	}
	fft(x, M);
	double dn = 1.0 / ((double)M * dx);
	const double lo[] = {0.02, 0.04, 0.08, 0.16, 0.32, 0.64, 1.28},
	             hi[] = {0.04, 0.08, 0.16, 0.32, 0.64, 1.28, 2.56};
	double worst = 0;
	for (int b = 0; b < 7; ++b) {
		double p = 0;
		for (size_t k = 1; k < M / 2; ++k) {
			double n = (double)k * dn;
			if (n >= lo[b] && n < hi[b])
				p += 2.0 * dx * creal(x[k] * conj(x[k])) / sw2 * dn;
		}
		double q = 256e-6 * 0.01 * (1 / lo[b] - 1 / hi[b]);
		worst = fmax(worst, fabs(p / q - 1));
	}
	free(x);
	ok(worst < 0.05, "iso8608: octave-band PSD of a generated profile on the class C line "
	   "(worst %.2g %%, tolerance 5 %%)", 100 * worst);
	char buf[200];
	isd_road_snprint(buf, sizeof buf, r, 4);
	is_str(buf, "iso8608(class C, Gd(n0) 0.000256 m^3, 0.011..2.83 cycles/m, 400 harmonics, "
	       "seed 42)", "iso8608: description");
	isd_road_unref(r);
	isd_diag_clear(&dg);
	is_int(isd_road_iso8608("Q", 1, nmin, nmax, N, &r, &dg), ISD_E_ARG, "iso8608: bad class");
	ok(strstr(dg.msg, "A to H") != NULL, "iso8608: message lists the classes (%s)", dg.msg);
	isd_diag_clear(&dg);
	is_int(isd_road_iso8608("B", 1, 0.5, 0.1, N, &r, &dg), ISD_E_ARG,
	       "iso8608: n_min > n_max rejected");
}

static void test_profile(void)
{
	struct isd_road *r;
	double s[] = {0, 1, 3, 4}, z[] = {0.01, 0.03, -0.01, 0.02};
	is_int(isd_road_profile(s, z, 4, ISD_ROAD_SPACE, ISD_ROAD_HOLD, &r, &dg), ISD_OK,
	       "profile");
	is_rel(isd_road_height(r, 1, 0.5), 0.02, 1e-15, "profile: interpolates");
	is_rel(isd_road_height(r, 1, 2.0), 0.01, 1e-15, "profile: interpolates a falling piece");
	is_rel(isd_road_height(r, 1, -5), 0.01, 0, "profile (hold): first height before");
	is_rel(isd_road_height(r, 1, 9), 0.02, 0, "profile (hold): last height after");
	double zz, dz;
	isd_road_eval(r, 2.0, 1.0, 1.0, &zz, &dz);
	is_rel(dz, 2.0 * (-0.04 / 2), 1e-15, "profile: time slope = slope times speed");
	struct isd_road_break b[8];
	is_int((long)isd_road_breaks(r, 1, -1, 10, b, 8), 4, "profile: a break at every point");
	ok(b[0].kind == ISD_BREAK_SLOPE && b[3].kind == ISD_BREAK_SLOPE,
	   "profile (hold): ends are slope breaks");
	isd_road_unref(r);
	is_int(isd_road_profile(s, z, 4, ISD_ROAD_SPACE, ISD_ROAD_ZERO, &r, &dg), ISD_OK,
	       "profile, zero outside");
	is_rel(isd_road_height(r, 1, -0.001), 0, 0, "profile (zero): 0 before");
	is_rel(isd_road_height(r, 1, 4.0), 0, 0, "profile (zero): 0 from the last point on");
	isd_road_breaks(r, 1, -1, 10, b, 8);
	ok(b[0].kind == ISD_BREAK_HEIGHT && b[1].kind == ISD_BREAK_SLOPE &&
	   b[3].kind == ISD_BREAK_HEIGHT, "profile (zero): ends are height jumps");
	isd_road_unref(r);
	double s2[] = {0, 1, 1};
	isd_diag_clear(&dg);
	is_int(isd_road_profile(s2, z, 3, ISD_ROAD_SPACE, ISD_ROAD_HOLD, &r, &dg), ISD_E_ARG,
	       "profile: repeated position rejected");
	ok(strstr(dg.msg, "point 3") != NULL, "profile: message names the point (%s)", dg.msg);
	isd_diag_clear(&dg);
}

static enum isd_status parse(const char *text, struct isd_road **r)
{
	isd_diag_clear(&dg);
	return isd_road_profile_parse("p.csv", text, strlen(text), ISD_ROAD_HOLD, r, &dg);
}

static void test_csv(void)
{
	struct isd_road *r;
	is_int(parse("distance,height\r\n0,0\r\n# comment\r\n\r\n2, 0.04\r\n4;0.0\n", &r), ISD_OK,
	       "csv: header, CRLF, comment, blank line, spaces, semicolon");
	ok(r && fabs(isd_road_height(r, 1, 1) - 0.02) < 1e-15 &&
	   fabs(isd_road_height(r, 1, 3) - 0.02) < 1e-15, "csv: values interpolate");
	isd_road_unref(r);
	is_int(parse("0 0\n1\t0.5\n", &r), ISD_OK, "csv: blank- and tab-separated");
	isd_road_unref(r);
	is_int(parse("x,z\n0,0\n1,0.1\nabc\n", &r), ISD_E_IO, "csv: bad line");
	is_str(dg.msg, "p.csv:4: expected two numbers (distance,height), got 'abc'",
	       "csv: message names the file and line");
	is_int(parse("0,0\n1,0.1\n1,0.2\n", &r), ISD_E_IO, "csv: distance not increasing");
	ok(strncmp(dg.msg, "p.csv:3: distance 1 m does not come after", 41) == 0,
	   "csv: message for a repeated distance (%s)", dg.msg);
	is_int(parse("0,0\n1,nan\n", &r), ISD_E_IO, "csv: NaN");
	ok(strncmp(dg.msg, "p.csv:2: numbers must be finite", 31) == 0, "csv: NaN message (%s)",
	   dg.msg);
	is_int(parse("0,0,0\n1,1,1\n2,2,2\n", &r), ISD_E_IO, "csv: three columns");
	/* a line of numbers is data, never a header: without a header it
	 * must be two numbers */
	is_str(dg.msg, "p.csv:1: expected two numbers (distance,height), got '0,0,0'",
	       "csv: three columns reported on line 1, numbers are not a header");
	is_int(parse("x,z\n5,1\n", &r), ISD_E_IO, "csv: one point");
	is_str(dg.msg, "p.csv: a profile needs at least two points (distance,height), found 1",
	       "csv: one-point message");
	is_int(parse("", &r), ISD_E_IO, "csv: empty text");
	char nul[] = "0,0\n1,\0\n";
	isd_diag_clear(&dg);
	is_int(isd_road_profile_parse("b.csv", nul, sizeof nul - 1, ISD_ROAD_HOLD, &r, &dg),
	       ISD_E_IO, "csv: NUL byte");
	is_str(dg.msg, "b.csv:2: unexpected NUL byte (not a text file?)", "csv: NUL message");
	/* A long line. */
	char *lng = malloc(5000);
	strcpy(lng, "0,0\n1,");
	memset(lng + 6, '1', 4000);
	strcpy(lng + 4006, "\n");
	is_int(parse(lng, &r), ISD_E_IO, "csv: a 4000-digit line");
	ok(strncmp(dg.msg, "p.csv:2: line too long", 22) == 0, "csv: long line message");
	free(lng);
	/* Random bytes never crash (run under the sanitizers). */
	uint64_t s = 7;
	char buf[300];
	int crashes = 0;
	for (int k = 0; k < 3000; ++k) {
		size_t len = (size_t)(k % 300);
		for (size_t i = 0; i < len; ++i) {
			s = s * 6364136223846793005ull + 1442695040888963407ull;
			const char alpha[] = "0123456789.,;-+eE \t\r\n#xnai\0\xff";
			buf[i] = alpha[(s >> 33) % (sizeof alpha - 1)];
		}
		isd_diag_clear(&dg);
		enum isd_status st = isd_road_profile_parse("f.csv", buf, len, ISD_ROAD_ZERO, &r, &dg);
		if (st == ISD_OK)
			isd_road_unref(r);
		else if (st != ISD_E_IO || dg.msg[0] == '\0')
			++crashes;
	}
	is_int(crashes, 0, "csv: 3000 random texts give a road or an I/O error with a message");
	is_int(isd_road_profile_read("/nonexistent/x.csv", ISD_ROAD_HOLD, &r, &dg), ISD_E_IO,
	       "csv: missing file");
	isd_diag_clear(&dg);
	is_int(isd_road_profile_read("/", ISD_ROAD_HOLD, &r, &dg), ISD_E_IO, "csv: a directory");
	isd_diag_clear(&dg);
}

/* Sums, scaling, mixed domains, and the smooth pieces against evaluation. */
static void test_sum(void)
{
	struct isd_road *st, *bu, *sn, *hu, *pr, *s1 = NULL, *s2 = NULL, *s3 = NULL, *s4 = NULL,
	                *sc = NULL;
	double ps[] = {0, 2, 5}, pz[] = {0, 0.02, -0.01};
	double amp[] = {0.01, 0.005}, f[] = {1.2, 3.1};
	if (isd_road_step(0.05, 0.3, ISD_ROAD_TIME, &st, &dg) ||
	    isd_road_bump(0.04, 1.5, 3.0, ISD_ROAD_SPACE, &bu, &dg) ||
	    isd_road_sines(amp, f, NULL, 2, ISD_ROAD_TIME, &sn, &dg) ||
	    isd_road_humps(0.015, 0.5, 0.5, 6, 2, 1.0, &hu, &dg) ||
	    isd_road_profile(ps, pz, 3, ISD_ROAD_SPACE, ISD_ROAD_HOLD, &pr, &dg)) {
		ok(0, "road constructors");
		return;
	}
	ok(isd_road_add(st, bu, &s1, &dg) == ISD_OK && isd_road_add(s1, sn, &s2, &dg) == ISD_OK &&
	   isd_road_add(s2, hu, &s3, &dg) == ISD_OK && isd_road_scale(pr, -2.0, &sc, &dg) == ISD_OK &&
	   isd_road_add(s3, sc, &s4, &dg) == ISD_OK, "sum and scale");
	if (!s4)
		return;
	is_int(isd_road_domain(s1), ISD_ROAD_MIXED, "time + space road is mixed");
	double V = 7.0, t = 0.611;
	double want = isd_road_height(st, V, t) + isd_road_height(bu, V, t) +
	              isd_road_height(sn, V, t) + isd_road_height(hu, V, t) -
	              2.0 * isd_road_height(pr, V, t);
	is_rel(isd_road_height(s4, V, t), want, 1e-15, "sum: heights add, scale multiplies");
	/* Drop the leaves: the sum keeps its own references. */
	isd_road_unref(st);
	isd_road_unref(bu);
	isd_road_unref(sn);
	isd_road_unref(hu);
	isd_road_unref(pr);
	isd_road_unref(s1);
	isd_road_unref(s2);
	isd_road_unref(s3);
	isd_road_unref(sc);
	/* Breaks: size, fill, sorted. */
	size_t need = isd_road_breaks(s4, V, 0, 2, NULL, 0);
	struct isd_road_break *b = malloc((need + 1) * sizeof *b);
	size_t n = isd_road_breaks(s4, V, 0, 2, b, need);
	int sorted = 1;
	for (size_t i = 1; i < n; ++i)
		sorted &= b[i].t > b[i - 1].t;
	ok(n > 10 && n <= need && sorted, "sum: %zu breaks in [0, 2] s, sorted and distinct", n);
	/* On every piece the piece formula equals the evaluation (1e-15 of the
	 * road's size, rounding only). */
	size_t nt = isd_road_nterms(s4);
	double a[16], w[16], ph[16];
	struct isd_road_piece pc = {.amp = a, .w = w, .phase = ph};
	double worst = 0, dworst = 0;
	for (size_t i = 0; i + 1 < n; ++i) {
		double ta = b[i].t, tb = b[i + 1].t, tm = 0.5 * (ta + tb);
		isd_road_piece(s4, V, tm, &pc);
		for (int k = 0; k <= 4; ++k) {
			double tt = ta + (tb - ta) * k / 4.0, z, dz;
			isd_road_eval(s4, V, tt, tm, &z, &dz);
			double zp = pc.c0 + pc.c1 * (tt - pc.t0), dp = pc.c1;
			for (size_t j = 0; j < pc.nterms; ++j) {
				zp += a[j] * sin(w[j] * tt + ph[j]);
				dp += a[j] * w[j] * cos(w[j] * tt + ph[j]);
			}
			worst = fmax(worst, fabs(zp - z));
			dworst = fmax(dworst, fabs(dp - dz));
		}
	}
	ok(nt == 3 && worst < 1e-15 * 0.2 * 10 && dworst < 1e-13,
	   "pieces reproduce height and slope (errors %.2g m, %.2g m/s)", worst, dworst);
	free(b);
	char buf[400];
	isd_road_snprint(buf, sizeof buf, s4, 3);
	ok(strncmp(buf, "sum(sum(sum(sum(step(0.05 m at 0.3 s), bump(", 44) == 0,
	   "sum: description (%s)", buf);
	isd_road_unref(s4);
}

int main(void)
{
	test_step();
	test_bump();
	test_sines();
	test_humps();
	test_iso();
	test_profile();
	test_csv();
	test_sum();
	return done_testing();
}
