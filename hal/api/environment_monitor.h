#pragma once

#include "hal/api/device_fault.h"

#include <limits>
#include <optional>

namespace starbench::hal {

struct EnvironmentReading {
    double temperature_c = 0.0;
    double relative_humidity_pct = 0.0;
    double pressure_hpa = 0.0;
    double timestamp_s = 0.0;  // on the bench clock
    // The unit's temperature as the device measures it (a chamber's probe on the sensor's
    // mount), degC; NaN for a device without one. The run takes it where the star sensor
    // reports no temperature of its own.
    double sensor_temperature_c = std::numeric_limits<double>::quiet_NaN();
};

// What a chamber states of itself: the setpoints it accepts and, where known, the time
// constant with which the sensor inside follows a setpoint step (the planner's estimate).
struct ChamberRange {
    double setpoint_min_c = 0.0;
    double setpoint_max_c = 0.0;
    std::optional<double> time_constant_s;
};

// The lab's temperature, humidity and pressure sensor, or a thermal chamber that also
// takes a temperature setpoint. Threading as for Turntable.
class EnvironmentMonitor {
public:
    virtual ~EnvironmentMonitor() = default;
    virtual EnvironmentReading read() = 0;

    // A chamber's setpoint. A device without one (a lab sensor) refuses setSetpointC with
    // a DeviceFault naming itself and returns no setpoint.
    virtual bool hasSetpoint() const { return false; }
    virtual void setSetpointC(double /*setpoint_c*/)
    {
        throw DeviceFault("the environment monitor has no temperature setpoint (a lab sensor, not a chamber)");
    }
    virtual std::optional<double> setpointC() const { return std::nullopt; }
    // A chamber that states its range; nothing for a lab sensor or a chamber that does not.
    virtual std::optional<ChamberRange> chamberRange() const { return std::nullopt; }
};

} // namespace starbench::hal
