#include "core/plan/plan.h"

#include "core/plan/part_plans.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

// Large enough for any bench plan, small enough that a plan fits in memory.
constexpr int kMaxPositions = 1'000'000;
constexpr double kMaxAttitudeSamples = 1e9;

std::string text(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

[[noreturn]] void refuse(const std::string &field, const std::string &requirement, const std::string &got)
{
    throw std::invalid_argument(field + " must be " + requirement + ", got " + got);
}

void requirePositive(const std::string &field, double value)
{
    if (!(value > 0.0) || !std::isfinite(value))
        refuse(field, "positive", text(value));
}

void requireCount(const std::string &field, int value, int max = kMaxPositions)
{
    if (value < 1 || value > max)
        refuse(field, "in 1.." + std::to_string(max), std::to_string(value));
}

void requireFraction(const std::string &field, double value)
{
    if (!(value > 0.0 && value <= 1.0))
        refuse(field, "in (0, 1]", text(value));
}

// 0 (no drift reference) or an interval of 1..kMaxPositions steps.
void requireReferenceInterval(const std::string &field, int value)
{
    if (value < 0 || value > kMaxPositions)
        refuse(field, "0 (no drift reference) or in 1.." + std::to_string(kMaxPositions), std::to_string(value));
}

void requireFinite(const std::string &field, double value)
{
    if (!std::isfinite(value))
        refuse(field, "finite", text(value));
}

void validateTeStatic(const TeStaticParameters &p)
{
    requirePositive("te_static.duration_s", p.duration_s);
    requirePositive("te_static.rate_hz", p.rate_hz);
    requirePositive("te_static.chunk_s", p.chunk_s);
    if (p.duration_s * p.rate_hz > kMaxAttitudeSamples)
        refuse("te_static.duration_s", "at most " + text(kMaxAttitudeSamples) + " samples at rate_hz",
               text(p.duration_s));
    if (std::llround(std::min(p.chunk_s, p.duration_s) * p.rate_hz) < 1)
        refuse("te_static.chunk_s", "long enough to hold one sample at rate_hz", text(p.chunk_s));
    if (std::llround(p.duration_s * p.rate_hz) < 1)
        refuse("te_static.duration_s", "long enough to hold one sample at rate_hz", text(p.duration_s));
}

void validateHsfe(const HsfeParameters &p, const PlanInstrument &instrument)
{
    if (!(p.step_pixel_fraction > 0.0 && p.step_pixel_fraction < 1.0))
        refuse("hsfe.step_pixel_fraction", "in (0, 1)", text(p.step_pixel_fraction));
    requireCount("hsfe.steps_per_route", p.steps_per_route);
    requireCount("hsfe.captures_per_step", p.captures_per_step);
    requireFraction("hsfe.region_fraction", p.region_fraction);
    requireReferenceInterval("hsfe.reference_every", p.reference_every);
    const PixelBox region = centralRegion(instrument.width_px, instrument.height_px, p.region_fraction);
    for (const PlannedHsfeRoute &route : hsfeRouteLayout(p, region)) {
        if (!region.contains(route.pointAt(0)) || !region.contains(route.pointAt(route.steps - 1)))
            refuse("hsfe.steps_per_route",
                   "short enough for a route to fit in its third of the region (route "
                       + std::to_string(route.route_id) + " is "
                       + text((route.steps - 1) * route.step_px) + " px long)",
                   std::to_string(p.steps_per_route));
    }
}

// Magnitudes a star simulator can present at all (bright planets to faint field stars);
// the bench's own range is the dry run's check.
constexpr double kBrightestMagnitude = -5.0;
constexpr double kFaintestMagnitude = 20.0;
constexpr int kMaxMagnitudeSteps = 1000;

void validateSensitivity(const SensitivityParameters &p)
{
    const auto magnitude = [](const std::string &field, double value) {
        if (!(value >= kBrightestMagnitude && value <= kFaintestMagnitude))
            refuse(field, "in " + text(kBrightestMagnitude) + " .. " + text(kFaintestMagnitude) + " mag", text(value));
    };
    magnitude("sensitivity.magnitude_min", p.magnitude_min);
    magnitude("sensitivity.magnitude_max", p.magnitude_max);
    if (!(p.magnitude_max >= p.magnitude_min))
        refuse("sensitivity.magnitude_max", "at least magnitude_min (" + text(p.magnitude_min) + ")",
               text(p.magnitude_max));
    requirePositive("sensitivity.magnitude_step", p.magnitude_step);
    if ((p.magnitude_max - p.magnitude_min) / p.magnitude_step + 1.0 > kMaxMagnitudeSteps)
        refuse("sensitivity.magnitude_step", "large enough for at most " + std::to_string(kMaxMagnitudeSteps)
                                                 + " magnitudes in the range",
               text(p.magnitude_step));
    requireCount("sensitivity.positions", p.positions, 1000);
    if (!(p.off_axis_fraction >= 0.0 && p.off_axis_fraction < 1.0))
        refuse("sensitivity.off_axis_fraction", "in [0, 1)", text(p.off_axis_fraction));
    // A magnitude's centroid noise is the spread of its centroids: one capture has none.
    if (p.captures < 2)
        refuse("sensitivity.captures", "at least 2 (the NEA is the spread of a position's centroids)",
               std::to_string(p.captures));
    requireCount("sensitivity.captures", p.captures);
}

} // namespace

