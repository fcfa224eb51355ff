#pragma once

#include "core/spots/image_view.h"

#include <optional>

namespace starbench {

// One measured star spot, in detector pixels (centre of the first pixel at (0, 0)).
struct SpotMeasurement {
    double x_px = 0.0;
    double y_px = 0.0;
    double energy_adu = 0.0;      // background-subtracted sum over the spot's pixels
    double peak_adu = 0.0;        // brightest pixel, background subtracted
    double background_adu = 0.0;  // per pixel, from the window's border
    double noise_adu = 0.0;       // per-pixel noise sigma, from the window's border
    double snr = 0.0;             // energy over its noise
    int pixel_count = 0;          // pixels above the threshold
    bool saturated = false;       // some spot pixel reached the saturation level
};

struct CogOptions {
    double threshold_sigma = 3.0;           // pixels above background + k * noise count
    std::uint16_t saturation_adu = 65535;   // this value or above flags the spot
    double min_snr = 5.0;                   // below this, what crossed the threshold is noise
};

// Thresholded centre of gravity of the spot in a window: the 8-connected pixels above
// background + k * noise around the brightest pixel. Background and noise come from the
// window's one-pixel border (median and MAD, so a spot touching the border does not
// pull them). Returns nothing when no pixel rises above the threshold, or when what
// does has an SNR below options.min_snr (noise peaks of an empty window).
// Throws std::invalid_argument for a window smaller than 3 x 3.
std::optional<SpotMeasurement> centroidThresholdedCog(const ImageView16 &window,
                                                      const CogOptions &options = {});

struct PixelLocation {
    int x = 0;  // detector column
    int y = 0;  // detector row
    std::uint16_t value = 0;
};

// The brightest pixel of the view, in detector coordinates (first one on ties).
// Throws std::invalid_argument for an empty view.
PixelLocation findBrightestPixel(const ImageView16 &image);

} // namespace starbench
