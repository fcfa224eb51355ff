#pragma once

#include "core/units/angle.h"

#include <Eigen/Core>

namespace starbench {

// Angles of the two-axis turntable that carries the sensor. The rotation axis is the
// sensor's Y axis and the tilt axis its X axis (method, "The unit under test and the
// bench"); at (0, 0) the collimated star lies along the boresight. Signs: a positive
// rotation moves the star towards +X (increasing column), a positive tilt towards +Y.
struct TableAngles {
    Angle rotation;
    Angle tilt;
};

// Direction of the collimated star in the sensor frame for the given table angles:
// (sin a cos b, sin b, cos a cos b) for rotation a, tilt b. The default
// TurntableKinematics gives the same numbers.
Eigen::Vector3d starDirectionInSensor(const TableAngles &angles);

// The table angles that put the star along `direction` (need not be normalised;
// its Z must be positive). Inverse of starDirectionInSensor.
TableAngles tableAnglesForDirection(const Eigen::Vector3d &direction);

enum class SensorAxis { kX, kY };

// Which stage carries which: the outer axis is fixed to the bench, the inner one rides
// on it (and carries the sensor). The default, rotation carried by tilt, is the
// method's table: d = R_y(a) R_x(-b) e_z.
enum class AxisOrder { kRotationCarriedByTilt, kTiltCarriedByRotation };

// How the turntable's axes sit relative to the sensor (docs/GEOMETRY.md has a sketch).
// An axis assigned to sensor Y moves the star along x, one assigned to X along y; a
// positive angle moves it towards + unless the axis is `reversed`.
struct TurntableConfig {
    AxisOrder order = AxisOrder::kRotationCarriedByTilt;
    SensorAxis rotation_axis = SensorAxis::kY;  // the tilt axis is the other one
    bool rotation_reversed = false;
    bool tilt_reversed = false;
    // Small rotation from the inner stage's frame to the sensor frame,
    // M = Rz(about_z) Ry(about_y) Rx(about_x); zero is a perfect mounting.
    double mounting_about_x_arcsec = 0.0;
    double mounting_about_y_arcsec = 0.0;
    double mounting_about_z_arcsec = 0.0;
    // The inner axis leans by this angle towards the outer axis's nominal sensor axis
    // (+X or +Y), so the two are not quite perpendicular.
    double axis_non_orthogonality_arcsec = 0.0;
};

// Two-axis turntable kinematics: table angles -> direction of the collimated star in
// the sensor frame, and back. The star is fixed in the lab along the boresight at
// (0, 0); d = M R(inner) R(outer) e_z with the stages' effective rotations of the star.
class TurntableKinematics {
public:
    // Throws std::invalid_argument naming the parameter when a misalignment is not
    // finite or not small (|angle| >= 5 deg).
    explicit TurntableKinematics(const TurntableConfig &config = {});

    const TurntableConfig &config() const { return config_; }

    Eigen::Vector3d starDirection(const TableAngles &angles) const;
    // The attitude of the sensor at these angles: the rotation from the lab frame (the
    // collimated star along its +Z) to the sensor frame, M R(inner) R(outer), so that
    // starDirection(angles) = attitude(angles) * e_z. A star fixed in the lab at direction
    // u is seen along attitude(angles) * u.
    Eigen::Matrix3d attitude(const TableAngles &angles) const;
    // d(direction) / d(rotation, tilt) in 1/rad; columns: rotation, tilt.
    Eigen::Matrix<double, 3, 2> directionJacobian(const TableAngles &angles) const;

    // The angles (each inside (-90, 90) deg) that put the star along `direction`. Closed
    // form for perpendicular axes; with a non-orthogonality, Gauss-Newton from the
    // closed form until the direction matches to 1e-15. Throws std::invalid_argument for
    // a direction behind the sensor or one the table cannot reach.
    TableAngles anglesForDirection(const Eigen::Vector3d &direction) const;

private:
    struct Stage {
        Eigen::Vector3d star_axis;  // axis of the star's effective rotation, sensor frame at (0, 0)
        double sign;                // +1 or -1 (reversed)
        bool is_rotation;
        SensorAxis sensor_axis;
    };
    double angleOf(const Stage &stage, const TableAngles &angles) const;
    TableAngles closedFormAngles(const Eigen::Vector3d &in_stage_frame) const;

    TurntableConfig config_;
    Eigen::Matrix3d mounting_;  // inner-stage frame -> sensor frame
    bool perfect_mounting_;
    Stage inner_;
    Stage outer_;
};

} // namespace starbench
