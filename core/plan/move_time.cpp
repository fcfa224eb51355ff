#include "core/plan/move_time.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

double axisMoveTimeS(double distance_deg, double max_speed_deg_s, double acceleration_deg_s2)
{
    if (!(max_speed_deg_s > 0.0) || !std::isfinite(max_speed_deg_s))
        throw std::invalid_argument("max_speed_deg_s must be positive, got " + std::to_string(max_speed_deg_s));
    if (!(acceleration_deg_s2 > 0.0) || !std::isfinite(acceleration_deg_s2))
        throw std::invalid_argument("acceleration_deg_s2 must be positive, got "
                                    + std::to_string(acceleration_deg_s2));
    const double d = std::fabs(distance_deg);
    // Accelerating to full speed and back down covers v^2 / a.
    const double ramp_distance_deg = max_speed_deg_s * max_speed_deg_s / acceleration_deg_s2;
    if (d <= ramp_distance_deg)
        return 2.0 * std::sqrt(d / acceleration_deg_s2);
    return d / max_speed_deg_s + max_speed_deg_s / acceleration_deg_s2;
}

double maxAxisDistanceDeg(const hal::TurntablePosition &from, const hal::TurntablePosition &to)
{
    return std::max(std::fabs(to.rotation_deg - from.rotation_deg), std::fabs(to.tilt_deg - from.tilt_deg));
}

double moveTimeS(const hal::TurntablePosition &from, const hal::TurntablePosition &to, double max_speed_deg_s,
                 double acceleration_deg_s2)
{
    return axisMoveTimeS(maxAxisDistanceDeg(from, to), max_speed_deg_s, acceleration_deg_s2);
}

} // namespace starbench
