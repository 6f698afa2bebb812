/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/tracks.h"

#include <math.h>
#include <string.h>

enum isd_status isd_tracks_init(struct isd_tracks *tr, struct isd_road *left,
                                struct isd_road *right, struct isd_diag *dg)
{
	memset(tr, 0, sizeof *tr);
	if (!left || !right)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "tracks: no %s road",
		                  left ? "right" : "left");
	tr->left = isd_road_ref(left);
	tr->right = isd_road_ref(right);
	return ISD_OK;
}

void isd_tracks_fini(struct isd_tracks *tr)
{
	if (!tr)
		return;
	isd_road_unref(tr->left);
	isd_road_unref(tr->right);
	memset(tr, 0, sizeof *tr);
}

/* zR = rho zL + sqrt(1 - rho^2) zI (tracks.h); the road constructors check
 * gd0, the band and N. */
enum isd_status isd_tracks_iso8608(double gd0, uint64_t seed, double n_min, double n_max, size_t N,
                                   double rho, struct isd_tracks *out, struct isd_diag *dg)
{
	memset(out, 0, sizeof *out);
	if (!isfinite(rho) || rho < -1 || rho > 1)
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG,
		                  "tracks: coherence rho must be between -1 and 1 (got %g)", rho);
	struct isd_road *zl = NULL, *zi = NULL, *a = NULL, *b = NULL, *zr = NULL;
	enum isd_status st = isd_road_iso8608_gd(gd0, seed, n_min, n_max, N, &zl, dg);
	if (st)
		return st;
	if (rho == 1) {
		zr = isd_road_ref(zl);
	} else if ((st = isd_road_iso8608_gd(gd0, seed ^ ISD_TRACKS_SEED_MIX, n_min, n_max, N, &zi,
	                                     dg))) {
		goto out;
	} else if (rho == 0) {
		zr = isd_road_ref(zi);
	} else if (!(st = isd_road_scale(zl, rho, &a, dg)) &&
	           !(st = isd_road_scale(zi, sqrt(1 - rho * rho), &b, dg))) {
		st = isd_road_add(a, b, &zr, dg);
	}
	if (!st) {
		out->left = zl;
		out->right = zr;
		zl = zr = NULL;
	}
out:
	isd_road_unref(zl);
	isd_road_unref(zi);
	isd_road_unref(a);
	isd_road_unref(b);
	isd_road_unref(zr);
	return st;
}