void validatePlanInstrument(const PlanInstrument &in)
{
    requireCount("instrument.width_px", in.width_px, 1'000'000);
    requireCount("instrument.height_px", in.height_px, 1'000'000);
    if (!(in.field_of_view_deg > 0.0 && in.field_of_view_deg < 180.0))
        refuse("instrument.field_of_view_deg", "in (0, 180)", text(in.field_of_view_deg));
    requireFinite("instrument.limits.rotation_min_deg", in.limits.rotation_min_deg);
    requireFinite("instrument.limits.rotation_max_deg", in.limits.rotation_max_deg);
    requireFinite("instrument.limits.tilt_min_deg", in.limits.tilt_min_deg);
    requireFinite("instrument.limits.tilt_max_deg", in.limits.tilt_max_deg);
    if (!(in.limits.rotation_min_deg < in.limits.rotation_max_deg))
        refuse("instrument.limits.rotation_max_deg", "above rotation_min_deg", text(in.limits.rotation_max_deg));
    if (!(in.limits.tilt_min_deg < in.limits.tilt_max_deg))
        refuse("instrument.limits.tilt_max_deg", "above tilt_min_deg", text(in.limits.tilt_max_deg));
    requirePositive("instrument.max_speed_deg_s", in.max_speed_deg_s);
    requirePositive("instrument.acceleration_deg_s2", in.acceleration_deg_s2);
    if (!(in.settle_s >= 0.0) || !std::isfinite(in.settle_s))
        refuse("instrument.settle_s", "zero or positive", text(in.settle_s));
    if (!(in.exposure_ms >= 0.0) || !std::isfinite(in.exposure_ms))
        refuse("instrument.exposure_ms", "zero or positive", text(in.exposure_ms));
    requirePositive("instrument.attitude_rate_hz", in.attitude_rate_hz);
}

void validatePlanParameters(const PlanParameters &p, const PlanInstrument &instrument)
{
    for (Procedure part : partsOf(p.procedure)) {
        switch (part) {
        case Procedure::TeStatic:
            validateTeStatic(p.te_static);
            break;
        case Procedure::TeSingle:
            requireCount("te_single.positions", p.te_single.positions);
            // A position's noise is the spread of its centroids: one capture has none.
            if (p.te_single.captures < 2)
                refuse("te_single.captures", "at least 2 (temporal error is the spread of a position's centroids)",
                       std::to_string(p.te_single.captures));
            requireCount("te_single.captures", p.te_single.captures);
            requireFraction("te_single.field_fraction", p.te_single.field_fraction);
            break;
        case Procedure::Hsfe:
            validateHsfe(p.hsfe, instrument);
            break;
        case Procedure::Lsfe:
            requireCount("lsfe.positions", p.lsfe.positions);
            if (p.lsfe.captures < 2)
                refuse("lsfe.captures", "at least 2 (the LSFE removes each position's temporal noise)",
                       std::to_string(p.lsfe.captures));
            requireCount("lsfe.captures", p.lsfe.captures);
            requireFraction("lsfe.region_fraction", p.lsfe.region_fraction);
            requireReferenceInterval("lsfe.reference_every", p.lsfe.reference_every);
            break;
        case Procedure::Sensitivity:
            validateSensitivity(p.sensitivity);
            break;
        case Procedure::Acceptance:
            break;
        }
    }
}

} // namespace starbench
