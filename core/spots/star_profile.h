#pragma once

#include "core/spots/image_view.h"

#include <vector>

namespace starbench {

// The size of a star image, as the focusing tools report it (PHD2's star profile, the
// Ekos focus module), measured on a window around the star with its background known.
//   FWHM: the full width at half the peak (above the background) of the row and of the
//         column through the centroid, each between the two half-maximum crossings found
//         by linear interpolation between pixel centres.
//   HFD:  the diameter of the circle about the centroid that holds half of the
//         background-subtracted flux of the window; each pixel is split into 4 x 4
//         sub-pixels at their own distance, and the enclosed-flux curve is interpolated.
// For a circular Gaussian of width sigma both are 2 sqrt(2 ln 2) sigma = 2.3548 sigma:
// the enclosed fraction is 1 - exp(-r^2 / 2 sigma^2), a half at r = sigma sqrt(2 ln 2).
struct StarProfileMetrics {
    bool valid = false;      // false when the window holds no star above the background
    double peak_adu = 0.0;   // brightest pixel above the background
    double fwhm_x_px = 0.0;  // along the row through the centroid
    double fwhm_y_px = 0.0;  // along the column
    double fwhm_px = 0.0;    // the mean of the two
    double hfd_px = 0.0;
};

// Half-maximum width of one profile (background already subtracted); values[i] is the
// pixel whose centre is at i. 0 when the profile never falls to half its peak on a side.
double fullWidthAtHalfMaximum(const std::vector<double> &values);

// `window` in detector coordinates, the centroid (x_px, y_px) inside it.
StarProfileMetrics measureStarProfile(const ImageView16 &window, double x_px, double y_px, double background_adu);

} // namespace starbench
