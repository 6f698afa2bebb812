/* isd — the builtins table: one table drives dispatch, help(), the man page
 * check (`isd --list-builtins`) and completion.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_BUILTINS_H
#define ISD_LANG_BUILTINS_H

#include <stdbool.h>
#include <stddef.h>

#include <stdio.h>

#include "eval.h"
#include "isd/h2.h"

enum { ISD_MAX_PARAMS = 24 };

/* As the last parameter name: the builtin takes any further keyword
 * arguments (sweep's variables), in isd_call.kwnames/kwvals. */
#define ISD_KWARGS "**"
/* Whether a parameter name is ISD_KWARGS (every builtin call asks). */
static inline bool isd_is_kwargs(const char *param)
{
	return param[0] == '*' && param[1] == '*' && param[2] == '\0';
}

struct isd_builtin_form;

/* The arguments of one builtin call, bound to the builtin's parameters. */
struct isd_call {
	const struct isd_builtin *bi;
	/* The parameter list the arguments were bound to: bi->params, or those
	 * of the second form chosen by the first argument (then `form`). */
	const struct isd_builtin_form *form;  /* NULL for the builtin's own list */
	const char *const *params;
	const char *synopsis;
	struct isd_value args[ISD_MAX_PARAMS]; /* by parameter; NONE when absent */
	bool present[ISD_MAX_PARAMS];
	bool named[ISD_MAX_PARAMS];            /* given by keyword, not by position */
	struct isd_loc locs[ISD_MAX_PARAMS];   /* argument locations (call's if absent) */
	const struct isd_value *rest;          /* extra positional arguments (variadic) */
	const struct isd_loc *restlocs;
	size_t nrest;
	/* extra keyword arguments, for a builtin whose last parameter is ISD_KWARGS */
	const char *kwnames[ISD_MAX_PARAMS];
	struct isd_value kwvals[ISD_MAX_PARAMS];
	struct isd_loc kwlocs[ISD_MAX_PARAMS];
	size_t nkw;
	struct isd_loc loc;                    /* the whole call */
};

typedef enum isd_status (*isd_builtin_fn)(struct isd_ctx *cx, const struct isd_call *c,
                                          struct isd_value *out);

struct isd_builtin {
	const char *name;
	const char *const *params; /* NULL-terminated parameter names */
	size_t nreq;               /* the first nreq are required */
	bool variadic;             /* extra positional arguments go to rest */
	isd_builtin_fn fn;
	const char *synopsis;      /* "quarter(ms, mu, kt, strut, ct = 0)" */
	const char *help;          /* what it does, units, result */
	const char *example;       /* a line that runs */
	const char *topic;         /* help topic: "numbers", "lists", "networks", ... */
};

/* A second signature of a builtin, chosen when the first argument (given
 * positionally, or by this form's first parameter name) is of type
 * `first`: rms(car, wn, weighting) and rms(run, output, from, to).  The
 * binder then binds positional and keyword arguments to these names, and
 * messages name them.  The builtin's synopsis shows both forms. */
struct isd_model_type;
struct isd_builtin_form {
	const char *name;                   /* the builtin's name */
	const struct isd_model_type *first; /* the kind of first argument that selects it */
	const char *const *params;          /* NULL-terminated */
	size_t nreq;
	const char *synopsis;               /* this form alone */
	const char *example;                /* a line that runs */
};
/* Every second form, terminated by an entry with name == NULL. */
extern const struct isd_builtin_form isd_builtin_forms[];

