#include "core/geometry/turntable_kinematics.h"

#include <cmath>
#include <stdexcept>

namespace starbench {

Eigen::Vector3d starDirectionInSensor(const TableAngles &angles)
{
    const double a = angles.rotation.inRadians();
    const double b = angles.tilt.inRadians();
    return {std::sin(a) * std::cos(b), std::sin(b), std::cos(a) * std::cos(b)};
}

TableAngles tableAnglesForDirection(const Eigen::Vector3d &direction)
{
    if (!(direction.z() > 0.0))
        throw std::invalid_argument("a star direction must lie in front of the sensor (z > 0)");
    const Eigen::Vector3d d = direction.normalized();
    return {Angle::radians(std::atan2(d.x(), d.z())), Angle::radians(std::asin(d.y()))};
}

} // namespace starbench
