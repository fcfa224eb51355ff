#include "core/geometry/turntable_kinematics.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

Eigen::Vector3d starDirectionInSensor(const TableAngles &angles)
{
    const double a = angles.rotation.inRadians();
    const double b = angles.tilt.inRadians();
    return {std::sin(a) * std::cos(b), std::sin(b), std::cos(a) * std::cos(b)};
}

TableAngles tableAnglesForDirection(const Eigen::Vector3d &direction)
{
    if (!(direction.z() > 0.0))
        throw std::invalid_argument("a star direction must lie in front of the sensor (z > 0)");
    const Eigen::Vector3d d = direction.normalized();
    return {Angle::radians(std::atan2(d.x(), d.z())), Angle::radians(std::asin(d.y()))};
}

namespace {

constexpr double kMaxMisalignmentArcsec = 5.0 * 3600.0;

void requireSmall(double value_arcsec, const char *name)
{
    if (!std::isfinite(value_arcsec) || !(std::fabs(value_arcsec) < kMaxMisalignmentArcsec))
        throw std::invalid_argument(std::string(name) + " must be finite and below 5 deg (18000 arcsec), got "
                                    + std::to_string(value_arcsec));
}

// Rotation by `angle_rad` about the unit `axis`. Coordinate axes get the elementary
// matrix, whose zeros keep the default configuration bit-identical to
// starDirectionInSensor; Rodrigues' formula would not.
Eigen::Matrix3d rotationAbout(const Eigen::Vector3d &axis, double angle_rad)
{
    const bool along_x = axis.y() == 0.0 && axis.z() == 0.0 && std::fabs(axis.x()) == 1.0;
    const bool along_y = axis.x() == 0.0 && axis.z() == 0.0 && std::fabs(axis.y()) == 1.0;
    if (!along_x && !along_y)
        return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
    const double angle = along_x ? axis.x() * angle_rad : axis.y() * angle_rad;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    Eigen::Matrix3d r;
    if (along_x)
        r << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
    else
        r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
    return r;
}

// The star's effective rotation axis for a stage on a sensor axis: a positive angle
// about +Y swings e_z towards +x; about -X it swings e_z towards +y.
Eigen::Vector3d starAxisFor(SensorAxis axis)
{
    return axis == SensorAxis::kY ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(-1.0, 0.0, 0.0);
}

Eigen::Vector3d nominalAxis(SensorAxis axis)
{
    return axis == SensorAxis::kY ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
}

} // namespace

TurntableKinematics::TurntableKinematics(const TurntableConfig &config) : config_(config)
{
    requireSmall(config.mounting_about_x_arcsec, "mounting_about_x_arcsec");
    requireSmall(config.mounting_about_y_arcsec, "mounting_about_y_arcsec");
    requireSmall(config.mounting_about_z_arcsec, "mounting_about_z_arcsec");
    requireSmall(config.axis_non_orthogonality_arcsec, "axis_non_orthogonality_arcsec");

    const double to_rad = Angle::kRadPerArcsec;
    mounting_ = rotationAbout(Eigen::Vector3d::UnitZ(), config.mounting_about_z_arcsec * to_rad)
                * rotationAbout(Eigen::Vector3d::UnitY(), config.mounting_about_y_arcsec * to_rad)
                * rotationAbout(Eigen::Vector3d::UnitX(), config.mounting_about_x_arcsec * to_rad);
    perfect_mounting_ = config.mounting_about_x_arcsec == 0.0 && config.mounting_about_y_arcsec == 0.0
                        && config.mounting_about_z_arcsec == 0.0;

    const SensorAxis tilt_axis = config.rotation_axis == SensorAxis::kY ? SensorAxis::kX : SensorAxis::kY;
    const Stage rotation{starAxisFor(config.rotation_axis), config.rotation_reversed ? -1.0 : 1.0, true,
                         config.rotation_axis};
    const Stage tilt{starAxisFor(tilt_axis), config.tilt_reversed ? -1.0 : 1.0, false, tilt_axis};
    const bool rotation_inner = config.order == AxisOrder::kRotationCarriedByTilt;
    inner_ = rotation_inner ? rotation : tilt;
    outer_ = rotation_inner ? tilt : rotation;
    if (config.axis_non_orthogonality_arcsec != 0.0) {
        const double lean = config.axis_non_orthogonality_arcsec * to_rad;
        inner_.star_axis = (std::cos(lean) * inner_.star_axis + std::sin(lean) * nominalAxis(outer_.sensor_axis))
                               .normalized();
    }
}

