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
    std::vector<double> sigma_x_px; // sigma_i per position
    std::vector<double> sigma_y_px;
    double mean_sigma_x_px = 0.0; // sigma
    double mean_sigma_y_px = 0.0;
    AxisErrors three_sigma; // TE = IFOV * 3 sigma
    int position_count = 0;
    int min_samples_per_position = 0;

    // Degrees of freedom behind sigma: sum over positions of (K_i - 1), i.e. N x (K - 1)
    // for K samples everywhere. Each sigma_i is estimated about its own position's mean,
    // which costs one dof per position; the N positions are independent, and with the
    // same noise everywhere the mean of the sigma_i behaves like the pooled estimate with
    // that many dof. (If the noise varies over the field the interval is too narrow for
    // the field-wide spread; it only describes the sampling error of sigma.)
    double degrees_of_freedom = 0.0;
    AxisErrorFigures three_sigma_figures; // three_sigma with its chi-square interval
    int equivalent_star_count = 0;
    AxisErrorFigures equivalent_three_sigma; // formula 13: three_sigma / sqrt(N stars)
};

struct TemporalErrorOptions {
    double confidence_level = 0.95;
    int equivalent_star_count = 13; // the paper's static simulator and its formula 13
};

// Throws std::invalid_argument naming the position (and sample) when there are no
// positions, a position has fewer than two samples, or a sample is not finite; and for
// a confidence level outside (0, 1) or an equivalent star count below 1.
SingleStarTemporalError temporalErrorFromPositions(std::span<const std::vector<CentroidSample>> positions,
                                                   PixelScale scale,
                                                   const TemporalErrorOptions &options = {});

} // namespace starbench
