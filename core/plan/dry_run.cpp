#include "core/plan/plan.h"

#include "core/plan/move_time.h"
#include "core/plan/plan_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace starbench {
namespace {

// A target must put the spot this close to its expected pixel.
constexpr double kPixelTolerancePx = 0.01;

std::string text(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string stepLabel(int index, const PlanStep &step)
{
    return "step " + std::to_string(index) + " (" + procedureName(step.part) + ")";
}

std::string pixelText(double x_px, double y_px)
{
    return "(" + text(x_px) + ", " + text(y_px) + ") px";
}

void addWarnings(const PlanParameters &p, const PlanInstrument &in, std::vector<std::string> &warnings)
{
    for (Procedure part : partsOf(p)) {
        if (part == Procedure::TeStatic) {
            if (p.te_static.duration_s < 1800.0)
                warnings.push_back("te-static: a series of " + text(p.te_static.duration_s)
                                   + " s is shorter than the method's 30 min (1800 s)");
            if (p.te_static.rate_hz != in.attitude_rate_hz)
                warnings.push_back("te-static: samples counted at " + text(p.te_static.rate_hz)
                                   + " Hz but the sensor's attitude rate is " + text(in.attitude_rate_hz)
                                   + " Hz, so the series lasts " + text(p.te_static.duration_s * p.te_static.rate_hz
                                                                        / in.attitude_rate_hz)
                                   + " s");
        } else if (part == Procedure::TeSingle) {
            if (p.te_single.positions < 100)
                warnings.push_back("te-single: N = " + std::to_string(p.te_single.positions)
                                   + " positions, the method asks for at least 100");
            if (p.te_single.captures < 500)
                warnings.push_back("te-single: K = " + std::to_string(p.te_single.captures)
                                   + " captures per position, the method asks for at least 500");
        } else if (part == Procedure::Hsfe) {
            const double f = p.hsfe.step_pixel_fraction;
            if (f < 0.25 - 1e-12 || f > 1.0 / 3.0 + 1e-12)
                warnings.push_back("hsfe: a micro-step of " + text(f) + " pixel ("
                                   + text(f * in.field_of_view_deg * 3600.0 / in.width_px)
                                   + " arcsec) is outside the method's 1/4 - 1/3 of a pixel");
        } else if (part == Procedure::Lsfe) {
            if (p.lsfe.positions < 5000)
                warnings.push_back("lsfe: N = " + std::to_string(p.lsfe.positions)
                                   + " positions, the method asks for 5000");
            if (p.lsfe.captures < 20)
                warnings.push_back("lsfe: M = " + std::to_string(p.lsfe.captures)
                                   + " captures per position, the method asks for 20");
        } else if (part == Procedure::Rate) {
            if (p.rate.rates_deg_s.size() < 3)
                warnings.push_back("rate: " + std::to_string(p.rate.rates_deg_s.size())
                                   + " rates: the lag is a line fitted through the rates, and needs at least 3");
            if (p.rate.samples < 10)
                warnings.push_back("rate: " + std::to_string(p.rate.samples)
                                   + " samples per rate: the 3 sigma noise from fewer than 10 is uncertain by more "
                                     "than 25 %");
        } else if (part == Procedure::Sensitivity) {
            // The Wilson interval of a detection probability from K trials is about
            // 1 / sqrt(K) wide: below 20 a step cannot tell 0.9 from 0.7.
            if (p.sensitivity.captures < 20)
                warnings.push_back("sensitivity: K = " + std::to_string(p.sensitivity.captures)
                                   + " captures per magnitude, fewer than 20 leave the detection probability's "
                                     "interval wider than 0.3");
            const std::size_t magnitudes = sensitivityMagnitudes(p.sensitivity).size();
            if (magnitudes < 3)
                warnings.push_back("sensitivity: " + std::to_string(magnitudes)
                                   + " magnitudes: the limiting magnitude needs steps on both sides of it");
        } else if (part == Procedure::Thermal) {
            if (!in.thermal_time_constant_s)
                warnings.push_back("thermal: the bench states no thermal time constant, so each plateau is "
                                   "counted at its settle timeout of " + text(p.thermal.settle_timeout_s) + " s");
            // Hysteresis is the down leg against the up leg at the same setpoint.
            bool revisited = false;
            for (std::size_t i = 0; i < p.thermal.setpoints_c.size() && !revisited; ++i)
                for (std::size_t j = i + 1; j < p.thermal.setpoints_c.size(); ++j)
                    revisited = revisited || p.thermal.setpoints_c[i] == p.thermal.setpoints_c[j];
            if (!revisited)
                warnings.push_back("thermal: no setpoint is visited twice, so the hysteresis cannot be measured");
            // The chamber holds its last setpoint after the profile: an acceptance part that
            // follows runs there, judged against the lab's temperature limits again.
            const std::vector<Procedure> parts = partsOf(p);
            const auto thermal = std::find(parts.begin(), parts.end(), Procedure::Thermal);
            const auto following = parts.end() - (thermal + 1);
            std::string after;
            for (auto it = thermal + 1; it != parts.end(); ++it)
                after += (after.empty() ? "" : ", ") + procedureName(*it);
            if (following > 0 && !p.thermal.setpoints_c.empty())
                warnings.push_back("thermal: " + after + (following > 1 ? " run" : " runs")
                                   + " after it with the chamber held at its last setpoint, "
                                   + text(p.thermal.setpoints_c.back())
                                   + " degC, and the lab's temperature limits judge it there");
        }
    }
}

void checkLimits(int index, const PlanStep &step, const hal::TurntableLimits &limits,
                 std::vector<DryRunProblem> &problems)
{
    const auto axis = [](const char *name, double value, double min, double max) -> std::string {
        if (!std::isfinite(value))
            return std::string(name) + " " + text(value) + " deg is not a number";
        if (value < min)
            return std::string(name) + " " + text(value) + " deg is below the limit " + text(min) + " deg";
        if (value > max)
            return std::string(name) + " " + text(value) + " deg is beyond the limit " + text(max) + " deg";
        return {};
    };
    const std::string rotation =
        axis("rotation", step.target.rotation_deg, limits.rotation_min_deg, limits.rotation_max_deg);
    const std::string tilt = axis("tilt", step.target.tilt_deg, limits.tilt_min_deg, limits.tilt_max_deg);
    if (rotation.empty() && tilt.empty())
        return;
    std::string message = stepLabel(index, step) + ": ";
    message += rotation;
    if (!rotation.empty() && !tilt.empty())
        message += "; ";
    message += tilt;
    problems.push_back({index, message});
}

void checkSpot(int index, const PlanStep &step, const PlanGeometry &geometry, const PlanInstrument &in,
               std::vector<DryRunProblem> &problems)
{
    const SpotPixel expected{step.expected_x_px, step.expected_y_px};
    if (!geometry.isOnDetector(expected)) {
        problems.push_back({index, stepLabel(index, step) + ": the spot at " + pixelText(expected.x_px, expected.y_px)
                                       + " is off the " + std::to_string(in.width_px) + " x "
                                       + std::to_string(in.height_px) + " px detector"});
        return;
    }
    if (!std::isfinite(step.target.rotation_deg) || !std::isfinite(step.target.tilt_deg))
        return;  // reported by checkLimits
    const auto actual = geometry.pixelForTarget(step.target);
    if (!actual || std::hypot(actual->x_px - expected.x_px, actual->y_px - expected.y_px) > kPixelTolerancePx) {
        const std::string where = actual ? "at " + pixelText(actual->x_px, actual->y_px) : "behind the sensor";
        problems.push_back({index, stepLabel(index, step) + ": the target puts the spot " + where
                                       + ", not at the expected " + pixelText(expected.x_px, expected.y_px)});
    }
}

// A sensitivity step's magnitude against the simulator's range, where the bench knows it.
void checkMagnitude(int index, const PlanStep &step, const PlanInstrument &in, std::vector<DryRunProblem> &problems)
{
    if (step.part != Procedure::Sensitivity)
        return;
    if (!step.hasStarMagnitude()) {
        problems.push_back({index, stepLabel(index, step) + ": a sensitivity step needs a star magnitude"});
        return;
    }
    const double m = step.star_magnitude;
    const std::string stated =
        in.star_magnitude_range_source.empty() ? "" : " (stated by " + in.star_magnitude_range_source + ")";
    if (in.star_magnitude_min && m < *in.star_magnitude_min)
        problems.push_back({index, stepLabel(index, step) + ": magnitude " + text(m)
                                       + " is brighter than the star simulator's brightest, "
                                       + text(*in.star_magnitude_min) + stated});
    if (in.star_magnitude_max && m > *in.star_magnitude_max)
        problems.push_back({index, stepLabel(index, step) + ": magnitude " + text(m)
                                       + " is fainter than the star simulator's faintest, "
                                       + text(*in.star_magnitude_max) + stated});
}

// A rate step against the table: its rate within the table's speed, its sweep's end
// within the limits, the star on the detector at both ends, and a sensor whose pixels the
// window can follow. Returns the time the sweep takes from its start: the ramp up, the
// constant-speed span and the ramp down.
double checkRateSweep(int index, const PlanStep &step, const PlanGeometry &geometry, const PlanInstrument &in,
                      std::vector<DryRunProblem> &problems)
{
    if (!step.hasRate() || !(step.rate_deg_s > 0.0)) {
        problems.push_back({index, stepLabel(index, step) + ": a rate step needs a rate above 0 deg/s"});
        return 0.0;
    }
    if (step.rate_deg_s > in.max_speed_deg_s)
        problems.push_back({index, stepLabel(index, step) + ": rate " + text(step.rate_deg_s)
                                       + " deg/s is beyond the table's speed limit " + text(in.max_speed_deg_s)
                                       + " deg/s"});
    PlanStep end = step;
    end.target = step.sweep_end;
    checkLimits(index, end, in.limits, problems);
    for (const hal::TurntablePosition &at : {step.target, step.sweep_end}) {
        const auto pixel = geometry.pixelForTarget(at);
        if (!pixel || !geometry.isOnDetector(*pixel))
            problems.push_back({index, stepLabel(index, step) + ": the sweep puts the star off the detector at ("
                                           + text(at.rotation_deg) + ", " + text(at.tilt_deg) + ") deg"});
    }
    if (in.centroids != CentroidSource::Pixels)
        problems.push_back({index, stepLabel(index, step)
                                       + ": a rate sweep follows the star with windows of the sensor's pixels, and "
                                         "this sensor sends none"});
    const double distance_deg = maxAxisDistanceDeg(step.target, step.sweep_end);
    const double ramp_deg = step.rate_deg_s * step.rate_deg_s / (2.0 * in.acceleration_deg_s2);
    const double needed_deg = 2.0 * ramp_deg + step.rate_deg_s * step.captures * in.exposure_ms / 1000.0;
    if (distance_deg + 1e-9 < needed_deg)
        problems.push_back({index, stepLabel(index, step) + ": the sweep of " + text(distance_deg)
                                       + " deg is shorter than the ramps at " + text(in.acceleration_deg_s2)
                                       + " deg/s2 and its " + std::to_string(step.captures) + " samples need ("
                                       + text(needed_deg) + " deg)"});
    return std::isfinite(distance_deg) ? axisMoveTimeS(distance_deg, step.rate_deg_s, in.acceleration_deg_s2) : 0.0;
}

// A thermal step's setpoint against the environment device, where the bench knows it.
void checkSetpoint(int index, const PlanStep &step, const PlanInstrument &in, std::vector<DryRunProblem> &problems)
{
    if (step.part != Procedure::Thermal)
        return;
    if (!step.hasChamberSetpoint()) {
        problems.push_back({index, stepLabel(index, step) + ": a thermal step needs a chamber setpoint"});
        return;
    }
    const double c = step.chamber_setpoint_c;
    if (in.chamber_setpoint_min_c && c < *in.chamber_setpoint_min_c)
        problems.push_back({index, stepLabel(index, step) + ": setpoint " + text(c)
                                       + " degC is below the chamber's lowest, " + text(*in.chamber_setpoint_min_c)
                                       + " degC"});
    if (in.chamber_setpoint_max_c && c > *in.chamber_setpoint_max_c)
        problems.push_back({index, stepLabel(index, step) + ": setpoint " + text(c)
                                       + " degC is above the chamber's highest, " + text(*in.chamber_setpoint_max_c)
                                       + " degC"});
}

std::string sourceText(StepKind kind, CentroidSource centroids)
{
    if (kind == StepKind::AttitudeSeries)
        return "attitude stream";
    switch (centroids) {
    case CentroidSource::Pixels:
        return "centroids from the sensor's pixels";
    case CentroidSource::Reported:
        return "centroids the sensor reports";
    case CentroidSource::None:
        break;
    }
    return "no centroids";
}

DryRunPartEstimate &estimateFor(Procedure part, std::vector<DryRunPartEstimate> &parts)
{
    for (auto &p : parts)
        if (p.part == part)
            return p;
    parts.push_back({part, 0, 0, 0.0, {}});
    return parts.back();
}

} // namespace

DryRunReport dryRun(const Plan &plan)
{
    DryRunReport report;
    const PlanInstrument &in = plan.instrument;
    try {
        validatePlanInstrument(in);
    } catch (const std::invalid_argument &e) {
        report.problems.push_back({-1, std::string("the instrument is not usable: ") + e.what()});
        return report;  // no camera and no motion profile to check against
    }
    try {
        validatePlanParameters(plan.parameters, in);
    } catch (const std::invalid_argument &e) {
        report.problems.push_back({-1, std::string("the parameters are out of range: ") + e.what()});
    }
    addWarnings(plan.parameters, in, report.warnings);
    if (plan.steps.empty())
        report.problems.push_back({-1, "the plan has no steps"});
    const bool thermal = std::any_of(plan.steps.begin(), plan.steps.end(),
                                     [](const PlanStep &s) { return s.part == Procedure::Thermal; });
    if (thermal && in.environment_takes_setpoint && !*in.environment_takes_setpoint)
        report.problems.push_back({-1, "thermal: the bench's environment device takes no temperature setpoint (a lab "
                                       "sensor, not a chamber); a thermal profile needs a chamber"});
    double setpoint_c = std::numeric_limits<double>::quiet_NaN();  // the chamber's, as the steps leave it
    int plateau = -1;

    const PlanGeometry geometry(in);
    hal::TurntablePosition at{};  // the table starts at home
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        const int index = static_cast<int>(i);
        if (step.index != index)
            report.problems.push_back({index, "step " + std::to_string(index) + ": index is "
                                                  + std::to_string(step.index) + ", expected " + std::to_string(index)});
        if (step.part == Procedure::Acceptance)
            report.problems.push_back({index, stepLabel(index, step) + ": a step belongs to one of the plan's parts"});
        if (step.captures < 1)
            report.problems.push_back({index, stepLabel(index, step) + ": captures is "
                                                  + std::to_string(step.captures) + ", at least 1 is needed"});
        checkLimits(index, step, in.limits, report.problems);
        checkMagnitude(index, step, in, report.problems);
        // A rate step's target is where its sweep starts; the star crosses the expected
        // pixel mid-sweep.
        const bool rate_step = step.part == Procedure::Rate;
        const double sweep_s = rate_step ? checkRateSweep(index, step, geometry, in, report.problems) : 0.0;
        checkSetpoint(index, step, in, report.problems);
        if (step.kind == StepKind::StarCaptures && !rate_step)
            checkSpot(index, step, geometry, in, report.problems);

        const bool finite = std::isfinite(step.target.rotation_deg) && std::isfinite(step.target.tilt_deg);
        const double move_s = finite ? moveTimeS(at, step.target, in.max_speed_deg_s, in.acceleration_deg_s2) : 0.0;
        const long long captures = std::max(step.captures, 0);
        if (step.kind == StepKind::StarCaptures && in.centroids == CentroidSource::None)
            report.problems.push_back({index, stepLabel(index, step)
                                                  + ": a star step needs centroids, and the star sensor sends no "
                                                    "pixels and reports no star centroids"});
        // Reported centroids come with the sensor's outputs, one per period of its stream.
        const bool per_exposure = step.kind == StepKind::StarCaptures && in.centroids == CentroidSource::Pixels;
        const double record_s = per_exposure ? static_cast<double>(captures) * in.exposure_ms / 1000.0
                                             : static_cast<double>(captures) / in.attitude_rate_hz;
        // A sweep records while it turns: its time is the sweep's, not the captures'.
        double step_s = move_s + in.settle_s + (rate_step ? sweep_s : record_s);
        // The first step of a plateau waits for the sensor to settle after the setpoint
        // step (from the first setpoint itself: the chamber's start is not known).
        if (step.part == Procedure::Thermal && step.hasChamberSetpoint() && step.plateau != plateau) {
            const double change_c = std::isnan(setpoint_c) ? 0.0 : step.chamber_setpoint_c - setpoint_c;
            step_s += thermalSettleEstimateS(change_c, plan.parameters.thermal, in);
            setpoint_c = step.chamber_setpoint_c;
            plateau = step.plateau;
        }
        if (finite) {
            report.travel_deg += maxAxisDistanceDeg(at, step.target);
            at = step.target;
        }
        if (rate_step && std::isfinite(step.sweep_end.rotation_deg) && std::isfinite(step.sweep_end.tilt_deg)) {
            report.travel_deg += maxAxisDistanceDeg(step.target, step.sweep_end);
            at = step.sweep_end;
        }
        DryRunPartEstimate &part = estimateFor(step.part, report.parts);
        if (part.steps == 0)
            part.source = sourceText(step.kind, in.centroids);
        ++part.steps;
        part.captures += captures;
        part.duration_s += step_s;
        report.captures += captures;
        report.estimated_duration_s += step_s;
    }
    report.ok = report.problems.empty();
    return report;
}

} // namespace starbench
