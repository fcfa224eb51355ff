#pragma once

#include "hal/api/turntable.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace starbench {

// The test procedures of the method, and sensitivity, rate and thermal, which extend it
// (detection and centroid noise against the star's magnitude; accuracy, lag and tracking
// against the table's angular rate; the bias against the sensor's temperature:
// docs/METHOD-NOTES.md). Acceptance runs the method's four in sequence, then the
// procedures its plan includes (acceptance.include).
enum class Procedure { TeStatic, TeSingle, Hsfe, Lsfe, Acceptance, Sensitivity, Rate, Thermal };

// "te-static", "te-single", "hsfe", "lsfe", "acceptance", "sensitivity", "rate", "thermal".
std::string procedureName(Procedure procedure);
std::optional<Procedure> procedureFromName(std::string_view name);

// The parts a procedure's plan is made of, in the order they run: the procedure itself,
// or for acceptance te-static, te-single, hsfe, lsfe (the method's order; the static
// pattern first, while the table rests at home). Throws std::invalid_argument for a
// value outside the enum.
std::vector<Procedure> partsOf(Procedure procedure);

struct PlanParameters;
// The parts of a plan of these parameters: partsOf(parameters.procedure), and for
// acceptance the procedures it includes after the method's four, in their order.
std::vector<Procedure> partsOf(const PlanParameters &parameters);

enum class StepKind {
    // The static multi-star pattern on, the table at rest: record `captures` outputs of
    // the sensor's attitude stream at its rate.
    AttitudeSeries,
    // The single star on: move the table to `target`, wait until it is settled, find the
    // star near the expected pixel, then take `captures` windowed centroids. A step with a
    // star_magnitude (sensitivity) first sets the simulator to it, and records a capture
    // without a star as a non-detection rather than failing. A step with a rate (rate)
    // settles at `target`, then turns the table at that rate towards `sweep_end` and takes
    // its captures at constant speed, the window following the star; a capture that finds
    // no star is recorded lost (tracking lost), not a failure.
    // A step with a chamber_setpoint_c (thermal) first brings the chamber to it and waits
    // until the sensor's temperature has settled.
    StarCaptures,
};

// "attitude-series", "star-captures".
std::string stepKindName(StepKind kind);
std::optional<StepKind> stepKindFromName(std::string_view name);

// One step of a plan: plain data, the unit of recording (a session commits a whole step
// or nothing of it).
// The axes a rate step turns: the rotation (azimuth) axis, the tilt axis, or both at once,
// each at the step's rate.
enum class RateAxis { Azimuth, Tilt, Both };

// "azimuth", "tilt", "both".
std::string rateAxisName(RateAxis axis);

struct PlanStep {
    int index = 0;                           // position in Plan::steps; the key in a session
    Procedure part = Procedure::TeSingle;    // one of the plan's parts (partsOf), never acceptance
    StepKind kind = StepKind::StarCaptures;
    hal::TurntablePosition target;           // table angles, degrees; (0, 0) for AttitudeSeries
    double expected_x_px = 0.0;              // StarCaptures: where the nominal camera puts the star
    double expected_y_px = 0.0;
    int captures = 0;                        // centroids, or attitude samples
    int route_id = 0;                        // HSFE: route 1..6; 0 otherwise
    int route_step = -1;                     // HSFE: index along the route; -1 otherwise
    // HSFE and LSFE: a revisit of the part's drift reference (the field centre), not a
    // point of the part's figure; its centroids measure the drift of the bench over time.
    bool drift_reference = false;
    // Sensitivity: the star simulator's magnitude for this step; NaN (other parts) leaves
    // the simulator as it is.
    double star_magnitude = std::numeric_limits<double>::quiet_NaN();
    bool hasStarMagnitude() const { return !std::isnan(star_magnitude); }
    // Rate: the rate each turning axis holds (deg/s), the axes, and where the sweep ends
    // (the table decelerates to rest there); NaN (other parts) for a step at rest. `target`
    // is where the sweep starts; expected_x/y_px where the star crosses mid-sweep.
    double rate_deg_s = std::numeric_limits<double>::quiet_NaN();
    RateAxis rate_axis = RateAxis::Azimuth;
    hal::TurntablePosition sweep_end;
    bool hasRate() const { return !std::isnan(rate_deg_s); }
    // Thermal: the chamber's setpoint, degC, and the plateau of the profile it belongs to
    // (0..); NaN and -1 for the other parts.
    double chamber_setpoint_c = std::numeric_limits<double>::quiet_NaN();
    int plateau = -1;
    bool hasChamberSetpoint() const { return !std::isnan(chamber_setpoint_c); }
};

struct TeStaticParameters {
    double duration_s = 1800.0;  // method 1.1: at least 30 min
    double rate_hz = 5.0;        // the sensor's attitude output rate
    double chunk_s = 60.0;       // one step records this much of the series
};

