#include "core/geometry/lens_distortion.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

Eigen::Vector2d distortNormalised(const BrownConradyDistortion &d, const Eigen::Vector2d &ideal)
{
    const double x = ideal.x();
    const double y = ideal.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
            y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

Eigen::Matrix2d distortionJacobian(const BrownConradyDistortion &d, const Eigen::Vector2d &ideal)
{
    const double x = ideal.x();
    const double y = ideal.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    // d(radial)/d(r^2); d(r^2)/dx = 2x.
    const double dradial_dr2 = d.k1 + r2 * (2.0 * d.k2 + 3.0 * r2 * d.k3);
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2.0 * x * x * dradial_dr2 + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    j(0, 1) = 2.0 * x * y * dradial_dr2 + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    j(1, 0) = 2.0 * x * y * dradial_dr2 + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    j(1, 1) = radial + 2.0 * y * y * dradial_dr2 + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    return j;
}

Eigen::Vector2d undistortNormalised(const BrownConradyDistortion &d, const Eigen::Vector2d &distorted)
{
    if (d.isZero())
        return distorted;
    constexpr int kMaxIterations = 50;
    constexpr double kStepTolerance = 1e-15;
    Eigen::Vector2d ideal = distorted;
    for (int i = 0; i < kMaxIterations; ++i) {
        const Eigen::Vector2d residual = distortNormalised(d, ideal) - distorted;
        const Eigen::Matrix2d j = distortionJacobian(d, ideal);
        const double det = j.determinant();
        if (!(det > 0.0))
            break;
        const Eigen::Vector2d step = j.inverse() * residual;
        ideal -= step;
        if (step.norm() <= kStepTolerance * (1.0 + ideal.norm()))
            return ideal;
    }
    throw std::invalid_argument("distortion (k1, k2, k3, p1, p2) cannot be inverted at normalised point ("
                                + std::to_string(distorted.x()) + ", " + std::to_string(distorted.y()) + ")");
}

} // namespace starbench
