#pragma once

#include "core/units/angle.h"

#include <Eigen/Core>
#include <optional>

namespace starbench {

// Pinhole model of the star sensor: pixel <-> unit star vector in the sensor frame.
// Sensor frame: +Z along the boresight, +X along increasing column, +Y along
// increasing row. Pixel centres are integers; the first pixel's centre is (0, 0).
class CameraModel {
public:
    // Focal length from the full field of view across `width_px` columns:
    // f = (width / 2) / tan(FOV / 2); principal point at the detector centre.
    // Throws std::invalid_argument for a non-positive size or a FOV outside (0, 180) deg.
    static CameraModel fromFieldOfView(Angle field_of_view, int width_px, int height_px);

    int widthPx() const { return width_px_; }
    int heightPx() const { return height_px_; }
    double focalLengthPx() const { return focal_length_px_; }
    Eigen::Vector2d principalPointPx() const { return principal_px_; }

    // Where a star seen along `direction` lands; nothing when it is behind the sensor.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d &direction) const;
    Eigen::Vector3d unproject(const Eigen::Vector2d &pixel) const;
    bool isOnDetector(const Eigen::Vector2d &pixel) const;

private:
    CameraModel(int width_px, int height_px, double focal_length_px, Eigen::Vector2d principal_px)
        : width_px_(width_px), height_px_(height_px), focal_length_px_(focal_length_px),
          principal_px_(principal_px) {}

    int width_px_;
    int height_px_;
    double focal_length_px_;
    Eigen::Vector2d principal_px_;
};

} // namespace starbench
