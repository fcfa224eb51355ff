#include "core/analysis/lsfe.h"
#include "core/analysis/sample_statistics.h"

#include "core/analysis/lsfe_component.h"
#include "core/analysis/motion_check.h"
#include "core/analysis/surface_fit.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <optional>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

std::string positionLabel(std::size_t i) { return "LSFE position " + std::to_string(i); }

void validateOptions(const LsfeOptions &options)
{
    if (!(options.max_motion_error_px_per_px > 0.0 && options.max_motion_error_px_per_px <= 1.0))
        throw std::invalid_argument("LSFE: max_motion_error_px_per_px must be in (0, 1], got "
                                    + std::to_string(options.max_motion_error_px_per_px));
    if (!(options.max_position_residual_px > 0.0))
        throw std::invalid_argument("LSFE: max_position_residual_px must be positive");
    if (!(options.confidence_level > 0.0 && options.confidence_level < 1.0))
        throw std::invalid_argument("LSFE: confidence level must be in (0, 1)");
}

// The pixel angle and the focal length are two statements of one scale; a large
// disagreement means one of them was given in the wrong unit.
void validateInstrument(const LsfeInstrument &instrument)
{
    const double focal_pixel_arcsec = Angle::radians(std::atan(1.0 / instrument.camera.focalLengthPx())).inArcseconds();
    const double ifov_arcsec = instrument.scale.pixelAngle().inArcseconds();
    if (std::fabs(ifov_arcsec / focal_pixel_arcsec - 1.0) > 0.1)
        throw std::invalid_argument("LSFE: the pixel angle (" + std::to_string(ifov_arcsec)
                                    + " arcsec) does not match the camera's focal length ("
                                    + std::to_string(focal_pixel_arcsec)
                                    + " arcsec per pixel at the centre); mismatched units?");
}

void validatePosition(const LsfeGridPosition &position, std::size_t i, std::size_t expected_samples)
{
    const double rotation_deg = position.table.rotation.inDegrees();
    const double tilt_deg = position.table.tilt.inDegrees();
    if (!std::isfinite(rotation_deg) || !std::isfinite(tilt_deg))
        throw std::invalid_argument(positionLabel(i) + ": the table angles are not finite");
    if (std::fabs(rotation_deg) >= 90.0 || std::fabs(tilt_deg) >= 90.0)
        throw std::invalid_argument(positionLabel(i) + ": table angles (" + std::to_string(rotation_deg)
                                    + ", " + std::to_string(tilt_deg)
                                    + ") deg are beyond +-90 deg; mismatched units?");
    if (position.centroids.size() < 2)
        throw std::invalid_argument(positionLabel(i) + " has " + std::to_string(position.centroids.size())
                                    + " centroids; the LSFE needs at least 2 per position");
    if (position.centroids.size() != expected_samples)
        throw std::invalid_argument(positionLabel(i) + " has " + std::to_string(position.centroids.size())
                                    + " centroids but position 0 has " + std::to_string(expected_samples)
                                    + "; every position needs the same M");
    for (std::size_t j = 0; j < position.centroids.size(); ++j)
        if (!std::isfinite(position.centroids[j].x_px) || !std::isfinite(position.centroids[j].y_px))
            throw std::invalid_argument(positionLabel(i) + ", centroid " + std::to_string(j) + " is not finite");
}

// The table angles must put the star on the detector (with a margin for the misalignment
// the estimation can absorb).
void validatePlacement(const Eigen::Vector2d &predicted_px, const CameraModel &camera, std::size_t i)
{
    const double margin_x = 0.1 * camera.widthPx();
    const double margin_y = 0.1 * camera.heightPx();
    if (predicted_px.x() < -margin_x || predicted_px.y() < -margin_y
        || predicted_px.x() > camera.widthPx() + margin_x || predicted_px.y() > camera.heightPx() + margin_y)
        throw std::invalid_argument(positionLabel(i) + ": the table angles put the star at pixel ("
                                    + std::to_string(predicted_px.x()) + ", " + std::to_string(predicted_px.y())
                                    + "), off the detector; mismatched units?");
}

