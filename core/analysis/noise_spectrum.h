#pragma once

#include <span>
#include <vector>

namespace starbench {

// One-sided power spectral density of a uniformly sampled series, in the samples' unit
// squared per hertz (arcsec^2/Hz for attitude residuals) against frequency in Hz.
struct PowerSpectrum {
    std::vector<double> frequency_hz; // 0 .. sample_rate / 2, step sample_rate / segment_length
    std::vector<double> density;      // unit^2 / Hz
    double sample_rate_hz = 0.0;
    int segment_length = 0; // samples per segment (the whole series: a periodogram)
    int segment_count = 0;  // segments averaged
};

// Welch's estimate: segments of `segment_length` samples overlapping by half, each with
// its mean removed and a Hann window applied; the windowed periodograms are averaged and
// scaled so that the integral of the density over 0 .. fs/2 equals the variance (white
// noise of variance s^2 reads 2 s^2 / fs). segment_length == size gives a single Hann
// periodogram. segment_length 0 picks the default: the largest power of two <= size / 4,
// capped at 1024, or the whole series when that would be below 16 samples.
// Throws std::invalid_argument for fewer than 4 samples, a non-finite sample, a
// non-positive or non-finite sample rate, or a segment length outside 4 .. size.
PowerSpectrum welchPowerSpectrum(std::span<const double> samples, double sample_rate_hz,
                                 int segment_length = 0);

// Overlapping Allan deviation of a series of rate-like samples y_i (each the average over
// one sample interval tau0, as attitude residuals are): for m = 1, 2, 4, ... up to
// (size - 1) / 2,
//   sigma^2(m tau0) = 1 / (2 m^2 (M - 2m + 1)) sum_j (sum_{i=j}^{j+m-1} (y_{i+m} - y_i))^2.
// White noise of deviation s reads s / sqrt(m): a slope of -1/2 on a log-log plot.
struct AllanDeviation {
    std::vector<double> tau_s;     // averaging time m * tau0
    std::vector<double> deviation; // in the samples' unit
    std::vector<int> term_count;   // M - 2m + 1 overlapping differences behind each point
};

// Throws std::invalid_argument for fewer than 3 samples, a non-finite sample, or a
// non-positive or non-finite sample interval.
AllanDeviation overlappingAllanDeviation(std::span<const double> samples, double sample_interval_s);

} // namespace starbench
