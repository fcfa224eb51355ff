#pragma once

#include "core/analysis/error_budget.h"
#include "core/units/pixel_scale.h"

#include <span>
#include <vector>

namespace starbench {

struct CentroidSample {
    double x_px = 0.0;
    double y_px = 0.0;
};

// Temporal error from the single-star centroid method (method section 1.2): at each of
// N positions, sigma_i is the standard deviation of that position's centroids about
// their mean (n - 1 in the denominator), sigma is the mean of the sigma_i, and
// TE = IFOV * 3 sigma per axis.
struct SingleStarTemporalError {
    std::vector<double> sigma_x_px;  // sigma_i per position
    std::vector<double> sigma_y_px;
    double mean_sigma_x_px = 0.0;    // sigma
    double mean_sigma_y_px = 0.0;
    AxisErrors three_sigma;          // TE = IFOV * 3 sigma
    int position_count = 0;
    int min_samples_per_position = 0;
};

// Throws std::invalid_argument naming the position (and sample) when there are no
// positions, a position has fewer than two samples, or a sample is not finite.
SingleStarTemporalError temporalErrorFromPositions(
    std::span<const std::vector<CentroidSample>> positions, PixelScale scale);

} // namespace starbench