struct TeSingleParameters {
    int positions = 100;          // N >= 100 (method 1.2)
    int captures = 500;           // K >= 500
    double field_fraction = 0.9;  // positions lie uniformly in this central part of the detector
};


struct HsfeParameters {
    double step_pixel_fraction = 1.0 / 3.5;  // micro-step as a fraction of the pixel angle
    int steps_per_route = 36;                // positions along each route
    int captures_per_step = 10;              // centroids averaged at each position
    double region_fraction = 0.8;            // the routes lie in this central part of the detector
    // The drift reference is visited before the first step, after every this many steps
    // and after the last; 0 plans no visits (and the analysis cannot measure the drift).
    // The default visits between routes, never inside one: a route's micro-steps stay one
    // unbroken walk, without a long move (and its backlash) in the middle.
    int reference_every = 36;
};

struct LsfeParameters {
    int positions = 5000;          // N (method 3)
    int captures = 20;             // M
    double region_fraction = 0.9;  // uniformly over a region slightly smaller than the FOV
    bool jittered_grid = false;    // one random point per cell of a near-square grid instead
    int reference_every = 100;     // drift reference visits, as HsfeParameters::reference_every
};

// The magnitude ladder: at each field position the star simulator steps from
// magnitude_min (bright) to magnitude_max (faint) by magnitude_step, `captures` captures at
// each magnitude. Position 0 is the detector's centre; the others lie on a circle of
// off_axis_fraction of the half-width around it, the first on the diagonal towards
// (width, height), the rest evenly spaced after it.
struct SensitivityParameters {
    double magnitude_min = 2.0;
    double magnitude_max = 8.0;
    double magnitude_step = 0.5;
    int positions = 3;
    double off_axis_fraction = 0.6;
    int captures = 20;             // K per magnitude and position
};

// The magnitudes of the ladder, brightest first (magnitude_max included when the steps
// reach it to within 1e-9 mag).
std::vector<double> sensitivityMagnitudes(const SensitivityParameters &parameters);

// The rate sweeps: for each axis in `axes` and each rate (deg/s, ascending as given),
// `samples` captures while the table holds the rate, the star crossing the central
// `field_fraction` of the detector through its centre. A rate whose samples do not fit in
// one crossing takes several, in alternating directions (docs/PLANS.md).
struct RateParameters {
    std::vector<double> rates_deg_s{0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0};
    std::vector<RateAxis> axes{RateAxis::Azimuth, RateAxis::Tilt, RateAxis::Both};
    int samples = 20;              // per rate and axis
    double field_fraction = 0.8;
};

// The thermal profile: the chamber steps through setpoints_c (a plateau each, in order);
// at each, once the sensor's temperature has changed by less than settle_rate_c_per_min
// between samples settle_interval_s apart for settle_hold_s (at most settle_timeout_s),
// the star is measured at `positions` fixed field positions (as SensitivityParameters
// places them), `captures` captures each.
struct ThermalParameters {
    std::vector<double> setpoints_c{20.0, 30.0, 40.0, 30.0, 20.0};
    double settle_rate_c_per_min = 0.05;
    double settle_hold_s = 300.0;
    double settle_interval_s = 10.0;
    double settle_timeout_s = 7200.0;
    int positions = 3;
    double off_axis_fraction = 0.6;
    int captures = 10;             // K per position and plateau
};

// Everything a plan is built from; the same parameters and seed give the same plan.
struct PlanParameters {
    Procedure procedure = Procedure::TeSingle;
    std::uint64_t seed = 1;
    TeStaticParameters te_static;
    TeSingleParameters te_single;
    HsfeParameters hsfe;
    LsfeParameters lsfe;
    SensitivityParameters sensitivity;
    RateParameters rate;
    ThermalParameters thermal;

    // Acceptance only: the procedures run after the method's four, in this order, each with
    // its own parameters above (acceptance.include; core/plan/acceptance_include.h lists
    // which). Empty, the default: the method's four alone.
    std::vector<Procedure> acceptance_include;
    bool optimise_order = true;  // visit random positions in a short-travel order
};

// Where a star step's centroids come from: the bench centroids the sensor's pixels, the
// sensor reports its own (a sensor heard through its telemetry), or neither (a sensor
// that gives only attitudes: no star step can run).
enum class CentroidSource { Pixels, Reported, None };

// "pixels", "reported", "none": the names the dry run's JSON uses.
std::string centroidSourceName(CentroidSource source);

