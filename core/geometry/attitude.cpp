#include "core/geometry/attitude.h"

#include <cmath>
#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

// Smallest eigenvalue of sum (I - v v^T), per star, below which the directions count as
// collinear: two stars 0.3" apart give about 1e-12.
constexpr double kCollinearEigenvaluePerStar = 1e-12;

Eigen::Vector3d unitDirection(const Eigen::Vector3d &v, const std::string &what)
{
    const double norm = v.norm();
    if (!v.allFinite() || !(norm > 0.0))
        throw std::invalid_argument(what + " is not a finite, non-zero direction");
    return v / norm;
}

// sum_i (I - v_i v_i^T) of unit directions: singular exactly when they are all collinear.
Eigen::Matrix3d perpendicularProjectorSum(std::span<const Eigen::Vector3d> unit_directions)
{
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const auto &v : unit_directions)
        sum += Eigen::Matrix3d::Identity() - v * v.transpose();
    return sum;
}

void requireNotCollinear(std::span<const Eigen::Vector3d> unit_directions, const std::string &which)
{
    const Eigen::Matrix3d sum = perpendicularProjectorSum(unit_directions);
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sum).eigenvalues()(0);
    if (smallest < kCollinearEigenvaluePerStar * static_cast<double>(unit_directions.size()))
        throw std::invalid_argument("the " + which +
                                    " star directions are collinear: the rotation about their "
                                    "common line is undetermined");
}

Eigen::Vector4d asVector(const Eigen::Quaterniond &q)
{
    return {q.w(), q.x(), q.y(), q.z()};
}

} // namespace

std::array<double, 4> toScalarFirst(const Eigen::Quaterniond &attitude)
{
    const double sign = attitude.w() < 0.0 ? -1.0 : 1.0;
    return {sign * attitude.w(), sign * attitude.x(), sign * attitude.y(), sign * attitude.z()};
}

Eigen::Quaterniond fromScalarFirst(const std::array<double, 4> &wxyz)
{
    Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    if (!q.coeffs().allFinite() || !(q.norm() > 0.0))
        throw std::invalid_argument("quaternion (w, x, y, z) is not finite and non-zero");
    return q.normalized();
}

AttitudeError attitudeError(const Eigen::Quaterniond &attitude, const Eigen::Quaterniond &reference)
{
    Eigen::Quaterniond dq = attitude.normalized() * reference.normalized().conjugate();
    if (dq.w() < 0.0)
        dq.coeffs() = -dq.coeffs();
    const Eigen::Vector3d v = dq.vec();
    const double n = v.norm();
    // theta = angle * axis with angle = 2 atan2(|v|, w); the limit for |v| -> 0 is 2 v / w.
    const Eigen::Vector3d theta =
        n > 0.0 ? Eigen::Vector3d(2.0 * std::atan2(n, dq.w()) / n * v) : Eigen::Vector3d::Zero();
    return {Angle::radians(theta.x()), Angle::radians(theta.y()), Angle::radians(theta.z())};
}

Eigen::Quaterniond meanAttitude(std::span<const Eigen::Quaterniond> attitudes)
{
    if (attitudes.empty())
        throw std::invalid_argument("mean attitude needs at least one quaternion, got none");
    Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
    for (std::size_t i = 0; i < attitudes.size(); ++i) {
        const Eigen::Vector4d q = asVector(attitudes[i]);
        if (!q.allFinite() || !(q.norm() > 0.0))
            throw std::invalid_argument("attitude " + std::to_string(i) +
                                        " is not a finite, non-zero quaternion");
        const Eigen::Vector4d unit = q / q.norm();
        scatter += unit * unit.transpose();
    }
    const Eigen::Vector4d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(scatter).eigenvectors().col(3);
    Eigen::Quaterniond mean(m(0), m(1), m(2), m(3));
    if (mean.w() < 0.0)
        mean.coeffs() = -mean.coeffs();
    return mean.normalized();
}

