#pragma once

#include <optional>

namespace starbench::hal::sim {

// A thermal chamber's air and the sensor inside it: the air approaches the setpoint with a
// first-order response (time constant air_tau_s), and the sensor follows the air through
// its own first-order lag (sensor_tau_s). Both start in equilibrium at start_c. The
// setpoint is piecewise constant, so each value is a closed form from the last change:
// exact on either clock. A time constant of 0 follows at once.
class ChamberResponse {
public:
    ChamberResponse(double start_c, double air_tau_s, double sensor_tau_s);

    // From time_s on, the air heads for setpoint_c (times before the last change are read
    // as that change).
    void setSetpoint(double setpoint_c, double time_s);
    std::optional<double> setpoint() const { return setpoint_c_; }
    // The last setpoint change was downwards: the down leg of a profile.
    bool cooling() const { return cooling_; }

    double airC(double time_s) const;
    double sensorC(double time_s) const;

private:
    double air_tau_s_;
    double sensor_tau_s_;
    double since_s_ = 0.0;   // the last setpoint change
    double air0_c_;          // the air and the sensor then
    double sensor0_c_;
    double target_c_;        // the setpoint, or start_c before any
    std::optional<double> setpoint_c_;
    bool cooling_ = false;
};

} // namespace starbench::hal::sim
