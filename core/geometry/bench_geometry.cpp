#include "core/geometry/bench_geometry.h"

#include <stdexcept>

namespace starbench {

std::optional<Eigen::Vector2d> BenchGeometry::pixelForTableAngles(const TableAngles &angles) const
{
    return camera_.project(kinematics_.starDirection(angles));
}

TableAngles BenchGeometry::tableAnglesForPixel(const Eigen::Vector2d &pixel) const
{
    if (!pixel.allFinite())
        throw std::invalid_argument("a target pixel must be finite");
    return kinematics_.anglesForDirection(camera_.unproject(pixel));
}

} // namespace starbench
