/* The half car's, full car's and vehicle's analyses as the tests have
 * always called them, now a model built by its assembler and analysed by
 * the one linear analysis (isd/lti.h): the tests keep their checks and
 * their independent references (quadrature, closed forms, the half car
 * inside the full car) while the library has one analysis API.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_TESTS_MODEL_ANALYSES_H
#define ISD_TESTS_MODEL_ANALYSES_H

#include <stdlib.h>
#include <string.h>

#include "isd/full.h"
#include "isd/half.h"
#include "isd/lti.h"
#include "isd/vehicle.h"
#include "tap.h"

struct half_rms_out {
	double J[ISD_HOUT_N];
	char reason[ISD_HOUT_N][ISD_LTI_REASON];
};
struct full_rms_out {
	double J[ISD_FOUT_N];
	char reason[ISD_FOUT_N][ISD_LTI_REASON];
};
/* Which road a full car's response is per unit of. */
enum full_input { FIN_BOTH, FIN_LEFT, FIN_RIGHT, FIN_ANTI };
static TAP_UNUSED const char *full_input_name(enum full_input in)
{
	static const char *const names[] = {"both", "left", "right", "anti"};
	return (unsigned)in <= FIN_ANTI ? names[in] : "?";
}

static TAP_UNUSED enum isd_status half_poles(const struct isd_half *car, struct isd_mode *v, size_t cap,
                               size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_poles(&md, v, cap, n, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status half_modes(const struct isd_half *car, struct isd_table **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_modes(&md, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status half_freq(const struct isd_half *car, double V, const double *w, size_t n,
                              double *const re[ISD_HOUT_N], double *const im[ISD_HOUT_N],
                              struct isd_diag *dg)
{
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (st)
		return st;
	double *buf = malloc(2 * ISD_HOUT_N * (n ? n : 1) * sizeof *buf);
	if (!buf)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "half car: out of memory");
	else if (!(st = isd_lti_freq(&md, V, NULL, w, n, buf, buf + ISD_HOUT_N * n, dg)))
		for (size_t o = 0; o < ISD_HOUT_N; ++o) {
			if (re[o])
				memcpy(re[o], buf + o * n, n * sizeof *buf);
			if (im[o])
				memcpy(im[o], buf + (ISD_HOUT_N + o) * n, n * sizeof *buf);
		}
	free(buf);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status half_response(const struct isd_half *car, double V, const double *w,
                                  size_t n, struct isd_table **out, struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_response(&md, V, NULL, w, n, NULL, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status half_rms(const struct isd_half *car, double V, double kappa,
                             struct half_rms_out *out, struct isd_diag *dg)
{
	struct isd_sim_model md;
	enum isd_status st = isd_half_sim_model(car, &md, dg);
	if (!st) {
		struct isd_lti_road road = {V, kappa, 0, ISD_WEIGHT_NONE, 0};
		char reason[ISD_HOUT_N + 1][ISD_LTI_REASON];
		double J[ISD_HOUT_N + 1];
		st = isd_lti_rms(&md, &road, J, reason, dg);
		for (int o = 0; o < ISD_HOUT_N; ++o) {
			out->J[o] = J[o];
			memcpy(out->reason[o], reason[o], sizeof out->reason[o]);
		}
	}
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status full_poles(const struct isd_full *car, struct isd_mode *v, size_t cap,
                               size_t *n, struct isd_diag *dg)
{
	*n = 0;
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_poles(&md, v, cap, n, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status full_modes(const struct isd_full *car, struct isd_table **out,
                               struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st)
		st = isd_lti_modes(&md, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

/* Weight of the left and right tracks for each input selection. */
static TAP_UNUSED enum isd_status input_weights(enum full_input in, double wt[2], struct isd_diag *dg)
{
	static const double w[][2] = {{1, 1}, {1, 0}, {0, 1}, {1, -1}};
	if ((int)in < 0 || (size_t)in >= sizeof w / sizeof w[0])
		return isd_errorf(dg, ISD_LOC_NONE, ISD_E_ARG, "full car: unknown road input %d",
		                  (int)in);
	wt[0] = w[in][0];
	wt[1] = w[in][1];
	return ISD_OK;
}

static TAP_UNUSED enum isd_status full_freq(const struct isd_full *car, double V, enum full_input in,
                              const double *w, size_t n, double *const re[ISD_FOUT_N],
                              double *const im[ISD_FOUT_N], struct isd_diag *dg)
{
	double wt[2];
	struct isd_sim_model md;
	enum isd_status st = input_weights(in, wt, dg);
	if (st || (st = isd_full_sim_model(car, &md, dg)))
		return st;
	double *buf = malloc(2 * ISD_FOUT_N * (n ? n : 1) * sizeof *buf);
	if (!buf)
		st = isd_errorf(dg, ISD_LOC_NONE, ISD_E_NOMEM, "full car: out of memory");
	else if (!(st = isd_lti_freq(&md, V, wt, w, n, buf, buf + ISD_FOUT_N * n, dg)))
		for (size_t o = 0; o < ISD_FOUT_N; ++o) {
			if (re[o])
				memcpy(re[o], buf + o * n, n * sizeof *buf);
			if (im[o])
				memcpy(im[o], buf + (ISD_FOUT_N + o) * n, n * sizeof *buf);
		}
	free(buf);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status full_response(const struct isd_full *car, double V, enum full_input in,
                                  const double *w, size_t n, struct isd_table **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	double wt[2];
	struct isd_sim_model md;
	enum isd_status st = input_weights(in, wt, dg);
	if (st || (st = isd_full_sim_model(car, &md, dg)))
		return st;
	st = isd_lti_response(&md, V, wt, w, n, NULL, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status full_rms(const struct isd_full *car, double V, double kappa, double rho,
                             struct full_rms_out *out, struct isd_diag *dg)
{
	struct isd_sim_model md;
	enum isd_status st = isd_full_sim_model(car, &md, dg);
	if (!st) {
		struct isd_lti_road road = {V, kappa, rho, ISD_WEIGHT_NONE, 0};
		char reason[ISD_FOUT_N + 1][ISD_LTI_REASON];
		double J[ISD_FOUT_N + 1];
		st = isd_lti_rms(&md, &road, J, reason, dg);
		for (int o = 0; o < ISD_FOUT_N; ++o) {
			out->J[o] = J[o];
			memcpy(out->reason[o], reason[o], sizeof out->reason[o]);
		}
	}
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status vehicle_poles(const struct isd_vehicle *v, struct isd_mode *out, size_t cap,
                                  size_t *nout, struct isd_diag *dg)
{
	*nout = 0;
	struct isd_sim_model md;
	enum isd_status st = isd_vehicle_sim_model(v, &md, dg);
	if (!st)
		st = isd_lti_poles(&md, out, cap, nout, dg);
	isd_sim_model_fini(&md);
	return st;
}

static TAP_UNUSED enum isd_status vehicle_modes(const struct isd_vehicle *v, struct isd_table **out,
                                  struct isd_diag *dg)
{
	*out = NULL;
	struct isd_sim_model md;
	enum isd_status st = isd_vehicle_sim_model(v, &md, dg);
	if (!st)
		st = isd_lti_modes(&md, out, dg);
	isd_sim_model_fini(&md);
	return st;
}

#endif