// What the planner needs to know of the bench: the sensor's geometry, the table's limits
// and speeds, and the timings that set the duration.
struct PlanInstrument {
    int width_px = 2048;
    int height_px = 2048;
    double field_of_view_deg = 20.0;      // across the columns
    hal::TurntableLimits limits;
    double max_speed_deg_s = 10.0;
    double acceleration_deg_s2 = 20.0;
    double settle_s = 0.3;                // time from the end of a move to settled
    double exposure_ms = 100.0;
    double attitude_rate_hz = 5.0;
    // Where the star steps' centroids come from on this bench (a property of the bench,
    // not stored with the plan).
    CentroidSource centroids = CentroidSource::Pixels;
    // The star simulator's magnitude range where the bench knows it (not stored with the
    // plan either): the dry run refuses a sensitivity ladder outside it, naming who stated
    // it ("the bench file", "the star simulator"; planInstrumentOf).
    std::optional<double> star_magnitude_min;
    std::optional<double> star_magnitude_max;
    std::string star_magnitude_range_source;
    // The environment device, where the bench knows it (not stored with the plan): whether
    // it takes a setpoint (a chamber) at all, the setpoints it accepts, and the time
    // constant with which the sensor's temperature follows a step of it. The dry run
    // refuses a thermal profile on a device without a setpoint or outside its range, and
    // estimates each plateau's settling from the time constant (from the timeout without).
    std::optional<bool> environment_takes_setpoint;
    std::optional<double> chamber_setpoint_min_c;
    std::optional<double> chamber_setpoint_max_c;
    std::optional<double> thermal_time_constant_s;
};

// How long a plateau of the thermal profile waits before it measures, after a setpoint
// step of step_c: with the bench's time constant tau, the first-order estimate of when the
// rate falls below the criterion, tau ln(|step| 60 / (tau rate)), plus the hold; without
// one, the timeout. Never more than the timeout.
double thermalSettleEstimateS(double step_c, const ThermalParameters &parameters, const PlanInstrument &instrument);

// Travel of the random positions of one part, in the generated and in the visited order.
struct VisitOrderSummary {
    Procedure part = Procedure::TeSingle;
    double generated_travel_deg = 0.0;   // sum over moves of the larger axis distance
    double ordered_travel_deg = 0.0;
    double generated_move_time_s = 0.0;  // time the moves take with the table's profile
    double ordered_move_time_s = 0.0;
};

struct Plan {
    PlanParameters parameters;
    PlanInstrument instrument;
    std::vector<PlanStep> steps;
    std::vector<VisitOrderSummary> ordering;  // one per part whose positions were reordered
};

// Builds the plan of `parameters.procedure`. Throws std::invalid_argument naming the
// parameter that is out of range (N < 100 or K < 500 are allowed but flagged by dryRun).
// docs/PLANS.md describes each procedure's layout.
Plan buildPlan(const PlanParameters &parameters, const PlanInstrument &instrument);

// The checks buildPlan makes, by themselves: a json::JsonFieldError of the one shape, the
// path as a plan file spells it ("plan: parameters.te_single.positions: expected a whole
// number in 1 .. 1000000, got 0"; "instrument.width_px", ...). `source` names the plan
// file; a plan built from parameters is "plan". Only the parameters of the parts
// `parameters.procedure` uses are checked.
void validatePlanInstrument(const PlanInstrument &instrument, const std::string &source = "plan");
void validatePlanParameters(const PlanParameters &parameters, const PlanInstrument &instrument,
                            const std::string &source = "plan");

struct DryRunProblem {
    int step_index = -1;   // -1: the plan as a whole
    std::string message;   // names the step, the value and the limit
};

struct DryRunPartEstimate {
    Procedure part = Procedure::TeSingle;
    int steps = 0;
    long long captures = 0;
    double duration_s = 0.0;
    // What the part's figures are measured from: "attitude stream" (te-static), "centroids
    // from the sensor's pixels" or "centroids the sensor reports".
    std::string source;
};

// The check made before anything moves. The table starts at home (0, 0); each step
// costs the move from the previous target (both axes at once, trapezoidal profile),
// settle_s, and its recording: captures * exposure_ms, or captures / attitude_rate_hz
// (attitude series, and star steps on centroids the sensor reports with its outputs). A
// star step on a bench with no centroid source is a problem.
struct DryRunReport {
    bool ok = false;                         // no problems: the plan may run
    std::vector<DryRunProblem> problems;     // errors: targets beyond limits, region beyond the FOV
    std::vector<std::string> warnings;       // allowed but outside the method (N < 100, K < 500, ...)
    std::vector<DryRunPartEstimate> parts;
    double estimated_duration_s = 0.0;       // moves + settling + exposures + attitude series
    double travel_deg = 0.0;
    long long captures = 0;
};

DryRunReport dryRun(const Plan &plan);

// The plan as JSON ("schema": "starbench.plan", "version": kPlanSchemaVersion), and back.
// planFromJson also reads version 1, which has no drift references (docs/PLANS.md); it
// throws std::invalid_argument naming the field that is missing or wrong.
inline constexpr int kPlanSchemaVersion = 2;
std::string planToJson(const Plan &plan);
Plan planFromJson(const std::string &json);
std::string dryRunToJson(const DryRunReport &report);

} // namespace starbench
