#include "core/plan/plan_geometry.h"

#include "core/geometry/turntable_kinematics.h"

namespace starbench {

PlanGeometry::PlanGeometry(const PlanInstrument &instrument)
    : camera_(CameraModel::fromFieldOfView(Angle::degrees(instrument.field_of_view_deg), instrument.width_px,
                                           instrument.height_px))
{
}

hal::TurntablePosition PlanGeometry::targetForPixel(const SpotPixel &pixel) const
{
    const TableAngles angles = tableAnglesForDirection(camera_.unproject({pixel.x_px, pixel.y_px}));
    return {angles.rotation.inDegrees(), angles.tilt.inDegrees()};
}

std::optional<SpotPixel> PlanGeometry::pixelForTarget(const hal::TurntablePosition &target) const
{
    const auto pixel = camera_.project(
        starDirectionInSensor({Angle::degrees(target.rotation_deg), Angle::degrees(target.tilt_deg)}));
    if (!pixel)
        return std::nullopt;
    return SpotPixel{pixel->x(), pixel->y()};
}

bool PlanGeometry::isOnDetector(const SpotPixel &pixel) const
{
    return camera_.isOnDetector({pixel.x_px, pixel.y_px});
}

double PlanGeometry::pixelAngleArcsec() const
{
    return camera_.pixelScale().pixelAngle().inArcseconds();
}

PixelBox PlanGeometry::region(double fraction) const
{
    return centralRegion(camera_.widthPx(), camera_.heightPx(), fraction);
}

PlanStep PlanGeometry::starStep(const SpotPixel &pixel, int captures) const
{
    PlanStep step;
    step.kind = StepKind::StarCaptures;
    step.target = targetForPixel(pixel);
    step.expected_x_px = pixel.x_px;
    step.expected_y_px = pixel.y_px;
    step.captures = captures;
    return step;
}

} // namespace starbench
