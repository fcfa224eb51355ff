#include "core/plan/part_plans.h"

#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

// The turning axes' unit of motion: +1 on each axis the sweep turns.
hal::TurntablePosition axisDirection(RateAxis axis)
{
    switch (axis) {
    case RateAxis::Azimuth:
        return {1.0, 0.0};
    case RateAxis::Tilt:
        return {0.0, 1.0};
    case RateAxis::Both:
        break;
    }
    return {1.0, 1.0};
}

} // namespace

double rateSampleIntervalS(const PlanInstrument &instrument)
{
    return instrument.exposure_ms / 1000.0;
}

RateSweepLayout rateSweepLayout(double rate_deg_s, RateAxis axis, double field_fraction, const PlanGeometry &geometry,
                                const PlanInstrument &instrument)
{
    const PixelBox detector = geometry.region(1.0);
    const double centre_x = 0.5 * (detector.min_x_px + detector.max_x_px);
    const double centre_y = 0.5 * (detector.min_y_px + detector.max_y_px);
    // The table angle that moves the star from the centre to the edge of the central field,
    // along each axis; both axes turning together stop at the nearer of the two.
    const double rotation_half_deg =
        std::fabs(geometry.targetForPixel({centre_x + 0.5 * field_fraction * detector.widthPx(), centre_y}).rotation_deg);
    const double tilt_half_deg =
        std::fabs(geometry.targetForPixel({centre_x, centre_y + 0.5 * field_fraction * detector.heightPx()}).tilt_deg);
    RateSweepLayout layout;
    layout.field_half_deg = axis == RateAxis::Azimuth ? rotation_half_deg
                            : axis == RateAxis::Tilt  ? tilt_half_deg
                                                      : std::min(rotation_half_deg, tilt_half_deg);
    layout.ramp_deg = rate_deg_s * rate_deg_s / (2.0 * instrument.acceleration_deg_s2);
    // The constant-speed span holds the samples and one interval more, so the last
    // exposure ends before the table slows.
    const double constant_deg = 2.0 * (layout.field_half_deg - layout.ramp_deg);
    const double per_sample_deg = rate_deg_s * rateSampleIntervalS(instrument);
    layout.samples_per_crossing =
        per_sample_deg > 0.0 ? static_cast<int>(std::floor(constant_deg / per_sample_deg + 1e-9)) - 1 : 0;
    return layout;
}

std::vector<PlanStep> rateSteps(const RateParameters &p, const PlanGeometry &geometry, const PlanInstrument &instrument)
{
    const PixelBox detector = geometry.region(1.0);
    const SpotPixel centre{0.5 * (detector.min_x_px + detector.max_x_px), 0.5 * (detector.min_y_px + detector.max_y_px)};
    const hal::TurntablePosition centre_target = geometry.targetForPixel(centre);
    std::vector<PlanStep> steps;
    for (RateAxis axis : p.axes) {
        const hal::TurntablePosition unit = axisDirection(axis);
        for (double rate : p.rates_deg_s) {
            const RateSweepLayout layout = rateSweepLayout(rate, axis, p.field_fraction, geometry, instrument);
            const int per_crossing = std::max(layout.samples_per_crossing, 1);
            const int crossings = (p.samples + per_crossing - 1) / per_crossing;
            for (int k = 0; k < crossings; ++k) {
                // The samples shared evenly, the first crossings taking the remainder.
                const int count = p.samples / crossings + (k < p.samples % crossings ? 1 : 0);
                const double half_deg =
                    layout.ramp_deg + 0.5 * rate * (count + 1) * rateSampleIntervalS(instrument);
                const double sign = k % 2 == 0 ? 1.0 : -1.0;  // alternate directions
                PlanStep step;
                step.kind = StepKind::StarCaptures;
                step.captures = count;
                step.expected_x_px = centre.x_px;
                step.expected_y_px = centre.y_px;
                step.rate_deg_s = rate;
                step.rate_axis = axis;
                step.target = {centre_target.rotation_deg - sign * half_deg * unit.rotation_deg,
                               centre_target.tilt_deg - sign * half_deg * unit.tilt_deg};
                step.sweep_end = {centre_target.rotation_deg + sign * half_deg * unit.rotation_deg,
                                  centre_target.tilt_deg + sign * half_deg * unit.tilt_deg};
                steps.push_back(step);
            }
        }
    }
    return steps;
}

} // namespace starbench
