/* isd — networks, transfer functions and vehicles as language values.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_LANG_MODEL_NET_H
#define ISD_LANG_MODEL_NET_H

#include "isd/network.h"
#include "isd/poly.h"
#include "isd/airspring.h"
#include "isd/full.h"
#include "isd/half.h"
#include "isd/vehicle.h"
#include "isd/quarter.h"
#include "value.h"

extern const struct isd_model_type isd_type_network;
extern const struct isd_model_type isd_type_rational;
extern const struct isd_model_type isd_type_quarter;
extern const struct isd_model_type isd_type_whitenoise;
extern const struct isd_model_type isd_type_half;
extern const struct isd_model_type isd_type_full;
extern const struct isd_model_type isd_type_vehicle;
extern const struct isd_model_type isd_type_paper_road;

/* The full-vehicle paper's model (owns references to its struts). */
struct isd_vehicle_obj {
	struct isd_vehicle v;
};
/* One of the paper's roads with its reading. */
struct isd_paper_road_obj {
	struct isd_paper_road p;
	enum isd_paper_kind kind;
};

/* A full car owning references to its four struts. */
struct isd_full_obj {
	struct isd_full car;
};

/* A half car owning references to its struts. */
struct isd_half_obj {
	struct isd_half car;
};

/* A quarter car owning a reference to its strut.  With an air spring in
 * the strut, `air` describes it for the nonlinear simulation (air.net the
 * networks beside it, referenced) and car.strut is its linearisation at
 * the car's static load. */
struct isd_quarter_obj {
	struct isd_quarter car;
	bool has_air;
	struct isd_quarter_air air;
};

/* Road-velocity white noise of Smith & Wang: two-sided PSD 4 pi^2 kappa V. */
struct isd_whitenoise {
	double V;     /* m/s */
	double kappa; /* m^3 (per cycle/m) */
};

/* Wrap (ownership of the pointer passes to the value, also on failure). */
bool isd_val_net(struct isd_net *net, struct isd_value *out);
bool isd_val_rational(const struct isd_rat *r, struct isd_value *out);

/* The half car, full car and vehicle objects in the one linear form
 * (isd/lti.h): what response, modes, peaks and rms analyse. */
enum isd_status isd_half_linear(const void *p, struct isd_sim_model *md, struct isd_diag *dg);
enum isd_status isd_full_linear(const void *p, struct isd_sim_model *md, struct isd_diag *dg);
enum isd_status isd_vehicle_linear(const void *p, struct isd_sim_model *md, struct isd_diag *dg);

#endif
