#pragma once

#include "core/plan/plan.h"

#include <vector>

namespace starbench::ui {

// One plateau of a thermal plan on the planner's time axis: the chamber is set at
// start_s, the sensor is expected settled at settled_s (the dry run's estimate), and the
// plateau's captures end at end_s.
struct ThermalPlateauSpan {
    int plateau = 0;
    double setpoint_c = 0.0;
    double start_s = 0.0;
    double settled_s = 0.0;
    double end_s = 0.0;
};

// The plan's plateaus in order (none for a plan without the thermal part). Each plateau's
// settling is thermalSettleEstimateS from the previous setpoint; its measuring, per step,
// the instrument's settle time and the captures' exposures.
std::vector<ThermalPlateauSpan> thermalProfileSpans(const Plan &plan);

} // namespace starbench::ui
