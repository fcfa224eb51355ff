#pragma once

#include "core/geometry/camera_model.h"
#include "hal/api/turntable.h"

#include <Eigen/Core>

namespace starbench::ui {

// The star's offset from the camera's principal point, in detector pixels.
struct StarOffset {
    double dx_px = 0.0;
    double dy_px = 0.0;
    double lengthPx() const;
};

StarOffset offsetFromPrincipalPoint(const CameraModel &camera, const Eigen::Vector2d &star_px);

// The table angles that bring the star seen at `star_px` (with the table at `current`) onto
// the principal point: the table angles of the seen direction and of the principal point's
// direction, through the camera model and the turntable kinematics (core/geometry), differ
// by the mounting offset; the target keeps that offset and aims the principal point.
// Throws std::invalid_argument for a pixel the camera cannot unproject.
hal::TurntablePosition centringTarget(const CameraModel &camera, const hal::TurntablePosition &current,
                                      const Eigen::Vector2d &star_px);

} // namespace starbench::ui
