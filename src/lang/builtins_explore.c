/* SPDX-License-Identifier: GPL-3.0-or-later
 * layouts(...) and explore(...): every series-parallel strut from a budget
 * of elements, each optimised on a quarter car and ranked.  Candidates are
 * independent, so they run on every core; each result goes to its
 * candidate's slot and the ranking sorts by (objective, index), so the
 * table is the same as a serial run's. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "builtins.h"
#include "choice.h"
#include "explore.h"
#include "explore_checkpoint.h"
#include "explore_family.h"
#include "isd/interrupt.h"
#include "isd/numfmt.h"
#include "isd/layouts.h"
#include "isd/optim.h"
#include "isd/ranks.h"
#include "model_net.h"
#include "model_table.h"
#include "note.h"
#include "tasks.h"

/* ---- the layout value ---- */

static void layout_free(void *p) { free(p); }

static void layout_print(FILE *out, const void *p, int digits, bool csv)
{
	(void)digits;
	(void)csv;
	fprintf(out, "layout %s", ((const struct isd_layout *)p)->str);
}

static int layout_field(const void *p, const char *name, struct isd_value *out, void *ctx)
{
	(void)ctx;
	const struct isd_layout *l = p;
	if (strcmp(name, "form") == 0)
		return isd_val_str(l->str, strlen(l->str), out) ? ISD_OK : ISD_E_NOMEM;
	if (strcmp(name, "elements") == 0) {
		*out = isd_val_num((double)l->nparams, ISD_DIM_NONE);
		return ISD_OK;
	}
	return ISD_E_NAME;
}

static const struct isd_model_type layout_type = {
	.name = "layout",
	.free = layout_free,
	.print = layout_print,
	.field = layout_field,
	.a_name = "a layout (from layouts())",
};

/* The layouts of a budget: arguments i_springs, i_springs + 1 (dampers),
 * + 2 (inerters) and + 3 (max_elements) of c, and the bridge layouts too
 * when argument i_bridges is true.  Without max_elements the kinds have
 * their own limits (2, 1, 1 by default) and the total is their sum; with
 * it, a kind not given has no limit of its own and both limits apply to
 * one that is.  *v (release with isd_layouts_free) and *n. */
static enum isd_status read_budget(struct isd_ctx *cx, const struct isd_call *c, size_t i_springs,
                                   size_t i_bridges, struct isd_layout **v, size_t *n)
{
	const size_t i_max = i_springs + 3;
	long S = 2, D = 1, B = 1, N = 0;
	enum isd_status st;
	*v = NULL;
	*n = 0;
	if (c->present[i_max]) {
		double x;
		if ((st = isd_arg_num(cx, c, i_max, ISD_DIM_NONE, &x)) != ISD_OK)
			return st;
		if (x != floor(x) || x < 1)
			return isd_arg_error(cx, c, i_max, ISD_E_ARG,
			                     "must be a whole number from 1 to %d, got %g",
			                     ISD_LAYOUT_MAXELEM, x);
		if (x > ISD_LAYOUT_MAXELEM) /* say how big the refused list would be */
			return isd_arg_error(cx, c, i_max, ISD_E_ARG,
			                     "must be at most %d (%d layouts of any mix), got %g: %d "
			                     "elements would already give %d layouts",
			                     ISD_LAYOUT_MAXELEM, ISD_LAYOUT_COUNT_MAX, x,
			                     ISD_LAYOUT_MAXELEM + 1, ISD_LAYOUT_COUNT_ABOVE);
		N = (long)x;
		S = D = B = N;
	}
	long *limit[3] = {&S, &D, &B};
	for (size_t k = 0; k < 3; ++k)
		if (c->present[i_springs + k] &&
		    (st = isd_arg_count(cx, c, i_springs + k, 0, ISD_LAYOUT_MAXELEM, limit[k])) != ISD_OK)
			return st;
	bool bridges = false;
	if ((st = isd_arg_bool(cx, c, i_bridges, &bridges)) != ISD_OK)
		return st;
	if (!c->present[i_max])
		N = S + D + B;
	if (bridges && N > ISD_LAYOUT_BRIDGE_MAXELEM && isd_note_due(cx, c->locs[i_bridges])) {
		char msg[256];
		snprintf(msg, sizeof msg,
		         "%s: the bridge layouts go to %d elements; of more, only the series-parallel "
		         "networks are listed, not the others (a bridge with a branch of three "
		         "elements, say)",
		         c->bi->name, ISD_LAYOUT_BRIDGE_MAXELEM);
		isd_note_print(cx, c->locs[i_bridges], msg);
	}
	if (bridges)
		st = isd_layouts_with_bridges((size_t)S, (size_t)D, (size_t)B, (size_t)N, v, n, cx->dg);
	else if (c->present[i_max])
		st = isd_layouts_enumerate_max((size_t)S, (size_t)D, (size_t)B, (size_t)N, v, n, cx->dg);
	else
		st = isd_layouts_enumerate((size_t)S, (size_t)D, (size_t)B, v, n, cx->dg);
	if (st != ISD_OK)
		isd_diag_default_loc(cx->dg, c->loc);
	return st;
}

