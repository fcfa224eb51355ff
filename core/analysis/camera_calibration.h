#pragma once

#include "core/units/angle.h"

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace starbench {

// The pinhole camera of the LSFE analysis, with its mounting on the turntable: what
// the camera-parameter estimation adjusts. A star along the table-frame direction d
// lands at  p = principal_point + f * (u_x, u_y) / u_z  with  u = R d,  where R is the
// rotation by the rotation vector `mounting_rotation` (small angles about the sensor
// X, Y and Z axes, in that order). Kept separate from core/geometry's CameraModel so
// the estimation can move every parameter freely.
struct PinholeCamera {
    double focal_length_px = 1.0;
    Eigen::Vector2d principal_point_px = Eigen::Vector2d::Zero();
    Eigen::Vector3d mounting_rotation_rad = Eigen::Vector3d::Zero();

    Eigen::Matrix3d mountingRotation() const;
    // Table-frame star direction -> sensor-frame direction (R d).
    Eigen::Vector3d toSensor(const Eigen::Vector3d &table_direction) const;
    // Sensor-frame direction -> pixel. Throws std::invalid_argument when the direction
    // is not in front of the sensor.
    Eigen::Vector2d project(const Eigen::Vector3d &sensor_direction) const;
    // Pixel -> unit sensor-frame direction.
    Eigen::Vector3d unproject(const Eigen::Vector2d &pixel) const;
};

// Whether the estimation moves the principal point. A shift of the principal point by c px
// and a mounting rotation of c / f about the sensor's Y (or X) axis move every star by
// nearly the same amount; they differ only by the projection's c (x / f)^2 over the field
// (about 2.5 % of c at 9 deg), which a distortion of the same shape (tangential, a tilted
// focal plane) also produces. Estimated together over a narrow field they trade one
// against the other (correlation 0.99994 in size over +-9 deg) and a distortion shows as a
// principal point far off with a compensating rotation.
enum class PrincipalPointMode {
    Auto,       // estimated only when the positions separate it from the rotation (below)
    Fixed,      // held at the nominal camera's; the mounting rotation takes a constant offset
    Estimated,  // always estimated, with the rotation
};

const char *principalPointModeName(PrincipalPointMode mode);  // "auto", "fixed", "estimated"
// Throws std::invalid_argument naming the known modes.
PrincipalPointMode principalPointModeFromName(const std::string &name);

struct CameraCalibrationOptions {
    int max_iterations = 30;
    // Stop when no parameter moves by more than this, in pixel-equivalents (the
    // rotation steps are multiplied by the focal length).
    double step_tolerance_px = 1e-9;
    // A normal matrix (of the parameters scaled to pixel-equivalents) worse conditioned
    // than this means the positions cannot separate the parameters.
    double max_condition_number = 1e12;
    PrincipalPointMode principal_point = PrincipalPointMode::Auto;
    // Auto estimates the principal point only when, in the full six-parameter model at
    // the nominal camera, no correlation between a principal-point coordinate and a
    // mounting angle exceeds this in size.
    double max_principal_point_correlation = 0.99;
};

// One estimated parameter, with its one-sigma standard error (from the residual scatter
// and the normal matrix). Names: focal_length, principal_point_x, principal_point_y (px),
// rotation_x, rotation_y, rotation_z (arcsec, about the sensor axes).
struct CalibrationParameter {
    std::string name;
    std::string unit;  // "px" or "arcsec"
    double value = 0.0;
    double std_error = 0.0;
};

struct ParameterCorrelation {
    std::string first;
    std::string second;
    double correlation = 0.0;
};

// Result of the least-squares estimation of focal length, principal point and mounting
// rotation from star positions with known table directions.
struct CameraCalibration {
    PinholeCamera nominal;
    PinholeCamera estimated;
    // One-sigma standard errors from the residual scatter and the normal matrix:
    // focal length, principal point x, y (px) and the three mounting angles. A parameter
    // held fixed has standard error 0.
    double focal_length_std_px = 0.0;
    Eigen::Vector2d principal_point_std_px = Eigen::Vector2d::Zero();
    Eigen::Vector3d mounting_rotation_std_rad = Eigen::Vector3d::Zero();
    PrincipalPointMode principal_point_mode = PrincipalPointMode::Auto;
    bool principal_point_estimated = false;
    // The full six-parameter model's largest correlation (signed) between a
    // principal-point coordinate and a mounting angle, at the nominal camera, and the pair:
    // why Auto estimated the principal point or held it.
    ParameterCorrelation principal_point_rotation_correlation;
    // Every estimated parameter, in the order of the names above.
    std::vector<CalibrationParameter> parameters;
    // The largest correlations between estimated parameters, largest in size first (up to 3).
    std::vector<ParameterCorrelation> largest_correlations;
    // RMS of the residual vectors' length (sqrt(2) x the per-axis RMS for round noise).
    double rms_residual_before_px = 0.0;  // with the nominal camera
    double rms_residual_after_px = 0.0;   // with the estimated camera
    std::vector<Eigen::Vector2d> residuals_px;  // measured - predicted, estimated camera
    // Of the estimated parameters' normal matrix (scaled to pixel-equivalents).
    double normal_matrix_condition_number = 0.0;
    int iterations = 0;
    bool converged = false;

    Angle mountingAngle(int axis) const { return Angle::radians(estimated.mounting_rotation_rad(axis)); }
    // Relative focal-length change, estimated / nominal - 1.
    double focalLengthChange() const { return estimated.focal_length_px / nominal.focal_length_px - 1.0; }
};

// Gauss-Newton on the pixel residuals (measured centroid minus projection of the
// table direction) over the focal length, the mounting rotation and (see
// PrincipalPointMode) the principal point, starting from `nominal`. Throws
// std::invalid_argument when the spans differ in length, there are fewer than 6
// positions, a value is not finite, the positions cannot separate the parameters, or
// the iteration does not converge.
CameraCalibration calibratePinholeCamera(std::span<const Eigen::Vector3d> table_directions,
                                         std::span<const Eigen::Vector2d> measured_px,
                                         const PinholeCamera &nominal,
                                         const CameraCalibrationOptions &options = {});

} // namespace starbench
