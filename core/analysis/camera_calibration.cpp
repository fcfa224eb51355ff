#include "core/analysis/camera_calibration.h"

#include "core/units/angle.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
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

double conditionNumber(const Eigen::MatrixXd &symmetric)
{
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric, Eigen::EigenvaluesOnly);
    const double smallest = solver.eigenvalues()(0);
    return smallest > 0.0 ? solver.eigenvalues()(solver.eigenvalues().size() - 1) / smallest
                          : std::numeric_limits<double>::infinity();
}

const char *const kParameterNames[6] = {"focal_length", "principal_point_x", "principal_point_y",
                                        "rotation_x",   "rotation_y",        "rotation_z"};

// The rows and columns of the estimated parameters.
std::vector<int> estimatedIndices(bool principal_point)
{
    return principal_point ? std::vector<int>{0, 1, 2, 3, 4, 5} : std::vector<int>{0, 3, 4, 5};
}

Eigen::MatrixXd select(const Matrix6d &m, const std::vector<int> &indices)
{
    const auto n = static_cast<Eigen::Index>(indices.size());
    Eigen::MatrixXd out(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            out(i, j) = m(indices[static_cast<std::size_t>(i)], indices[static_cast<std::size_t>(j)]);
    return out;
}

// Correlation matrix of the inverse of a normal matrix.
Eigen::MatrixXd correlationOf(const Eigen::MatrixXd &normal)
{
    const Eigen::MatrixXd covariance = normal.inverse();
    const Eigen::VectorXd sd = covariance.diagonal().cwiseSqrt();
    return covariance.cwiseQuotient(sd * sd.transpose());
}

// The full model's largest correlation between a principal-point coordinate and an angle.
ParameterCorrelation principalPointRotationCorrelation(const Matrix6d &normal)
{
    const Eigen::MatrixXd correlation = correlationOf(normal);
    ParameterCorrelation worst{kParameterNames[1], kParameterNames[3], 0.0};
    for (int p = 1; p <= 2; ++p)
        for (int r = 3; r <= 5; ++r)
            if (std::fabs(correlation(p, r)) > std::fabs(worst.correlation))
                worst = {kParameterNames[p], kParameterNames[r], correlation(p, r)};
    return worst;
}

} // namespace

const char *principalPointModeName(PrincipalPointMode mode)
{
    switch (mode) {
    case PrincipalPointMode::Auto:
        return "auto";
    case PrincipalPointMode::Fixed:
        return "fixed";
    case PrincipalPointMode::Estimated:
        return "estimated";
    }
    return "?";
}

