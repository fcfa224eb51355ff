#pragma once

#include <vector>

namespace starbench {

// The 1-D pixel-integrated Gaussian: the fraction of a unit Gaussian of width sigma_px
// centred at centre_px that falls into each pixel [p - 0.5, p + 0.5], p = first_px ...
// first_px + count - 1, with its derivatives by the centre and by sigma. A 2-D circular
// spot is separable: fraction(col, row) = fx(col) * fy(row). The Gaussian fit and the
// Cramer-Rao bound share it, so the bound describes exactly the model that is fitted.
struct PixelFractions1D {
    std::vector<double> fraction;
    std::vector<double> d_centre;  // d fraction / d centre_px
    std::vector<double> d_sigma;   // d fraction / d sigma_px
};

// Fills `out` (resized to count). Requires sigma_px > 0.
void pixelIntegratedGaussian(double centre_px, double sigma_px, int first_px, int count, PixelFractions1D &out);

// The fractions alone (no derivatives), with erf to 1.5e-7 absolute: for callers that
// only steer a small correction with the model (the IWC S-curve removal).
void pixelIntegratedFractions(double centre_px, double sigma_px, int first_px, int count, std::vector<double> &fraction);

} // namespace starbench
