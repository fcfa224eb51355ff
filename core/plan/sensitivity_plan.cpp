#include "core/plan/part_plans.h"

#include <cmath>
#include <numbers>

namespace starbench {

std::vector<double> sensitivityMagnitudes(const SensitivityParameters &p)
{
    // A step count from the rounded quotient, so 2 .. 8 in 0.5 is 13 magnitudes and not
    // 12 from a quotient of 11.999999.
    const int count = static_cast<int>(std::floor((p.magnitude_max - p.magnitude_min) / p.magnitude_step + 1e-9)) + 1;
    std::vector<double> magnitudes;
    magnitudes.reserve(static_cast<std::size_t>(std::max(count, 0)));
    for (int k = 0; k < count; ++k)
        magnitudes.push_back(p.magnitude_min + k * p.magnitude_step);
    return magnitudes;
}

std::vector<SpotPixel> sensitivityPositions(const SensitivityParameters &p, const PlanGeometry &geometry)
{
    const PixelBox detector = geometry.region(1.0);
    const double centre_x = 0.5 * (detector.min_x_px + detector.max_x_px);
    const double centre_y = 0.5 * (detector.min_y_px + detector.max_y_px);
    const double radius_px = p.off_axis_fraction * 0.5 * std::min(detector.widthPx(), detector.heightPx());
    std::vector<SpotPixel> positions{{centre_x, centre_y}};
    const int off_axis = p.positions - 1;
    for (int i = 0; i < off_axis; ++i) {
        const double angle = std::numbers::pi / 4.0 + 2.0 * std::numbers::pi * i / off_axis;
        positions.push_back({centre_x + radius_px * std::cos(angle), centre_y + radius_px * std::sin(angle)});
    }
    return positions;
}

std::vector<PlanStep> sensitivitySteps(const SensitivityParameters &p, const PlanGeometry &geometry)
{
    const std::vector<double> magnitudes = sensitivityMagnitudes(p);
    std::vector<PlanStep> steps;
    for (const SpotPixel &pixel : sensitivityPositions(p, geometry)) {
        for (double magnitude : magnitudes) {
            PlanStep step = geometry.starStep(pixel, p.captures);
            step.star_magnitude = magnitude;
            steps.push_back(step);
        }
    }
    return steps;
}

} // namespace starbench
