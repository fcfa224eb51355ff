#include "ui/wizard/star_alignment.h"

#include "core/geometry/turntable_kinematics.h"

#include <cmath>

namespace starbench::ui {

double StarOffset::lengthPx() const
{
    return std::hypot(dx_px, dy_px);
}

StarOffset offsetFromPrincipalPoint(const CameraModel &camera, const Eigen::Vector2d &star_px)
{
    const Eigen::Vector2d offset = star_px - camera.principalPointPx();
    return {offset.x(), offset.y()};
}

hal::TurntablePosition centringTarget(const CameraModel &camera, const hal::TurntablePosition &current,
                                      const Eigen::Vector2d &star_px)
{
    const TableAngles seen = tableAnglesForDirection(camera.unproject(star_px));
    const TableAngles aim = tableAnglesForDirection(camera.unproject(camera.principalPointPx()));
    return {current.rotation_deg + (aim.rotation - seen.rotation).inDegrees(),
            current.tilt_deg + (aim.tilt - seen.tilt).inDegrees()};
}

} // namespace starbench::ui
