#pragma once

#include "core/analysis/camera_calibration.h"
#include "core/analysis/confidence.h"
#include "core/analysis/temporal_error.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"
#include "core/units/angle.h"
#include "core/units/pixel_scale.h"

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

namespace starbench {

// One position of the LSFE grid: the table angles (alpha_i, beta_i) and the M
// centroids captured there.
struct LsfeGridPosition {
    TableAngles table;
    std::vector<CentroidSample> centroids;
};

// The instrument: the nominal camera (focal length, principal point, detector size)
// and the pixel angle (IFOV) that converts the temporal noise to an angle.
struct LsfeInstrument {
    CameraModel camera;
    PixelScale scale;
};

struct LsfeOptions {
    int surface_order = 3;  // order of the error surface f(alpha, beta) (method: 3)
    // Estimate focal length, mounting rotation and (calibration.principal_point: only when
    // the grid separates it from the rotation, by default) the principal point from the
    // same data before computing the errors; off: use the nominal camera as mounted.
    bool estimate_camera = true;
    CameraCalibrationOptions calibration;
    // The sensor's calibrated principal point, as an offset (px) from the nominal camera's
    // (the detector centre): the camera starts from it, and where the principal point is
    // held (calibration.principal_point fixed, or auto when the grid cannot separate it from
    // the rotation) it is held there. Zero: the nominal camera's.
    Eigen::Vector2d principal_point_offset_px = Eigen::Vector2d::Zero();
    double max_surface_condition_number = 1e10;
    // Over the grid the mean centroids must move as the nominal camera says the table
    // angles move the star: the offset (centroid minus nominal prediction) may change by
    // at most this many pixels per pixel (beyond 3 standard errors of its affine fit). A
    // constant offset of any size passes (principal point, a mounting misalignment about
    // X or Y, which the camera estimate takes out), and so does a mounting rotation of
    // 1 deg about the boresight (0.017 px/px); a unit or axis mix-up does not.
    double max_motion_error_px_per_px = 0.05;
    // A position whose mean centroid is farther than this from where that affine motion
    // puts it (far beyond any distortion) was not measured in the grid's units.
    double max_position_residual_px = 50.0;
    double confidence_level = 0.95;
};

// Steps 3-5 of the method for one error component (the total angle theta, or its
// X or Y component): the values over the positions, the fitted surface, and the
// statistics. All angles in arcseconds in the vectors.
struct LsfeComponent {
    std::vector<double> theta_arcsec;     // theta_i
    std::vector<double> fitted_arcsec;    // theta-hat_i = f(alpha_i, beta_i)
    std::vector<double> residual_arcsec;  // delta-theta_i = theta_i - theta-hat_i
    std::vector<double> surface_coefficients_arcsec;  // see PolynomialSurfaceDesign
    Angle bias;   // BE = mean theta (formula 10)
    Angle sigma;  // std theta (formula 8)
    Angle t;      // T = std delta-theta (formula 11)
    Angle lsfe;   // sqrt(sigma^2 - T^2) (formula 12)
    // The intervals: each statistic is a variance-like sum, S^2 = sum psi_i / (N - 1), and
    // its variance comes from the spread of its own psi_i (fourth moments, so the field's
    // kurtosis counts; varianceFromInfluence): psi = (theta - mean)^2 for sigma,
    // delta-theta^2 for T, (theta - mean)^2 - delta-theta^2 for LSFE^2 (whose
    // surface-coefficient error drops out to first order: the fit minimises the residual
    // sum). Each is then the chi-square interval at the equivalent dof 2 S^4 / Var(S^2)
    // (equivalentDegreesOfFreedom), the dof stored beside it.
    ConfidenceInterval sigma_arcsec;
    ConfidenceInterval t_arcsec;
    ConfidenceInterval lsfe_arcsec;
    double sigma_degrees_of_freedom = 0.0;
    double t_degrees_of_freedom = 0.0;
    double lsfe_degrees_of_freedom = 0.0;
    // Kurtosis E[(v - mean)^4] / var^2 of the fitted surface values theta-hat (3 for
    // normal values, 1.8 for uniform ones): what makes the normal-theory N - 1 interval wrong for LSFE.
    double surface_kurtosis = 0.0;
};

// Everything the LSFE analysis found, with the intermediates its plots need.
struct LsfeResult {
    int position_count = 0;
    int samples_per_position = 0;
    // Step 1: the temporal noise seen during the run (formulas 4-6).
    std::vector<double> delta_x_arcsec;  // per position: std of the M x centroids * IFOV
    std::vector<double> delta_y_arcsec;
    Angle delta_x;                       // means over the positions
    Angle delta_y;
    // Step 2: predicted and mean measured vectors (formula 7), sensor frame.
    std::vector<Eigen::Vector3d> predicted_vectors;
    std::vector<Eigen::Vector3d> measured_vectors;  // (1/M) sum of the M unit vectors
    // The camera the errors were computed with, and its estimation when it was run.
    bool camera_estimated = false;
    std::optional<CameraCalibration> calibration;
    PinholeCamera camera;
    // Step 4: the error surface.
    int surface_order = 3;
    int surface_coefficient_count = 0;
    double surface_condition_number = 0.0;
    // Steps 3-5 for the total angle and its components along the sensor X and Y axes.
    LsfeComponent total;
    LsfeComponent x;
    LsfeComponent y;
};

// LSFE from the grid (method section 3). theta_i is the angle between the predicted
// vector p_i (the table direction through the mounting rotation) and the mean measured
// vector m_i; its X and Y components are the angles of m_i from p_i in the tangent
// plane at p_i, along the projections of the sensor X and Y axes:
// theta_x = atan2(m.e_x, m.p), theta_y = atan2(m.e_y, m.p), e_x = unit(X - (X.p) p),
// e_y = p x e_x (measured minus predicted; for p on the boresight, e_x = X, e_y = Y).
//
// Throws std::invalid_argument naming the position when there are no positions, a
// position has fewer than 2 centroids or a different count from the first, a value is
// not finite, the table angles are beyond +-90 deg, the star falls off the detector or
// far from its centroids (units), the pixel scale does not match the camera's focal
// length, or the grid cannot support the surface (too few positions, or all on a line).
LsfeResult analyseLsfe(std::span<const LsfeGridPosition> positions, const LsfeInstrument &instrument,
                       const LsfeOptions &options = {});

} // namespace starbench
