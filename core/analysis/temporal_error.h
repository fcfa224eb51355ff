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

    // Degrees of freedom of the sampling alone: sum over positions of (K_i - 1), i.e.
    // N x (K - 1) for K samples everywhere (each sigma_i is taken about its own position's
    // mean, one dof per position).
    double degrees_of_freedom = 0.0;
    // Spread of the sigma_i between positions (standard deviation over the N positions,
    // each sigma_i divided by c4(K_i) so that it is unbiased for its position's sigma).
    double between_position_sd_x_px = 0.0;
    double between_position_sd_y_px = 0.0;
    // three_sigma with its between-position (random-effects) interval: sigma varies over
    // the field, and the N positions are a sample of it, so the interval is that of the
    // field's mean sigma, from the spread of the sigma_i between positions (Student's t
    // with N - 1 dof), never narrower than the sampling alone allows. Its dof is the
    // chi-square equivalent of that spread (equivalentDegreesOfFreedom), which the
    // combination (formula 14) uses. See docs/METHOD-NOTES.md.
    AxisErrorFigures three_sigma_figures;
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
