#include "core/geometry/camera_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

void requireDetectorSize(int width_px, int height_px)
{
    if (width_px <= 0 || height_px <= 0)
        throw std::invalid_argument("detector size must be positive, got "
                                    + std::to_string(width_px) + " x " + std::to_string(height_px));
}

double focalLengthPxFromFieldOfView(Angle field_of_view, int width_px)
{
    const double fov_deg = field_of_view.inDegrees();
    if (!(fov_deg > 0.0 && fov_deg < 180.0))
        throw std::invalid_argument("field of view must be between 0 and 180 deg, got "
                                    + std::to_string(fov_deg) + " deg");
    return 0.5 * width_px / std::tan(0.5 * field_of_view.inRadians());
}

void requirePositive(double value, const char *name)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string(name) + " must be positive and finite, got "
                                    + std::to_string(value));
}

void requireFiniteCoefficients(const BrownConradyDistortion &d)
{
    const std::pair<const char *, double> coefficients[] = {
        {"k1", d.k1}, {"k2", d.k2}, {"k3", d.k3}, {"p1", d.p1}, {"p2", d.p2}};
    for (const auto &[name, value] : coefficients)
        if (!std::isfinite(value))
            throw std::invalid_argument(std::string("distortion coefficient ") + name + " must be finite");
}

// The radial part r (1 + k1 r^2 + k2 r^4 + k3 r^6) must keep growing until it has
// covered the detector's farthest corner, or two directions would share one pixel.
void requireMonotoneRadialDistortion(const BrownConradyDistortion &d, double corner_radius)
{
    const double step = corner_radius / 2000.0;
    for (double r = 0.0; r < 100.0 * corner_radius; r += step) {
        const double r2 = r * r;
        const double slope = 1.0 + r2 * (3.0 * d.k1 + r2 * (5.0 * d.k2 + 7.0 * r2 * d.k3));
        if (!(slope > 0.0))
            throw std::invalid_argument("radial distortion (k1, k2, k3) folds over inside the detector: "
                                        "d(r_distorted)/dr <= 0 at normalised radius "
                                        + std::to_string(r));
        const double distorted_r = r * (1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3)));
        if (distorted_r > 1.01 * corner_radius)
            return;
    }
    throw std::invalid_argument("radial distortion (k1, k2, k3) never reaches the detector's corner");
}

// Undistorts a grid over the whole detector (edges included) and checks that each
// point is a regular, exact inverse; this catches tangential terms that fold too.
void requireInvertibleOverDetector(const BrownConradyDistortion &d, int width_px, int height_px,
                                   double focal_px, const Eigen::Vector2d &principal_px)
{
    constexpr int kSamples = 33;
    for (int i = 0; i < kSamples; ++i) {
        for (int j = 0; j < kSamples; ++j) {
            const Eigen::Vector2d pixel(-0.5 + width_px * i / double(kSamples - 1),
                                        -0.5 + height_px * j / double(kSamples - 1));
            const Eigen::Vector2d distorted = (pixel - principal_px) / focal_px;
            const Eigen::Vector2d ideal = undistortNormalised(d, distorted);
            const bool regular = distortionJacobian(d, ideal).determinant() > 0.0;
            const double error_px = focal_px * (distortNormalised(d, ideal) - distorted).norm();
            if (!regular || !(error_px < 1e-9))
                throw std::invalid_argument("distortion (k1, k2, k3, p1, p2) is not invertible at pixel ("
                                            + std::to_string(pixel.x()) + ", " + std::to_string(pixel.y())
                                            + ")");
        }
    }
}

} // namespace

CameraModel CameraModel::fromFieldOfView(Angle field_of_view, int width_px, int height_px)
{
    requireDetectorSize(width_px, height_px);
    const double focal_px = focalLengthPxFromFieldOfView(field_of_view, width_px);
    const Eigen::Vector2d centre(0.5 * (width_px - 1), 0.5 * (height_px - 1));
    return CameraModel(width_px, height_px, focal_px, centre, {}, std::nullopt);
}

