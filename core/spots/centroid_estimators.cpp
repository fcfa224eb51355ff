#include "core/spots/centroid_estimators.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

namespace starbench {

std::string_view estimatorName(CentroidEstimator estimator)
{
    return kCentroidEstimatorNames.name(estimator);
}

CentroidEstimator parseEstimator(std::string_view name)
{
    return kCentroidEstimatorNames.parse(name, "centroid estimator");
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

// The weight factor (weight sigma / PSF sigma) in {1.2, 1.4, 1.6, 1.8, 2.0, 2.3} that
// minimises the predicted variance of x: a narrow weight suits a background-limited
// spot, a wide one a photon-limited one (the unweighted CoG is efficient there). The
// variance of the fixed point is sum w^2 dx^2 var / (sum w s (1 - dx^2 / sw^2))^2 with
// var = noise^2 + N f / gain; for a Gaussian image of variance si^2 = sigma^2 + 1/12
// every sum is a Gaussian integral, with u = si^2 sw^2 / (si^2 + sw^2) and
// v = si^2 sw^2 / (2 si^2 + sw^2):
//     var = (noise^2 pi sw^4 / 2 + (N / gain) v^2 / si^2) / (N (u / si^2) sw^2 / (si^2 + sw^2))^2.
// (Within a few per cent of the sampled sums for weights above 0.7 px, and only the
// ranking matters.)
double iwcWeightFactorFor(double sigma_px, double flux_adu, double noise_adu, double gain)
{
    auto require = [](bool ok, const char *name, double value) {
        if (!ok)
            throw std::invalid_argument(std::string("IWC weight choice: ") + name + " must be "
                                        + (std::string(name) == "noise_adu" ? "a number >= 0" : "a positive number")
                                        + ", got " + std::to_string(value));
    };
    require(sigma_px > 0.0 && std::isfinite(sigma_px), "psf_sigma_px", sigma_px);
    require(flux_adu > 0.0 && std::isfinite(flux_adu), "flux_adu", flux_adu);
    require(noise_adu >= 0.0 && std::isfinite(noise_adu), "noise_adu", noise_adu);
    require(gain > 0.0 && std::isfinite(gain), "gain_e_per_adu", gain);
    const double si2 = sigma_px * sigma_px + 1.0 / 12.0;
    const double background_term = noise_adu * noise_adu * std::numbers::pi / 2.0;
    double best_factor = 1.5;
    double best_variance = 0.0;
    for (const double factor : {1.2, 1.4, 1.6, 1.8, 2.0, 2.3}) {
        const double sw2 = factor * factor * sigma_px * sigma_px;
        const double u = si2 * sw2 / (si2 + sw2);
        // Skip weights whose product with the spot is narrower than 0.55 px: their
        // sampling S-curve grows steeply and its correction would hinge on sigma.
        if (factor < 2.3 && u < 0.55 * 0.55)
            continue;
        const double v = si2 * sw2 / (2.0 * si2 + sw2);
        const double numerator = background_term * sw2 * sw2 + flux_adu / gain * v * v / si2;
        const double denominator = flux_adu * (u / si2) * sw2 / (si2 + sw2);
        const double variance = numerator / (denominator * denominator);
        if (best_variance == 0.0 || variance < best_variance) {
            best_variance = variance;
            best_factor = factor;
        }
    }
    return best_factor;
}


std::optional<SpotMeasurement> centroidSquaredCog(const ImageView16 &window, const EstimatorOptions &options)
{
    validateEstimatorOptions(options);
    requireWindow(window, 3, "centroid");
    ScratchBuffer<int, 64 * 64> indices(static_cast<std::size_t>(window.width * window.height));
    const auto found = measureThresholdedSpot(window, cogOptionsOf(options), indices.data());
    if (!found)
        return std::nullopt;
    SpotMeasurement spot = found->cog;
    const double background = spot.background_adu;
    const std::span<const int> pixel_indices(indices.data(), static_cast<std::size_t>(spot.pixel_count));
    double sum_w = 0.0;
    double sum_x = 0.0;
    double sum_y = 0.0;
    for (const int index : pixel_indices) {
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
    for (const int index : pixel_indices) {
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
