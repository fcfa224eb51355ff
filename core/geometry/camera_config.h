#pragma once

#include "core/geometry/lens_distortion.h"

#include <Eigen/Core>
#include <optional>

namespace starbench {

// Everything CameraModel::fromConfig needs to describe the star sensor's optics.
//
// Two quantities are independent: the pixel count across the width and the focal
// length in pixels. Everything else follows:
//   f_px = f_mm * 1000 / pitch_um,   FOV = 2 atan((width / 2) / f_px).
// So give EITHER focal_length_mm together with pixel_pitch_um, OR field_of_view_deg
// (with pixel_pitch_um optional, which then yields f_mm). focal_length_mm, when set,
// wins over field_of_view_deg. The defaults are the paper's sensor: 2048 x 2048 px,
// 20 deg across the width.
struct CameraConfig {
    int width_px = 2048;
    int height_px = 2048;
    double field_of_view_deg = 20.0;            // full FOV across width_px
    std::optional<double> focal_length_mm;      // requires pixel_pitch_um
    std::optional<double> pixel_pitch_um;       // square pixels
    std::optional<Eigen::Vector2d> principal_point_px;  // default ((W - 1) / 2, (H - 1) / 2)
    BrownConradyDistortion distortion;          // default: none (pure pinhole)
};

} // namespace starbench
