/* SPDX-License-Identifier: GPL-3.0-or-later
 * The accepted values of every string parameter that takes one of a fixed
 * set, with what each selects: the one list isd_arg_choice checks against
 * and help() and isd(7) print.  A builtin reads the index of the value
 * given, so each table's order is the order its builtin decodes. */
#include "choice.h"

/* airspring(method), linearize(method): decoded by air_lin_methods order */
static const struct isd_choice air_lin[] = {
	{"secant", "the secant of the ISO 6358 flow over the stroke (the AISD paper)"},
	{"df", "the describing function of the flow at that stroke"},
	{NULL, NULL},
};

/* mechatronic(connection): decoded by index, series first */
static const struct isd_choice shunt_connection[] = {
	{"series", "the shunt's resistor, inductor and capacitor in series (impedances add)"},
	{"parallel", "the shunt's elements in parallel (admittances add)"},
	{NULL, NULL},
};

/* response(spacing) */
/* locus(spacing) */
static const struct isd_choice value_spacing[] = {
	{"log", "values evenly spaced in log scale (both bounds above zero)"},
	{"linear", "values evenly spaced"},
	{NULL, NULL},
};

static const struct isd_choice spacing[] = {
	{"log", "frequencies evenly spaced in log scale (from must be above zero)"},
	{"linear", "frequencies evenly spaced"},
	{NULL, NULL},
};

/* response(input), peaks(input): a model with left and right tracks */
static const struct isd_choice track_input[] = {
	{"both", "the same road under both tracks"},
	{"left", "the road under the left track, the right flat"},
	{"right", "the road under the right track, the left flat"},
	{"anti", "left = -right: pure cross slope"},
	{NULL, NULL},
};

/* rms(weighting): ISO 2631-1 (1997) frequency weightings, in the order
 * of enum isd_weighting.  aw weights the model's heave acceleration; the
 * standard's use of each is what the user picks it by. */
static const struct isd_choice weighting[] = {
	{"none", "no weighted measure (no aw)"},
	{"Wk", "vertical (z) acceleration at the seat surface and the feet, seated or standing (health, comfort)"},
	{"Wd", "horizontal (x, y) acceleration, seated, standing or lying"},
	{"Wc", "fore-and-aft (x) acceleration at the seat back"},
	{"We", "rotational (roll, pitch, yaw) acceleration of the seat, in rad/s^2"},
	{"Wj", "vertical acceleration under the head of a lying person"},
	{"Wf", "vertical acceleration, for motion sickness (0.1 Hz to 0.5 Hz)"},
	{NULL, NULL},
};

/* iso2631(weighting), compare(weighting), simulate(weighting): the weightings of the time-domain
 * measures, decoded by name (isd_weighting_from_name) */
static const struct isd_choice iso_weighting[] = {
	{"Wk", "vertical (z) acceleration at the seat surface and the feet, seated or standing (health, comfort)"},
	{"Wd", "horizontal (x, y) acceleration, seated, standing or lying"},
	{"Wc", "fore-and-aft (x) acceleration at the seat back"},
	{"We", "rotational (roll, pitch, yaw) acceleration of the seat, in rad/s^2"},
	{"Wj", "vertical acceleration under the head of a lying person"},
	{"Wf", "vertical acceleration, for motion sickness (0.1 Hz to 0.5 Hz); adds msdv"},
	{NULL, NULL},
};

/* explore(objective), best_admittance(objective) */
static const struct isd_choice objective[] = {
	{"J1", "RMS body acceleration [m/s^2]"},
	{"J3", "RMS dynamic tyre load [N]"},
	{"J5", "RMS suspension deflection [m]"},
	{NULL, NULL},
};

/* minimize/maximize/explore(method): NLopt algorithms, in the order of
 * isd_optim_method_names (a unit test checks it) */
