#pragma once

#include <cstdint>

namespace starbench {

// Conditions found while measuring a spot; a spot may carry several (bitwise OR).
enum SpotFlag : std::uint32_t {
    kSpotSaturated = 1u << 0,    // some spot pixel reached the saturation level
    kSpotHotPixel = 1u << 1,     // a hot pixel in the window was replaced before centroiding
    kSpotTouchesEdge = 1u << 2,  // the spot reaches the window border, or the window the frame edge
    kSpotBadPixel = 1u << 3,     // a masked bad pixel in the window was replaced before centroiding
};

// One measured star spot, in detector pixels (centre of the first pixel at (0, 0)).
struct SpotMeasurement {
    double x_px = 0.0;
    double y_px = 0.0;
    double energy_adu = 0.0;      // background-subtracted sum (the estimator's flux estimate)
    double peak_adu = 0.0;        // brightest pixel, background subtracted
    double background_adu = 0.0;  // per pixel, from the window's border (or the fit)
    double noise_adu = 0.0;       // per-pixel noise sigma, from the window's border
    double snr = 0.0;             // energy over its noise
    int pixel_count = 0;          // pixels above the threshold
    bool saturated = false;       // some spot pixel reached the saturation level
    double sigma_x_px = 0.0;      // 1-sigma uncertainty of x_px, propagated from the pixel noise
    double sigma_y_px = 0.0;      // 1-sigma uncertainty of y_px
    double psf_sigma_px = 0.0;    // Gaussian width of the spot (estimated or fitted; 0 if unknown)
    int iterations = 0;           // iterations the estimator used (0 for the closed-form ones)
    std::uint32_t flags = 0;      // SpotFlag bits
};

} // namespace starbench
