#include "core/analysis/camera_calibration.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace starbench {

Eigen::Matrix3d PinholeCamera::mountingRotation() const
{
    const double angle = mounting_rotation_rad.norm();
    if (angle == 0.0)
        return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, mounting_rotation_rad / angle).toRotationMatrix();
}

Eigen::Vector3d PinholeCamera::toSensor(const Eigen::Vector3d &table_direction) const
{
    return mountingRotation() * table_direction;
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d &sensor_direction) const
{
    if (!(sensor_direction.z() > 0.0))
        throw std::invalid_argument("pinhole camera: the direction is not in front of the sensor");
    return principal_point_px + focal_length_px * sensor_direction.head<2>() / sensor_direction.z();
}

Eigen::Vector3d PinholeCamera::unproject(const Eigen::Vector2d &pixel) const
{
    const Eigen::Vector2d xy = (pixel - principal_point_px) / focal_length_px;
    return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct NormalEquations {
    Matrix6d jtj = Matrix6d::Zero();
    Vector6d jtr = Vector6d::Zero();
    double sum_sq_px2 = 0.0;
};

// Normal equations of the pixel residuals at `camera`, in scaled parameters: focal
// length and principal point in px, the rotation increment times the focal length
// (so every column is in pixels per pixel-equivalent). The rotation increment w acts
// on the left, R <- exp([w]x) R, so du/dw = -[u]x.
NormalEquations buildNormalEquations(std::span<const Eigen::Vector3d> directions,
                                     std::span<const Eigen::Vector2d> measured_px,
                                     const PinholeCamera &camera)
{
    NormalEquations eq;
    const Eigen::Matrix3d rotation = camera.mountingRotation();
    const double f = camera.focal_length_px;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        const Eigen::Vector3d u = rotation * directions[i];
        if (!(u.z() > 0.0))
            throw std::invalid_argument("camera calibration: position " + std::to_string(i)
                                        + " is not in front of the sensor");
        const Eigen::Vector2d normalised = u.head<2>() / u.z();
        const Eigen::Vector2d r = measured_px[i] - (camera.principal_point_px + f * normalised);
        Eigen::Matrix<double, 2, 3> d_proj;
        d_proj << 1.0 / u.z(), 0.0, -u.x() / (u.z() * u.z()),
                  0.0, 1.0 / u.z(), -u.y() / (u.z() * u.z());
        Eigen::Matrix3d minus_u_cross;
        minus_u_cross << 0.0, u.z(), -u.y(),
                         -u.z(), 0.0, u.x(),
                         u.y(), -u.x(), 0.0;
        Eigen::Matrix<double, 2, 6> j;
        j.col(0) = normalised;
        j.col(1) = Eigen::Vector2d(1.0, 0.0);
        j.col(2) = Eigen::Vector2d(0.0, 1.0);
        j.rightCols<3>() = d_proj * minus_u_cross;  // f * (...) / f: scaled rotation column
        eq.jtj.noalias() += j.transpose() * j;
        eq.jtr.noalias() += j.transpose() * r;
        eq.sum_sq_px2 += r.squaredNorm();
    }
    return eq;
}

void applyStep(PinholeCamera &camera, const Vector6d &step)
{
    const double f = camera.focal_length_px;
    const Eigen::Vector3d w = step.tail<3>() / f;
    camera.focal_length_px += step(0);
    camera.principal_point_px += step.segment<2>(1);
    const double w_angle = w.norm();
    if (w_angle > 0.0) {
        const Eigen::Matrix3d updated =
            Eigen::AngleAxisd(w_angle, w / w_angle).toRotationMatrix() * camera.mountingRotation();
        const Eigen::AngleAxisd axis_angle(updated);
        camera.mounting_rotation_rad = axis_angle.angle() * axis_angle.axis();
    }
}

