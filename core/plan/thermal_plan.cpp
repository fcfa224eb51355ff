#include "core/plan/part_plans.h"

#include <algorithm>
#include <cmath>

namespace starbench {

std::vector<PlanStep> thermalSteps(const ThermalParameters &p, const PlanGeometry &geometry)
{
    SensitivityParameters placement;
    placement.positions = p.positions;
    placement.off_axis_fraction = p.off_axis_fraction;
    const std::vector<SpotPixel> positions = sensitivityPositions(placement, geometry);
    std::vector<PlanStep> steps;
    steps.reserve(p.setpoints_c.size() * positions.size());
    for (std::size_t plateau = 0; plateau < p.setpoints_c.size(); ++plateau) {
        for (const SpotPixel &pixel : positions) {
            PlanStep step = geometry.starStep(pixel, p.captures);
            step.chamber_setpoint_c = p.setpoints_c[plateau];
            step.plateau = static_cast<int>(plateau);
            steps.push_back(step);
        }
    }
    return steps;
}

double thermalSettleEstimateS(double step_c, const ThermalParameters &p, const PlanInstrument &instrument)
{
    if (!instrument.thermal_time_constant_s || !(*instrument.thermal_time_constant_s > 0.0))
        return p.settle_timeout_s;
    const double tau_s = *instrument.thermal_time_constant_s;
    // A first-order response to a step of size d changes at d / tau exp(-t / tau): below the
    // criterion's rate from t = tau ln(d / (tau rate)), then the hold.
    const double initial_rate_c_per_min = std::fabs(step_c) * 60.0 / tau_s;
    const double approach_s = initial_rate_c_per_min > p.settle_rate_c_per_min
                                  ? tau_s * std::log(initial_rate_c_per_min / p.settle_rate_c_per_min)
                                  : 0.0;
    return std::min(approach_s + p.settle_hold_s, p.settle_timeout_s);
}

} // namespace starbench