static enum isd_status bi_layouts(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	struct isd_layout *v = NULL;
	size_t n = 0;
	enum isd_status st = read_budget(cx, c, 0, 4, &v, &n);
	if (st != ISD_OK)
		return st;
	struct isd_list *l = isd_list_new(n);
	bool okl = l != NULL;
	for (size_t i = 0; okl && i < n; ++i) {
		struct isd_layout *one = malloc(sizeof *one);
		okl = one && isd_val_model(&layout_type, one, &l->v[i]);
		if (okl)
			*one = v[i];
	}
	isd_layouts_free(v);
	if (!okl) {
		if (l)
			isd_val_unref(isd_val_list(l));
		return isd_err_nomem(cx, c->loc);
	}
	*out = isd_val_list(l);
	return ISD_OK;
}

static enum isd_status family_group(struct isd_ctx *cx, size_t k, void *ud)
{
	return isd_family_work_group(ud, k, cx->dg);
}

/* isd_layout_families with the layouts of each shape (independent
 * groups) as tasks on every core: the same result. */
static enum isd_status families_on_every_core(struct isd_ctx *cx, const struct isd_layout **l,
                                              size_t n, size_t *fam, int *deg, bool *settled)
{
	struct isd_family_work *w = NULL;
	enum isd_status st = isd_family_work_new(l, n, &w, cx->dg);
	if (st != ISD_OK)
		return st;
	const size_t ng = isd_family_work_groups(w), levels = isd_family_work_levels(w);
	bool done = true;
	/* the progress line names the element count the shapes are at */
	_Static_assert(ISD_FAMILY_MAX_ELEMENTS == 6, "a label for each element count");
	static const char *const label[ISD_FAMILY_MAX_ELEMENTS + 1] = {
	    "families", "families, 1 element", "families, 2 elements", "families, 3 elements",
	    "families, 4 elements", "families, 5 elements", "families, 6 elements"};
	for (size_t level = 1; done && level <= levels; ++level) {
		isd_family_work_level(w, level);
		done = isd_tasks_run(cx, ng, label[level], "shapes", family_group, w, &st) == ng;
	}
	if (done)
		isd_family_work_result(w, fam, deg, settled);
	isd_family_work_free(w);
	return st;
}

/* families(layouts): the table of layout, family, members and degree. */
static enum isd_status bi_families(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	enum isd_status st = isd_arg_type(cx, c, 0, ISD_V_LIST, "list of layouts");
	if (st != ISD_OK)
		return st;
	const struct isd_list *ls = (const struct isd_list *)c->args[0].u.o;
	size_t n = ls->n;
	const struct isd_layout **l = malloc((n ? n : 1) * sizeof *l);
	size_t *fam = malloc((n ? n : 1) * sizeof *fam);
	size_t *members = calloc(n ? n : 1, sizeof *members);
	int *deg = malloc((n ? n : 1) * sizeof *deg);
	bool *settled = malloc((n ? n : 1) * sizeof *settled);
	struct isd_table *t = NULL;
	if (!l || !fam || !members || !deg || !settled) {
		st = isd_err_nomem(cx, c->loc);
		goto done;
	}
	for (size_t i = 0; i < n; ++i)
		if (!(l[i] = isd_val_model_as(ls->v[i], &layout_type))) {
			st = isd_arg_error(cx, c, 0, ISD_E_TYPE,
			                   "must hold layouts (from layouts()), element %zu is %s", i,
			                   isd_val_a_type_name(ls->v[i]));
			goto done;
		} else if (l[i]->nparams > ISD_FAMILY_MAX_ELEMENTS) {
			st = isd_arg_error(cx, c, 0, ISD_E_ARG,
			                   "must hold layouts of at most %d elements, element %zu (%s) has "
			                   "%zu: larger catalogues are not checked",
			                   ISD_FAMILY_MAX_ELEMENTS, i, l[i]->str, l[i]->nparams);
			goto done;
		}
	if ((st = isd_ctx_charge(cx, (double)n * n, c->loc)) != ISD_OK)
		goto done;
	if ((st = families_on_every_core(cx, l, n, fam, deg, settled)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->loc);
		goto done;
	}
	for (size_t i = 0; i < n; ++i)
		++members[fam[i]];
	t = isd_table_new(n);
	char **form = t ? isd_table_add_str(t, "layout") : NULL;
	double *family = form ? isd_table_add_num(t, "family", ISD_DIM_NONE, NULL, 1) : NULL;
	double *size = family ? isd_table_add_num(t, "members", ISD_DIM_NONE, NULL, 1) : NULL;
	double *degree = size ? isd_table_add_num(t, "degree", ISD_DIM_NONE, NULL, 1) : NULL;
	char **sure = degree ? isd_table_add_str(t, "settled") : NULL;
	bool okt = sure != NULL;
	for (size_t i = 0; okt && i < n; ++i) {
		okt = (form[i] = strdup(l[i]->str)) && (sure[i] = strdup(settled[i] ? "yes" : "no"));
		family[i] = (double)(fam[i] + 1);
		size[i] = (double)members[fam[i]];
		degree[i] = deg[i];
	}
	if (!okt || !isd_val_table(t, out)) {
		isd_table_free(t);
		st = isd_err_nomem(cx, c->loc);
	}
done:
	free(l);
	free(fam);
	free(members);
	free(deg);
	free(settled);
	return st;
}

