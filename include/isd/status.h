/* isd — status codes shared by the library and the language.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_STATUS_H
#define ISD_ISD_STATUS_H

/* Every function that can fail returns one of these; ISD_OK is 0. */
enum isd_status {
	ISD_OK = 0,
	ISD_E_SYNTAX,     /* malformed input */
	ISD_E_INCOMPLETE, /* input ended inside a bracket or after an operator */
	ISD_E_NAME,       /* unknown variable, function, field or keyword */
	ISD_E_TYPE,       /* wrong kind of value */
	ISD_E_DIM,        /* incompatible physical dimensions */
	ISD_E_ARG,        /* bad argument value (range, count, size) */
	ISD_E_NUMERIC,    /* unstable, singular or non-finite model */
	ISD_E_SOLVER,     /* SUNDIALS, NLopt or LAPACK reported a failure */
	ISD_E_IO,         /* file could not be read or written */
	ISD_E_NOMEM,      /* allocation failed */
	ISD_E_INTERRUPT,  /* stopped by Ctrl-C */
};

#define ISD_MUST_CHECK __attribute__((warn_unused_result))

/* Short English name of a status ("syntax error", "dimension error", ...). */
const char *isd_status_name(enum isd_status st);

#endif
