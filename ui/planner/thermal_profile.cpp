#include "ui/planner/thermal_profile.h"

#include <cmath>

namespace starbench::ui {

std::vector<ThermalPlateauSpan> thermalProfileSpans(const Plan &plan)
{
    std::vector<ThermalPlateauSpan> spans;
    double now_s = 0.0;
    for (const PlanStep &step : plan.steps) {
        if (step.part != Procedure::Thermal || !step.hasChamberSetpoint())
            continue;
        if (spans.empty() || spans.back().plateau != step.plateau) {
            const double change_c = spans.empty() ? 0.0 : step.chamber_setpoint_c - spans.back().setpoint_c;
            ThermalPlateauSpan span;
            span.plateau = step.plateau;
            span.setpoint_c = step.chamber_setpoint_c;
            span.start_s = now_s;
            span.settled_s = now_s + thermalSettleEstimateS(change_c, plan.parameters.thermal, plan.instrument);
            span.end_s = span.settled_s;
            spans.push_back(span);
        }
        ThermalPlateauSpan &span = spans.back();
        span.end_s += plan.instrument.settle_s + std::max(step.captures, 0) * plan.instrument.exposure_ms / 1000.0;
        now_s = span.end_s;
    }
    return spans;
}

} // namespace starbench::ui