// The mean centroids must follow the motion the table angles command (motion_check.h),
// each position within `max_position_residual_px` of that affine motion.
void checkMotion(const Eigen::MatrixXd &predicted_px, const Eigen::MatrixXd &measured_px, const LsfeOptions &options)
{
    const MotionError motion = fitMotionError(predicted_px, measured_px - predicted_px);
    // The worst position is named: one far outlier also pulls the fit away from the others.
    Eigen::Index worst = 0;
    const double residual_px = motion.residual_px.rowwise().norm().maxCoeff(&worst);
    if (residual_px > options.max_position_residual_px)
        throw std::invalid_argument(positionLabel(static_cast<std::size_t>(worst)) + ": the mean centroid is "
                                    + std::to_string(residual_px) + " px from where the grid's own motion puts "
                                    "it (more than " + std::to_string(options.max_position_residual_px)
                                    + " px); mismatched units?");
    const char *const commanded[] = {"x", "y"};
    const std::string beyond = motionErrorBeyond(motion, options.max_motion_error_px_per_px, commanded);
    if (!beyond.empty())
        throw std::invalid_argument("LSFE: the mean centroids do not follow the star's motion the table angles "
                                    "command through the nominal camera: " + beyond + " (at most "
                                    + std::to_string(options.max_motion_error_px_per_px)
                                    + " px/px); mismatched units or axes?");
}

struct AngularError {
    double total_arcsec;
    double x_arcsec;
    double y_arcsec;
};

// The angle from predicted p to measured m, and its components in the tangent plane
// at p along the projected sensor X and Y axes (see analyseLsfe).
AngularError angularError(const Eigen::Vector3d &predicted, const Eigen::Vector3d &measured)
{
    const Eigen::Vector3d p = predicted.normalized();
    const Eigen::Vector3d e_x = (Eigen::Vector3d::UnitX() - p.x() * p).normalized();
    const Eigen::Vector3d e_y = p.cross(e_x);
    const double along = measured.dot(p);
    return {Angle::radians(std::atan2(p.cross(measured).norm(), along)).inArcseconds(),
            Angle::radians(std::atan2(measured.dot(e_x), along)).inArcseconds(),
            Angle::radians(std::atan2(measured.dot(e_y), along)).inArcseconds()};
}

struct ComponentValues {
    std::vector<double> total_arcsec, x_arcsec, y_arcsec;
};

// Step 2 through `camera`: theta_i and its X and Y components; the vectors into `result`
// when it is given.
ComponentValues componentValues(std::span<const LsfeGridPosition> positions,
                                const std::vector<Eigen::Vector3d> &table_directions, const PinholeCamera &camera,
                                LsfeResult *result)
{
    const std::size_t n = positions.size();
    const Eigen::Matrix3d mounting = camera.mountingRotation();
    ComponentValues out;
    out.total_arcsec.resize(n);
    out.x_arcsec.resize(n);
    out.y_arcsec.resize(n);
    if (result) {
        result->predicted_vectors.resize(n);
        result->measured_vectors.resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const auto &c : positions[i].centroids)
            sum += camera.unproject(Eigen::Vector2d(c.x_px, c.y_px));
        const Eigen::Vector3d measured = sum / static_cast<double>(positions[i].centroids.size());
        const Eigen::Vector3d predicted = mounting * table_directions[i];
        if (result) {
            result->measured_vectors[i] = measured;
            result->predicted_vectors[i] = predicted;
        }
        const AngularError error = angularError(predicted, measured);
        out.total_arcsec[i] = error.total_arcsec;
        out.x_arcsec[i] = error.x_arcsec;
        out.y_arcsec[i] = error.y_arcsec;
    }
    return out;
}

// The camera with one estimated parameter moved by `step`, in the calibration's order:
// focal length (px), principal point x, y when estimated (px), the mounting rotation
// vector's components (rad).
PinholeCamera perturbed(const PinholeCamera &camera, bool principal_point, std::size_t parameter, double step)
{
    PinholeCamera out = camera;
    const std::size_t rotation_start = principal_point ? 3 : 1;
    if (parameter == 0)
        out.focal_length_px += step;
    else if (parameter < rotation_start)
        out.principal_point_px(static_cast<Eigen::Index>(parameter - 1)) += step;
    else
        out.mounting_rotation_rad(static_cast<Eigen::Index>(parameter - rotation_start)) += step;
    return out;
}