CameraModel CameraModel::fromFocalLength(double focal_length_mm, double pixel_pitch_um, int width_px,
                                         int height_px)
{
    CameraConfig config;
    config.width_px = width_px;
    config.height_px = height_px;
    config.focal_length_mm = focal_length_mm;
    config.pixel_pitch_um = pixel_pitch_um;
    return fromConfig(config);
}

CameraModel CameraModel::fromConfig(const CameraConfig &config)
{
    requireDetectorSize(config.width_px, config.height_px);
    if (config.pixel_pitch_um)
        requirePositive(*config.pixel_pitch_um, "pixel_pitch_um");
    double focal_px = 0.0;
    if (config.focal_length_mm) {
        requirePositive(*config.focal_length_mm, "focal_length_mm");
        if (!config.pixel_pitch_um)
            throw std::invalid_argument("focal_length_mm needs pixel_pitch_um to give a focal length in px");
        focal_px = *config.focal_length_mm * 1000.0 / *config.pixel_pitch_um;
    } else {
        focal_px = focalLengthPxFromFieldOfView(Angle::degrees(config.field_of_view_deg), config.width_px);
    }
    const Eigen::Vector2d principal = config.principal_point_px.value_or(
        Eigen::Vector2d(0.5 * (config.width_px - 1), 0.5 * (config.height_px - 1)));
    if (!principal.allFinite())
        throw std::invalid_argument("principal_point_px must be finite");

    const BrownConradyDistortion &d = config.distortion;
    requireFiniteCoefficients(d);
    if (!d.isZero()) {
        double corner_radius = 0.0;
        for (const Eigen::Vector2d &corner :
             {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(config.width_px - 0.5, -0.5),
              Eigen::Vector2d(-0.5, config.height_px - 0.5),
              Eigen::Vector2d(config.width_px - 0.5, config.height_px - 0.5)})
            corner_radius = std::max(corner_radius, ((corner - principal) / focal_px).norm());
        requireMonotoneRadialDistortion(d, corner_radius);
        requireInvertibleOverDetector(d, config.width_px, config.height_px, focal_px, principal);
    }
    return CameraModel(config.width_px, config.height_px, focal_px, principal, d, config.pixel_pitch_um);
}

std::optional<double> CameraModel::focalLengthMm() const
{
    if (!pixel_pitch_um_)
        return std::nullopt;
    return focal_length_px_ * *pixel_pitch_um_ / 1000.0;
}

Angle CameraModel::fieldOfView() const
{
    return Angle::radians(2.0 * std::atan(0.5 * width_px_ / focal_length_px_));
}

Eigen::Vector2d CameraModel::pixelForNormalised(const Eigen::Vector2d &ideal) const
{
    if (distortion_.isZero())
        return principal_px_ + focal_length_px_ * ideal;
    return principal_px_ + focal_length_px_ * distortNormalised(distortion_, ideal);
}

Eigen::Vector2d CameraModel::normalisedForPixel(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d distorted = (pixel - principal_px_) / focal_length_px_;
    return undistortNormalised(distortion_, distorted);
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d &direction) const
{
    if (direction.z() <= 0.0)
        return std::nullopt;
    return pixelForNormalised(Eigen::Vector2d(direction.x(), direction.y()) / direction.z());
}

Eigen::Vector3d CameraModel::unproject(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d xy = normalisedForPixel(pixel);
    return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

bool CameraModel::isOnDetector(const Eigen::Vector2d &pixel) const
{
    return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width_px_ - 0.5
           && pixel.y() < height_px_ - 0.5;
}

FieldAngles CameraModel::fieldAnglesForPixel(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d xy = normalisedForPixel(pixel);
    return {Angle::radians(std::atan(xy.x())), Angle::radians(std::atan(xy.y()))};
}

Eigen::Vector2d CameraModel::pixelForFieldAngles(const FieldAngles &angles) const
{
    for (const Angle a : {angles.along_x, angles.along_y})
        if (!(std::fabs(a.inDegrees()) < 90.0))
            throw std::invalid_argument("field angle must be inside (-90, 90) deg, got "
                                        + std::to_string(a.inDegrees()) + " deg");
    return pixelForNormalised({std::tan(angles.along_x.inRadians()), std::tan(angles.along_y.inRadians())});
}

} // namespace starbench
