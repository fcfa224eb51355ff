#include "hal/sim/chamber_response.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal::sim {

ChamberResponse::ChamberResponse(double start_c, double air_tau_s, double sensor_tau_s)
    : air_tau_s_(std::max(air_tau_s, 0.0)), sensor_tau_s_(std::max(sensor_tau_s, 0.0)), air0_c_(start_c),
      sensor0_c_(start_c), target_c_(start_c)
{
}

void ChamberResponse::setSetpoint(double setpoint_c, double time_s)
{
    const double t = std::max(time_s, since_s_);
    const double air_c = airC(t);
    const double sensor_c = sensorC(t);
    cooling_ = setpoint_c < target_c_ ? true : (setpoint_c > target_c_ ? false : cooling_);
    since_s_ = t;
    air0_c_ = air_c;
    sensor0_c_ = sensor_c;
    target_c_ = setpoint_c;
    setpoint_c_ = setpoint_c;
}

double ChamberResponse::airC(double time_s) const
{
    const double t = std::max(time_s - since_s_, 0.0);
    if (air_tau_s_ == 0.0)
        return target_c_;
    return target_c_ + (air0_c_ - target_c_) * std::exp(-t / air_tau_s_);
}

double ChamberResponse::sensorC(double time_s) const
{
    const double t = std::max(time_s - since_s_, 0.0);
    if (sensor_tau_s_ == 0.0)
        return airC(time_s);
    const double air_offset = air0_c_ - target_c_;
    const double own = (sensor0_c_ - target_c_) * std::exp(-t / sensor_tau_s_);
    if (air_tau_s_ == 0.0)
        return target_c_ + own;
    // The response of the sensor's lag to the air's exponential: a difference of the two
    // exponentials, and its limit t / tau e^(-t / tau) when the time constants meet.
    const double a = air_tau_s_;
    const double s = sensor_tau_s_;
    double driven = 0.0;
    if (std::fabs(a - s) < 1e-9 * std::max(a, s))
        driven = air_offset * (t / s) * std::exp(-t / s);
    else
        driven = air_offset * a / (a - s) * (std::exp(-t / a) - std::exp(-t / s));
    return target_c_ + own + driven;
}

} // namespace starbench::hal::sim
