#include "core/run/lab_conditions.h"
#include "core/run/run_execution.h"
#include "core/run/thermal_settle.h"

#include <cmath>
#include <string>

namespace starbench {

void RunExecution::bringChamberTo(const PlanStep &step)
{
    hal::EnvironmentMonitor &chamber = devices_.environment;
    const std::optional<double> setpoint_c = chamber.setpointC();
    // The setpoint is written again whenever it is not the step's: a chamber restarted
    // between a kill and the resume forgets it.
    const bool set = !setpoint_c || *setpoint_c != step.chamber_setpoint_c;
    if (set)
        chamber.setSetpointC(step.chamber_setpoint_c);
    if (!set && settled_plateau_ == step.plateau)
        return;
    const ThermalParameters &t = plan_.parameters.thermal;
    const ThermalSettleCriterion criterion{t.settle_rate_c_per_min, t.settle_hold_s, t.settle_interval_s,
                                           t.settle_timeout_s};
    // The sensor's own temperature where it reports one, else the chamber's probe on it,
    // else the chamber's air. The checkpoint after every slice of the wait keeps the lab
    // log alive during a wait of hours, and answers a pause or an abort within a slice.
    const auto temperature_c = [this] {
        const double sensor_c = devices_.star_sensor.temperatureC();
        if (std::isfinite(sensor_c))
            return sensor_c;
        const hal::EnvironmentReading r = devices_.environment.read();
        return std::isfinite(r.sensor_temperature_c) ? r.sensor_temperature_c : r.temperature_c;
    };
    // The sensor's rate counts once the air is at the setpoint: before, a sensor that has
    // not yet begun to follow the step would look settled.
    const auto at_setpoint = [this, &step] {
        const double air_c = devices_.environment.read().temperature_c;
        return std::fabs(air_c - step.chamber_setpoint_c) <= kChamberAtSetpointC;
    };
    const ThermalSettleOutcome outcome =
        waitForThermalSettle(temperature_c, devices_.clock, criterion, [this] { checkpoint(); }, at_setpoint);
    const std::string plateau = "plateau " + std::to_string(step.plateau) + " at " + fixedText(step.chamber_setpoint_c, 2)
                                + " degC";
    if (!outcome.settled)
        throw StepFailure(plateau + ": " + outcome.text() + " (criterion: below " + fixedText(t.settle_rate_c_per_min, 3)
                          + " degC/min for " + fixedText(t.settle_hold_s, 0) + " s)");
    settled_plateau_ = step.plateau;
    event(RunEventKind::ChamberSettled, EventLevel::Info, plateau + ": " + outcome.text());
}

} // namespace starbench
