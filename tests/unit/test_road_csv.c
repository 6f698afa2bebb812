/* SPDX-License-Identifier: GPL-3.0-or-later
 * What export() writes, profile() reads back: every road kind sampled as
 * sample() does (t, x = V t, z), written by the CSV writer export() uses
 * with its columns in m, mm or cm (and t in s or ms for a time profile),
 * parsed by the profile reader, and sampled again at the same instants.
 *
 * Tolerance.  The writer prints v = x / f in the column's unit f to the
 * shortest text that reads back as v, and the reader takes v f: in SI
 * units (f = 1) that is x itself, so the heights must be equal to the last
 * bit.  For f != 1 the two roundings of x / f and v f leave x' within
 * 2 eps |x| of x (one half-ulp each, relative), and no choice of text can
 * do better (some x are not v f for any double v); the resampled height
 * then differs by at most 2 eps |z| plus the profile's slope times
 * 2 eps |x|.  The test allows twice that.  The header errors name file,
 * line, column and unit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isd/road.h"
#include "isd/table.h"
#include "isd/units.h"
#include "tap.h"

static struct isd_diag dg;

#define NS 201
static const double V = 12.5, DT = 0.005; /* 2.5 km/h steps of 6.25 cm, 1 s */

struct unit {
	const char *text;
	double f;
};

static struct unit unit(const char *text)
{
	struct isd_unit u;
	size_t bo, bl;
	if (isd_unit_parse(text, strlen(text), &u, &bo, &bl) != ISD_OK)
		u.factor = NAN;
	return (struct unit){text, u.factor};
}

/* The CSV text of (t, x, z) samples of r with the given units; the x
 * column only when with_x (a time profile otherwise).  Caller frees. */
static char *export_csv(const double *t, const double *x, const double *z, bool with_x,
                        struct unit ut, struct unit ul)
{
	static const struct isd_dim dl = ISD_DIM_LENGTH, dtm = ISD_DIM_TIME;
	struct isd_table *tb = isd_table_new(NS);
	double *ct = isd_table_add_num(tb, "t", dtm, ut.f == 1 ? NULL : ut.text, ut.f);
	double *cx =
	        with_x ? isd_table_add_num(tb, "x", dl, ul.f == 1 ? NULL : ul.text, ul.f) : NULL;
	double *cz = isd_table_add_num(tb, "z", dl, ul.f == 1 ? NULL : ul.text, ul.f);
	memcpy(ct, t, sizeof(double) * NS);
	if (cx)
		memcpy(cx, x, sizeof(double) * NS);
	memcpy(cz, z, sizeof(double) * NS);
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	isd_table_fprint_csv(f, tb, 0, "\r\n"); /* as export() writes files */
	fclose(f);
	isd_table_free(tb);
	return buf;
}

/* Read text back and compare with the samples; the worst deviation in
 * units of its allowance, -1 when reading failed. */
static double round_trip(const char *label, const double *t, const double *x, const double *z,
                         bool with_x, struct unit ut, struct unit ul)
{
	char *csv = export_csv(t, x, z, with_x, ut, ul);
	struct isd_road *p = NULL;
	isd_diag_clear(&dg);
	enum isd_status st =
	        isd_road_profile_parse("road.csv", csv, strlen(csv), ISD_ROAD_HOLD, &p, &dg);
	free(csv);
	if (st != ISD_OK) {
		ok(0, "%s: read back: %s", label, dg.msg);
		return -1;
	}
	ok(isd_road_domain(p) == (with_x ? ISD_ROAD_SPACE : ISD_ROAD_TIME), "%s: read as a %s road",
	   label, with_x ? "space" : "time");
	bool si = ut.f == 1 && ul.f == 1;
	double worst = 0, pos_scale = with_x ? V * t[NS - 1] : t[NS - 1];
	const double eps = 0x1p-52;
	for (size_t i = 0; i < NS; ++i) {
		double zr = isd_road_height(p, V, t[i]);
		double slope = 0;
		for (size_t j = i ? i - 1 : 0; j < i + 1 && j + 1 < NS; ++j)
			slope = fmax(slope, fabs(z[j + 1] - z[j]) /
			                            (with_x ? x[j + 1] - x[j] : t[j + 1] - t[j]));
		double allow = 2 * (2 * eps * fabs(z[i]) + slope * 2 * eps * pos_scale);
		double dev = fabs(zr - z[i]);
		if (si)
			worst = fmax(worst, dev == 0 ? 0 : INFINITY);
		else
			worst = fmax(worst, dev == 0 ? 0 : allow > 0 ? dev / allow : INFINITY);
	}
	ok(worst <= 1, "%s: %s (worst %.3g of the allowance)", label,
	   si ? "equal to the last bit" : "within 2 (2 eps |z| + slope 2 eps |x|)", worst);
	isd_road_unref(p);
	return worst;
}

