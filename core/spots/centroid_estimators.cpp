#include "core/spots/centroid_estimators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {

std::string_view estimatorName(CentroidEstimator estimator)
{
    switch (estimator) {
    case CentroidEstimator::ThresholdedCog:
        return "cog";
    case CentroidEstimator::SquaredCog:
        return "cog2";
    case CentroidEstimator::IterativeWeightedCog:
        return "iwc";
    case CentroidEstimator::GaussianFit:
        return "gauss";
    }
    throw std::invalid_argument("unknown centroid estimator value "
                                + std::to_string(static_cast<int>(estimator)));
}

CentroidEstimator parseEstimator(std::string_view name)
{
    for (const auto e : {CentroidEstimator::ThresholdedCog, CentroidEstimator::SquaredCog,
                         CentroidEstimator::IterativeWeightedCog, CentroidEstimator::GaussianFit})
        if (estimatorName(e) == name)
            return e;
    throw std::invalid_argument("unknown centroid estimator \"" + std::string(name)
                                + "\" (expected cog, cog2, iwc or gauss)");
}

void validateEstimatorOptions(const EstimatorOptions &o)
{
    auto positive = [](double v, const char *name) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw std::invalid_argument(std::string("centroid option ") + name + " must be a positive number, got "
                                        + std::to_string(v));
    };
    positive(o.threshold_sigma, "threshold_sigma");
    positive(o.gain_e_per_adu, "gain_e_per_adu");
    if (!(o.iwc_weight_factor >= 0.0) || !std::isfinite(o.iwc_weight_factor))
        throw std::invalid_argument("centroid option iwc_weight_factor must be >= 0 (0 = automatic), got "
                                    + std::to_string(o.iwc_weight_factor));
    positive(o.tolerance_px, "tolerance_px");
    positive(o.fit_min_psf_sigma_px, "fit_min_psf_sigma_px");
    if (!(o.psf_sigma_px >= 0.0) || !std::isfinite(o.psf_sigma_px))
        throw std::invalid_argument("centroid option psf_sigma_px must be >= 0 (0 = estimate), got "
                                    + std::to_string(o.psf_sigma_px));
    if (std::isnan(o.min_snr))
        throw std::invalid_argument("centroid option min_snr must not be NaN");
    if (o.max_iterations < 1)
        throw std::invalid_argument("centroid option max_iterations must be at least 1, got "
                                    + std::to_string(o.max_iterations));
}

CogOptions cogOptionsOf(const EstimatorOptions &options)
{
    CogOptions cog;
    cog.threshold_sigma = options.threshold_sigma;
    cog.saturation_adu = options.saturation_adu;
    cog.min_snr = options.min_snr;
    cog.gain_e_per_adu = options.gain_e_per_adu;
    return cog;
}

double psfSigmaFromMoments(const ImageView16 &window, const ThresholdedSpot &spot)
{
    const double cx = spot.cog.x_px - window.origin_x;
    const double cy = spot.cog.y_px - window.origin_y;
    double m2 = 0.0;
    for (const int index : spot.pixel_indices) {
        const int c = index % window.width;
        const int r = index / window.width;
        const double signal = window.at(c, r) - spot.cog.background_adu;
        m2 += signal * ((c - cx) * (c - cx) + (r - cy) * (r - cy));
    }
    // Per-axis second moment of the sampled spot is sigma^2 + 1/12 (pixel width).
    const double per_axis = 0.5 * m2 / spot.cog.energy_adu - 1.0 / 12.0;
    return std::max(std::sqrt(std::max(per_axis, 0.0)), 0.3);
}

std::optional<SpotMeasurement> centroidSquaredCog(const ImageView16 &window, const EstimatorOptions &options)
{
    validateEstimatorOptions(options);
    const auto found = findThresholdedSpot(window, cogOptionsOf(options));
    if (!found)
        return std::nullopt;
    SpotMeasurement spot = found->cog;
    const double background = spot.background_adu;
    double sum_w = 0.0;
    double sum_x = 0.0;
    double sum_y = 0.0;
    for (const int index : found->pixel_indices) {
        const double s = window.at(index % window.width, index / window.width) - background;
        sum_w += s * s;
        sum_x += s * s * (index % window.width);
        sum_y += s * s * (index / window.width);
    }
    const double cx = sum_x / sum_w;
    const double cy = sum_y / sum_w;
    // d x / d I_k = 2 s_k (x_k - x) / sum s^2.
    double var_x = 0.0;
    double var_y = 0.0;
    for (const int index : found->pixel_indices) {
        const double s = window.at(index % window.width, index / window.width) - background;
        const double var = spot.noise_adu * spot.noise_adu + std::max(s, 0.0) / options.gain_e_per_adu;
        const double dx = index % window.width - cx;
        const double dy = index / window.width - cy;
        var_x += 4.0 * s * s * dx * dx * var;
        var_y += 4.0 * s * s * dy * dy * var;
    }
    spot.x_px = window.origin_x + cx;
    spot.y_px = window.origin_y + cy;
    spot.sigma_x_px = std::sqrt(var_x) / sum_w;
    spot.sigma_y_px = std::sqrt(var_y) / sum_w;
    return spot;
}

std::optional<SpotMeasurement> centroidWindow(const ImageView16 &window, CentroidEstimator estimator,
                                              const EstimatorOptions &options)
{
    switch (estimator) {
    case CentroidEstimator::ThresholdedCog:
        validateEstimatorOptions(options);
        return centroidThresholdedCog(window, cogOptionsOf(options));
    case CentroidEstimator::SquaredCog:
        return centroidSquaredCog(window, options);
    case CentroidEstimator::IterativeWeightedCog:
        return centroidIterativeWeightedCog(window, options);
    case CentroidEstimator::GaussianFit:
        return centroidGaussianFit(window, options);
    }
    throw std::invalid_argument("unknown centroid estimator value "
                                + std::to_string(static_cast<int>(estimator)));
}

} // namespace starbench