/* ---- explore ---- */

/* explore's first budget argument (springs; then dampers, inerters,
 * max_elements), after method; checkpoint; bridges, the budget's too */
enum { I_BUDGET = 9, I_CHECKPOINT = 13, I_BRIDGES = 14 };


/* J1 m/s^2, J3 N, J5 m. */
static const struct isd_dim measure_dims[3] = {ISD_DIM_ACC, ISD_DIM_FORCE, ISD_DIM_LENGTH};

static int measure_index(const char *name)
{
	static const char *const names[] = {"J1", "J3", "J5"};
	for (int i = 0; i < 3; ++i)
		if (strcmp(names[i], name) == 0)
			return i;
	return -1;
}

static int by_rank(const void *a, const void *b)
{
	const struct candidate *x = *(const struct candidate *const *)a, *y = *(const struct candidate *const *)b;
	if (isd_explore_bounded(x) != isd_explore_bounded(y))
		return isd_explore_bounded(x) ? -1 : 1;
	if (x->feasible != y->feasible)
		return x->feasible ? -1 : 1;
	if (x->f != y->f)
		return x->f < y->f ? -1 : 1;
	return x < y ? -1 : x > y; /* candidate order: the same as a serial run */
}

/* The limits argument i (a record such as {J3: 5 m/s^2, J5: 20 mm}) into
 * limit_of[0..*n) (indices into isd_rms.J) and limit[]: each key a measure,
 * each value positive, finite and of that measure's dimension; at most
 * EXPLORE_MAX_LIMITS.  ISD_E_TYPE, ISD_E_ARG or ISD_E_DIM at the argument. */
enum isd_status isd_arg_rms_limits(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                   int *limit_of, double *limit, size_t *n)
{
	enum isd_status st =
	        isd_arg_type(cx, c, i, ISD_V_RECORD, "record of limits {J3: ..., J5: ...}");
	if (st != ISD_OK)
		return st;
	const struct isd_record *r = (const struct isd_record *)c->args[i].u.o;
	if (r->n > EXPLORE_MAX_LIMITS)
		return isd_arg_error(cx, c, i, ISD_E_ARG, "has more than %d limits", EXPLORE_MAX_LIMITS);
	*n = 0;
	for (size_t j = 0; j < r->n; ++j) {
		int k = measure_index(r->keys[j]);
		if (k < 0 || r->v[j].kind != ISD_V_NUM)
			return isd_arg_error(cx, c, i, ISD_E_ARG,
			                     "must map J1, J3 or J5 to a positive limit, got '%s'",
			                     r->keys[j]);
		/* A bare number is refused: taking 5 as 5 m silently is how a
		 * limit meant in mm goes wrong. */
		char want[64], got[64], unit[32];
		struct isd_dim d = r->v[j].u.q.dim;
		if (!isd_dim_eq(d, measure_dims[k]))
			return isd_arg_error(
			        cx, c, i, ISD_E_DIM,
			        "limit %s must have the dimension of %s (%s), got %s%s", r->keys[j],
			        isd_dim_describe(measure_dims[k], want, sizeof want),
			        isd_dim_si_unit(measure_dims[k], unit, sizeof unit),
			        isd_dim_is_none(d) ? "a bare number"
			                           : isd_dim_describe(d, got, sizeof got),
			        isd_dim_is_none(d) ? " (give its unit)" : "");
		if (!(r->v[j].u.q.x > 0) || !isfinite(r->v[j].u.q.x))
			return isd_arg_error(cx, c, i, ISD_E_ARG,
			                     "limit %s must be positive and finite, got %g %s",
			                     r->keys[j], r->v[j].u.q.x, unit);
		limit_of[*n] = k;
		limit[(*n)++] = r->v[j].u.q.x;
	}
	return ISD_OK;
}

static enum isd_status read_limits(struct isd_ctx *cx, const struct isd_call *c, struct explore *e)
{
	return isd_arg_rms_limits(cx, c, 4, e->limit_of, e->limit, &e->nlimits);
}

/* Solve every candidate on every core and rank (isd_explore_run()); the
 * status of the whole run: an MPI failure, a failure in another rank, or
 * the first error of this one (its diagnostic moved to cx). */
static enum isd_status solve_all(struct isd_ctx *cx, const struct isd_call *c, struct explore *e)
{
	bool other_failed;
	if (!isd_explore_run(e, &other_failed))
		return isd_errorf(cx->dg, c->loc, ISD_E_NOMEM,
		                  "explore(): the MPI ranks could not exchange results");
	if (other_failed)
		return isd_errorf(
		        cx->dg, c->loc, ISD_E_ARG,
		        "explore(): failed in another MPI rank (run without mpirun to see why)");
	if (e->err != ISD_OK) {
		*cx->dg = e->dg;
		isd_diag_default_loc(cx->dg, c->loc);
		return e->err;
	}
	return ISD_OK;
}

/* The candidate's parameters as text ("12.5 kN/m, 3.1 kN*s/m, 200 kg") in
 * buf[size], at the given significant digits. */