double TurntableKinematics::angleOf(const Stage &stage, const TableAngles &angles) const
{
    return stage.sign * (stage.is_rotation ? angles.rotation : angles.tilt).inRadians();
}

Eigen::Vector3d TurntableKinematics::starDirection(const TableAngles &angles) const
{
    const Eigen::Vector3d in_stage = rotationAbout(inner_.star_axis, angleOf(inner_, angles))
                                     * (rotationAbout(outer_.star_axis, angleOf(outer_, angles))
                                        * Eigen::Vector3d::UnitZ());
    return perfect_mounting_ ? in_stage : Eigen::Vector3d(mounting_ * in_stage);
}

Eigen::Matrix3d TurntableKinematics::attitude(const TableAngles &angles) const
{
    const Eigen::Matrix3d stages =
        rotationAbout(inner_.star_axis, angleOf(inner_, angles)) * rotationAbout(outer_.star_axis, angleOf(outer_, angles));
    return perfect_mounting_ ? stages : Eigen::Matrix3d(mounting_ * stages);
}

Eigen::Matrix<double, 3, 2> TurntableKinematics::directionJacobian(const TableAngles &angles) const
{
    const Eigen::Matrix3d r_inner = rotationAbout(inner_.star_axis, angleOf(inner_, angles));
    const Eigen::Vector3d after_outer = rotationAbout(outer_.star_axis, angleOf(outer_, angles))
                                        * Eigen::Vector3d::UnitZ();
    // d/dphi R(u, phi) w = u x (R(u, phi) w).
    const Eigen::Vector3d d_inner = mounting_ * (inner_.sign * inner_.star_axis.cross(r_inner * after_outer));
    const Eigen::Vector3d d_outer = mounting_ * (r_inner * (outer_.sign * outer_.star_axis.cross(after_outer)));
    Eigen::Matrix<double, 3, 2> j;
    j.col(inner_.is_rotation ? 0 : 1) = d_inner;
    j.col(outer_.is_rotation ? 0 : 1) = d_outer;
    return j;
}

TableAngles TurntableKinematics::closedFormAngles(const Eigen::Vector3d &v) const
{
    // Perpendicular axes: inner on Y gives v = (cos po sin pi, sin po, cos po cos pi);
    // inner on X gives v = (sin po, cos po sin pi, cos po cos pi).
    const bool inner_on_y = inner_.sensor_axis == SensorAxis::kY;
    const double outer_phi = std::asin(std::clamp(inner_on_y ? v.y() : v.x(), -1.0, 1.0));
    const double inner_phi = std::atan2(inner_on_y ? v.x() : v.y(), v.z());
    TableAngles angles;
    (inner_.is_rotation ? angles.rotation : angles.tilt) = Angle::radians(inner_.sign * inner_phi);
    (outer_.is_rotation ? angles.rotation : angles.tilt) = Angle::radians(outer_.sign * outer_phi);
    return angles;
}

TableAngles TurntableKinematics::anglesForDirection(const Eigen::Vector3d &direction) const
{
    if (!direction.allFinite() || direction.norm() == 0.0)
        throw std::invalid_argument("a star direction must be a finite, non-zero vector");
    const Eigen::Vector3d target = direction.normalized();
    const Eigen::Vector3d in_stage = perfect_mounting_ ? target : Eigen::Vector3d(mounting_.transpose() * target);
    if (!(in_stage.z() > 0.0))
        throw std::invalid_argument("a star direction must lie in front of the sensor (z > 0)");
    TableAngles angles = closedFormAngles(in_stage);
    if (config_.axis_non_orthogonality_arcsec == 0.0)
        return angles;

    constexpr int kMaxIterations = 30;
    for (int i = 0; i < kMaxIterations; ++i) {
        const Eigen::Vector3d residual = target - starDirection(angles);
        if (residual.norm() < 1e-15)
            return angles;
        const Eigen::Matrix<double, 3, 2> j = directionJacobian(angles);
        const Eigen::Vector2d step = (j.transpose() * j).inverse() * (j.transpose() * residual);
        angles.rotation += Angle::radians(step.x());
        angles.tilt += Angle::radians(step.y());
        if (step.norm() < 1e-16)
            break;
    }
    if ((target - starDirection(angles)).norm() < 1e-13)
        return angles;
    throw std::invalid_argument("the turntable cannot put the star along the requested direction");
}

} // namespace starbench
