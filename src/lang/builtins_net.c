/* SPDX-License-Identifier: GPL-3.0-or-later
 * Network builtins: spring, damper, inerter, series, parallel, bridge and the
 * queries admittance, stiffness, static_stiffness, elements, counts,
 * positive_real, and admittance_strut (a strut given by its admittance). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "model_air.h"
#include "model_device.h"
#include "model_net.h"
#include "model_nlnet.h"

static const struct isd_dim dim_stiffness = ISD_DIM_STIFFNESS;
static const struct isd_dim dim_damping = ISD_DIM_DAMPING;
static const struct isd_dim dim_frequency = ISD_DIM_FREQ;

/* The library's error, placed on argument i. */
static enum isd_status at_arg(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                              enum isd_status st)
{
	if (cx->dg->loc.src == ISD_SRC_NONE) {
		cx->dg->loc = c->locs[i];
		cx->dg->caret = c->locs[i].off;
	}
	return st;
}

static enum isd_status element(struct isd_ctx *cx, const struct isd_call *c, struct isd_dim dim,
                               enum isd_status (*make)(double, struct isd_net **, struct isd_diag *),
                               struct isd_value *out)
{
	double x;
	enum isd_status st = isd_arg_num(cx, c, 0, dim, &x);
	if (st != ISD_OK)
		return st;
	if (!(x > 0))
		return isd_arg_error(cx, c, 0, ISD_E_ARG, "must be positive, got %g (leave the element out instead)", x);
	struct isd_net *net;
	if ((st = make(x, &net, cx->dg)) != ISD_OK)
		return at_arg(cx, c, 0, st);
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_spring(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return element(cx, c, dim_stiffness, isd_net_spring, out);
}

static enum isd_status bi_damper(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return element(cx, c, dim_damping, isd_net_damper, out);
}


/* The arguments of series()/parallel(), lists flattened: v[k] and where
 * it was written. */
struct flat_arg {
	struct isd_value v;
	struct isd_loc loc;
	size_t argno;
};

/* series()/parallel() with a nonlinear device among the arguments: a
 * nonlinear strut, each argument a device, a network or a nonlinear strut;
 * an air spring is refused (simulate() has one nonlinear model at a time). */
static enum isd_status combine_nl(struct isd_ctx *cx, const struct isd_call *c, bool series,
                                  const struct flat_arg *a, size_t n, struct isd_value *out)
{
	struct isd_nlnet **kids = calloc(n, sizeof *kids), *res = NULL;
	if (!kids)
		return isd_err_nomem(cx, c->loc);
	enum isd_status st = ISD_OK;
	for (size_t i = 0; i < n && st == ISD_OK; ++i) {
		bool nomem = false;
		if (isd_val_model_as(a[i].v, &isd_type_air))
			st = isd_errorf(cx->dg, a[i].loc, ISD_E_TYPE,
			                "%s(): argument %zu is an air spring, and another argument a "
			                "nonlinear inerter device: simulate() runs one of the two "
			                "nonlinear models at a time (linearize() the device, or the air "
			                "spring, first)",
			                c->bi->name, a[i].argno);
		else if (!(kids[i] = isd_val_to_nlnet(a[i].v, &nomem)))
			st = nomem ? isd_err_nomem(cx, a[i].loc)
			           : isd_errorf(cx->dg, a[i].loc, ISD_E_TYPE,
			                        "%s(): argument %zu must be a network or an inerter "
			                        "device, got %s",
			                        c->bi->name, a[i].argno, isd_val_a_type_name(a[i].v));
	}
	if (st == ISD_OK && (st = (series ? isd_nlnet_series : isd_nlnet_parallel)(kids, n, &res,
	                                                                         cx->dg)) != ISD_OK)
		isd_diag_default_loc(cx->dg, c->loc);
	for (size_t i = 0; i < n; ++i)
		isd_nlnet_unref(kids[i]);
	free(kids);
	if (st != ISD_OK)
		return st;
	return isd_val_nlnet(res, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* series(...) and parallel(...) with a nonlinear device among the
 * arguments (lists flattened) go to combine_nl; *done says so. */
static enum isd_status maybe_nonlinear(struct isd_ctx *cx, const struct isd_call *c, size_t n,
                                       bool series, struct isd_value *out, bool *done)
{
	*done = false;
	bool any = false;
	for (size_t i = 0; i < c->nrest && !any; ++i) {
		const struct isd_value *v = &c->rest[i];
		size_t m = 1;
		if (v->kind == ISD_V_LIST) {
			m = ((const struct isd_list *)v->u.o)->n;
			v = ((const struct isd_list *)v->u.o)->v;
		}
		for (size_t j = 0; j < m && !any; ++j)
			any = isd_val_is_nonlinear_strut(v[j]);
	}
	if (!any)
		return ISD_OK;
	*done = true;
	struct flat_arg *a = malloc(n * sizeof *a);
	if (!a)
		return isd_err_nomem(cx, c->loc);
	size_t k = 0;
	for (size_t i = 0; i < c->nrest; ++i) {
		const struct isd_value *v = &c->rest[i];
		size_t m = 1;
		if (v->kind == ISD_V_LIST) {
			m = ((const struct isd_list *)v->u.o)->n;
			v = ((const struct isd_list *)v->u.o)->v;
		}
		for (size_t j = 0; j < m; ++j)
			a[k++] = (struct flat_arg){v[j], c->restlocs[i], i + 1};
	}
	enum isd_status st = combine_nl(cx, c, series, a, n, out);
	free(a);
	return st;
}

/* series(...) and parallel(...): networks, or lists of networks, flattened. */
static enum isd_status combine(struct isd_ctx *cx, const struct isd_call *c,
                               enum isd_status (*make)(struct isd_net *const *, size_t,
                                                       struct isd_net **, struct isd_diag *),
                               struct isd_value *out)
{
	size_t n = 0;
	for (size_t i = 0; i < c->nrest; ++i)
		n += c->rest[i].kind == ISD_V_LIST ? ((const struct isd_list *)c->rest[i].u.o)->n : 1;
	if (n == 0)
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG, "%s() needs at least one network", c->bi->name);
	struct isd_net *few[8]; /* most networks are built a few elements at a time */
	struct isd_net **kids = n <= 8 ? few : malloc(n * sizeof *kids);
	if (!kids)
		return isd_err_nomem(cx, c->loc);
	size_t k = 0;
	enum isd_status st = ISD_OK;
	/* parallel(air spring, others...): still an air spring (with the others
	 * in parallel), so that simulate() can run its nonlinear model; the air
	 * springs are counted as the networks are gathered (nair matters only
	 * when every argument is one) */
	const struct isd_air_obj *air = NULL;
	size_t nair = 0;
	for (size_t i = 0; i < c->nrest && st == ISD_OK; ++i) {
		const struct isd_value *v = &c->rest[i];
		size_t m = 1;
		if (v->kind == ISD_V_LIST) {
			m = ((const struct isd_list *)v->u.o)->n;
			v = ((const struct isd_list *)v->u.o)->v;
		}
		for (size_t j = 0; j < m; ++j) {
			struct isd_net *net = isd_val_model_as(v[j], &isd_type_network);
			const struct isd_air_obj *a = net ? NULL : isd_val_model_as(v[j], &isd_type_air);
			if (a) {
				air = a;
				++nair;
				net = a->lin;
			}
			if (!net) {
				/* not a network: a nonlinear device among the arguments
				 * makes a nonlinear strut of them all, else an error */
				bool done;
				st = maybe_nonlinear(cx, c, n, make == isd_net_series, out, &done);
				if (done) {
					if (kids != few)
						free(kids);
					return st;
				}
				st = isd_errorf(cx->dg, c->restlocs[i], ISD_E_TYPE,
				                "%s(): argument %zu must be a network (spring, damper, inerter, "
				                "series or parallel), got %s",
				                c->bi->name, i + 1, isd_val_a_type_name(v[j]));
				break;
			}
			kids[k++] = net;
		}
	}
	size_t k2 = 0;
	if (st == ISD_OK && make == isd_net_parallel && nair == 1) {
		/* the others, plus what the air spring already had beside it */
		struct isd_net **others = malloc((n + 1) * sizeof *others);
		if (!others) {
			if (kids != few)
				free(kids);
			return isd_err_nomem(cx, c->loc);
		}
		for (size_t i = 0; i < n; ++i)
			if (kids[i] != air->lin)
				others[k2++] = kids[i];
		if (air->rest)
			others[k2++] = air->rest;
		struct isd_net *rest = NULL;
		if (k2 == 1)
			rest = isd_net_ref(others[0]);
		else if (k2 > 1 && (st = isd_net_parallel(others, k2, &rest, cx->dg)) != ISD_OK)
			isd_diag_default_loc(cx->dg, c->loc);
		free(others);
		if (kids != few)
			free(kids);
		if (st != ISD_OK)
			return st;
		st = isd_air_value(cx, c->loc, &air->p, rest, out);
		isd_net_unref(rest);
		return st;
	}
	struct isd_net *net = NULL;
	if (st == ISD_OK && (st = make(kids, n, &net, cx->dg)) != ISD_OK)
		isd_diag_default_loc(cx->dg, c->loc);
	if (kids != few)
		free(kids);
	if (st != ISD_OK)
		return st;
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_series(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return combine(cx, c, isd_net_series, out);
}

static enum isd_status bi_parallel(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	return combine(cx, c, isd_net_parallel, out);
}

/* bridge(a, b, c, d, e): five networks; a nonlinear device or an air
 * spring has no place in it (simulate() lays out nonlinear struts of
 * series and parallel groups only, and an air spring's model is a
 * strut of its own). */
static enum isd_status bi_bridge(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	static const char *const arm[] = {"the branch from terminal 1 to p",
	                                  "the branch from terminal 1 to q",
	                                  "the branch from p to terminal 2",
	                                  "the branch from q to terminal 2", "the arm from p to q"};
	struct isd_net *kids[ISD_NET_BRIDGE_ARMS];
	for (size_t i = 0; i < ISD_NET_BRIDGE_ARMS; ++i) {
		kids[i] = isd_val_model_as(c->args[i], &isd_type_network);
		if (kids[i])
			continue;
		if (isd_val_is_nonlinear_strut(c->args[i]))
			return isd_arg_error(cx, c, i, ISD_E_TYPE,
			                     "(%s) is a nonlinear inerter device or strut, which a bridge "
			                     "cannot hold (simulate() lays out series and parallel groups of "
			                     "them only): linearize() it, or put the device beside the bridge",
			                     arm[i]);
		if (isd_val_model_as(c->args[i], &isd_type_air))
			return isd_arg_error(cx, c, i, ISD_E_TYPE,
			                     "(%s) is an air spring, which a bridge cannot hold (its "
			                     "nonlinear model is a strut of its own): put it beside the "
			                     "bridge, parallel(air, bridge(...))",
			                     arm[i]);
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "(%s) must be a network, got %s", arm[i],
		                     isd_val_a_type_name(c->args[i]));
	}
	struct isd_net *net;
	enum isd_status st = isd_net_bridge(kids, &net, cx->dg);
	if (st != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		return st;
	}
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status want_net(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                struct isd_net **net)
{
	*net = isd_val_as_net(c->args[i]);
	if (!*net)
		return isd_arg_error(cx, c, i, ISD_E_TYPE, "must be a network, got %s",
		                     isd_val_a_type_name(c->args[i]));
	return ISD_OK;
}

static enum isd_status bi_admittance(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_net *net;
	enum isd_status st = want_net(cx, c, 0, &net);
	if (st != ISD_OK)
		return st;
	return isd_val_rational(isd_net_admittance(net), out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_stiffness(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_net *net;
	enum isd_status st = want_net(cx, c, 0, &net);
	if (st != ISD_OK)
		return st;
	struct isd_rat K;
	isd_net_dynamic_stiffness(net, &K);
	return isd_val_rational(&K, out) ? ISD_OK
	       : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_static_stiffness(struct isd_ctx *cx, const struct isd_call *c,
                                           struct isd_value *out)
{
	struct isd_net *net;
	enum isd_status st = want_net(cx, c, 0, &net);
	if (st == ISD_OK)
		*out = isd_val_num(isd_net_static_stiffness(net), dim_stiffness);
	return st;
}

static enum isd_status bi_elements(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_net *net;
	enum isd_status st = want_net(cx, c, 0, &net);
	if (st != ISD_OK)
		return st;
	size_t n = isd_net_elements(net, NULL, 0);
	const struct isd_net **v = malloc((n ? n : 1) * sizeof *v);
	struct isd_list *l = isd_list_new(n);
	if (!v || !l) {
		free(v);
		if (l)
			isd_val_unref(isd_val_list(l));
		return isd_err_nomem(cx, c->loc);
	}
	isd_net_elements(net, v, n);
	for (size_t i = 0; i < n; ++i)
		if (!isd_val_net(isd_net_ref((struct isd_net *)v[i]), &l->v[i])) {
			free(v);
			isd_val_unref(isd_val_list(l));
			return isd_err_nomem(cx, c->loc);
		}
	free(v);
	*out = isd_val_list(l);
	return ISD_OK;
}

static enum isd_status bi_counts(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_net *net;
	enum isd_status st = want_net(cx, c, 0, &net);
	if (st != ISD_OK)
		return st;
	struct isd_net_counts k;
	isd_net_count(net, &k);
	struct isd_record *r = isd_record_new(4);
	if (!r)
		return isd_err_nomem(cx, c->loc);
	bool okr = isd_record_set(r, 0, "springs", isd_val_num((double)k.springs, ISD_DIM_NONE)) &&
	           isd_record_set(r, 1, "dampers", isd_val_num((double)k.dampers, ISD_DIM_NONE)) &&
	           isd_record_set(r, 2, "inerters", isd_val_num((double)k.inerters, ISD_DIM_NONE)) &&
	           isd_record_set(r, 3, "elements", isd_val_num((double)k.elements, ISD_DIM_NONE));
	*out = isd_val_record(r);
	return okr ? ISD_OK : isd_err_nomem(cx, c->loc);
}

enum { PR_NET, PR_NUM, PR_DEN, PR_DETAIL };

/* The admittance to test: a network's, a rational function (admittance()),
 * or num and den (args_admittance.c). */
static enum isd_status pr_operand(struct isd_ctx *cx, const struct isd_call *c, struct isd_rat *q)
{
	return isd_arg_admittance(cx, c, PR_NET, PR_NUM, PR_DEN, q);
}

static enum isd_status pr_record(struct isd_ctx *cx, const struct isd_call *c,
                                 const struct isd_pr_verdict *v, struct isd_value *out)
{
	size_t n = v->has_w ? 6 : 2;
	struct isd_record *r = isd_record_new(n);
	if (!r)
		return isd_err_nomem(cx, c->loc);
	struct isd_value why;
	bool okr = isd_val_str(v->why, strlen(v->why), &why) &&
	           isd_record_set(r, 0, "pr", isd_val_bool(v->pr)) &&
	           isd_record_set(r, 1, "why", why);
	if (okr && v->has_w)
		okr = isd_record_set(r, 2, "w", isd_val_num(v->w, dim_frequency)) &&
		      isd_record_set(r, 3, "re", isd_val_num(v->re, dim_damping)) &&
		      isd_record_set(r, 4, "band_lo", isd_val_num(v->band_lo, dim_frequency)) &&
		      isd_record_set(r, 5, "band_hi", isd_val_num(v->band_hi, dim_frequency));
	*out = isd_val_record(r);
	return okr ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static enum isd_status bi_positive_real(struct isd_ctx *cx, const struct isd_call *c,
                                        struct isd_value *out)
{
	struct isd_rat q;
	enum isd_status st = pr_operand(cx, c, &q);
	if (st != ISD_OK)
		return st;
	bool detail = false;
	if ((st = isd_arg_bool(cx, c, PR_DETAIL, &detail)) != ISD_OK)
		return st;
	struct isd_pr_verdict v;
	if ((st = isd_rat_pr_verdict(&q, &v, cx->dg)) != ISD_OK)
		return at_arg(cx, c, c->present[PR_NET] ? PR_NET : PR_DEN, st);
	if (!detail) {
		*out = isd_val_bool(v.pr);
		return ISD_OK;
	}
	return pr_record(cx, c, &v, out);
}

/* admittance_strut(Q | num, den): the leaf standing for a given positive-real
 * admittance; Q may be a rational function (admittance(...),
 * best_admittance(...).Q) or a network, whose admittance it takes. */
static enum isd_status bi_strut(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_rat q;
	enum isd_status st = pr_operand(cx, c, &q);
	if (st != ISD_OK)
		return st;
	struct isd_net *net;
	if ((st = isd_net_admittance_leaf(&q, &net, cx->dg)) != ISD_OK)
		return at_arg(cx, c, c->present[PR_NET] ? PR_NET : PR_DEN, st);
	return isd_val_net(net, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

static const char *const p_k[] = {"k", NULL};
static const char *const p_c[] = {"c", NULL};
static const char *const p_b[] = {"b", "stiffness", "damping", "friction", "backlash", "quadratic", NULL};
static const char *const p_none[] = {NULL};
static const char *const p_net[] = {"net", NULL};
static const char *const p_pr[] = {"net", "num", "den", "detail", NULL};
static const char *const p_strut[] = {"Q", "num", "den", NULL};
static const char *const p_bridge[] = {"a", "b", "c", "d", "e", NULL};

const struct isd_builtin isd_builtins_net[] = {
	{"spring", p_k, 1, false, bi_spring, "spring(k)",
	 "A spring of stiffness k (force per displacement, e.g. 60 kN/m): admittance\n"
	 "Q(s) = k/s.",
	 "spring(60 kN/m)", "networks"},
	{"damper", p_c, 1, false, bi_damper, "damper(c)",
	 "A damper of damping coefficient c (force per velocity, e.g. 2 kN*s/m):\n"
	 "Q(s) = c.",
	 "damper(2 kN*s/m)", "networks"},
	{"inerter", p_b, 1, false, isd_bi_inerter,
	 "inerter(b, stiffness = inf, damping = 0, friction = 0, backlash = 0, quadratic = 0)",
	 "An inerter of inertance b (force per relative acceleration, in kg):\n"
	 "Q(s) = b s.  A built device adds a series `stiffness` (the screw's or\n"
	 "rack's compliance) and a parallel viscous `damping` (a fluid inerter's):\n"
	 "the network parallel(series(spring(stiffness), inerter(b)), damper(damping)),\n"
	 "Q(s) = 1/(1/(b s) + s/stiffness) + damping, which it prints as.  Coulomb\n"
	 "`friction` [N], `backlash` (half the free play, m) and `quadratic` damping\n"
	 "(force quadratic v|v|) make a nonlinear device, which is not a network:\n"
	 "series() and parallel() take it into a nonlinear strut, which a quarter\n"
	 "car's simulate() runs (a nodal model with friction F tanh(v/1e-4 m/s));\n"
	 "linearize(device, amplitude, freq) gives the network of its describing\n"
	 "functions (isd(7), Real inerters).  Its fields are the parameters.",
	 "inerter(50 kg, stiffness = 1 MN/m, damping = 100 N*s/m)", "networks"},
	{"series", p_none, 0, true, bi_series, "series(n1, n2, ...)",
	 "Networks connected end to end: the same force goes through each and the\n"
	 "relative velocities add, so the impedances 1/Q add.  Lists of networks\n"
	 "are flattened into the argument list.  With a nonlinear inerter device\n"
	 "among them the result is a nonlinear strut, printed as written: only a\n"
	 "quarter car's simulate() runs it, linearize(strut, amplitude, freq)\n"
	 "gives its network for every other analysis.",
	 "series(spring(10 kN/m), inerter(50 kg))", "networks"},
	{"parallel", p_none, 0, true, bi_parallel, "parallel(n1, n2, ...)",
	 "Networks side by side: the relative velocity is shared and the forces\n"
	 "add, so the admittances add.  With a nonlinear inerter device among them\n"
	 "the result is a nonlinear strut, as for series().",
	 "parallel(spring(60 kN/m), damper(2 kN*s/m))", "networks"},
	{"bridge", p_bridge, 5, false, bi_bridge, "bridge(a, b, c, d, e)",
	 "The bridge (Wheatstone) network of five branches, the smallest network\n"
	 "that is not series-parallel: terminals 1 and 2, inner nodes p and q,\n"
	 "a from 1 to p, b from 1 to q, c from p to 2, d from q to 2 and the arm e\n"
	 "from p to q; each branch is any network.  Its admittance, by nodal\n"
	 "analysis in the branch admittances, is\n"
	 "Q = [a b (c + d) + c d (a + b) + e (a + b)(c + d)] /\n"
	 "[(a + c)(b + d) + e (a + b + c + d)].  A balanced bridge (a d = b c)\n"
	 "carries nothing in its arm.  It goes wherever a network does, in\n"
	 "simulate() beside inerter devices too; a branch cannot be a nonlinear\n"
	 "device or an air spring.",
	 "bridge(spring(20 kN/m), damper(2 kN*s/m), inerter(100 kg), spring(40 kN/m), damper(1 kN*s/m))",
	 "networks"},
	{"admittance", p_net, 1, false, bi_admittance, "admittance(net)",
	 "The admittance Q(s) = force / relative velocity of the network, a\n"
	 "rational function of s with common factors cancelled and a monic\n"
	 "denominator, coefficients in SI (N*s/m at s in s^-1).  Its .num and .den\n"
	 "are the coefficient lists, highest power first.",
	 "admittance(parallel(spring(60 kN/m), damper(2 kN*s/m)))", "networks"},
	{"stiffness", p_net, 1, false, bi_stiffness, "stiffness(net)",
	 "The dynamic stiffness K(s) = s Q(s) = force / relative displacement [N/m].",
	 "stiffness(parallel(spring(60 kN/m), damper(2 kN*s/m)))", "networks"},
	{"static_stiffness", p_net, 1, false, bi_static_stiffness, "static_stiffness(net)",
	 "K(0), the stiffness at rest: springs count, dampers and inerters do not;\n"
	 "0 when a damper or inerter is in series with everything.",
	 "static_stiffness(parallel(spring(60 kN/m), series(spring(10 kN/m), inerter(50 kg))))",
	 "networks"},
	{"elements", p_net, 1, false, bi_elements, "elements(net)",
	 "The springs, dampers and inerters of the network, left to right.",
	 "elements(parallel(spring(60 kN/m), damper(2 kN*s/m)))", "networks"},
	{"counts", p_net, 1, false, bi_counts, "counts(net)",
	 "A record with the number of springs, dampers, inerters and elements.",
	 "counts(series(spring(10 kN/m), inerter(50 kg)))", "networks"},
	{"positive_real", p_pr, 0, false, bi_positive_real,
	 "positive_real(net | num = [...], den = [...], detail = false)",
	 "Whether the admittance Q(s) is positive real (realisable by a passive\n"
	 "network): of a network, of a rational function from admittance(), or of\n"
	 "Q = num/den with the coefficient lists (SI, highest power first).  The\n"
	 "test is exact, not sampled: after cancelling common factors, n + d must\n"
	 "be strictly Hurwitz (Routh array; no poles or zeros in Re s > 0, those on\n"
	 "the imaginary axis simple with positive residues) and Re Q(jw) =\n"
	 "E(w^2)/|d(jw)|^2 >= 0 for every w, decided by a Sturm sequence on the\n"
	 "polynomial E(x) and its sign between its roots.  A dip below zero\n"
	 "smaller than about 1e-10 of |Q| counts as touching zero.  With\n"
	 "detail = true: a record {pr, why} and, when Re Q < 0 is the reason, w\n"
	 "(where Re Q(jw) is least), re (that value) and the band band_lo ..\n"
	 "band_hi where it is negative (band_hi may be inf).",
	 "positive_real(num = [1, 0.5, 1], den = [1, 2, 4], detail = true)", "networks"},
	{"admittance_strut", p_strut, 0, false, bi_strut,
	 "admittance_strut(Q | num = [...], den = [...])",
	 "A strut given by its admittance alone, with no layout: Q a rational\n"
	 "function (admittance(...), best_admittance(...).Q), or Q = num/den with\n"
	 "the coefficient lists (SI, highest power first), or a network (its\n"
	 "admittance).  It must be positive real by positive_real's exact test,\n"
	 "else an error names the frequency where Re Q(jw) < 0; a positive-real\n"
	 "admittance is that of some passive network (Bott-Duffin), so the strut\n"
	 "is physical even before a network for it is chosen.  It goes wherever\n"
	 "a network does (quarter, rms, response, simulate, compare) and prints\n"
	 "as admittance_strut(num = [...], den = [...]); its static stiffness is the residue\n"
	 "of Q at s = 0, and it has no elements to count.",
	 "admittance_strut(num = [2000, 60000], den = [1, 0])", "networks"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