AttitudeErrorSeries attitudeErrorsAboutMean(std::span<const Eigen::Quaterniond> attitudes)
{
    AttitudeErrorSeries series;
    series.mean = meanAttitude(attitudes);
    series.errors.reserve(attitudes.size());
    for (const auto &q : attitudes)
        series.errors.push_back(attitudeError(q, series.mean));
    return series;
}

QMethodSolution solveQMethod(std::span<const StarObservation> stars)
{
    if (stars.size() < 2)
        throw std::invalid_argument("the q-method needs at least 2 stars, got " +
                                    std::to_string(stars.size()));
    std::vector<Eigen::Vector3d> sensor;
    std::vector<Eigen::Vector3d> reference;
    for (std::size_t i = 0; i < stars.size(); ++i) {
        const std::string name = "star " + std::to_string(i);
        sensor.push_back(unitDirection(stars[i].sensor, name + " sensor direction"));
        reference.push_back(unitDirection(stars[i].reference, name + " reference direction"));
        if (!std::isfinite(stars[i].weight) || !(stars[i].weight > 0.0))
            throw std::invalid_argument(name + " weight must be finite and positive, got " +
                                        std::to_string(stars[i].weight));
    }
    requireNotCollinear(sensor, "sensor-frame");
    requireNotCollinear(reference, "reference-frame");

    // Davenport's K with the quaternion ordered (vector, scalar) as in Shuster's papers,
    // whose attitude matrix A(q) = (q4^2 - |q|^2) I + 2 q q^T - 2 q4 [q x] is the Hamilton
    // rotation of (w = q4, v = -q).
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    Eigen::Vector3d z = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < stars.size(); ++i) {
        b += stars[i].weight * sensor[i] * reference[i].transpose();
        z += stars[i].weight * sensor[i].cross(reference[i]);
    }
    const double trace = b.trace();
    Eigen::Matrix4d k;
    k.topLeftCorner<3, 3>() = b + b.transpose() - trace * Eigen::Matrix3d::Identity();
    k.topRightCorner<3, 1>() = z;
    k.bottomLeftCorner<1, 3>() = z.transpose();
    k(3, 3) = trace;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(k);
    const Eigen::Vector4d optimal = eigen.eigenvectors().col(3);

    QMethodSolution solution;
    solution.attitude = Eigen::Quaterniond(optimal(3), -optimal(0), -optimal(1), -optimal(2)).normalized();
    if (solution.attitude.w() < 0.0)
        solution.attitude.coeffs() = -solution.attitude.coeffs();
    solution.max_eigenvalue = eigen.eigenvalues()(3);
    // The loss straight from the residuals: sum w - lambda_max cancels catastrophically
    // when the fit is nearly perfect.
    const Eigen::Matrix3d a = solution.attitude.toRotationMatrix();
    for (std::size_t i = 0; i < stars.size(); ++i)
        solution.loss += 0.5 * stars[i].weight * (sensor[i] - a * reference[i]).squaredNorm();
    return solution;
}

Eigen::Matrix3d attitudeErrorCovarianceRad2(std::span<const Eigen::Vector3d> sensor_directions,
                                            Angle per_star_sigma)
{
    if (sensor_directions.size() < 2)
        throw std::invalid_argument("the attitude covariance needs at least 2 stars, got " +
                                    std::to_string(sensor_directions.size()));
    const double sigma_rad = per_star_sigma.inRadians();
    if (!std::isfinite(sigma_rad) || !(sigma_rad > 0.0))
        throw std::invalid_argument("per-star sigma must be finite and positive, got " +
                                    std::to_string(per_star_sigma.inArcseconds()) + " arcsec");
    std::vector<Eigen::Vector3d> unit;
    for (std::size_t i = 0; i < sensor_directions.size(); ++i)
        unit.push_back(unitDirection(sensor_directions[i], "star " + std::to_string(i) + " direction"));
    requireNotCollinear(unit, "sensor-frame");
    return sigma_rad * sigma_rad * perpendicularProjectorSum(unit).inverse();
}

} // namespace starbench
