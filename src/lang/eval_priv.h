/* isd — what the evaluator's files (eval.c, arith.c, call.c) share.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_EVAL_PRIV_H
#define ISD_LANG_EVAL_PRIV_H

#include "eval.h"

/* Report "interrupted" at loc; return the status. */
enum isd_status isd_err_interrupted(struct isd_ctx *cx, struct isd_loc loc);
/* An error spanning `loc` with the caret at `caret`. */
enum isd_status isd_err_at(struct isd_ctx *cx, struct isd_loc loc, uint32_t caret,
                           enum isd_status code, const char *msg);
/* a op b for two numbers (dimension checks; comparisons with == tolerance). */
enum isd_status isd_num_op(struct isd_ctx *cx, enum isd_op op, struct isd_value a,
                           struct isd_value b, struct isd_loc loc, uint32_t caret,
                           struct isd_value *out) ISD_MUST_CHECK;
/* Call a function value with evaluated arguments; argnodes (may be NULL)
 * give keyword names and the locations for messages. */
enum isd_status isd_call_any(struct isd_ctx *cx, struct isd_value f, const struct isd_value *vals,
                             const struct isd_arg *argnodes, size_t nargs, struct isd_loc loc,
                             struct isd_value *out) ISD_MUST_CHECK;
/* Call the builtin that the call node n names (n->a resolved to it), with
 * the arguments' values: as isd_call_any does, with the shape the
 * resolver found for its parameters. */
enum isd_status isd_call_builtin_node(struct isd_ctx *cx, const struct isd_node *n,
                                      const struct isd_value *vals, struct isd_value *out)
                                      ISD_MUST_CHECK;
/* a[b:c]: a slice of a list or string (slice.c). */
enum isd_status isd_eval_slice(struct isd_ctx *cx, const struct isd_node *n, struct isd_env *env,
                               struct isd_value *out) ISD_MUST_CHECK;
/* The element an index value iv (the node `in`, for messages) picks of n:
 * a whole plain number, negative from the end; out of range is an error. */
enum isd_status isd_index_of(struct isd_ctx *cx, struct isd_value iv, const struct isd_node *in,
                             size_t n, size_t *k) ISD_MUST_CHECK;
/* `x[i] = e`, `r.f = e`: the assignment s whose target s->b is an element
 * or field of the variable s->str (update.c). */
enum isd_status isd_exec_update(struct isd_ctx *cx, const struct isd_node *s) ISD_MUST_CHECK;
/* for x in xs { ... }: the loop statement s (loop.c). */
enum isd_status isd_exec_for(struct isd_ctx *cx, const struct isd_node *s) ISD_MUST_CHECK;

#endif
