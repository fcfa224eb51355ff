#include "core/plan/plan.h"

#include "core/plan/acceptance_include.h"
#include "core/plan/part_plans.h"
#include "core/plan/plan_geometry.h"

#include "core/json/json_error.h"
#include "core/json/json_reader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

using json::formatNumber;
using json::Range;

// Large enough for any bench plan, small enough that a plan fits in memory.
constexpr int kMaxPositions = 1'000'000;
constexpr double kMaxAttitudeSamples = 1e9;

// Refuses with the one error shape: "SOURCE: PREFIX.FIELD: expected …, got …", PREFIX
// "instrument" or "parameters", as the plan file spells the field's path.
class Refusal {
public:
    Refusal(const std::string &source, std::string prefix) : source_(source), prefix_(std::move(prefix)) {}

    [[noreturn]] void refuse(const std::string &field, const std::string &expected, const std::string &got) const
    {
        throw json::JsonFieldError(source_, json::keyPath(prefix_, field), expected, got);
    }
    void inRange(const std::string &field, double value, const Range &range) const
    {
        if (!range.contains(value))
            refuse(field, "a number " + range.describe(), formatNumber(value));
    }
    void count(const std::string &field, int value, int max = kMaxPositions) const
    {
        if (value < 1 || value > max)
            refuse(field, "a whole number " + Range::between(1, max).describe(), std::to_string(value));
    }
    void positive(const std::string &field, double value) const { inRange(field, value, Range::above(0.0)); }
    void fraction(const std::string &field, double value) const
    {
        Range range = Range::between(0.0, 1.0);
        range.min_open = true;
        inRange(field, value, range);
    }
    // 0 (no drift reference) or an interval of 1..kMaxPositions steps.
    void referenceInterval(const std::string &field, int value) const
    {
        if (value < 0 || value > kMaxPositions)
            refuse(field, "0 (no drift reference) or a whole number " + Range::between(1, kMaxPositions).describe(),
                   std::to_string(value));
    }

private:
    const std::string &source_;
    std::string prefix_;
};

void validateTeStatic(const TeStaticParameters &p, const Refusal &r)
{
    r.positive("te_static.duration_s", p.duration_s);
    r.positive("te_static.rate_hz", p.rate_hz);
    r.positive("te_static.chunk_s", p.chunk_s);
    if (p.duration_s * p.rate_hz > kMaxAttitudeSamples)
        r.refuse("te_static.duration_s", "at most " + formatNumber(kMaxAttitudeSamples) + " samples at rate_hz",
                 formatNumber(p.duration_s));
    if (std::llround(std::min(p.chunk_s, p.duration_s) * p.rate_hz) < 1)
        r.refuse("te_static.chunk_s", "long enough to hold one sample at rate_hz", formatNumber(p.chunk_s));
    if (std::llround(p.duration_s * p.rate_hz) < 1)
        r.refuse("te_static.duration_s", "long enough to hold one sample at rate_hz", formatNumber(p.duration_s));
}

void validateHsfe(const HsfeParameters &p, const PlanInstrument &instrument, const Refusal &r)
{
    Range open_fraction = Range::between(0.0, 1.0);
    open_fraction.min_open = open_fraction.max_open = true;
    r.inRange("hsfe.step_pixel_fraction", p.step_pixel_fraction, open_fraction);
    r.count("hsfe.steps_per_route", p.steps_per_route);
    r.count("hsfe.captures_per_step", p.captures_per_step);
    r.fraction("hsfe.region_fraction", p.region_fraction);
    r.referenceInterval("hsfe.reference_every", p.reference_every);
    const PixelBox region = centralRegion(instrument.width_px, instrument.height_px, p.region_fraction);
    for (const PlannedHsfeRoute &route : hsfeRouteLayout(p, region)) {
        if (!region.contains(route.pointAt(0)) || !region.contains(route.pointAt(route.steps - 1)))
            r.refuse("hsfe.steps_per_route",
                     "short enough for a route to fit in its third of the region (route "
                         + std::to_string(route.route_id) + " is "
                         + formatNumber((route.steps - 1) * route.step_px) + " px long)",
                     std::to_string(p.steps_per_route));
    }
}

// Magnitudes a star simulator can present at all (bright planets to faint field stars);
// the bench's own range is the dry run's check.
constexpr double kBrightestMagnitude = -5.0;
constexpr double kFaintestMagnitude = 20.0;
constexpr int kMaxMagnitudeSteps = 1000;

