#pragma once

#include <Eigen/Core>
#include <string>

namespace starbench {

// Whether the measured spot follows the commanded motion, from the geometry of the data
// itself: the least-squares slopes of the offset (measured minus commanded, x and y)
// against the commanded coordinates, in pixels per pixel. A constant offset (a principal
// point off the centre, a mounting misalignment about the sensor's X or Y axis) leaves the
// slopes at zero and a small rotation about the boresight makes them sin and 1 - cos of
// its angle, while a unit or axis mix-up (pixels against arcseconds, binned pixels, a
// swapped or mirrored axis) makes them of order one.
struct MotionError {
    Eigen::MatrixXd slope_px_per_px;       // rows: commanded coordinates; columns: offset x, y
    Eigen::MatrixXd standard_error_px_per_px;  // of each slope, from the fit's residuals
    Eigen::MatrixXd residual_px;           // per point, x and y: the offset the affine fit leaves
};

// `commanded_px`: one row per point, one column per commanded coordinate (1 or 2);
// `offset_px`: one row per point, columns x and y. Needs more points than columns + 1
// for a standard error (with exactly columns + 1 it is zero).
MotionError fitMotionError(const Eigen::MatrixXd &commanded_px, const Eigen::MatrixXd &offset_px);

// The slope that exceeds `tolerance_px_per_px` by the most, beyond three of its standard
// errors (so that the noise of a short route does not trip it); an empty string when none
// does, else what it is: "offset y against commanded x: 0.98 px/px".
std::string motionErrorBeyond(const MotionError &error, double tolerance_px_per_px, const char *const *commanded_names);

} // namespace starbench
