#include "core/units/pixel_scale.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

PixelScale PixelScale::fromFieldOfView(Angle field_of_view, int pixel_count)
{
    const double fov_deg = field_of_view.inDegrees();
    if (!(fov_deg > 0.0 && fov_deg < 180.0))
        throw std::invalid_argument("field of view must be between 0 and 180 deg, got "
                                    + std::to_string(fov_deg) + " deg");
    if (pixel_count <= 0)
        throw std::invalid_argument("pixel count must be positive, got "
                                    + std::to_string(pixel_count));
    return PixelScale(field_of_view / pixel_count);
}

PixelScale PixelScale::fromPixelAngle(Angle pixel_angle)
{
    const double arcsec = pixel_angle.inArcseconds();
    if (!(arcsec > 0.0 && std::isfinite(arcsec)))
        throw std::invalid_argument("pixel angle must be positive and finite, got "
                                    + std::to_string(arcsec) + " arcsec");
    return PixelScale(pixel_angle);
}

} // namespace starbench