static void test_round_trips(void)
{
	struct isd_road *roads[16] = {0};
	const char *names[16] = {0};
	size_t nr = 0;
	double amp[3] = {0.01, 0.004, 0.002}, fr[3] = {0.3, 1.1, 2.9}, ph[3] = {0, 1, 2};
	enum isd_status st = ISD_OK;
#define ROAD(label, call)          \
	do {                       \
		names[nr] = label; \
		if (st == ISD_OK)  \
			st = call; \
		++nr;              \
	} while (0)
	ROAD("step (space)", isd_road_step(0.05, 3.0, ISD_ROAD_SPACE, &roads[nr], &dg));
	ROAD("step (time)", isd_road_step(0.05, 0.3, ISD_ROAD_TIME, &roads[nr], &dg));
	ROAD("bump (space)", isd_road_bump(0.08, 2.0, 1.0, ISD_ROAD_SPACE, &roads[nr], &dg));
	ROAD("bump (time)", isd_road_bump(0.08, 0.2, 0.1, ISD_ROAD_TIME, &roads[nr], &dg));
	ROAD("sine (space)", isd_road_sine(0.02, 0.7, ISD_ROAD_SPACE, &roads[nr], &dg));
	ROAD("sine (time)", isd_road_sine(0.02, 3.0, ISD_ROAD_TIME, &roads[nr], &dg));
	ROAD("sines", isd_road_sines(amp, fr, ph, 3, ISD_ROAD_SPACE, &roads[nr], &dg));
	ROAD("humps", isd_road_humps(0.015, 0.5, 0.5, 6, 2, 1.0, &roads[nr], &dg));
	ROAD("iso8608", isd_road_iso8608("C", 3, 0.011, 2.83, 200, &roads[nr], &dg));
	if (st != ISD_OK) {
		ok(0, "roads: %s", dg.msg);
		return;
	}
	double ps[4] = {0, 2, 5, 9}, pz[4] = {0, 0.03, -0.01, 0.02};
	ROAD("profile",
	     isd_road_profile(ps, pz, 4, ISD_ROAD_SPACE, ISD_ROAD_HOLD, &roads[nr], &dg));
	ROAD("sum", isd_road_add(roads[0], roads[4], &roads[nr], &dg));
	ROAD("scale", isd_road_scale(roads[2], -1.5, &roads[nr], &dg));
	if (st != ISD_OK) {
		ok(0, "roads: %s", dg.msg);
		return;
	}
	const struct unit lens[3] = {unit("m"), unit("mm"), unit("cm")};
	const struct unit times[2] = {unit("s"), unit("ms")};
	double t[NS], x[NS], z[NS];
	for (size_t k = 0; k < nr; ++k) {
		for (size_t i = 0; i < NS; ++i) {
			t[i] = (double)i * DT; /* as sample() */
			x[i] = V * t[i];
			z[i] = isd_road_height(roads[k], V, t[i]);
		}
		char label[96];
		for (size_t u = 0; u < 3; ++u) {
			snprintf(label, sizeof label, "%s: t, x, z in s, %s, %s", names[k],
			         lens[u].text, lens[u].text);
			round_trip(label, t, x, z, true, times[0], lens[u]);
			for (size_t w = 0; w < 2; ++w) {
				snprintf(label, sizeof label, "%s: t, z in %s, %s", names[k],
				         times[w].text, lens[u].text);
				round_trip(label, t, x, z, false, times[w], lens[u]);
			}
		}
	}
	for (size_t k = 0; k < nr; ++k)
		isd_road_unref(roads[k]);
}

