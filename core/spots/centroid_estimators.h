#pragma once

#include "core/json/enum_names.h"
#include "core/spots/image_view.h"
#include "core/spots/spot_measurement.h"
#include "core/spots/window_centroid.h"

#include <cstdint>
#include <optional>
#include <string_view>

namespace starbench {

// The centroid estimators a window can be measured with. Each one returns x, y, energy,
// peak, SNR and a 1-sigma uncertainty from the same background and noise (the window
// border's median and MAD). Their systematic errors (S-curves) are in docs/SPOTS.md.
enum class CentroidEstimator {
    ThresholdedCog,        // centre of gravity of the thresholded spot pixels
    SquaredCog,            // the same pixels weighted by their signal squared
    IterativeWeightedCog,  // IWC: CoG under a Gaussian weight that follows the estimate
    GaussianFit,           // weighted least squares of a pixel-integrated Gaussian (LM)
};

// The names the estimators are written and read by (run options, `starbench spots
// --estimator`, the spots JSON): the one table every parser and printer of them uses.
inline constexpr json::EnumNames<CentroidEstimator, 4> kCentroidEstimatorNames{{{
    {CentroidEstimator::ThresholdedCog, "cog"},
    {CentroidEstimator::SquaredCog, "cog2"},
    {CentroidEstimator::IterativeWeightedCog, "iwc"},
    {CentroidEstimator::GaussianFit, "gauss"},
}}};

// "cog", "cog2", "iwc", "gauss"; throws std::invalid_argument for a value outside the enum.
std::string_view estimatorName(CentroidEstimator estimator);
// The estimator with that name; throws std::invalid_argument "centroid estimator:
// expected one of cog, cog2, iwc, gauss, got \"moffat\"" otherwise.
CentroidEstimator parseEstimator(std::string_view name);

struct EstimatorOptions {
    double threshold_sigma = 3.0;          // spot pixels: above background + k * noise
    std::uint16_t saturation_adu = 65535;  // this value or above flags the spot
    double min_snr = 5.0;                  // below this the thresholded spot is noise
    double gain_e_per_adu = 1.0;           // shot noise of a pixel: signal / gain (ADU^2)
    double psf_sigma_px = 0.0;             // known PSF width; 0 = estimate it from the spot
    // IWC weight sigma = factor * PSF sigma. 0 (default) picks 1.4 ... 2.3 per spot, the
    // one with the least predicted variance; about 1 peak-locks.
    double iwc_weight_factor = 0.0;
    int max_iterations = 30;               // for IWC and the Gaussian fit
    double tolerance_px = 1e-4;            // converged when a step moves less than this
    double fit_min_psf_sigma_px = 0.3;     // the Gaussian fit's floor on the PSF width
};

// Measures the spot of a window with one estimator. Returns nothing when the window
// holds no spot (nothing above the threshold, SNR below min_snr, or a fit that leaves
// the window). Throws std::invalid_argument for a window smaller than 3 x 3 (5 x 5 for
// the Gaussian fit), or NaN or impossible options.
std::optional<SpotMeasurement> centroidWindow(const ImageView16 &window, CentroidEstimator estimator,
                                              const EstimatorOptions &options = {});

// The estimators one by one (centroidWindow dispatches to them).
std::optional<SpotMeasurement> centroidSquaredCog(const ImageView16 &window, const EstimatorOptions &options);
std::optional<SpotMeasurement> centroidIterativeWeightedCog(const ImageView16 &window,
                                                            const EstimatorOptions &options);
std::optional<SpotMeasurement> centroidGaussianFit(const ImageView16 &window, const EstimatorOptions &options);

// Throws std::invalid_argument naming the first NaN or impossible option.
void validateEstimatorOptions(const EstimatorOptions &options);
// The thresholded-CoG options that EstimatorOptions imply.
CogOptions cogOptionsOf(const EstimatorOptions &options);
// PSF sigma from the thresholded spot's second moments (pixel width removed), at least
// 0.3 px: a start value for the IWC weight and the fit.
double psfSigmaFromMoments(const ImageView16 &window, const ThresholdedSpot &spot);

// The IWC weight factor (weight sigma / PSF sigma) in {1.2, 1.4, 1.6, 1.8, 2.0, 2.3} with
// the least predicted position variance for a spot of this width, flux (ADU), per-pixel
// noise (ADU) and gain (e-/ADU): narrow for background-limited spots, wide for
// photon-limited ones. Closed form (no exponentials); see centroid_estimators.cpp.
// Throws std::invalid_argument naming a non-positive (or NaN) width, flux or gain, or a
// negative noise.
double iwcWeightFactorFor(double psf_sigma_px, double flux_adu, double noise_adu, double gain_e_per_adu);

} // namespace starbench
