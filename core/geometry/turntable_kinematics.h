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
// (sin a cos b, sin b, cos a cos b) for rotation a, tilt b.
Eigen::Vector3d starDirectionInSensor(const TableAngles &angles);

// The table angles that put the star along `direction` (need not be normalised;
// its Z must be positive). Inverse of starDirectionInSensor.
TableAngles tableAnglesForDirection(const Eigen::Vector3d &direction);

} // namespace starbench