static void format_params(const struct candidate *cd, int digits, char *buf, size_t size)
{
	buf[0] = '\0';
	size_t used = 0;
	size_t np = isd_layout_nparams(cd->layout);
	for (size_t k = 0; k < np && used < size; ++k) {
		enum isd_net_kind kind = isd_layout_param_kind(cd->layout, k);
		char num[32];
		double scale = kind == ISD_NET_SPRING ? 1e3 : kind == ISD_NET_DAMPER ? 1e3 : 1;
		isd_fmt_double(num, sizeof num, cd->x[k] / scale, digits);
		used += (size_t)snprintf(buf + used, size - used, "%s%s %s", k ? ", " : "", num,
		                         kind == ISD_NET_SPRING   ? "kN/m"
		                         : kind == ISD_NET_DAMPER ? "kN*s/m"
		                                                  : "kg");
	}
}

/* The parameters of a candidate that ended on a bound of their range, by
 * their place in its parameters ("#1 lower, #3 upper"), or "-". */
static void format_bounds(const struct candidate *cd, char *buf, size_t size)
{
	snprintf(buf, size, "-");
	size_t used = 0;
	size_t np = isd_layout_nparams(cd->layout);
	for (size_t k = 0; k < np && used < size && isfinite(cd->f); ++k) {
		bool lo = cd->lower >> k & 1u, hi = cd->upper >> k & 1u;
		if (lo || hi)
			used += (size_t)snprintf(buf + used, size - used, "%s#%zu %s", used ? ", " : "",
			                         k + 1, lo ? "lower" : "upper");
	}
}

/* One note for the whole ranking (not one per layout): how many layouts
 * have a value on a bound of its range, and how many spent maxeval. */
static void note_caveats(struct isd_ctx *cx, const struct isd_call *c, const struct explore *e,
                         struct candidate *const *rank, size_t nd)
{
	size_t nb = 0, ncap = 0, nunsure = 0;
	for (size_t i = 0; i < nd; ++i) {
		nb += isfinite(rank[i]->f) && (rank[i]->lower | rank[i]->upper) != 0;
		ncap += rank[i]->capped;
		nunsure += rank[i]->uncertain;
	}
	char msg[ISD_DIAG_MSG];
	if (nb > 0 && isd_note_due(cx, e->layouts_loc)) {
		snprintf(msg, sizeof msg,
		         "explore: %zu of the %zu layouts %s a value on a bound of its range (springs "
		         "10 N/m-1000 kN/m, dampers 1 N*s/m-100 kN*s/m, inerters 0.01-1000 kg; column "
		         "at_bound): such an optimum is the end of a range, where an element would rather "
		         "be softer or stiffer than it allows (often: absent, or rigid)",
		         nb, nd, nb == 1 ? "has" : "have");
		isd_note_print(cx, e->layouts_loc, msg);
	}
	/* both say a search may have stopped short: one note, at maxeval */
	if ((ncap > 0 || nunsure > 0) && isd_note_due(cx, c->locs[7])) {
		size_t used = 0;
		if (ncap > 0 && e->seeded)
			used = (size_t)snprintf(msg, sizeof msg,
			                        "explore: the searches of %zu of the %zu layouts ended "
			                        "with a run that spent all its evaluations (%ld from a "
			                        "start, 15 %% of maxeval; maxeval for the global search) and "
			                        "may not have converged (column maxeval_hit)",
			                        ncap, nd, isd_explore_run_evals(e));
		else if (ncap > 0)
			used = (size_t)snprintf(msg, sizeof msg,
			                        "explore: the searches of %zu of the %zu layouts spent all "
			                        "%ld evaluations of maxeval and may not have converged "
			                        "(column maxeval_hit)",
			                        ncap, nd, e->maxeval);
		if (nunsure > 0 && used < sizeof msg && e->seeded)
			used += (size_t)snprintf(
			        msg + used, sizeof msg - used,
			        "%s the optima of %zu of the %zu layouts are uncertain: the best two ends of "
			        "their searches from different starts differ by more than %g %% (column "
			        "uncertain; the best end is shown)",
			        ncap > 0 ? ";" : "explore:", nunsure, nd, EXPLORE_CONFIRM_REL * 100);
		else if (nunsure > 0 && used < sizeof msg)
			used += (size_t)snprintf(
			        msg + used, sizeof msg - used,
			        "%s the optima of %zu of the %zu layouts are uncertain: a second search "
			        "(\"%s\") ended more than %g %% from the first (column uncertain; the better "
			        "end is shown)",
			        ncap > 0 ? ";" : "explore:", nunsure, nd,
			        isd_explore_second_method(e), EXPLORE_CONFIRM_REL * 100);
		if (used < sizeof msg)
			snprintf(msg + used, sizeof msg - used, "; raise maxeval");
		isd_note_print(cx, c->locs[7], msg);
	}
}

/* The McMillan degree of the whole strut with the layout's values x:
 * parallel(spring(ks), layout) as it goes on the car, the static spring
 * included, so that it is the degree best_admittance counts (a spring of
 * the layout beside the static one adds nothing, any other spring or
 * inerter generically one).  -1 when the network cannot be built. */
