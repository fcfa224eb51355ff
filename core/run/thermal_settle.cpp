#include "core/run/thermal_settle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace starbench {
namespace {

void requirePositive(const std::string &field, double value)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument("thermal settle: " + field + ": expected a positive number, got "
                                    + std::to_string(value));
}

std::string fixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

} // namespace

void validateSettleCriterion(const ThermalSettleCriterion &c)
{
    requirePositive("max_rate_c_per_min", c.max_rate_c_per_min);
    requirePositive("hold_s", c.hold_s);
    requirePositive("sample_interval_s", c.sample_interval_s);
    requirePositive("timeout_s", c.timeout_s);
    if (c.sample_interval_s > c.hold_s)
        throw std::invalid_argument("thermal settle: sample_interval_s: expected at most hold_s (" + fixed(c.hold_s, 1)
                                    + " s), got " + fixed(c.sample_interval_s, 1));
    if (c.timeout_s < c.hold_s)
        throw std::invalid_argument("thermal settle: timeout_s: expected at least hold_s (" + fixed(c.hold_s, 1)
                                    + " s), got " + fixed(c.timeout_s, 1));
}

std::string ThermalSettleOutcome::text() const
{
    if (settled)
        return "settled at " + fixed(temperature_c, 3) + " C after " + fixed(waited_s, 0) + " s";
    const std::string air = chamber_at_setpoint ? "" : "the chamber's air has not reached its setpoint; the sensor ";
    return "not settled after " + fixed(waited_s, 0) + " s: " + air + "at " + fixed(temperature_c, 3)
           + " C, still changing by " + fixed(last_rate_c_per_min, 3) + " C/min";
}

ThermalSettleOutcome waitForThermalSettle(const std::function<double()> &temperature_c, hal::Clock &clock,
                                          const ThermalSettleCriterion &c,
                                          const std::function<void()> &between_slices,
                                          const std::function<bool()> &chamber_at_setpoint)
{
    validateSettleCriterion(c);
    const double start_s = clock.nowS();
    ThermalSettleOutcome outcome;
    double previous_c = temperature_c();
    double previous_s = start_s;
    double calm_since_s = start_s;  // the start of the current run of slow samples
    outcome.temperature_c = previous_c;
    // Bounded by samples as well as by time, should a clock not advance.
    const auto max_samples = static_cast<long>(std::ceil(c.timeout_s / c.sample_interval_s)) + 1;
    for (long sample = 0; sample < max_samples; ++sample) {
        const double due_s = clock.nowS() + c.sample_interval_s;
        // Bounded by slices as well, should a clock not advance.
        const auto max_slices = static_cast<long>(std::ceil(c.sample_interval_s / kThermalSettleSliceS)) + 1;
        for (long slice = 0; slice < max_slices; ++slice) {
            const double left_s = due_s - clock.nowS();
            if (left_s <= 0.0)
                break;
            clock.sleepFor(std::min(left_s, kThermalSettleSliceS));
            if (between_slices)
                between_slices();
        }
        const double now_s = clock.nowS();
        const double now_c = temperature_c();
        const double dt_s = now_s - previous_s;
        outcome.last_rate_c_per_min = dt_s > 0.0 ? std::fabs(now_c - previous_c) / dt_s * 60.0 : 0.0;
        outcome.temperature_c = now_c;
        outcome.waited_s = now_s - start_s;
        outcome.chamber_at_setpoint = !chamber_at_setpoint || chamber_at_setpoint();
        if (outcome.last_rate_c_per_min >= c.max_rate_c_per_min || !outcome.chamber_at_setpoint)
            calm_since_s = now_s;
        if (now_s - calm_since_s >= c.hold_s) {
            outcome.settled = true;
            return outcome;
        }
        if (outcome.waited_s >= c.timeout_s)
            return outcome;
        previous_c = now_c;
        previous_s = now_s;
    }
    return outcome;
}

} // namespace starbench