void validateSensitivity(const SensitivityParameters &p, const Refusal &r)
{
    const Range magnitudes = Range::between(kBrightestMagnitude, kFaintestMagnitude, "mag");
    r.inRange("sensitivity.magnitude_min", p.magnitude_min, magnitudes);
    r.inRange("sensitivity.magnitude_max", p.magnitude_max, magnitudes);
    if (!(p.magnitude_max >= p.magnitude_min))
        r.refuse("sensitivity.magnitude_max", "a number at least magnitude_min " + formatNumber(p.magnitude_min),
                 formatNumber(p.magnitude_max));
    r.positive("sensitivity.magnitude_step", p.magnitude_step);
    if ((p.magnitude_max - p.magnitude_min) / p.magnitude_step + 1.0 > kMaxMagnitudeSteps)
        r.refuse("sensitivity.magnitude_step",
                 "a step large enough for at most " + std::to_string(kMaxMagnitudeSteps) + " magnitudes in the range",
                 formatNumber(p.magnitude_step));
    r.count("sensitivity.positions", p.positions, 1000);
    Range off_axis = Range::between(0.0, 1.0);
    off_axis.max_open = true;
    r.inRange("sensitivity.off_axis_fraction", p.off_axis_fraction, off_axis);
    // A magnitude's centroid noise is the spread of its centroids: one capture has none.
    if (p.captures < 2)
        r.refuse("sensitivity.captures", "at least 2 (the NEA is the spread of a position's centroids)",
                 std::to_string(p.captures));
    r.count("sensitivity.captures", p.captures);
}

// Rates a table can hold at all; the bench's own limit is the dry run's check.
constexpr double kMaxRateDegS = 360.0;
constexpr std::size_t kMaxRates = 100;