PrincipalPointMode principalPointModeFromName(const std::string &name)
{
    for (PrincipalPointMode mode : {PrincipalPointMode::Auto, PrincipalPointMode::Fixed, PrincipalPointMode::Estimated})
        if (name == principalPointModeName(mode))
            return mode;
    throw std::invalid_argument("unknown principal point mode \"" + name + "\" (known: auto, fixed, estimated)");
}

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
    result.principal_point_mode = options.principal_point;
    PinholeCamera camera = nominal;
    const auto n = static_cast<double>(measured_px.size());
    NormalEquations eq = buildNormalEquations(table_directions, measured_px, camera);
    result.rms_residual_before_px = std::sqrt(eq.sum_sq_px2 / n);
    if (conditionNumber(eq.jtj) <= options.max_condition_number)
        result.principal_point_rotation_correlation = principalPointRotationCorrelation(eq.jtj);
    else  // the full model cannot be inverted: the positions cannot separate them at all
        result.principal_point_rotation_correlation = {kParameterNames[1], kParameterNames[3], 1.0};
    switch (options.principal_point) {
    case PrincipalPointMode::Fixed:
        result.principal_point_estimated = false;
        break;
    case PrincipalPointMode::Estimated:
        result.principal_point_estimated = true;
        break;
    case PrincipalPointMode::Auto:
        result.principal_point_estimated = std::fabs(result.principal_point_rotation_correlation.correlation)
                                           <= options.max_principal_point_correlation;
        break;
    }
    const std::vector<int> indices = estimatedIndices(result.principal_point_estimated);
    const auto k = static_cast<Eigen::Index>(indices.size());
    result.normal_matrix_condition_number = conditionNumber(select(eq.jtj, indices));
    if (!(result.normal_matrix_condition_number <= options.max_condition_number))
        throw std::invalid_argument(std::string("camera calibration: the positions cannot separate focal length, ")
                                    + (result.principal_point_estimated ? "principal point " : "")
                                    + "and mounting rotation (condition number "
                                    + std::to_string(result.normal_matrix_condition_number) + ")");

    auto fullStep = [&](const NormalEquations &e) {
        Eigen::VectorXd rhs(k);
        for (Eigen::Index i = 0; i < k; ++i)
            rhs(i) = e.jtr(indices[static_cast<std::size_t>(i)]);
        const Eigen::VectorXd sub = select(e.jtj, indices).ldlt().solve(rhs);
        Vector6d step = Vector6d::Zero();
        for (Eigen::Index i = 0; i < k; ++i)
            step(indices[static_cast<std::size_t>(i)]) = sub(i);
        return step;
    };
    for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
        const Vector6d step = fullStep(eq);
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
    const Eigen::MatrixXd normal = select(eq.jtj, indices);
    result.normal_matrix_condition_number = conditionNumber(normal);
    result.rms_residual_after_px = std::sqrt(eq.sum_sq_px2 / n);
    // Residual variance per coordinate with 2N - (estimated parameters) degrees of freedom.
    const double variance_px2 = eq.sum_sq_px2 / (2.0 * n - static_cast<double>(k));
    const Eigen::MatrixXd covariance = variance_px2 * normal.inverse();
    Vector6d std_scaled = Vector6d::Zero();
    for (Eigen::Index i = 0; i < k; ++i)
        std_scaled(indices[static_cast<std::size_t>(i)]) = std::sqrt(covariance(i, i));
    result.focal_length_std_px = std_scaled(0);
    result.principal_point_std_px = std_scaled.segment<2>(1);
    result.mounting_rotation_std_rad = std_scaled.tail<3>() / camera.focal_length_px;

    // Every estimate with its standard error, and the largest correlations between them.
    const double arcsec_per_rad = 1.0 / Angle::kRadPerArcsec;
    for (int index : indices) {
        CalibrationParameter p{kParameterNames[index], index < 3 ? "px" : "arcsec", 0.0, 0.0};
        if (index == 0) {
            p.value = camera.focal_length_px;
            p.std_error = result.focal_length_std_px;
        } else if (index < 3) {
            p.value = camera.principal_point_px(index - 1);
            p.std_error = result.principal_point_std_px(index - 1);
        } else {
            p.value = camera.mounting_rotation_rad(index - 3) * arcsec_per_rad;
            p.std_error = result.mounting_rotation_std_rad(index - 3) * arcsec_per_rad;
        }
        result.parameters.push_back(std::move(p));
    }
    const Eigen::MatrixXd correlation = correlationOf(normal);
    std::vector<ParameterCorrelation> pairs;
    for (Eigen::Index i = 0; i < k; ++i)
        for (Eigen::Index j = i + 1; j < k; ++j)
            pairs.push_back({kParameterNames[indices[static_cast<std::size_t>(i)]],
                             kParameterNames[indices[static_cast<std::size_t>(j)]], correlation(i, j)});
    std::stable_sort(pairs.begin(), pairs.end(), [](const ParameterCorrelation &a, const ParameterCorrelation &b) {
        return std::fabs(a.correlation) > std::fabs(b.correlation);
    });
    pairs.resize(std::min<std::size_t>(pairs.size(), 3));
    result.largest_correlations = std::move(pairs);

    const Eigen::Matrix3d rotation = camera.mountingRotation();
    result.residuals_px.reserve(measured_px.size());
    for (std::size_t i = 0; i < measured_px.size(); ++i)
        result.residuals_px.push_back(measured_px[i] - camera.project(rotation * table_directions[i]));
    return result;
}

} // namespace starbench
