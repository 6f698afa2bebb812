/* bench_explore_lib [EVERY [-v]]: explore(method = "global")'s search of the (2,2,2) budget
 * (749 layouts) on Smith & Wang's quarter car with the limits of
 * examples/explore.isd, in the library on one thread: every EVERY-th
 * layout (default 5), each searched with the memo of evaluated points
 * (explore_memo.h) and without it (the previous method), alternately, so
 * that both are measured in the same run.  Prints the CPU ms and the
 * evaluations a layout, the ratio of the times, whether every result is
 * the same bit for bit, and how the two searches of a layout (explore's
 * method, then the confirming one) end: which is lower, by how much, and
 * what each costs; -v adds a line a layout.  bench_explore_lib 1 -t
 * [-v]: the seeded search instead (compare_seeded below); -t4 the same
 * on every layout of at most 4 elements of any mix.  Not a test:
 * nothing is compared against a figure.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "explore.h"
#include "explore_seeds.h"
#include "isd/network.h"

static double cpu_ms(void)
{
	struct timespec t;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

/* How the two searches of the layouts ended. */
struct ends {
	size_t searched;             /* both ended feasible and finite */
	size_t first_lower, second_lower; /* by more than EXPLORE_CONFIRM_REL */
	double max_gap;              /* largest |f1 - f2| / max(f1, f2) */
	long evals[2];
};

/* Tally layout a's two ends; the relative gap (f1 - f2) / max(f1, f2),
 * NAN unless both ended feasible and finite. */
static double tally(struct ends *t, const struct candidate *a)
{
	t->evals[0] += a->search_evals[0];
	t->evals[1] += a->search_evals[1];
	if (!a->search_feasible[0] || !a->search_feasible[1])
		return NAN;
	double f1 = a->search_f[0], f2 = a->search_f[1];
	double gap = (f1 - f2) / fmax(fabs(f1), fabs(f2));
	++t->searched;
	t->first_lower += gap < -EXPLORE_CONFIRM_REL;
	t->second_lower += gap > EXPLORE_CONFIRM_REL;
	t->max_gap = fmax(t->max_gap, fabs(gap));
	return gap;
}

static int by_size(const void *a, const void *b)
{
	const struct isd_layout *x = a, *y = b;
	if (x->nparams != y->nparams)
		return x->nparams < y->nparams ? -1 : 1;
	return strcmp(x->str, y->str);
}

/* The list's layouts before the one being seeded (the list goes by
 * increasing size), and their results. */
struct earlier {
	const struct isd_layout *v;
	const struct candidate *done;
	size_t n;
};

static const struct candidate *find_earlier(const char *str, void *ud)
{
	const struct earlier *w = ud;
	for (size_t k = 0; k < w->n; ++k)
		if (strcmp(w->v[k].str, str) == 0)
			return &w->done[k];
	return NULL;
}

/* The seeds of layout v[i] from the results of its sub-layouts among
 * v[0 .. i): their number. */
static size_t sub_seeds(const struct isd_layout *v, size_t i, const struct candidate *done,
                        double *seeds)
{
	struct earlier w = {v, done, i};
	return isd_explore_seeds(&v[i], find_earlier, &w, seeds);
}

/* -t: the seeded search (explore_solve.c) with the sub-layouts' results
 * as seeds, every layout in list order (by increasing size, so that a
 * layout's sub-layouts are solved before it; explore's default), against
 * the two searches of explore(method = "global") (the lower end of the
 * two), layout by layout; -v a line a
 * layout: layout, elements, evaluations and objective of each, the gap
 * (f_seeded - f_old) / max, whether the seeded one is uncertain, its
 * number of seeds. */
