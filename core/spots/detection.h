#pragma once

#include "core/spots/centroid_estimators.h"
#include "core/spots/image_view.h"
#include "core/spots/spot_measurement.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace starbench {

// How detectSpots finds and measures stars in a full frame.
struct DetectionOptions {
    double threshold_sigma = 5.0;          // candidate pixels: above background + k * noise
    int min_area_px = 3;                   // smaller components are hot pixels or noise
    int max_area_px = 2500;                // larger ones are not stars (stray light, blobs)
    std::uint16_t saturation_adu = 65535;  // a raw pixel at or above this flags the spot
    int window_px = 15;                    // centroid window, centred on the component's peak
    CentroidEstimator estimator = CentroidEstimator::IterativeWeightedCog;
    EstimatorOptions estimator_options;
    const std::uint8_t *bad_pixel_mask = nullptr;  // frame-sized, row major, nonzero = bad
    std::size_t bad_pixel_mask_size_px = 0;        // must be width * height when a mask is given
    const ImageView16 *dark_frame = nullptr;       // same size as the frame; subtracted first
    double hot_pixel_contrast = 30.0;      // a pixel this many times its brightest 4-neighbour is hot
    int background_sample_step_px = 16;    // background from every n-th pixel of every n-th row
    double duplicate_distance_px = 2.0;    // a spot this close to a brighter one is the same star
};

// What detectSpots found, with the intermediates a report or a plot needs.
struct DetectionResult {
    double background_adu = 0;   // median of the (dark-subtracted) sparse sample
    double noise_adu = 0;        // robust sigma of that sample (16-84 % quantile half-width)
    std::vector<SpotMeasurement> spots;  // brightest first, detector coordinates
    int rejected_components = 0; // too small, too large, no spot in the window, or duplicates
    double threshold_adu = 0;    // background + threshold_sigma * noise
    int candidate_pixels = 0;    // pixels above the threshold
    int components = 0;          // 8-connected components of candidate pixels
};

// Finds the stars of a full frame (8- to 16-bit values in uint16) and centroids each.
// One pass over the 16-bit data: the background and noise come from a sparse sample,
// candidate pixels from a vectorisable compare against the threshold, 8-connected
// components (run-length labelling) only where candidates are, then a window per
// component with dark subtraction, bad-pixel and hot-pixel repair, and the estimator.
// The background is one level for the frame (each window still subtracts its own).
// Throws std::invalid_argument for an empty frame, a frame smaller than the window,
// NaN or impossible options, or a mask or dark frame of the wrong size.
DetectionResult detectSpots(const ImageView16 &frame, const DetectionOptions &options = {});

} // namespace starbench