// The part of each statistic's influence that comes through the camera estimated from the
// same positions: S(c-hat) = S(c*) + g^T (c-hat - c*), and c-hat - c* = A^-1 sum J_i^T r_i
// for the least-squares estimate (J_i the pixel Jacobian of position i, r_i its residual,
// A = sum J_i^T J_i), so position i adds (N - 1) g^T A^-1 J_i^T r_i to its psi_i. The
// gradient g of sigma^2, T^2 and LSFE^2 and the Jacobians are central and forward
// differences. Without it the total angle's interval is a third too wide: the estimate
// takes up part of the positions' own variation.
std::array<LsfeExtraInfluence, 3> calibrationInfluence(std::span<const LsfeGridPosition> positions,
                                                       const std::vector<Eigen::Vector3d> &table_directions,
                                                       const std::vector<Eigen::Vector2d> &mean_centroid_px,
                                                       const CameraCalibration &calibration,
                                                       const PolynomialSurfaceDesign &surface)
{
    const PinholeCamera &camera = calibration.estimated;
    const bool pp = calibration.principal_point_estimated;
    const std::size_t k = pp ? 6 : 4;
    const std::size_t n = positions.size();
    std::vector<double> steps(k);
    for (std::size_t j = 0; j < k; ++j)
        steps[j] = j == 0 ? 1e-6 * camera.focal_length_px : (pp && j < 3) ? 1e-3 : 1e-3 / camera.focal_length_px;

    // Jacobians and residuals of the pixel fit.
    const Eigen::Matrix3d rotation = camera.mountingRotation();
    std::vector<Eigen::Vector2d> predicted(n);
    for (std::size_t i = 0; i < n; ++i)
        predicted[i] = camera.project(rotation * table_directions[i]);
    std::vector<Eigen::MatrixXd> jacobian(n, Eigen::MatrixXd(2, static_cast<Eigen::Index>(k)));
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < k; ++j) {
        const PinholeCamera moved = perturbed(camera, pp, j, steps[j]);
        const Eigen::Matrix3d moved_rotation = moved.mountingRotation();
        for (std::size_t i = 0; i < n; ++i)
            jacobian[i].col(static_cast<Eigen::Index>(j)) =
                (moved.project(moved_rotation * table_directions[i]) - predicted[i]) / steps[j];
    }
    for (std::size_t i = 0; i < n; ++i)
        normal.noalias() += jacobian[i].transpose() * jacobian[i];
    const Eigen::MatrixXd normal_inverse = normal.inverse();

    // Gradients of the three statistics of the three components.
    Eigen::MatrixXd gradient(9, static_cast<Eigen::Index>(k));  // rows: component * 3 + statistic
    for (std::size_t j = 0; j < k; ++j) {
        const ComponentValues plus = componentValues(positions, table_directions, perturbed(camera, pp, j, steps[j]), nullptr);
        const ComponentValues minus =
            componentValues(positions, table_directions, perturbed(camera, pp, j, -steps[j]), nullptr);
        const std::vector<double> *p[3] = {&plus.total_arcsec, &plus.x_arcsec, &plus.y_arcsec};
        const std::vector<double> *m[3] = {&minus.total_arcsec, &minus.x_arcsec, &minus.y_arcsec};
        for (int c = 0; c < 3; ++c) {
            const LsfeStatistics sp = lsfeStatistics(*p[c], surface);
            const LsfeStatistics sm = lsfeStatistics(*m[c], surface);
            const double h2 = 2.0 * steps[j];
            gradient(3 * c + 0, static_cast<Eigen::Index>(j)) = (sp.sigma2 - sm.sigma2) / h2;
            gradient(3 * c + 1, static_cast<Eigen::Index>(j)) = (sp.t2 - sm.t2) / h2;
            gradient(3 * c + 2, static_cast<Eigen::Index>(j)) = (sp.lsfe2 - sm.lsfe2) / h2;
        }
    }
    const Eigen::MatrixXd through = gradient * normal_inverse;  // 9 x k
    std::array<LsfeExtraInfluence, 3> out;
    for (auto &o : out) {
        o.sigma2.resize(n);
        o.t2.resize(n);
        o.lsfe2.resize(n);
    }
    const double scale = static_cast<double>(n) - 1.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::VectorXd score = jacobian[i].transpose() * (mean_centroid_px[i] - predicted[i]);
        const Eigen::VectorXd contribution = scale * (through * score);
        for (int c = 0; c < 3; ++c) {
            out[static_cast<std::size_t>(c)].sigma2[i] = contribution(3 * c + 0);
            out[static_cast<std::size_t>(c)].t2[i] = contribution(3 * c + 1);
            out[static_cast<std::size_t>(c)].lsfe2[i] = contribution(3 * c + 2);
        }
    }
    return out;
}

} // namespace