static void compare_seeded(struct explore *e, const struct isd_layout *v, size_t n,
                           const char *what, bool verbose)
{
	struct candidate *nw = calloc(n, sizeof *nw);
	double *seeds = malloc(ISD_LAYOUT_MAXELEM * ISD_LAYOUT_MAXELEM * sizeof *seeds);
	double t_old = 0, t_new = 0, worst = 0;
	long ev_old = 0, ev_new = 0;
	size_t worse = 0, better = 0, unc_old = 0, unc_new = 0, lost = 0, nseeds = 0;
	for (size_t i = 0; i < n && e->err == ISD_OK; ++i) {
		struct candidate a = {.layout = &v[i]};
		nw[i].layout = &v[i];
		size_t ns = sub_seeds(v, i, nw, seeds);
		nseeds += ns;
		double t0 = cpu_ms();
		e->seeded = false;
		isd_explore_solve(e, &a);
		double t1 = cpu_ms();
		e->seeded = true;
		isd_explore_solve_from(e, &nw[i], seeds, ns);
		t_new += cpu_ms() - t1;
		t_old += t1 - t0;
		const struct candidate *b = &nw[i];
		ev_old += a.evals;
		ev_new += b->evals;
		unc_old += a.uncertain;
		unc_new += b->uncertain;
		double gap = NAN;
		if (a.feasible && !b->feasible) {
			++lost;
		} else if (a.feasible && b->feasible) {
			gap = (b->f - a.f) / fmax(fabs(a.f), fabs(b->f));
			worse += gap > EXPLORE_CONFIRM_REL;
			better += gap < -EXPLORE_CONFIRM_REL;
			worst = fmax(worst, gap);
		}
		if (verbose)
			printf("%s %zu %ld %ld %.9g %.9g %.3g %s %zu%s\n", v[i].str, isd_layout_nparams(&v[i]),
			       a.evals, b->evals, a.f, b->f, gap, b->uncertain ? "yes" : "no", ns,
			       a.feasible && !b->feasible ? " infeasible" : "");
	}
	double c = (double)n;
	printf("explore %s, all %zu layouts by size, one thread, CPU time:\n", what, n);
	printf("  \"global\" then \"auto\"            %8.2f ms, %6.0f evaluations a layout, "
	       "%zu uncertain\n",
	       t_old / c, (double)ev_old / c, unc_old);
	printf("  seeded from sub-layouts        %8.2f ms, %6.0f evaluations a layout, %zu "
	       "uncertain (%.2fx faster; %.1f seeds a layout)\n",
	       t_new / c, (double)ev_new / c, unc_new, t_old / t_new, (double)nseeds / c);
	printf("  seeded worse by > %g %%: %zu (by %.3g %% at most), better: %zu, feasible "
	       "lost: %zu\n",
	       100 * EXPLORE_CONFIRM_REL, worse, 100 * worst, better, lost);
	free(seeds);
	free(nw);
}