static int strut_degree(const struct explore *e, const struct candidate *cd)
{
	struct isd_net *net = NULL, *ks = NULL, *strut = NULL;
	struct isd_diag dg;
	isd_diag_clear(&dg);
	enum isd_status st = isd_layout_build(cd->layout, cd->x, &net, &dg);
	if (st == ISD_OK && e->ks > 0) {
		st = isd_net_spring(e->ks, &ks, &dg);
		struct isd_net *kids[2] = {ks, net};
		if (st == ISD_OK)
			st = isd_net_parallel(kids, 2, &strut, &dg);
	} else if (st == ISD_OK) {
		strut = isd_net_ref(net);
	}
	int deg = -1;
	if (st == ISD_OK) {
		const struct isd_rat *Q = isd_net_admittance(strut);
		deg = Q->num.deg > Q->den.deg ? Q->num.deg : Q->den.deg;
	}
	isd_net_unref(net);
	isd_net_unref(ks);
	isd_net_unref(strut);
	return deg;
}

/* The ranking: rows of t (made for `rows` rows) from the best `rows`
 * candidates in rank[], with their measures, parameters, admittance and,
 * when a measure is unbounded, why.  False when out of memory. */
static bool fill_ranking(struct isd_ctx *cx, struct explore *e, struct candidate *const *rank,
                         size_t rows, struct isd_table *t)
{
	double *rk = isd_table_add_num(t, "rank", ISD_DIM_NONE, NULL, 1);
	char **form = rk ? isd_table_add_str(t, "layout") : NULL;
	double *J1 = form ? isd_table_add_num(t, "J1", measure_dims[0], NULL, 1) : NULL;
	double *J3 = J1 ? isd_table_add_num(t, "J3", measure_dims[1], NULL, 1) : NULL;
	double *J5 = J3 ? isd_table_add_num(t, "J5", measure_dims[2], "mm", 1e-3) : NULL;
	char **feas = J5 ? isd_table_add_str(t, "feasible") : NULL;
	char **params = feas ? isd_table_add_str(t, "parameters") : NULL;
	char **adm = params ? isd_table_add_str(t, "admittance") : NULL;
	char **why = adm ? isd_table_add_str(t, "why") : NULL;
	char **hit = why ? isd_table_add_str(t, "at_bound") : NULL;
	char **capped = hit ? isd_table_add_str(t, "maxeval_hit") : NULL;
	char **unsure = capped ? isd_table_add_str(t, "uncertain") : NULL;
	double *nel = unsure ? isd_table_add_num(t, "elements", ISD_DIM_NONE, NULL, 1) : NULL;
	double *deg = nel ? isd_table_add_num(t, "degree", ISD_DIM_NONE, NULL, 1) : NULL;
	bool okt = deg != NULL;
	for (size_t i = 0; okt && i < rows; ++i) {
		const struct candidate *cd = rank[i];
		rk[i] = (double)(i + 1);
		J1[i] = cd->J[0];
		J3[i] = cd->J[1];
		J5[i] = cd->J[2];
		form[i] = strdup(cd->layout->str);
		feas[i] = strdup(cd->feasible ? "yes" : "no");
		char buf[512];
		format_params(cd, cx->digits, buf, sizeof buf);
		params[i] = strdup(isfinite(cd->f) ? buf : "-"); /* no optimum to show */
		struct isd_net *net = NULL;
		struct isd_diag dg;
		isd_diag_clear(&dg);
		if (isfinite(cd->f) && isd_layout_build(cd->layout, cd->x, &net, &dg) == ISD_OK) {
			isd_rat_snprint(buf, sizeof buf, isd_net_admittance(net), 4);
			isd_net_unref(net);
		} else {
			snprintf(buf, sizeof buf, "-");
		}
		adm[i] = strdup(buf);
		/* the reason is recomputed here, where every rank's results are */
		isd_explore_why(e, cd, buf, sizeof buf);
		why[i] = strdup(buf);
		format_bounds(cd, buf, sizeof buf);
		hit[i] = strdup(buf);
		capped[i] = strdup(cd->capped ? "yes" : "no");
		unsure[i] = strdup(cd->uncertain ? "yes" : "no");
		nel[i] = (double)isd_layout_nparams(cd->layout);
		/* the layout's values always build a network: -1 would be a defect */
		deg[i] = (double)strut_degree(e, cd);
		okt = form[i] && feas[i] && params[i] && adm[i] && why[i] && hit[i] && capped[i] &&
		      unsure[i];
	}
	return okt;
}

/* The candidates (e->cand, e->n): the list `layouts`, or the layouts of a
 * budget (arguments I_BUDGET..I_BUDGET + 3, as in layouts()) in *owned,
 * which the caller releases with isd_layouts_free, as e->cand with free. */