LsfeResult analyseLsfe(std::span<const LsfeGridPosition> positions, const LsfeInstrument &instrument,
                       const LsfeOptions &options)
{
    validateOptions(options);
    validateInstrument(instrument);
    if (positions.empty())
        throw std::invalid_argument("LSFE needs grid positions, got none");
    const std::size_t n = positions.size();
    const std::size_t m = positions.front().centroids.size();
    for (std::size_t i = 0; i < n; ++i)
        validatePosition(positions[i], i, m);

    // The grid geometry first: a grid that cannot carry the surface cannot carry the
    // camera estimation either, and this message says why.
    std::vector<double> alpha_rad(n), beta_rad(n);
    for (std::size_t i = 0; i < n; ++i) {
        alpha_rad[i] = positions[i].table.rotation.inRadians();
        beta_rad[i] = positions[i].table.tilt.inRadians();
    }
    const PolynomialSurfaceDesign surface(alpha_rad, beta_rad, options.surface_order,
                                          options.max_surface_condition_number);
    if (n <= static_cast<std::size_t>(surface.coefficientCount()))
        throw std::invalid_argument("LSFE: " + std::to_string(n) + " positions leave no degrees of freedom "
                                    "for T after an order-" + std::to_string(options.surface_order)
                                    + " surface with " + std::to_string(surface.coefficientCount())
                                    + " coefficients");

    LsfeResult result;
    result.position_count = static_cast<int>(n);
    result.samples_per_position = static_cast<int>(m);
    result.surface_order = options.surface_order;
    result.surface_coefficient_count = surface.coefficientCount();
    result.surface_condition_number = surface.conditionNumber();

    // Step 1: temporal noise during the run.
    const double ifov_arcsec = instrument.scale.pixelAngle().inArcseconds();
    double delta_x_sum = 0.0, delta_y_sum = 0.0;
    std::vector<Eigen::Vector3d> table_directions(n);
    std::vector<Eigen::Vector2d> mean_centroid_px(n);
    PinholeCamera camera;
    camera.focal_length_px = instrument.camera.focalLengthPx();
    camera.principal_point_px = instrument.camera.principalPointPx() + options.principal_point_offset_px;
    Eigen::MatrixXd predicted_px(static_cast<Eigen::Index>(n), 2), measured_px(static_cast<Eigen::Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) {
        const auto &centroids = positions[i].centroids;
        result.delta_x_arcsec.push_back(sampleStdDev(centroids, &CentroidSample::x_px) * ifov_arcsec);
        result.delta_y_arcsec.push_back(sampleStdDev(centroids, &CentroidSample::y_px) * ifov_arcsec);
        delta_x_sum += result.delta_x_arcsec.back();
        delta_y_sum += result.delta_y_arcsec.back();
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto &c : centroids)
            mean += Eigen::Vector2d(c.x_px, c.y_px);
        mean_centroid_px[i] = mean / static_cast<double>(m);
        table_directions[i] = starDirectionInSensor(positions[i].table);
        if (!(table_directions[i].z() > 0.0))
            throw std::invalid_argument(positionLabel(i) + ": the star is behind the sensor");
        const Eigen::Vector2d predicted = camera.project(table_directions[i]);
        validatePlacement(predicted, instrument.camera, i);
        predicted_px.row(static_cast<Eigen::Index>(i)) = predicted.transpose();
        measured_px.row(static_cast<Eigen::Index>(i)) = mean_centroid_px[i].transpose();
    }
    checkMotion(predicted_px, measured_px, options);
    result.delta_x = Angle::arcseconds(delta_x_sum / static_cast<double>(n));
    result.delta_y = Angle::arcseconds(delta_y_sum / static_cast<double>(n));

    // The camera the errors are measured against.
    if (options.estimate_camera) {
        result.calibration = calibratePinholeCamera(table_directions, mean_centroid_px, camera, options.calibration);
        camera = result.calibration->estimated;
        result.camera_estimated = true;
    }
    result.camera = camera;

    // Step 2: predicted vectors and mean measured vectors (formula 7), then theta_i.
    ComponentValues values = componentValues(positions, table_directions, camera, &result);

    // Steps 3-5 per component; with the camera estimated from the same positions, each
    // statistic's influence values carry the estimate's part too (calibrationInfluence).
    std::optional<std::array<LsfeExtraInfluence, 3>> extra;
    if (result.calibration)
        extra = calibrationInfluence(positions, table_directions, mean_centroid_px, *result.calibration, surface);
    result.total = analyseLsfeComponent(std::move(values.total_arcsec), surface, options.confidence_level,
                                        extra ? &(*extra)[0] : nullptr);
    result.x = analyseLsfeComponent(std::move(values.x_arcsec), surface, options.confidence_level,
                                    extra ? &(*extra)[1] : nullptr);
    result.y = analyseLsfeComponent(std::move(values.y_arcsec), surface, options.confidence_level,
                                    extra ? &(*extra)[2] : nullptr);
    return result;
}

} // namespace starbench