double conditionNumber(const Matrix6d &symmetric)
{
    const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(symmetric, Eigen::EigenvaluesOnly);
    const double smallest = solver.eigenvalues()(0);
    return smallest > 0.0 ? solver.eigenvalues()(5) / smallest : std::numeric_limits<double>::infinity();
}

} // namespace

CameraCalibration calibratePinholeCamera(std::span<const Eigen::Vector3d> table_directions,
                                         std::span<const Eigen::Vector2d> measured_px,
                                         const PinholeCamera &nominal,
                                         const CameraCalibrationOptions &options)
{
    if (table_directions.size() != measured_px.size())
        throw std::invalid_argument("camera calibration: " + std::to_string(table_directions.size())
                                    + " directions but " + std::to_string(measured_px.size())
                                    + " measured positions");
    if (table_directions.size() < 6)
        throw std::invalid_argument("camera calibration: " + std::to_string(table_directions.size())
                                    + " positions cannot determine 6 parameters");
    if (!(nominal.focal_length_px > 0.0) || !nominal.principal_point_px.allFinite()
        || !nominal.mounting_rotation_rad.allFinite())
        throw std::invalid_argument("camera calibration: the nominal camera needs a positive focal "
                                    "length and finite parameters");
    for (std::size_t i = 0; i < measured_px.size(); ++i)
        if (!measured_px[i].allFinite() || !table_directions[i].allFinite())
            throw std::invalid_argument("camera calibration: position " + std::to_string(i)
                                        + " is not finite");

    CameraCalibration result;
    result.nominal = nominal;
    PinholeCamera camera = nominal;
    const auto n = static_cast<double>(measured_px.size());
    NormalEquations eq = buildNormalEquations(table_directions, measured_px, camera);
    result.rms_residual_before_px = std::sqrt(eq.sum_sq_px2 / n);
    result.normal_matrix_condition_number = conditionNumber(eq.jtj);
    if (!(result.normal_matrix_condition_number <= options.max_condition_number))
        throw std::invalid_argument("camera calibration: the positions cannot separate focal length, "
                                    "principal point and mounting rotation (condition number "
                                    + std::to_string(result.normal_matrix_condition_number) + ")");

    for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
        const Vector6d step = eq.jtj.ldlt().solve(eq.jtr);
        applyStep(camera, step);
        eq = buildNormalEquations(table_directions, measured_px, camera);
        result.iterations = iteration;
        if (step.cwiseAbs().maxCoeff() <= options.step_tolerance_px) {
            result.converged = true;
            break;
        }
    }
    if (!result.converged || !(camera.focal_length_px > 0.0))
        throw std::invalid_argument("camera calibration: Gauss-Newton did not converge in "
                                    + std::to_string(options.max_iterations)
                                    + " iterations; are the centroids and table angles consistent?");

    result.estimated = camera;
    result.normal_matrix_condition_number = conditionNumber(eq.jtj);
    result.rms_residual_after_px = std::sqrt(eq.sum_sq_px2 / n);
    // Residual variance per coordinate with 2N - 6 degrees of freedom.
    const double variance_px2 = eq.sum_sq_px2 / (2.0 * n - 6.0);
    const Matrix6d covariance = variance_px2 * eq.jtj.inverse();
    result.focal_length_std_px = std::sqrt(covariance(0, 0));
    result.principal_point_std_px = {std::sqrt(covariance(1, 1)), std::sqrt(covariance(2, 2))};
    for (int k = 0; k < 3; ++k)
        result.mounting_rotation_std_rad(k) = std::sqrt(covariance(3 + k, 3 + k)) / camera.focal_length_px;

    const Eigen::Matrix3d rotation = camera.mountingRotation();
    result.residuals_px.reserve(measured_px.size());
    for (std::size_t i = 0; i < measured_px.size(); ++i)
        result.residuals_px.push_back(measured_px[i] - camera.project(rotation * table_directions[i]));
    return result;
}

} // namespace starbench
