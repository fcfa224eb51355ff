#pragma once

#include "core/geometry/camera_model.h"
#include "core/plan/plan.h"
#include "core/plan/sampling.h"

#include <optional>

namespace starbench {

// Pixel <-> table angles for a plan, through the nominal camera of the instrument
// (CameraModel::fromFieldOfView, no distortion) and the ideal turntable
// (tableAnglesForDirection): the same conversion the measurement runs use.
class PlanGeometry {
public:
    // Throws std::invalid_argument for a detector size or field of view out of range.
    explicit PlanGeometry(const PlanInstrument &instrument);

    // The table angles that put the star on `pixel`.
    hal::TurntablePosition targetForPixel(const SpotPixel &pixel) const;
    // Where the star lands for the table angles; nothing when it is behind the sensor.
    std::optional<SpotPixel> pixelForTarget(const hal::TurntablePosition &target) const;
    bool isOnDetector(const SpotPixel &pixel) const;
    // The method's pixel angle (IFOV = FOV / width).
    double pixelAngleArcsec() const;
    PixelBox region(double fraction) const;

    // A StarCaptures step (index and part left for the caller) at `pixel`.
    PlanStep starStep(const SpotPixel &pixel, int captures) const;

private:
    CameraModel camera_;
};

} // namespace starbench
