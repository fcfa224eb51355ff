#pragma once

#include "core/units/angle.h"

#include <array>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace starbench {

// Attitude convention used everywhere in StarBench:
// - An attitude is an Eigen::Quaterniond q (Hamilton product, as Eigen implements it) that
//   maps a direction given in the reference frame (star catalogue / simulator frame) into
//   the sensor frame: v_sensor = q * v_reference, i.e. R(q) = q.toRotationMatrix() is the
//   attitude matrix A with b = A r.
// - On output (files, reports, the simulated sensor's telemetry) a quaternion is written
//   scalar first: (w, x, y, z), with w >= 0.
// - The small-angle error of q about a reference attitude q_ref is the rotation vector
//   theta of dq = q * q_ref^-1, so that q = dq * q_ref: a rotation about the sensor's own
//   X, Y, Z axes (X along increasing column, Y along increasing row, Z the boresight).
//   To first order these are the roll-pitch-yaw Euler errors, in any Euler order.

// Scalar-first (w, x, y, z) form with w >= 0 (q and -q are the same attitude).
std::array<double, 4> toScalarFirst(const Eigen::Quaterniond &attitude);
// From scalar-first components; normalises. Throws std::invalid_argument for a
// non-finite or zero-norm quaternion.
Eigen::Quaterniond fromScalarFirst(const std::array<double, 4> &wxyz);

// Small-angle attitude error about the sensor's X, Y and Z axes.
struct AttitudeError {
    Angle x;
    Angle y;
    Angle z;
};

// The rotation vector of attitude * reference^-1 (shortest way round).
AttitudeError attitudeError(const Eigen::Quaterniond &attitude, const Eigen::Quaterniond &reference);

// Mean attitude of a series by the eigenvector method (Markley et al. 2007): the unit
// eigenvector of the largest eigenvalue of sum q_i q_i^T. Insensitive to the sign of each
// q_i. Throws std::invalid_argument for an empty series or a non-finite quaternion.
Eigen::Quaterniond meanAttitude(std::span<const Eigen::Quaterniond> attitudes);

// Errors of every attitude about the series' mean attitude.
struct AttitudeErrorSeries {
    Eigen::Quaterniond mean;
    std::vector<AttitudeError> errors;
};
AttitudeErrorSeries attitudeErrorsAboutMean(std::span<const Eigen::Quaterniond> attitudes);

// One matched star for the q-method: its direction measured in the sensor frame, its
// catalogue (reference-frame) direction, and its weight (relative; 1 / sigma^2 is optimal).
struct StarObservation {
    Eigen::Vector3d sensor;
    Eigen::Vector3d reference;
    double weight = 1.0;
};

// Optimal attitude of Wahba's problem and its loss L = 1/2 sum w_i |b_i - A r_i|^2.
struct QMethodSolution {
    Eigen::Quaterniond attitude; // maps reference to sensor (the convention above)
    double loss = 0.0;           // at the solution, in the weights' unit (rad^2 x weight)
    double max_eigenvalue = 0.0; // of Davenport's K matrix; loss = sum w - max_eigenvalue
};

// Davenport's q-method: the attitude is the eigenvector of the largest eigenvalue of
// the 4x4 K matrix built from B = sum w_i b_i r_i^T. Directions are normalised first.
// Throws std::invalid_argument for fewer than 2 stars, a non-finite or zero vector, a
// non-positive or non-finite weight, or stars whose sensor or reference directions are
// all collinear (the rotation about their common line is then undetermined).
QMethodSolution solveQMethod(std::span<const StarObservation> stars);

// Covariance (rad^2) of the small-angle attitude error about the sensor axes for stars
// seen along `sensor_directions`, each with an independent, isotropic angular error of
// standard deviation `per_star_sigma` in the plane perpendicular to its direction (equal
// for all stars): P = sigma^2 (sum_i (I - v_i v_i^T))^-1 (Shuster's q-method covariance).
// Throws std::invalid_argument for fewer than 2 stars, collinear or non-finite
// directions, or a non-finite or non-positive sigma.
Eigen::Matrix3d attitudeErrorCovarianceRad2(std::span<const Eigen::Vector3d> sensor_directions,
                                            Angle per_star_sigma);

} // namespace starbench