/* Table sections, each terminated by an entry with name == NULL. */
extern const struct isd_builtin isd_builtins_core[];
extern const struct isd_builtin isd_builtins_math[];
extern const struct isd_builtin isd_builtins_list[];
extern const struct isd_builtin isd_builtins_io[];
extern const struct isd_builtin isd_builtins_net[];
extern const struct isd_builtin isd_builtins_synth[];
extern const struct isd_builtin isd_builtins_air[];
extern const struct isd_builtin isd_builtins_inerter[];
extern const struct isd_builtin isd_builtins_car[];
extern const struct isd_builtin isd_builtins_analysis[];
extern const struct isd_builtin isd_builtins_locus[];
extern const struct isd_builtin isd_builtins_vehicle[];
extern const struct isd_builtin isd_builtins_optim[];
extern const struct isd_builtin isd_builtins_sweep[];
extern const struct isd_builtin isd_builtins_explore[];
extern const struct isd_builtin isd_builtins_best[];
extern const struct isd_builtin isd_builtins_random[];
extern const struct isd_builtin isd_builtins_montecarlo[];
extern const struct isd_builtin isd_builtins_worst[];
extern const struct isd_builtin isd_builtins_pareto[];
extern const struct isd_builtin isd_builtins_road[];
extern const struct isd_builtin isd_builtins_sim[];
extern const struct isd_builtin isd_builtins_iso[];
extern const struct isd_builtin isd_builtins_plot[];
extern const struct isd_builtin isd_builtins_tour[];
extern const struct isd_builtin isd_builtins_lesson[];
extern const struct isd_builtin isd_builtins_session[];

/* What who() prints: the session's names with their kinds (builtins_session.c). */
void isd_print_who(struct isd_ctx *cx, FILE *out);

/* An air-spring value (parameters p, networks `rest` in parallel or NULL). */
struct isd_airspring_params;
struct isd_net;
enum isd_status isd_air_value(struct isd_ctx *cx, struct isd_loc loc, const struct isd_airspring_params *p,
                              struct isd_net *rest, struct isd_value *out) ISD_MUST_CHECK;

/* rms(run, output, from, to): the rms builtin's second form. */
enum isd_status isd_run_rms_call(struct isd_ctx *cx, const struct isd_call *c,
                                 struct isd_value *out) ISD_MUST_CHECK;

/* The time window [from, to] of arguments `from_arg` and `to_arg` over run
 * a (and run b unless NULL), NAN for an absent end (the run's start or
 * end).  One rule for every builtin that takes a window: each end finite,
 * from <= to (a reversed window is an error naming both values), and the
 * window meets every run. */
struct isd_run;
enum isd_status isd_arg_window(struct isd_ctx *cx, const struct isd_call *c, const struct isd_run *a,
                               const struct isd_run *b, size_t from_arg, size_t to_arg, double *from,
                               double *to) ISD_MUST_CHECK;

/* The run of argument i and the index of its output named by the string
 * argument o: errors name the parameter, and an unknown output's lists the
 * run's outputs. */
enum isd_status isd_arg_run_output(struct isd_ctx *cx, const struct isd_call *c, size_t i, size_t o,
                                   const struct isd_run **run, size_t *k) ISD_MUST_CHECK;

/* Argument i (present) as an ISO 2631-1 weighting (options.c's iso2631
 * list: Wk, Wd, Wc, We, Wj, Wf; builtins_iso.c). */
enum isd_status isd_arg_weighting(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                  enum isd_weighting *w) ISD_MUST_CHECK;

/* compare(a, b, from, to, weighting = arg wi, measures = arg mi) with a
 * weighting or measures given: the weighted table (builtins_iso.c). */
/* compare(car_a, car_b, wn, weighting): the RMS measures of two models
 * side by side with the decrease (compare_models.c); the indices are those
 * of compare's from, to, measures, weighting and wn. */
enum isd_status isd_compare_models_call(struct isd_ctx *cx, const struct isd_call *c, size_t i_from,
                                        size_t i_to, size_t i_measures, size_t i_wt, size_t i_wn,
                                        struct isd_value *out) ISD_MUST_CHECK;
enum isd_status isd_compare_iso_call(struct isd_ctx *cx, const struct isd_call *c,
                                     const struct isd_run *a, const struct isd_run *b, double from,
                                     double to, size_t wi, size_t mi,
                                     struct isd_value *out) ISD_MUST_CHECK;

