#pragma once

#include <Eigen/Core>

namespace starbench {

// Brown–Conrady lens distortion in normalised image coordinates (x, y) = (X/Z, Y/Z),
// measured from the principal point (the OpenCV convention):
//   r^2 = x^2 + y^2,  radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   x_d = x radial + 2 p1 x y + p2 (r^2 + 2 x^2)
//   y_d = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y
// The coefficients are dimensionless because the coordinates are (focal length = 1).
struct BrownConradyDistortion {
    double k1 = 0.0;
    double k2 = 0.0;
    double k3 = 0.0;
    double p1 = 0.0;
    double p2 = 0.0;

    bool isZero() const { return k1 == 0.0 && k2 == 0.0 && k3 == 0.0 && p1 == 0.0 && p2 == 0.0; }
};

// Forward distortion: ideal (pinhole) normalised coordinates -> distorted ones.
Eigen::Vector2d distortNormalised(const BrownConradyDistortion &d, const Eigen::Vector2d &ideal);

// d(distorted) / d(ideal) at `ideal`.
Eigen::Matrix2d distortionJacobian(const BrownConradyDistortion &d, const Eigen::Vector2d &ideal);

// Inverse of distortNormalised by Newton's method from the distorted point, iterated
// until the step is below 1e-15 in normalised units (6e-12 px at f = 6000 px, far
// inside the 1e-9 px the geometry promises). Throws std::invalid_argument when it does not
// converge, which happens only where the distortion folds over (CameraModel rejects
// such coefficients for the whole detector at construction).
Eigen::Vector2d undistortNormalised(const BrownConradyDistortion &d, const Eigen::Vector2d &distorted);

} // namespace starbench