static const struct isd_choice optim_method[] = {
	{"auto", "local first (BOBYQA, or COBYLA with constraints) from the centre of the box and "
	         "`starts` more points; where their ends disagree, a short DIRECT-L search that stops "
	         "when it gains nothing; the best end polished"},
	{"global", "DIRECT-L on half the budget, then local runs: for many basins"},
	{"direct", "DIRECT-L (global)"},
	{"crs", "CRS2, controlled random search (global)"},
	{"mlsl", "MLSL, multi-level single-linkage (global)"},
	{"isres", "ISRES, improved stochastic ranking evolution strategy (global)"},
	{"cobyla", "COBYLA (local)"},
	{"bobyqa", "BOBYQA (local)"},
	{"neldermead", "Nelder-Mead simplex (local)"},
	{"sbplx", "Subplex (local)"},
	{"slsqp", "SLSQP, sequential quadratic programming on finite-difference gradients (local, "
	          "takes the constraints itself): for smooth objectives, in a fraction of the "
	          "evaluations"},
	{NULL, NULL},
};

/* iso8608(class), iso8608_tracks(class): Gd(n0) = 16e-6 m^3 times 4 per
 * class after A (isd_road_iso8608_class_gd) */
static const struct isd_choice road_class[] = {
	{"A", "Gd(n0) = 16e-6 m^3"},
	{"B", "Gd(n0) = 64e-6 m^3"},
	{"C", "Gd(n0) = 256e-6 m^3"},
	{"D", "Gd(n0) = 1024e-6 m^3"},
	{"E", "Gd(n0) = 4096e-6 m^3"},
	{"F", "Gd(n0) = 16384e-6 m^3"},
	{"G", "Gd(n0) = 65536e-6 m^3"},
	{"H", "Gd(n0) = 262144e-6 m^3"},
	{NULL, NULL},
};

/* profile(outside), in the order of enum isd_road_outside */
static const struct isd_choice outside[] = {
	{"hold", "the end heights held"},
	{"zero", "height 0"},
	{NULL, NULL},
};

/* simulate(method) */
static const struct isd_choice sim_method[] = {
	{"auto", "the exact method for a linear car, CVODE for an air spring, where a road frequency "
	         "meets an undamped mode, or when rtol or atol is given"},
	{"cvode", "SUNDIALS CVODE (Adams-Moulton, or BDF for a stiff car)"},
	{"exact", "the matrix exponential between the road's breaks (a linear car only)"},
	{NULL, NULL},
};

/* vehicle(zs_at), paper_vehicle(zs_at), in the order of enum isd_zs_at */
static const struct isd_choice zs_at[] = {
	{"body", "zs, a and e at the body's centre of mass"},
	{"R", "at the reference point R (the paper's equations)"},
	{NULL, NULL},
};

/* paper_road(kind), in the order of enum isd_paper_kind */
static const struct isd_choice paper_kind[] = {
	{"periodic", "A1 sin w1 t + A2 sin w2 t"},
	{"humps", "sets of `count` humps"},
	{"coupled", "the sum of the two"},
	{NULL, NULL},
};

/* paper_road(side) */
static const struct isd_choice paper_side[] = {
	{"left", "the road under wheels 1 and 4, the other side flat"},
	{"both", "identical tracks: no roll"},
	{"shift", "the other side `shift` further on"},
	{NULL, NULL},
};

const struct isd_option isd_options[] = {
	{"airspring", "method", air_lin},
	{"mechatronic", "connection", shunt_connection},
	{"linearize", "method", air_lin},
	{"response", "spacing", spacing},
	{"response", "input", track_input},
	{"peaks", "input", track_input},
	{"hinf", "input", track_input},
	{"locus", "spacing", value_spacing},
	{"rms", "weighting", weighting},
	{"iso2631", "weighting", iso_weighting},
	{"compare", "weighting", iso_weighting},
	{"simulate", "weighting", iso_weighting},
	{"explore", "objective", objective},
	{"explore", "method", optim_method},
	{"best_admittance", "objective", objective},
	{"minimize", "method", optim_method},
	{"maximize", "method", optim_method},
	{"worst", "method", optim_method},
	{"pareto", "method", optim_method},
	{"iso8608", "class", road_class},
	{"iso8608_tracks", "class", road_class},
	{"profile", "outside", outside},
	{"simulate", "method", sim_method},
	{"vehicle", "zs_at", zs_at},
	{"paper_vehicle", "zs_at", zs_at},
	{"paper_road", "kind", paper_kind},
	{"paper_road", "side", paper_side},
	{NULL, NULL, NULL},
};