/* The case: a road exported in mm is not 1000 times too large. */
static void test_mm(void)
{
	const char *csv = "x [mm],z [mm]\r\n0,0\r\n10000,10\r\n";
	struct isd_road *p = NULL;
	if (isd_road_profile_parse("road.csv", csv, strlen(csv), ISD_ROAD_HOLD, &p, &dg) !=
	    ISD_OK) {
		ok(0, "mm: %s", dg.msg);
		return;
	}
	is_rel(isd_road_height(p, 1, 10), 0.01, 1e-15, "10000 mm along, 10 mm high: 1 cm at 10 m");
	is_rel(isd_road_height(p, 1, 5), 0.005, 1e-15, "0.5 cm half way");
	isd_road_unref(p);
	/* no unit: metres, the documented default */
	csv = "distance,height\n0,0\n10,0.01\n";
	if (isd_road_profile_parse("road.csv", csv, strlen(csv), ISD_ROAD_HOLD, &p, &dg) !=
	    ISD_OK) {
		ok(0, "plain: %s", dg.msg);
		return;
	}
	is_rel(isd_road_height(p, 1, 10), 0.01, 0, "a plain header: metres");
	isd_road_unref(p);
	/* a title line without units, as files had before headers had units:
	 * distance,height in metres whatever its word count */
	csv = "measured road A, lane 2, 2024\n0,0\n10,0.01\n";
	if (isd_road_profile_parse("road.csv", csv, strlen(csv), ISD_ROAD_HOLD, &p, &dg) !=
	    ISD_OK) {
		ok(0, "title: %s", dg.msg);
		return;
	}
	is_rel(isd_road_height(p, 1, 10), 0.01, 0, "a title line: metres");
	isd_road_unref(p);
	/* blanks between the columns, units in brackets */
	csv = "x [km]   z [mm]\n0 0\n0.01 10\n";
	if (isd_road_profile_parse("road.csv", csv, strlen(csv), ISD_ROAD_HOLD, &p, &dg) !=
	    ISD_OK) {
		ok(0, "blanks: %s", dg.msg);
		return;
	}
	is_rel(isd_road_height(p, 1, 10), 0.01, 1e-15, "blank-separated header with units");
	isd_road_unref(p);
}

static void test_errors(void)
{
	const struct {
		const char *csv, *want;
	} bad[] = {
	        {"x [m],z [furlong]\n0,0\n1,1\n",
	         "road.csv:1:10: column 2 'z [furlong]': unknown unit 'furlong'"},
	        {"x [m],z [s]\n0,0\n1,1\n",
	         "road.csv:1:7: column 2 'z [s]': the height must be a length, got time"},
	        {"m [kg],z [m]\n0,0\n1,1\n", "road.csv:1:1: column 1 'm [kg]': the position must "
	                                     "be a distance or a time, got mass"},
	        {"x [m,z [m]\n0,0\n1,1\n",
	         "road.csv:1:1: column 1 'x [m': the unit's '[' is not closed"},
	        {"t [s],x [m],z [m]\n0,0,0\n1,1\n",
	         "road.csv:3: expected 3 numbers (one per column of the header), got '1,1'"},
	        {"x [mm]\n0\n1\n", "road.csv:1: the header names 1 column, a profile needs two"},
	        {"x [m],z [m]\n0,0\n1e308,1\n", NULL},
	        {"x [km],z [m]\n0,0\n1e306,1\n",
	         "road.csv:3: numbers must be finite (got inf and 1 in SI)"},
	        {"t [ms],z [m]\n5,0\n5,1\n", "road.csv:3: time 0.005 s does not come after the "
	                                     "previous one (0.005 s); times must increase"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
		struct isd_road *p = NULL;
		isd_diag_clear(&dg);
		enum isd_status st = isd_road_profile_parse(
		        "road.csv", bad[i].csv, strlen(bad[i].csv), ISD_ROAD_HOLD, &p, &dg);
		if (!bad[i].want) {
			ok(st == ISD_OK, "accepted: %s", dg.msg);
			isd_road_unref(p);
			continue;
		}
		ok(st == ISD_E_IO && p == NULL, "refused: %s", bad[i].want);
		ok(strncmp(dg.msg, bad[i].want, strlen(bad[i].want)) == 0, "message: %s", dg.msg);
	}
}

int main(void)
{
	test_mm();
	test_errors();
	test_round_trips();
	return done_testing();
}