void validateRate(const RateParameters &p, const PlanInstrument &instrument, const Refusal &r)
{
    if (p.rates_deg_s.empty() || p.rates_deg_s.size() > kMaxRates)
        r.refuse("rate.rates_deg_s", "1 to " + std::to_string(kMaxRates) + " rates",
                 std::to_string(p.rates_deg_s.size()) + " rates");
    Range rates = Range::between(0.0, kMaxRateDegS, "deg/s");
    rates.min_open = true;
    for (std::size_t k = 0; k < p.rates_deg_s.size(); ++k)
        r.inRange("rate.rates_deg_s[" + std::to_string(k) + "]", p.rates_deg_s[k], rates);
    if (p.axes.empty() || p.axes.size() > 3)
        r.refuse("rate.axes", "1 to 3 of azimuth, tilt, both", std::to_string(p.axes.size()) + " axes");
    for (std::size_t k = 0; k < p.axes.size(); ++k)
        for (std::size_t j = 0; j < k; ++j)
            if (p.axes[j] == p.axes[k])
                r.refuse("rate.axes[" + std::to_string(k) + "]", "each axis once", """ + rateAxisName(p.axes[k]) + "" again");
    // The noise about the fitted motion is the spread of a rate's samples about a line.
    if (p.samples < 3)
        r.refuse("rate.samples", "at least 3 (the noise is the spread about a fitted line)", std::to_string(p.samples));
    r.count("rate.samples", p.samples);
    r.fraction("rate.field_fraction", p.field_fraction);
    const PlanGeometry geometry(instrument);
    for (RateAxis axis : p.axes)
        for (std::size_t k = 0; k < p.rates_deg_s.size(); ++k) {
            const RateSweepLayout layout = rateSweepLayout(p.rates_deg_s[k], axis, p.field_fraction, geometry, instrument);
            if (layout.samples_per_crossing < 1)
                r.refuse("rate.rates_deg_s[" + std::to_string(k) + "]",
                         "a rate at which the star, about " + rateAxisName(axis) + ", stays in the central "
                             + formatNumber(p.field_fraction) + " of the field for a sample at constant speed (ramp "
                             + formatNumber(layout.ramp_deg) + " deg each side of " + formatNumber(layout.field_half_deg)
                             + " deg at " + formatNumber(instrument.acceleration_deg_s2) + " deg/s2)",
                         formatNumber(p.rates_deg_s[k]));
        }
}

// Temperatures a bench's chamber can hold at all; the chamber's own range is the dry run's.
constexpr double kColdestSetpointC = -273.15;
constexpr double kHottestSetpointC = 1000.0;
constexpr std::size_t kMaxPlateaus = 1000;

void validateThermal(const ThermalParameters &p, const Refusal &r)
{
    if (p.setpoints_c.size() < 2 || p.setpoints_c.size() > kMaxPlateaus)
        r.refuse("thermal.setpoints_c", "2 .. " + std::to_string(kMaxPlateaus) + " setpoints (a coefficient needs two temperatures)",
                 std::to_string(p.setpoints_c.size()) + " setpoints");
    const Range setpoints = Range::between(kColdestSetpointC, kHottestSetpointC, "degC");
    for (std::size_t i = 0; i < p.setpoints_c.size(); ++i)
        r.inRange("thermal.setpoints_c[" + std::to_string(i) + "]", p.setpoints_c[i], setpoints);
    const auto [lowest, highest] = std::minmax_element(p.setpoints_c.begin(), p.setpoints_c.end());
    if (*lowest == *highest)
        r.refuse("thermal.setpoints_c", "at least two different temperatures", "all at " + formatNumber(*lowest) + " degC");
    r.positive("thermal.settle_rate_c_per_min", p.settle_rate_c_per_min);
    r.positive("thermal.settle_interval_s", p.settle_interval_s);
    r.inRange("thermal.settle_hold_s", p.settle_hold_s, Range::atLeast(p.settle_interval_s, "s"));
    r.inRange("thermal.settle_timeout_s", p.settle_timeout_s, Range::atLeast(p.settle_hold_s, "s"));
    r.count("thermal.positions", p.positions, 1000);
    Range off_axis = Range::between(0.0, 1.0);
    off_axis.max_open = true;
    r.inRange("thermal.off_axis_fraction", p.off_axis_fraction, off_axis);
    r.count("thermal.captures", p.captures);
}

} // namespace

void validatePlanInstrument(const PlanInstrument &in, const std::string &source)
{
    const Refusal r(source, "instrument");
    r.count("width_px", in.width_px, 1'000'000);
    r.count("height_px", in.height_px, 1'000'000);
    Range field_of_view = Range::between(0.0, 180.0, "deg");
    field_of_view.min_open = field_of_view.max_open = true;
    r.inRange("field_of_view_deg", in.field_of_view_deg, field_of_view);
    r.inRange("limits.rotation_min_deg", in.limits.rotation_min_deg, Range::any("deg"));
    r.inRange("limits.rotation_max_deg", in.limits.rotation_max_deg, Range::any("deg"));
    r.inRange("limits.tilt_min_deg", in.limits.tilt_min_deg, Range::any("deg"));
    r.inRange("limits.tilt_max_deg", in.limits.tilt_max_deg, Range::any("deg"));
    if (!(in.limits.rotation_min_deg < in.limits.rotation_max_deg))
        r.refuse("limits.rotation_max_deg", "a number above rotation_min_deg " + formatNumber(in.limits.rotation_min_deg),
                 formatNumber(in.limits.rotation_max_deg));
    if (!(in.limits.tilt_min_deg < in.limits.tilt_max_deg))
        r.refuse("limits.tilt_max_deg", "a number above tilt_min_deg " + formatNumber(in.limits.tilt_min_deg),
                 formatNumber(in.limits.tilt_max_deg));
    r.inRange("max_speed_deg_s", in.max_speed_deg_s, Range::above(0.0, "deg/s"));
    r.inRange("acceleration_deg_s2", in.acceleration_deg_s2, Range::above(0.0, "deg/s2"));
    r.inRange("settle_s", in.settle_s, Range::atLeast(0.0, "s"));
    r.inRange("exposure_ms", in.exposure_ms, Range::atLeast(0.0, "ms"));
    r.inRange("attitude_rate_hz", in.attitude_rate_hz, Range::above(0.0, "Hz"));
}

void validatePlanParameters(const PlanParameters &p, const PlanInstrument &instrument, const std::string &source)
{
    const Refusal r(source, "parameters");
    if (p.procedure == Procedure::Acceptance)
        validateAcceptanceInclude(p.acceptance_include, source);
    else if (!p.acceptance_include.empty())
        r.refuse("acceptance.include", "no procedures (only an acceptance plan includes others)",
                 std::to_string(p.acceptance_include.size()) + " procedures");
    for (Procedure part : partsOf(p)) {
        switch (part) {
        case Procedure::TeStatic:
            validateTeStatic(p.te_static, r);
            break;
        case Procedure::TeSingle:
            r.count("te_single.positions", p.te_single.positions);
            // A position's noise is the spread of its centroids: one capture has none.
            if (p.te_single.captures < 2)
                r.refuse("te_single.captures",
                         "at least 2 (temporal error is the spread of a position's centroids)",
                         std::to_string(p.te_single.captures));
            r.count("te_single.captures", p.te_single.captures);
            r.fraction("te_single.field_fraction", p.te_single.field_fraction);
            break;
        case Procedure::Hsfe:
            validateHsfe(p.hsfe, instrument, r);
            break;
        case Procedure::Lsfe:
            r.count("lsfe.positions", p.lsfe.positions);
            if (p.lsfe.captures < 2)
                r.refuse("lsfe.captures", "at least 2 (the LSFE removes each position's temporal noise)",
                         std::to_string(p.lsfe.captures));
            r.count("lsfe.captures", p.lsfe.captures);
            r.fraction("lsfe.region_fraction", p.lsfe.region_fraction);
            r.referenceInterval("lsfe.reference_every", p.lsfe.reference_every);
            break;
        case Procedure::Sensitivity:
            validateSensitivity(p.sensitivity, r);
            break;
        case Procedure::Rate:
            validateRate(p.rate, instrument, r);
            break;
        case Procedure::Thermal:
            validateThermal(p.thermal, r);
            break;
        case Procedure::Acceptance:
            break;
        }
    }
}

} // namespace starbench
