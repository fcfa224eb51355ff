#pragma once

#include "core/analysis/error_budget.h"
#include "core/analysis/noise_spectrum.h"
#include "core/geometry/attitude.h"

#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace starbench {

struct StaticTemporalErrorOptions {
    int polynomial_order = 1;       // trend removed per axis (the paper: "by data fitting")
    double confidence_level = 0.95; // of every 3-sigma interval
    int psd_segment_length = 0;     // Welch segment; 0 = welchPowerSpectrum's default
    // The PSD and Allan deviation assume uniform sampling: every interval must be within
    // this fraction of the median interval (a dropped sample fails loudly, not silently).
    double max_interval_deviation = 0.1;
};

// One axis of the static TE: the detrended series and its statistics.
struct StaticAxisTemporalError {
    std::vector<double> residual_arcsec;    // error minus the fitted trend, per sample
    std::vector<double> trend_coefficients; // c_k of sum_k c_k (t - t_0)^k, arcsec / s^k
    double sigma_arcsec = 0.0;              // residual RMS with N - (order + 1) in the denominator
    ErrorFigure three_sigma;                // TE = 3 sigma with its chi-square interval
    PowerSpectrum psd;                      // of the residuals, arcsec^2 / Hz
    AllanDeviation allan;                   // of the residuals, arcsec
};

// Temporal error from the static star simulator (method section 1.1): the sensor's
// attitude series of a fixed star pattern, turned into small-angle errors about the
// series' mean attitude, detrended per axis by a least-squares polynomial, with
// TE = 3 sigma of the residuals per axis X, Y, Z.
struct StaticTemporalError {
    std::vector<double> time_s;
    std::vector<AttitudeError> errors;                                 // before detrending
    Eigen::Quaterniond mean_attitude = Eigen::Quaterniond::Identity(); // identity for given errors
    StaticAxisTemporalError x;
    StaticAxisTemporalError y;
    StaticAxisTemporalError z;
    int sample_count = 0;
    int polynomial_order = 0;
    double degrees_of_freedom = 0.0; // N - (order + 1), behind every sigma
    double sample_rate_hz = 0.0;     // 1 / median interval
};

// From sensor attitudes (see core/geometry/attitude.h for the convention).
// Throws std::invalid_argument for an empty series, sizes that differ, a non-finite time
// or quaternion, times not strictly increasing or not uniform (see the options), a
// polynomial order below 0 or one the series cannot support (needs N >= order + 2, and at
// least 4 samples for the spectrum), or bad options.
StaticTemporalError staticTemporalErrorFromAttitudes(std::span<const double> time_s,
                                                     std::span<const Eigen::Quaterniond> attitudes,
                                                     const StaticTemporalErrorOptions &options = {});

// From already computed small-angle errors; same checks.
StaticTemporalError staticTemporalErrorFromErrors(std::span<const double> time_s,
                                                  std::span<const AttitudeError> errors,
                                                  const StaticTemporalErrorOptions &options = {});

// The method compares the static test with the single-star one axis by axis: its X and Y
// are the boresight's errors along the sensor's X and Y axes, i.e. the rotations about Y
// and about X. Swaps `x` and `y` of a result computed about the axes into that sense
// (`errors` keeps the rotations about X, Y, Z).
void toBoresightAxes(StaticTemporalError &result);

// Least-squares polynomial fit of `values` against `time_s`: coefficients of
// sum_k c_k (t - t_0)^k for k = 0 .. order, and the residuals. Times are scaled to [0, 1]
// for the solve so that high orders over long series stay well conditioned.
struct PolynomialFit {
    std::vector<double> coefficients;
    std::vector<double> residuals;
};
// Throws std::invalid_argument for order < 0, sizes that differ, fewer than order + 2
// samples, or non-finite or non-increasing times.
PolynomialFit fitPolynomial(std::span<const double> time_s, std::span<const double> values, int order);

} // namespace starbench
