#pragma once

#include "hal/api/clock.h"

#include <functional>
#include <string>

namespace starbench {

// When a thermal plateau is ready to measure: the sensor's temperature has changed by less
// than max_rate_c_per_min between every pair of samples, sample_interval_s apart, for
// hold_s; waiting longer than timeout_s for it is a failure of the plateau.
struct ThermalSettleCriterion {
    double max_rate_c_per_min = 0.05;
    double hold_s = 300.0;
    double sample_interval_s = 10.0;
    double timeout_s = 7200.0;
};

// Throws std::invalid_argument naming the field: non-positive or non-finite values, an
// interval longer than the hold, or a timeout shorter than the hold.
void validateSettleCriterion(const ThermalSettleCriterion &criterion);

struct ThermalSettleOutcome {
    bool settled = false;
    double waited_s = 0.0;
    double temperature_c = 0.0;        // the last sample
    double last_rate_c_per_min = 0.0;  // between the last two samples
    bool chamber_at_setpoint = true;   // at the last sample (true when not asked)
    std::string text() const;          // "settled at 30.012 C after 1620 s", or why not
};

// The longest the wait sleeps at once, seconds: a pause or an abort during a wait of
// hours is answered within it, not at the next sample.
inline constexpr double kThermalSettleSliceS = 0.25;

// A chamber's air is at its setpoint within this, degC (a chamber's control accuracy).
inline constexpr double kChamberAtSetpointC = 0.5;

// Samples `temperature_c` every sample_interval_s on `clock` (virtual time on a simulated
// bench) until the criterion holds or the timeout passes. Between samples the clock passes
// in slices of at most kThermalSettleSliceS, `between_slices` (if any) called after each:
// it may block (a pause) or throw (an abort), which ends the wait.
// With `chamber_at_setpoint`, the calm run counts only from a sample at which it is true:
// a sensor behind the chamber's air starts slowly after a setpoint step, and its first
// minutes, calm but not settled, must not pass for the hold.
ThermalSettleOutcome waitForThermalSettle(const std::function<double()> &temperature_c, hal::Clock &clock,
                                          const ThermalSettleCriterion &criterion,
                                          const std::function<void()> &between_slices = {},
                                          const std::function<bool()> &chamber_at_setpoint = {});

} // namespace starbench