static enum isd_status read_candidates(struct isd_ctx *cx, const struct isd_call *c,
                                       struct explore *e, struct isd_layout **owned)
{
	size_t budget_arg = I_BUDGET;
	while (budget_arg < I_BUDGET + 4 && !c->present[budget_arg])
		++budget_arg;
	if (budget_arg == I_BUDGET + 4 && c->present[I_BRIDGES])
		budget_arg = I_BRIDGES;
	bool budget = budget_arg != I_BUDGET + 4;
	if (c->present[2] && budget)
		return isd_arg_error(cx, c, budget_arg, ISD_E_ARG,
		                     "cannot be given with 'layouts': give the layouts or their "
		                     "budget (springs, dampers, inerters, max_elements, bridges), not both");
	if (!c->present[2] && !budget)
		return isd_errorf(cx->dg, c->loc, ISD_E_ARG,
		                  "explore(): missing argument 'layouts' (a list of layouts), or their "
		                  "budget: max_elements = N, springs, dampers, inerters as in layouts()");
	/* the notes at the layouts argument go to the budget's when it stands for it */
	e->layouts_loc = c->locs[c->present[2] ? 2 : budget_arg];
	enum isd_status st;
	const struct isd_list *ls = NULL;
	if (budget) {
		if ((st = read_budget(cx, c, I_BUDGET, I_BRIDGES, owned, &e->n)) != ISD_OK)
			return st;
	} else {
		if ((st = isd_arg_type(cx, c, 2, ISD_V_LIST, "list of layouts")) != ISD_OK)
			return st;
		ls = (const struct isd_list *)c->args[2].u.o;
		e->n = ls->n;
	}
	e->cand = calloc(e->n ? e->n : 1, sizeof *e->cand);
	if (!e->cand)
		return isd_err_nomem(cx, c->loc);
	for (size_t i = 0; i < e->n; ++i) {
		e->cand[i].layout = ls ? isd_val_model_as(ls->v[i], &layout_type) : &(*owned)[i];
		if (!e->cand[i].layout) {
			free(e->cand);
			e->cand = NULL;
			return isd_arg_error(cx, c, 2, ISD_E_TYPE,
			                     "must hold layouts (from layouts()), element %zu is %s", i,
			                     isd_val_a_type_name(ls->v[i]));
		}
	}
	return ISD_OK;
}

/* Solve every candidate (on every core and rank), rank them and make the
 * table of the best `top`. */
static enum isd_status run_and_rank(struct isd_ctx *cx, const struct isd_call *c,
                                    struct explore *e, size_t top, struct isd_value *out)
{
	enum isd_status st = solve_all(cx, c, e);
	if (st != ISD_OK)
		return st;
	/* Ctrl-C: rank what finished (every candidate before the next unhanded one) */
	size_t nd = 0;
	struct candidate **rank = malloc((e->n ? e->n : 1) * sizeof *rank);
	if (!rank)
		return isd_err_nomem(cx, c->loc);
	for (size_t i = 0; i < e->n; ++i)
		if (e->cand[i].done)
			rank[nd++] = &e->cand[i];
	if (nd < e->n) {
		isd_interrupt_clear();
		fprintf(cx->err, "explore: interrupted after %zu of %zu layouts; the ranking holds those\n",
		        nd, e->n);
	}
	qsort(rank, nd, sizeof *rank, by_rank);
	note_caveats(cx, c, e, rank, nd);
	size_t rows = nd < top ? nd : top;
	struct isd_table *t = isd_table_new(rows);
	bool okt = t && fill_ranking(cx, e, rank, rows, t);
	free(rank);
	if (!okt) {
		isd_table_free(t);
		return isd_err_nomem(cx, c->loc);
	}
	return isd_val_table(t, out) ? ISD_OK : isd_err_nomem(cx, c->loc);
}

/* The checkpoint argument: its file read (the layouts it holds marked
 * done, their number said on stderr) and kept for the run's writes. */
static enum isd_status open_checkpoint(struct isd_ctx *cx, const struct isd_call *c,
                                       struct explore *e)
{
	const char *path;
	enum isd_status st = isd_arg_str(cx, c, I_CHECKPOINT, &path);
	if (st != ISD_OK)
		return st;
	if (path[0] == '\0')
		return isd_arg_error(cx, c, I_CHECKPOINT, ISD_E_ARG,
		                     "must name a file, got an empty string");
	size_t resumed = 0;
	if ((st = isd_explore_checkpoint_open(e, path, &resumed, cx->dg)) != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->locs[I_CHECKPOINT]);
		return st;
	}
	if (resumed > 0)
		fprintf(cx->err, "explore: resumed %zu of the %zu layouts from checkpoint '%s'\n",
		        resumed, e->n, path);
	return ISD_OK;
}

