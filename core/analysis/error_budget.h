#pragma once

#include "core/analysis/confidence.h"
#include "core/units/angle.h"

#include <cstdint>
#include <Eigen/Core>
#include <initializer_list>
#include <span>
#include <vector>

namespace starbench {

// Per-axis pair of error terms (3 sigma), X and Y of the sensor frame.
struct AxisErrors {
    Angle x;
    Angle y;
};

// sqrt(sum of squares) of independent error terms (method formula 14).
Angle rootSumSquare(std::initializer_list<Angle> terms);

// The equivalent error when `star_count` stars are used together: sigma / sqrt(N)
// (method formulas 13 and 15). Throws std::invalid_argument for star_count < 1.
Angle scaleToStarCount(Angle single_star_error, int star_count);
AxisErrors scaleToStarCount(AxisErrors single_star_error, int star_count);

// The single-star error per axis from the three independent terms.
AxisErrors combineSingleStar(AxisErrors temporal, AxisErrors high_spatial, AxisErrors low_spatial);

// A 3-sigma error figure with the confidence interval that its sample count allows.
// degrees_of_freedom = +infinity marks a figure taken as exact (a specification or a
// quoted number with no sample count): its interval collapses onto the value.
struct ErrorFigure {
    Angle three_sigma;
    ConfidenceInterval interval_arcsec; // of three_sigma
    double degrees_of_freedom = 0.0;
};

// The chi-square interval of `three_sigma` (a standard deviation times 3) estimated with
// `degrees_of_freedom`. Throws std::invalid_argument for a non-finite or negative value,
// dof < 1 or NaN, or a level outside (0, 1).
ErrorFigure makeErrorFigure(Angle three_sigma, double degrees_of_freedom, double level = 0.95);

struct AxisErrorFigures {
    ErrorFigure x;
    ErrorFigure y;
};

// Formula 14 with intervals. The value is the plain RSS. The interval treats the squared
// RSS as a sum of independent scaled chi-square variables and approximates it by one
// chi-square with the Welch-Satterthwaite effective dof
//   nu = (sum s_i^2)^2 / sum (s_i^4 / nu_i),
// then takes sigmaConfidenceInterval(RSS, nu). Exact terms (nu_i infinite) add no
// uncertainty. All terms must share one level. Throws std::invalid_argument for no terms
// or mixed levels.
ErrorFigure rootSumSquare(std::span<const ErrorFigure> terms);
AxisErrorFigures combineSingleStar(const AxisErrorFigures &temporal, const AxisErrorFigures &high_spatial,
                                   const AxisErrorFigures &low_spatial);

// Formula 15 with intervals: value and interval scale by 1 / sqrt(N); dof unchanged.
ErrorFigure scaleToStarCount(const ErrorFigure &single_star_error, int star_count);
AxisErrorFigures scaleToStarCount(const AxisErrorFigures &single_star_error, int star_count);

// X, Y, Z attitude error (3 sigma) from the star geometry (method section 4, "open"):
// assuming every star's direction error is independent, isotropic in the plane
// perpendicular to the star and of the same size sigma, the attitude-error covariance is
// P = sigma^2 (sum_i (I - v_i v_i^T))^-1 (Shuster's q-method covariance). sigma is the
// isotropic single-star error sqrt((sigma_x^2 + sigma_y^2) / 2) of the given X/Y pair,
// whose interval (Welch-Satterthwaite dof) carries over to X, Y, Z by the same scale.
struct GeometricAttitudeError {
    std::vector<Eigen::Vector3d> star_directions;
    ErrorFigure per_star_three_sigma;   // the isotropic single-star error used
    Eigen::Matrix3d covariance_arcsec2; // P with sigma = the 3-sigma figure
    ErrorFigure x;
    ErrorFigure y;
    ErrorFigure z;
    double roll_to_cross_axis_ratio = 0.0; // z / sqrt((x^2 + y^2) / 2)
};

// Throws std::invalid_argument for fewer than 2 stars, collinear or non-finite
// directions, or a non-positive single-star error.
GeometricAttitudeError attitudeErrorFromGeometry(std::span<const Eigen::Vector3d> star_directions,
                                                 const AxisErrorFigures &single_star);

// The whole combination: formula 14, formula 15 for `star_count` stars, the Z error from
// the geometry and, beside it, the paper's rule of thumb (Z = 5-8 x the X/Y error of
// formula 15) as the range [5 min(X, Y), 8 max(X, Y)].
struct ErrorBudget {
    AxisErrorFigures single_star; // formula 14
    int star_count = 0;
    AxisErrorFigures n_star; // formula 15
    GeometricAttitudeError geometry;
    Angle roll_rule_low;  // 5 x min(X, Y) of n_star
    Angle roll_rule_high; // 8 x max(X, Y) of n_star
    bool geometry_roll_within_rule = false;
};

ErrorBudget combineErrorBudget(const AxisErrorFigures &temporal, const AxisErrorFigures &high_spatial,
                               const AxisErrorFigures &low_spatial, int star_count,
                               std::span<const Eigen::Vector3d> star_directions);

} // namespace starbench
