/* SPDX-License-Identifier: GPL-3.0-or-later
 * The arguments of a four-wheeled car that take one value for every corner
 * or one per corner (full() and vehicle()): the same rules and messages for
 * both, the order of the corners named by the caller. */
#include <math.h>

#include "angle_note.h"
#include "builtins.h"
#include "model_air.h"

static const struct isd_list *list_of_four(struct isd_value a)
{
	const struct isd_list *l = a.kind == ISD_V_LIST ? (const struct isd_list *)a.u.o : NULL;
	return l && l->n == 4 ? l : NULL;
}

enum isd_status isd_arg_corners(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                struct isd_dim want, double def, const char *order, double v[4])
{
	for (size_t k = 0; k < 4; ++k)
		v[k] = def;
	if (!c->present[i])
		return ISD_OK;
	struct isd_value a = c->args[i];
	if (a.kind == ISD_V_NUM) {
		enum isd_status st = isd_arg_num(cx, c, i, want, &v[0]);
		v[1] = v[2] = v[3] = v[0];
		return st;
	}
	const struct isd_list *l = list_of_four(a);
	if (!l && a.kind == ISD_V_LIST)
		return isd_arg_error(cx, c, i, ISD_E_ARG,
		                     "must be one value or a list of four (%s), got a list of %zu",
		                     order, ((const struct isd_list *)a.u.o)->n);
	if (!l)
		return isd_arg_error(cx, c, i, ISD_E_TYPE,
		                     "must be one value or a list of four (%s), got %s", order,
		                     isd_val_a_type_name(a));
	char dw[64], dg[64];
	for (size_t k = 0; k < 4; ++k) {
		struct isd_value e = l->v[k];
		isd_dim_describe(want, dw, sizeof dw);
		if (e.kind != ISD_V_NUM)
			return isd_arg_error(cx, c, i, ISD_E_TYPE,
			                     "element %zu must be %s%s, got %s", k, isd_article(dw),
			                     dw, isd_val_a_type_name(e));
		if (!isd_dim_compatible(e.u.q.dim, want)) {
			isd_dim_describe(e.u.q.dim, dg, sizeof dg);
			return isd_arg_error(cx, c, i, ISD_E_DIM,
			                     "element %zu must be %s%s, got %s%s", k,
			                     isd_article(dw), dw, isd_article(dg), dg);
		}
		/* as isd_arg_num refuses a NaN given for all four corners */
		if (isnan(e.u.q.x))
			return isd_arg_error(cx, c, i, ISD_E_ARG,
			                     "element %zu is not a number (NaN)", k);
		isd_angle_note_arg(cx, c, i, e, want);
		v[k] = e.u.q.x;
	}
	return ISD_OK;
}

enum isd_status isd_arg_struts(struct isd_ctx *cx, const struct isd_call *c, size_t i_struts,
                               size_t i_strut, const char *order, struct isd_net *strut[4])
{
	if (c->present[i_struts]) {
		struct isd_value a = c->args[i_struts];
		const struct isd_list *l = list_of_four(a);
		if (!l && a.kind == ISD_V_LIST)
			return isd_arg_error(
			        cx, c, i_struts, ISD_E_ARG,
			        "must be a list of four networks (%s), got a list of %zu", order,
			        ((const struct isd_list *)a.u.o)->n);
		if (!l)
			return isd_arg_error(cx, c, i_struts, ISD_E_TYPE,
			                     "must be a list of four networks (%s), got %s", order,
			                     isd_val_a_type_name(a));
		for (size_t k = 0; k < 4; ++k)
			if (!(strut[k] = isd_val_as_net(l->v[k])))
				return isd_arg_error(cx, c, i_struts, ISD_E_TYPE,
				                     "element %zu must be a network, got %s", k,
				                     isd_val_a_type_name(l->v[k]));
		return ISD_OK;
	}
	if (c->present[i_strut]) {
		struct isd_net *net = isd_val_as_net(c->args[i_strut]);
		if (!net)
			return isd_arg_error(cx, c, i_strut, ISD_E_TYPE,
			                     "must be a network, got %s",
			                     isd_val_a_type_name(c->args[i_strut]));
		for (size_t k = 0; k < 4; ++k)
			strut[k] = net;
		return ISD_OK;
	}
	return isd_errorf(
	        cx->dg, c->loc, ISD_E_ARG,
	        "%s(): missing argument '%s' (a list of four networks: %s), or %s = for every "
	        "corner",
	        c->bi->name, c->bi->params[i_struts], order, c->bi->params[i_strut]);
}