static enum isd_status bi_explore(struct isd_ctx *cx, const struct isd_call *c, struct isd_value *out)
{
	const struct isd_quarter_obj *q = isd_val_model_as(c->args[0], &isd_type_quarter);
	if (!q)
		return isd_arg_error(cx, c, 0, ISD_E_TYPE, "must be a quarter car (its strut is replaced), got %s",
		                     isd_val_a_type_name(c->args[0]));
	/* the seeded search by default: it starts each layout where its
	 * sub-layouts' optima put it, and reaches optima that "global" and
	 * "auto" (the two searches of an explicit method) miss, in less time */
	struct explore e = {.car = &q->car, .V = 25, .kappa = 5e-7, .maxeval = 2000,
	                    .method = "seeded", .seeded = true};
	if (c->present[1]) {
		const struct isd_whitenoise *w = isd_val_model_as(c->args[1], &isd_type_whitenoise);
		if (!w)
			return isd_arg_error(cx, c, 1, ISD_E_TYPE, "must be whitenoise(...), got %s",
			                     isd_val_a_type_name(c->args[1]));
		e.V = w->V;
		e.kappa = w->kappa;
	}
	enum isd_status st;
	size_t obj = 0;
	if (c->present[3] && (st = isd_arg_choice(cx, c, 3, &obj)) != ISD_OK)
		return st;
	e.objective = measure_index(isd_option_find("explore", "objective")->choices[obj].value);
	if (c->present[4] && (st = read_limits(cx, c, &e)) != ISD_OK)
		return st;
	if ((st = isd_arg_num_or(cx, c, 5, isd_dim_make(1, 0, -2, 0, 0), 0, &e.ks)) != ISD_OK)
		return st;
	long top = 10;
	size_t method = 0;
	if ((c->present[6] && (st = isd_arg_count(cx, c, 6, 1, 1000000, &top)) != ISD_OK) ||
	    (c->present[7] && (st = isd_arg_count(cx, c, 7, 10, 100000, &e.maxeval)) != ISD_OK) ||
	    (c->present[8] && (st = isd_arg_choice(cx, c, 8, &method)) != ISD_OK))
		return st;
	if (c->present[8]) {
		e.method = isd_option_find("explore", "method")->choices[method].value;
		e.seeded = false;
	}
	struct isd_layout *owned = NULL; /* the layouts of a budget */
	if ((st = read_candidates(cx, c, &e, &owned)) != ISD_OK) {
		isd_layouts_free(owned);
		return st;
	}
	e.rank = (size_t)isd_rank();
	e.nranks = (size_t)isd_rank_count();
	st = isd_ctx_charge(cx, (double)e.n * (double)e.maxeval, c->loc);
	if (st == ISD_OK && c->present[I_CHECKPOINT])
		st = open_checkpoint(cx, c, &e);
	if (st == ISD_OK)
		st = run_and_rank(cx, c, &e, (size_t)top, out);
	/* a checkpoint that could not be written fails the call: the run
	 * it was to protect is not protected */
	enum isd_status ck = isd_explore_checkpoint_close(&e, cx->dg);
	if (ck != ISD_OK) {
		isd_diag_default_loc(cx->dg, c->locs[I_CHECKPOINT]);
		if (st == ISD_OK)
			isd_val_unref(*out);
		st = ck;
	}
	free(e.cand);
	isd_layouts_free(owned);
	return st;
}

static const char *const p_layouts[] = {"springs", "dampers", "inerters", "max_elements", "bridges",
                                        NULL};
static const char *const p_families[] = {"layouts", NULL};
static const char *const p_explore[] = {"car", "wn", "layouts", "objective", "subject_to",
                                        "static_stiffness", "top", "maxeval", "method",
                                        "springs", "dampers", "inerters", "max_elements",
                                        "checkpoint", "bridges", NULL};