int main(int argc, char **argv)
{
	long every = argc > 1 ? strtol(argv[1], NULL, 10) : 5;
	bool catalogue = argc > 2 && strcmp(argv[2], "-t4") == 0;
	bool seeded = catalogue || (argc > 2 && strcmp(argv[2], "-t") == 0);
	int vi = seeded ? 3 : 2;
	bool verbose = argc > vi && strcmp(argv[vi], "-v") == 0;
	if (every < 1 || argc > vi + 1 || (argc > vi && !verbose) || (seeded && every != 1)) {
		fprintf(stderr, "usage: bench_explore_lib [EVERY >= 1 [-v]] | 1 -t|-t4 [-v]\n");
		return 2;
	}
	struct isd_diag dg;
	isd_diag_clear(&dg);
	struct isd_layout *v = NULL;
	size_t n = 0;
	struct isd_net *strut = NULL;
	if ((catalogue ? isd_layouts_enumerate_max(4, 4, 4, 4, &v, &n, &dg)
	               : isd_layouts_enumerate(2, 2, 2, &v, &n, &dg)) != ISD_OK ||
	    isd_net_spring(60e3, &strut, &dg) != ISD_OK) {
		fprintf(stderr, "bench_explore_lib: %s\n", dg.msg);
		return 1;
	}
	struct isd_quarter car = {.ms = 250, .mu = 35, .kt = 150e3, .ct = 0, .strut = strut};
	/* J3 and J5 of the optimal conventional strut (examples/explore.isd) */
	struct explore e = {.car = &car, .V = 25, .kappa = 5e-7, .ks = 60e3, .maxeval = 2000,
	                    .method = "global", .objective = ISD_RMS_J1,
	                    .limit_of = {ISD_RMS_J3, ISD_RMS_J5}, .limit = {508.066, 5.18535e-3},
	                    .nlimits = 2};
	pthread_mutex_init(&e.lock, NULL);
	if (seeded) {
		/* by increasing size, so that a layout's sub-layouts come first */
		qsort(v, n, sizeof *v, by_size);
		compare_seeded(&e, v, n, catalogue ? "every layout of at most 4 elements" : "(2,2,2)",
		               verbose);
		pthread_mutex_destroy(&e.lock);
		isd_net_unref(strut);
		isd_layouts_free(v);
		return e.err == ISD_OK ? 0 : 1;
	}
	double t_memo = 0, t_plain = 0;
	long evals = 0, reused = 0;
	size_t count = 0, differ = 0;
	struct ends ends = {0};
	if (verbose)
		printf("# layout elements evals1 evals2 f1 f2 gap uncertain "
		       "(f1: \"%s\", f2: \"%s\"; gap (f1 - f2) / max)\n",
		       e.method, isd_explore_second_method(&e));
	for (size_t i = 0; i < n && e.err == ISD_OK; i += (size_t)every) {
		struct candidate a = {.layout = &v[i]}, b = {.layout = &v[i]};
		double t0 = cpu_ms();
		e.no_memo = false;
		isd_explore_solve(&e, &a);
		double t1 = cpu_ms();
		e.no_memo = true;
		isd_explore_solve(&e, &b);
		t_plain += cpu_ms() - t1;
		t_memo += t1 - t0;
		evals += a.evals;
		reused += a.reused;
		++count;
		differ += memcmp(a.x, b.x, sizeof a.x) != 0 || memcmp(a.J, b.J, sizeof a.J) != 0 ||
		          a.evals != b.evals || a.uncertain != b.uncertain;
		double gap = tally(&ends, &a);
		if (verbose)
			printf("%s %zu %ld %ld %.9g %.9g %.3g %s\n", v[i].str, isd_layout_nparams(&v[i]),
			       a.search_evals[0], a.search_evals[1], a.search_f[0], a.search_f[1], gap,
			       a.uncertain ? "yes" : "no");
	}
	pthread_mutex_destroy(&e.lock);
	isd_net_unref(strut);
	isd_layouts_free(v);
	if (e.err != ISD_OK) {
		fprintf(stderr, "bench_explore_lib: %s\n", e.dg.msg);
		return 1;
	}
	double c = (double)count;
	printf("explore (2,2,2), %zu of %zu layouts, one thread, CPU time:\n", count, n);
	printf("  every point analysed          %8.2f ms a layout\n", t_plain / c);
	printf("  repeated points remembered    %8.2f ms a layout   (%.2fx faster; %.0f %% of "
	       "%.0f evaluations a layout reused)\n",
	       t_memo / c, t_plain / t_memo, 100.0 * (double)reused / (double)evals,
	       (double)evals / c);
	printf("  results that differ           %zu\n", differ);
	printf("  the two searches (\"%s\", then \"%s\"): %.0f and %.0f evaluations a layout;\n"
	       "  of the %zu that both ended feasible, the first ended lower (by more than "
	       "%g %%) in %zu,\n  the second in %zu, by %.3g %% at most\n",
	       e.method, isd_explore_second_method(&e), (double)ends.evals[0] / c,
	       (double)ends.evals[1] / c, ends.searched, 100 * EXPLORE_CONFIRM_REL,
	       ends.first_lower, ends.second_lower, 100 * ends.max_gap);
	return differ ? 1 : 0;
}
