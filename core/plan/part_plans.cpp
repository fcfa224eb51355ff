#include "core/plan/part_plans.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace starbench {

std::vector<PlanStep> teStaticSteps(const TeStaticParameters &p)
{
    // Whole samples throughout, so the chunks add up to exactly the series.
    const long long total_samples = std::llround(p.duration_s * p.rate_hz);
    // A chunk longer than the series is the whole series.
    const long long chunk_samples = std::llround(std::min(p.chunk_s, p.duration_s) * p.rate_hz);
    std::vector<PlanStep> steps;
    for (long long done = 0; done < total_samples; done += chunk_samples) {
        PlanStep step;
        step.kind = StepKind::AttitudeSeries;
        step.captures = static_cast<int>(std::min(chunk_samples, total_samples - done));
        steps.push_back(step);
    }
    return steps;
}

std::vector<PlanStep> teSingleSteps(const TeSingleParameters &p, const PlanGeometry &geometry, std::uint64_t seed)
{
    std::mt19937_64 engine(seed);
    std::vector<PlanStep> steps;
    for (const SpotPixel &pixel : uniformPoints(engine, geometry.region(p.field_fraction), p.positions))
        steps.push_back(geometry.starStep(pixel, p.captures));
    return steps;
}

std::vector<PlanStep> lsfeSteps(const LsfeParameters &p, const PlanGeometry &geometry, std::uint64_t seed)
{
    std::mt19937_64 engine(seed);
    const PixelBox region = geometry.region(p.region_fraction);
    const std::vector<SpotPixel> pixels = p.jittered_grid ? jitteredGridPoints(engine, region, p.positions)
                                                          : uniformPoints(engine, region, p.positions);
    std::vector<PlanStep> steps;
    steps.reserve(pixels.size());
    for (const SpotPixel &pixel : pixels)
        steps.push_back(geometry.starStep(pixel, p.captures));
    return steps;
}

std::vector<PlannedHsfeRoute> hsfeRouteLayout(const HsfeParameters &p, const PixelBox &region)
{
    const double cell_w = region.widthPx() / 3.0;
    const double cell_h = region.heightPx() / 3.0;
    const double length_px = (p.steps_per_route - 1) * p.step_pixel_fraction;
    std::vector<PlannedHsfeRoute> routes;
    for (int axis = 0; axis < 2; ++axis) {
        for (int k = 0; k < 3; ++k) {
            const int column = k;
            const int row = axis == 0 ? k : (k + 1) % 3;
            const double centre_x = region.min_x_px + (column + 0.5) * cell_w;
            const double centre_y = region.min_y_px + (row + 0.5) * cell_h;
            const double along_phase = k / 3.0;
            const double across_phase = (2 * k + 1) / 6.0;
            PlannedHsfeRoute route;
            route.route_id = 1 + 3 * axis + k;
            route.along_x = axis == 0;
            route.step_px = p.step_pixel_fraction;
            route.steps = p.steps_per_route;
            if (route.along_x)
                route.start = {std::floor(centre_x - 0.5 * length_px) + along_phase, std::floor(centre_y) + across_phase};
            else
                route.start = {std::floor(centre_x) + across_phase, std::floor(centre_y - 0.5 * length_px) + along_phase};
            routes.push_back(route);
        }
    }
    return routes;
}

std::vector<PlanStep> hsfeSteps(const HsfeParameters &p, const PlanGeometry &geometry)
{
    std::vector<PlanStep> steps;
    for (const PlannedHsfeRoute &route : hsfeRouteLayout(p, geometry.region(p.region_fraction))) {
        for (int i = 0; i < route.steps; ++i) {
            PlanStep step = geometry.starStep(route.pointAt(i), p.captures_per_step);
            step.route_id = route.route_id;
            step.route_step = i;
            steps.push_back(step);
        }
    }
    return steps;
}

PlanStep driftReferenceStep(const PlanGeometry &geometry, int captures)
{
    const PixelBox whole = geometry.region(1.0);
    PlanStep step = geometry.starStep({0.5 * (whole.min_x_px + whole.max_x_px), 0.5 * (whole.min_y_px + whole.max_y_px)},
                                      captures);
    step.drift_reference = true;
    return step;
}

std::vector<PlanStep> withDriftReferences(const std::vector<PlanStep> &steps, int every, const PlanStep &reference)
{
    if (every <= 0 || steps.empty())
        return steps;
    std::vector<PlanStep> out;
    out.reserve(steps.size() + steps.size() / static_cast<std::size_t>(every) + 2);
    out.push_back(reference);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        out.push_back(steps[i]);
        if ((i + 1) % static_cast<std::size_t>(every) == 0 || i + 1 == steps.size())
            out.push_back(reference);
    }
    return out;
}

} // namespace starbench
