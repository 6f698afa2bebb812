/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/status.h"

/* Short English name of a status code, for messages such as
 * "solver error: ..."; a static string, never NULL ("unknown error" for a
 * value outside the enum). */
const char *isd_status_name(enum isd_status st)
{
	switch (st) {
	case ISD_OK:
		return "ok";
	case ISD_E_SYNTAX:
		return "syntax error";
	case ISD_E_INCOMPLETE:
		return "incomplete input";
	case ISD_E_NAME:
		return "name error";
	case ISD_E_TYPE:
		return "type error";
	case ISD_E_DIM:
		return "dimension error";
	case ISD_E_ARG:
		return "argument error";
	case ISD_E_NUMERIC:
		return "numeric error";
	case ISD_E_SOLVER:
		return "solver error";
	case ISD_E_IO:
		return "I/O error";
	case ISD_E_NOMEM:
		return "out of memory";
	case ISD_E_INTERRUPT:
		return "interrupted";
	}
	return "unknown error";
}
