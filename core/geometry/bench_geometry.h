#pragma once

#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"

#include <Eigen/Core>
#include <optional>
#include <utility>

namespace starbench {

// The bench's geometry end to end: table angles <-> the pixel where the collimated
// star lands, through the turntable kinematics (axes, mounting) and the camera model
// (pinhole, distortion). What the planner and the GUI's "put the star here" use.
class BenchGeometry {
public:
    BenchGeometry(CameraModel camera, TurntableKinematics kinematics)
        : camera_(std::move(camera)), kinematics_(std::move(kinematics)) {}

    const CameraModel &camera() const { return camera_; }
    const TurntableKinematics &kinematics() const { return kinematics_; }

    // Where the star lands for these table angles; nothing when it is behind the sensor.
    std::optional<Eigen::Vector2d> pixelForTableAngles(const TableAngles &angles) const;

    // Where the table must go to put the star on `pixel`: the pixel is undistorted to a
    // direction (Newton), then the kinematics are inverted (closed form, or Gauss-Newton
    // with non-orthogonal axes). Round trips agree to 1e-9 px over the detector
    // (tests/core/geometry/bench_geometry_test.cpp). Throws std::invalid_argument for a
    // pixel that is not finite or a direction the table cannot reach.
    TableAngles tableAnglesForPixel(const Eigen::Vector2d &pixel) const;

private:
    CameraModel camera_;
    TurntableKinematics kinematics_;
};

} // namespace starbench
