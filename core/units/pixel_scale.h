#pragma once

#include "core/units/angle.h"

namespace starbench {

// The angle one detector pixel subtends (IFOV), the factor of every "pixel -> arcsec"
// conversion of the method. Built from the field of view over the pixel count, as the
// method's formulas use it (20 deg / 2048 px = 35.156"), or given directly (the paper's
// rounded 35.2").
class PixelScale {
public:
    // Throws std::invalid_argument when the field of view is not in (0, 180) deg or
    // the pixel count is not positive.
    static PixelScale fromFieldOfView(Angle field_of_view, int pixel_count);
    static PixelScale fromPixelAngle(Angle pixel_angle);

    Angle pixelAngle() const { return pixel_angle_; }
    Angle toAngle(double pixels) const { return pixel_angle_ * pixels; }
    double toPixels(Angle angle) const { return angle / pixel_angle_; }

private:
    explicit PixelScale(Angle pixel_angle) : pixel_angle_(pixel_angle) {}
    Angle pixel_angle_;
};

} // namespace starbench
