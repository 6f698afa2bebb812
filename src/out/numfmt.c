/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "isd/numfmt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void isd_fmt_double(char *buf, size_t n, double x, int digits)
{
	if (x == 0) {
		snprintf(buf, n, "0");
		return;
	}
	if (isinf(x)) {
		snprintf(buf, n, x > 0 ? "inf" : "-inf");
		return;
	}
	if (isnan(x)) {
		snprintf(buf, n, "nan");
		return;
	}
	char tmp[64];
	if (digits <= 0) {
		/* the shortest text that reads back as exactly x */
		for (digits = 15; digits < 17; ++digits) {
			snprintf(tmp, sizeof tmp, "%.*g", digits, x);
			if (strtod(tmp, NULL) == x)
				break;
		}
	}
	snprintf(tmp, sizeof tmp, "%.*g", digits, x);
	/* 1e+06 -> 1e6, 5e-07 -> 5e-7: shorter, and still read back by strtod */
	char *e = strchr(tmp, 'e');
	if (e) {
		char *p = e + 1, *q = e + 1;
		if (*p == '+')
			++p;
		else if (*p == '-')
			*q++ = *p++;
		while (*p == '0' && p[1])
			++p;
		memmove(q, p, strlen(p) + 1);
	}
	snprintf(buf, n, "%s", tmp);
}

void isd_fmt_number(char *buf, size_t n, double x, struct isd_dim dim, bool has_unit, int digits)
{
	if (!has_unit && isd_dim_is_none(dim) && x == floor(x) && fabs(x) < 1e15)
		snprintf(buf, n, "%.0f", x == 0 ? 0.0 : x);
	else
		isd_fmt_double(buf, n, x, digits);
}