const struct isd_builtin isd_builtins_explore[] = {
	{"layouts", p_layouts, 0, false, bi_layouts,
	 "layouts(springs = 2, dampers = 1, inerters = 1, max_elements, bridges = false)",
	 "Every distinct series-parallel network with at most that many springs,\n"
	 "dampers and inerters, each once: series and parallel are commutative\n"
	 "and associative, and networks with two like elements directly in series\n"
	 "or in parallel (which equal one element) are left out.  Each is shown by\n"
	 "its form, e.g. P(D,S(I,S)) (P parallel, S( series, S spring, D damper,\n"
	 "I inerter); explore() gives it values.  max_elements = N (1 to 8) lists\n"
	 "every such network of at most N elements in all, of any mix: 3, 9, 29,\n"
	 "119, 551, 2753, 14453 and 78695 for N = 1 to 8.  With it, a kind not\n"
	 "given has no limit of its own and both limits apply to one that is.\n"
	 "bridges = true adds the bridge layouts of the budget, after the\n"
	 "series-parallel ones of each size: B(a,b,c,d,e) as bridge() takes its\n"
	 "branches, of five single elements (78 of any mix; five of one kind are\n"
	 "one element, left out) and of six (1116: a branch a pair, or one more\n"
	 "element in parallel or in series, P(B(...),x)); none below five, and\n"
	 "none above six (a note says so when the budget goes further).",
	 "len(layouts(springs = 1, dampers = 1, inerters = 1))", "optimisation"},
	{"explore", p_explore, 1, false, bi_explore,
	 "explore(car, wn, layouts, objective = \"J1\", subject_to = {J3: ..., J5: ...}, static_stiffness, top = 10, maxeval = 2000, method, springs, dampers, inerters, max_elements, checkpoint, bridges = false)",
	 "For each layout, the strut parallel(spring(static_stiffness), layout) on\n"
	 "the quarter car with the layout's values optimised (springs 10 N/m-1000\n"
	 "kN/m, dampers 1 N*s/m-100 kN*s/m, inerters 0.01-1000 kg, log scale) for\n"
	 "the least objective (J1, J3 or J5 under wn) with each measure of\n"
	 "subject_to at most its limit.  Instead of a list of layouts, their\n"
	 "budget as in layouts(): max_elements = N (every layout of at most N\n"
	 "elements), springs, dampers, inerters, and bridges = true for the\n"
	 "bridge layouts as well.  Without method, the seeded\n"
	 "search: layouts go in rounds of increasing size, and each starts from\n"
	 "the optima of its sub-layouts (the layout with one element removed,\n"
	 "found in the list) with that element on the bound that removes it\n"
	 "(rigid in series, open in parallel or as a bridge's branch, which\n"
	 "leaves a series-parallel network), and from a short COBYLA run from\n"
	 "the middle of the ranges; SLSQP polishes each start (15 % of maxeval a\n"
	 "run), the best end is kept, and the layout is uncertain when the best\n"
	 "two ends differ by more than 0.1 %.  With method (minimize's), the\n"
	 "previous search: by that method, then a second time by the other\n"
	 "(\"global\" after \"auto\", else \"auto\"), maxeval each; the better end is\n"
	 "kept, uncertain when the two differ by more than 0.1 %.  The table ranks the best `top`: rank,\n"
	 "layout, J1, J3, J5, feasible, the optimal values (in the layout's order),\n"
	 "the admittance, why (the reason a measure is infinite, else -),\n"
	 "at_bound (the values on a bound of their range, by place: #2 lower),\n"
	 "maxeval_hit (the kept search spent every evaluation), uncertain, elements\n"
	 "(the layout's) and degree (the McMillan degree of the whole strut, static\n"
	 "spring included, as best_admittance counts it); notes on stderr count the\n"
	 "layouts at a bound, at maxeval and uncertain.  A\n"
	 "layout whose measures are unbounded (no damper, say) ranks last with inf;\n"
	 "one without a damper on a tyre without damping (ct = 0) is lossless at any\n"
	 "values and is not searched: its measures are those at the middle of its bounds.\n"
	 "Each limit has its measure's unit (J1 m/s^2, J3 N, J5 m); a bare number\n"
	 "is refused.  Layouts run on every core, most values first (the seeded\n"
	 "search: a round at a time), and under mpirun (an MPI build) across the\n"
	 "ranks, rank 0 handing them out as each rank finishes; the ranking is\n"
	 "the same as a serial run's.\n"
	 "Ctrl-C ranks the layouts finished so far.  checkpoint = \"file\" saves\n"
	 "the finished layouts' results every 30 s and when the run ends (whole:\n"
	 "a temporary renamed over it); a rerun with the same file and arguments\n"
	 "searches only the layouts it lacks and gives the same table.  A file\n"
	 "written for other arguments (car, wn, static_stiffness, objective,\n"
	 "subject_to, maxeval, method, layouts; not top) is an error.",
	 "explore(quarter(strut = spring(60 kN/m)), whitenoise(), max_elements = 1, static_stiffness = 60 kN/m, maxeval = 300)",
	 "optimisation"},
	{"families", p_families, 1, false, bi_families, "families(layouts)",
	 "The layouts grouped by the admittances they realise: two layouts are one\n"
	 "family when every admittance of one is an admittance of the other (equal\n"
	 "Q up to renaming of values).  Layouts are taken by element count.\n"
	 "Layouts that rewrites take one to another, in one step or a chain, are\n"
	 "one family, exactly: a part (a subtree, or some children of a\n"
	 "series or parallel node) replaced by another member of the part's\n"
	 "family, or the ladder lemma, S(x,P(x,Y)) and P(x,S(x,Y)) being one\n"
	 "family for any element kind x and network Y; like elements that come\n"
	 "to meet merge.  Other layouts are compared when their admittances,\n"
	 "normalised to a monic denominator, have the same degrees and the same\n"
	 "identically zero coefficients, at two random sets of values of each\n"
	 "(drawn again where two poles, or a pole and a zero, nearly meet):\n"
	 "whether one realises the other's Q is decided by synthesize's exact\n"
	 "decision (values pinned and verified, or excluded with a witness), and\n"
	 "where that is undecided by fitting its values, which counts only when\n"
	 "the network passes synthesize's 1e-9 check on a dense grid.  One\n"
	 "exclusion puts two layouts apart (from a whole family when the member\n"
	 "excluded is exactly of its first member's family); every draw realised\n"
	 "both ways (with every member of the family) makes them one family;\n"
	 "anything else leaves the pair unsettled, neither merged nor split.\n"
	 "Result: a table of layout, family (numbered from 1 in the order of\n"
	 "each family's first layout), members (the family's size), degree (of\n"
	 "the admittance) and settled (\"no\" when an unsettled pair leaves the\n"
	 "family open).  Layouts of at most 6 elements: the 119 of\n"
	 "layouts(max_elements = 4) form 65 families, all settled, in a second;\n"
	 "the 551 of at most 5 form 221, all settled, in some four seconds\n"
	 "(with bridges = true, 629 layouts in 261, all settled, in some 17 s of\n"
	 "processor time); the 749 of at most two springs, two dampers and two\n"
	 "inerters form 425, all settled, in some 30 s, and the 2,753 of at\n"
	 "most 6 form 866 with 49 layouts unsettled in some five minutes of\n"
	 "processor time.  A pair left unsettled has the draws the exact\n"
	 "decision left open decided again with ten times the boxes, and then 64\n"
	 "further draws each way decided exactly, one exclusion putting it\n"
	 "apart.  Layouts of different shapes are never compared (the rewrites\n"
	 "only read the families of smaller parts), so each shape's layouts of\n"
	 "one element count are a task of its own on every core (ISD_THREADS),\n"
	 "with the serial result.  Larger layouts are refused: they are not\n"
	 "checked.",
	 "families(layouts(springs = 0, dampers = 1, inerters = 2))", "optimisation"},
	{NULL, NULL, 0, false, NULL, NULL, NULL, NULL, NULL},
};