/* The poles of the car v (a quarter, half or full car or a vehicle), every
 * one (both of a complex pair) in the order of isd_modes_from_eig, into
 * re, im (room for cap).  ISD_E_TYPE (no diagnostic) when v is not a car;
 * the analysis' errors otherwise (builtins_analysis.c). */
enum isd_status isd_car_poles(struct isd_ctx *cx, struct isd_value v, double *re, double *im,
                              size_t cap, size_t *n) ISD_MUST_CHECK;

/* Look a builtin up by name (NULL if none). */
const struct isd_builtin *isd_builtin_find(const char *name);
/* Iterate: i = 0, 1, ... until NULL. */
const struct isd_builtin *isd_builtin_at(size_t i);
/* Call visit on the same builtins grouped by topic, in the order of
 * isd_help_topics (what help() and isd(7) list). */
void isd_builtins_each_by_topic(void (*visit)(const struct isd_builtin *b, void *ud), void *ud);

/* What help() prints: the topics and every builtin by topic. */
void isd_builtins_help_overview(FILE *out);

/* Help topics: name, title, text. */
struct isd_help_topic {
	const char *name;
	const char *title;
	const char *text;
};
extern const struct isd_help_topic isd_help_topics[];

/* Argument helpers: they report errors naming the builtin and parameter at
 * the argument's location. */
enum isd_status isd_arg_num(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                            struct isd_dim want, double *x) ISD_MUST_CHECK;
/* Like isd_arg_num, or `def` when the argument is absent. */
enum isd_status isd_arg_num_or(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                               struct isd_dim want, double def, double *x) ISD_MUST_CHECK;
/* Limits on RMS measures, {J1: ..., J3: ..., J5: ...} at argument i, into
 * limit_of[0..*n) (indices into isd_rms.J) and limit[] (at most 3; SI);
 * each with its measure's unit (builtins_explore.c). */
enum isd_status isd_arg_rms_limits(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                   int *limit_of, double *limit, size_t *n) ISD_MUST_CHECK;
enum isd_status isd_arg_count(struct isd_ctx *cx, const struct isd_call *c, size_t i, long lo,
                              long hi, long *n) ISD_MUST_CHECK;
/* Argument i as true or false into *b (left alone when i is absent). */
enum isd_status isd_arg_bool(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                             bool *b) ISD_MUST_CHECK;
enum isd_status isd_arg_str(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                            const char **s) ISD_MUST_CHECK;
enum isd_status isd_arg_type(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                             enum isd_vkind kind, const char *what) ISD_MUST_CHECK;
/* A quantity for each corner of a four-wheeled car (argument i): one
 * number for all four, or a list of four in the order `order` names
 * ("front-left, front-right, rear-left, rear-right"); `def` for all when
 * the argument is absent. */
enum isd_status isd_arg_corners(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                                struct isd_dim want, double def, const char *order,
                                double v[4]) ISD_MUST_CHECK;
/* The struts of the four corners: a list of four networks (argument
 * i_struts) or one network for every corner (i_strut); one of them must be
 * given.  The networks are borrowed from the arguments. */
enum isd_status isd_arg_struts(struct isd_ctx *cx, const struct isd_call *c, size_t i_struts,
                               size_t i_strut, const char *order,
                               struct isd_net *strut[4]) ISD_MUST_CHECK;
/* The admittance Q of arguments qi (a network or a rational function) or
 * numi and deni (coefficient lists, highest power first): one of the two
 * forms must be given; errors name the parameter (args_admittance.c). */
struct isd_rat;
enum isd_status isd_arg_admittance(struct isd_ctx *cx, const struct isd_call *c, size_t qi,
                                   size_t numi, size_t deni, struct isd_rat *q) ISD_MUST_CHECK;
/* ISD_E_IO "writing files is disabled in this session" when it is. */
enum isd_status isd_check_files(struct isd_ctx *cx, const struct isd_call *c) ISD_MUST_CHECK;
enum isd_status isd_arg_error(struct isd_ctx *cx, const struct isd_call *c, size_t i,
                              enum isd_status code, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));

#endif
