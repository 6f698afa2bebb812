/* SPDX-License-Identifier: GPL-3.0-or-later
 * A road value: prints as the expression that builds it; r1 + r2, r1 - r2,
 * k * r and r / k make new roads. */
#include "model_road.h"

#include <stdlib.h>
#include <string.h>

static void road_free(void *p) { isd_road_unref(p); }

static void road_print(FILE *out, const void *p, int digits, bool csv)
{
	(void)csv;
	char buf[512];
	size_t n = isd_road_snprint(buf, sizeof buf, p, digits);
	if (n < sizeof buf) {
		fputs(buf, out);
		return;
	}
	char *big = malloc(n + 1);
	if (big) {
		isd_road_snprint(big, n + 1, p, digits);
		fputs(big, out);
		free(big);
	}
}

static int road_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const char *s = NULL;
	if (strcmp(name, "kind") == 0)
		s = isd_road_kind_name(isd_road_kind(p));
	else if (strcmp(name, "domain") == 0)
		s = isd_road_domain_name(isd_road_domain(p));
	else if (strcmp(name, "max") == 0) {
		*out = isd_val_num(isd_road_max_abs(p), isd_dim_make(0, 1, 0, 0, 0));
		return ISD_OK;
	}
	if (!s)
		return ISD_E_NAME;
	return isd_val_str(s, strlen(s), out) ? ISD_OK : ISD_E_NOMEM;
}

/* A plain number (no unit) that scales a road. */
static bool scalar(struct isd_value v, double *k)
{
	if (v.kind != ISD_V_NUM || !isd_dim_is_none(v.u.q.dim))
		return false;
	*k = v.u.q.x;
	return true;
}

static int road_binop(enum isd_op_kind op, struct isd_value a, struct isd_value b,
                      struct isd_value *out, void *ctx)
{
	(void)ctx;
	struct isd_road *ra = isd_val_model_as(a, &isd_type_road);
	struct isd_road *rb = isd_val_model_as(b, &isd_type_road);
	struct isd_road *r = NULL, *tmp = NULL;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	double k;
	enum isd_status st;
	if (ra && rb && (op == ISD_OPK_ADD || op == ISD_OPK_SUB)) {
		st = op == ISD_OPK_ADD ? ISD_OK : isd_road_scale(rb, -1, &tmp, &dg);
		if (st == ISD_OK)
			st = isd_road_add(ra, tmp ? tmp : rb, &r, &dg);
		isd_road_unref(tmp);
	} else if (ra && op == ISD_OPK_MUL && scalar(b, &k)) {
		st = isd_road_scale(ra, k, &r, &dg);
	} else if (rb && op == ISD_OPK_MUL && scalar(a, &k)) {
		st = isd_road_scale(rb, k, &r, &dg);
	} else if (ra && op == ISD_OPK_DIV && scalar(b, &k) && k != 0) {
		st = isd_road_scale(ra, 1 / k, &r, &dg);
	} else {
		return ISD_E_TYPE;
	}
	if (st != ISD_OK)
		return st;
	return isd_val_road(r, out) ? ISD_OK : ISD_E_NOMEM;
}

const struct isd_model_type isd_type_road = {
	.name = "road",
	.free = road_free,
	.print = road_print,
	.field = road_field,
	.binop = road_binop,
	.a_name = "a road",
};

bool isd_val_road(struct isd_road *r, struct isd_value *out)
{
	return isd_val_model(&isd_type_road, r, out);
}

/* ---- left and right tracks ---- */

static void tracks_free(void *p)
{
	isd_tracks_fini(p);
	free(p);
}

static void tracks_print(FILE *out, const void *p, int digits, bool csv)
{
	const struct isd_tracks *t = p;
	fputs("tracks(", out);
	road_print(out, t->left, digits, csv);
	fputs(", ", out);
	road_print(out, t->right, digits, csv);
	fputc(')', out);
}

static int tracks_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const struct isd_tracks *t = p;
	if (strcmp(name, "left") == 0 || strcmp(name, "right") == 0)
		return isd_val_road(isd_road_ref(name[0] == 'l' ? t->left : t->right), out) ? ISD_OK : ISD_E_NOMEM;
	return ISD_E_NAME;
}

const struct isd_model_type isd_type_tracks = {
	.name = "tracks",
	.free = tracks_free,
	.print = tracks_print,
	.field = tracks_field,
	.a_name = "a pair of tracks (tracks(...))",
};

bool isd_val_tracks(struct isd_tracks *t, struct isd_value *out)
{
	struct isd_tracks *p = malloc(sizeof *p);
	if (!p) {
		isd_tracks_fini(t);
		return false;
	}
	*p = *t;
	return isd_val_model(&isd_type_tracks, p, out);
}
