#include "core/analysis/temporal_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

// Two-pass standard deviation with n - 1: stable for centroids near 2000 px that vary
// by thousandths of a pixel.
double sampleStdDev(const std::vector<CentroidSample> &samples, double CentroidSample::*axis)
{
    double mean = 0.0;
    for (const auto &s : samples)
        mean += s.*axis;
    mean /= static_cast<double>(samples.size());
    double sum_sq = 0.0;
    for (const auto &s : samples) {
        const double d = s.*axis - mean;
        sum_sq += d * d;
    }
    return std::sqrt(sum_sq / static_cast<double>(samples.size() - 1));
}

} // namespace

SingleStarTemporalError temporalErrorFromPositions(std::span<const std::vector<CentroidSample>> positions,
                                                   PixelScale scale, const TemporalErrorOptions &options)
{
    if (positions.empty())
        throw std::invalid_argument("temporal error needs at least one position, got none");
    if (!(options.confidence_level > 0.0 && options.confidence_level < 1.0))
        throw std::invalid_argument("temporal error: confidence level must lie in (0, 1), got " +
                                    std::to_string(options.confidence_level));
    if (options.equivalent_star_count < 1)
        throw std::invalid_argument("temporal error: equivalent star count must be at least 1, got " +
                                    std::to_string(options.equivalent_star_count));

    SingleStarTemporalError result;
    result.position_count = static_cast<int>(positions.size());
    result.min_samples_per_position = static_cast<int>(positions.front().size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const auto &samples = positions[i];
        if (samples.size() < 2)
            throw std::invalid_argument("position " + std::to_string(i) + " has " +
                                        std::to_string(samples.size()) +
                                        " samples; temporal error needs at least 2");
        for (std::size_t j = 0; j < samples.size(); ++j) {
            if (!std::isfinite(samples[j].x_px) || !std::isfinite(samples[j].y_px))
                throw std::invalid_argument("position " + std::to_string(i) + ", sample " +
                                            std::to_string(j) + " is not a finite centroid");
        }
        result.min_samples_per_position =
            std::min(result.min_samples_per_position, static_cast<int>(samples.size()));
        result.sigma_x_px.push_back(sampleStdDev(samples, &CentroidSample::x_px));
        result.sigma_y_px.push_back(sampleStdDev(samples, &CentroidSample::y_px));
        result.degrees_of_freedom += static_cast<double>(samples.size() - 1);
    }
    const auto n = static_cast<double>(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        result.mean_sigma_x_px += result.sigma_x_px[i] / n;
        result.mean_sigma_y_px += result.sigma_y_px[i] / n;
    }
    result.three_sigma = {scale.toAngle(3.0 * result.mean_sigma_x_px),
                          scale.toAngle(3.0 * result.mean_sigma_y_px)};
    result.three_sigma_figures = {
        makeErrorFigure(result.three_sigma.x, result.degrees_of_freedom, options.confidence_level),
        makeErrorFigure(result.three_sigma.y, result.degrees_of_freedom, options.confidence_level)};
    result.equivalent_star_count = options.equivalent_star_count;
    result.equivalent_three_sigma =
        scaleToStarCount(result.three_sigma_figures, options.equivalent_star_count);
    return result;
}

} // namespace starbench
