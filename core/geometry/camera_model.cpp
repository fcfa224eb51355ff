#include "core/geometry/camera_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

CameraModel CameraModel::fromFieldOfView(Angle field_of_view, int width_px, int height_px)
{
    if (width_px <= 0 || height_px <= 0)
        throw std::invalid_argument("detector size must be positive, got "
                                    + std::to_string(width_px) + " x " + std::to_string(height_px));
    const double fov_deg = field_of_view.inDegrees();
    if (!(fov_deg > 0.0 && fov_deg < 180.0))
        throw std::invalid_argument("field of view must be between 0 and 180 deg, got "
                                    + std::to_string(fov_deg) + " deg");
    const double focal_px = 0.5 * width_px / std::tan(0.5 * field_of_view.inRadians());
    const Eigen::Vector2d centre(0.5 * (width_px - 1), 0.5 * (height_px - 1));
    return CameraModel(width_px, height_px, focal_px, centre);
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d &direction) const
{
    if (direction.z() <= 0.0)
        return std::nullopt;
    return principal_px_ + focal_length_px_ * Eigen::Vector2d(direction.x(), direction.y()) / direction.z();
}

Eigen::Vector3d CameraModel::unproject(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d xy = (pixel - principal_px_) / focal_length_px_;
    return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

bool CameraModel::isOnDetector(const Eigen::Vector2d &pixel) const
{
    return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width_px_ - 0.5
           && pixel.y() < height_px_ - 0.5;
}

} // namespace starbench
