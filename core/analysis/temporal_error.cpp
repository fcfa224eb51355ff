#include "core/analysis/temporal_error.h"
#include "core/analysis/sample_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

// E[s] = c4(K) sigma for K normal samples.
double c4(std::size_t k)
{
    const double n = static_cast<double>(k);
    return std::sqrt(2.0 / (n - 1.0)) * std::exp(std::lgamma(0.5 * n) - std::lgamma(0.5 * (n - 1.0)));
}

// The random-effects figure of one axis (see SingleStarTemporalError::three_sigma_figures).
ErrorFigure betweenPositionFigure(const std::vector<double> &sigma_px, const std::vector<double> &c4_k,
                                  double sampling_dof, PixelScale scale, double level, double &between_sd_px)
{
    const std::size_t n = sigma_px.size();
    const auto count = static_cast<double>(n);
    double mean_px = 0.0, corrected_mean_px = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mean_px += sigma_px[i] / count;
        corrected_mean_px += sigma_px[i] / c4_k[i] / count;
    }
    // Var of the mean from sampling alone: sigma^2 / (2 sum (K_i - 1)).
    double variance_px2 = corrected_mean_px * corrected_mean_px / (2.0 * sampling_dof);
    between_sd_px = 0.0;
    if (n >= 2) {
        double sum_sq = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double d = sigma_px[i] / c4_k[i] - corrected_mean_px;
            sum_sq += d * d;
        }
        between_sd_px = std::sqrt(sum_sq / (count - 1.0));
        const double p = 0.5 * (1.0 + level);
        const double t_over_z = studentTQuantile(p, count - 1.0) / normalQuantile(p);
        variance_px2 = std::max(variance_px2, between_sd_px * between_sd_px / count * t_over_z * t_over_z);
    }
    // The dof of a chi-square sigma with this relative spread: Var(s) = s^2 / (2 nu).
    const double dof = variance_px2 > 0.0 ? std::max(1.0, corrected_mean_px * corrected_mean_px / (2.0 * variance_px2))
                                          : sampling_dof;
    ErrorFigure figure;
    figure.three_sigma = scale.toAngle(3.0 * mean_px);
    figure.degrees_of_freedom = dof;
    figure.interval_arcsec =
        sigmaConfidenceInterval(scale.toAngle(3.0 * corrected_mean_px).inArcseconds(), dof, level);
    return figure;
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
    std::vector<double> c4_k(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
        c4_k[i] = c4(positions[i].size());
    result.three_sigma_figures = {
        betweenPositionFigure(result.sigma_x_px, c4_k, result.degrees_of_freedom, scale, options.confidence_level,
                              result.between_position_sd_x_px),
        betweenPositionFigure(result.sigma_y_px, c4_k, result.degrees_of_freedom, scale, options.confidence_level,
                              result.between_position_sd_y_px)};
    result.equivalent_star_count = options.equivalent_star_count;
    result.equivalent_three_sigma =
        scaleToStarCount(result.three_sigma_figures, options.equivalent_star_count);
    return result;
}

} // namespace starbench
