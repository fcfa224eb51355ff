#include "core/analysis/noise_spectrum.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

void requireFinite(std::span<const double> samples, const char *where)
{
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (!std::isfinite(samples[i]))
            throw std::invalid_argument(std::string(where) + ": sample " + std::to_string(i) +
                                        " is not finite");
}

bool isPowerOfTwo(std::size_t n)
{
    return n > 0 && (n & (n - 1)) == 0;
}

// In-place iterative radix-2 FFT (size a power of two).
void fftRadix2(std::vector<std::complex<double>> &data)
{
    const std::size_t n = data.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j)
            std::swap(data[i], data[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double angle = -2.0 * std::numbers::pi / static_cast<double>(len);
        for (std::size_t start = 0; start < n; start += len) {
            for (std::size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> w = std::polar(1.0, angle * static_cast<double>(k));
                const std::complex<double> even = data[start + k];
                const std::complex<double> odd = w * data[start + k + len / 2];
                data[start + k] = even + odd;
                data[start + k + len / 2] = even - odd;
            }
        }
    }
}

// |X_k|^2 for k = 0 .. n/2: the FFT for powers of two, a direct DFT otherwise (only a
// whole-series periodogram of an odd-sized series takes that O(n^2) path).
std::vector<double> powerOfBins(const std::vector<double> &segment)
{
    const std::size_t n = segment.size();
    const std::size_t bins = n / 2 + 1;
    std::vector<double> power(bins);
    if (isPowerOfTwo(n)) {
        std::vector<std::complex<double>> data(segment.begin(), segment.end());
        fftRadix2(data);
        for (std::size_t k = 0; k < bins; ++k)
            power[k] = std::norm(data[k]);
        return power;
    }
    for (std::size_t k = 0; k < bins; ++k) {
        std::complex<double> sum = 0.0;
        for (std::size_t t = 0; t < n; ++t)
            sum += segment[t] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k * t % n) /
                                                    static_cast<double>(n));
        power[k] = std::norm(sum);
    }
    return power;
}

int defaultSegmentLength(std::size_t size)
{
    std::size_t length = 1;
    while (length * 2 <= size / 4 && length * 2 <= 1024)
        length *= 2;
    return length < 16 ? static_cast<int>(size) : static_cast<int>(length);
}

} // namespace

PowerSpectrum welchPowerSpectrum(std::span<const double> samples, double sample_rate_hz, int segment_length)
{
    if (samples.size() < 4)
        throw std::invalid_argument("power spectrum needs at least 4 samples, got " +
                                    std::to_string(samples.size()));
    requireFinite(samples, "power spectrum");
    if (!std::isfinite(sample_rate_hz) || !(sample_rate_hz > 0.0))
        throw std::invalid_argument("power spectrum: sample rate must be finite and positive, got " +
                                    std::to_string(sample_rate_hz) + " Hz");
    if (segment_length == 0)
        segment_length = defaultSegmentLength(samples.size());
    if (segment_length < 4 || static_cast<std::size_t>(segment_length) > samples.size())
        throw std::invalid_argument("power spectrum: segment length " + std::to_string(segment_length) +
                                    " is outside 4 .. " + std::to_string(samples.size()));

    const auto length = static_cast<std::size_t>(segment_length);
    std::vector<double> window(length);
    double window_power = 0.0;
    for (std::size_t i = 0; i < length; ++i) {
        // Periodic Hann: exact 50 % overlap-add and the usual Welch choice.
        window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                         static_cast<double>(length));
        window_power += window[i] * window[i];
    }

    PowerSpectrum psd;
    psd.sample_rate_hz = sample_rate_hz;
    psd.segment_length = segment_length;
    const std::size_t bins = length / 2 + 1;
    psd.density.assign(bins, 0.0);
    const std::size_t hop = std::max<std::size_t>(1, length / 2);
    std::vector<double> segment(length);
    for (std::size_t start = 0; start + length <= samples.size(); start += hop) {
        double mean = 0.0;
        for (std::size_t i = 0; i < length; ++i)
            mean += samples[start + i] / static_cast<double>(length);
        for (std::size_t i = 0; i < length; ++i)
            segment[i] = (samples[start + i] - mean) * window[i];
        const std::vector<double> power = powerOfBins(segment);
        for (std::size_t k = 0; k < bins; ++k)
            psd.density[k] += power[k];
        ++psd.segment_count;
    }
    const double scale = 1.0 / (sample_rate_hz * window_power * psd.segment_count);
    psd.frequency_hz.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) {
        // One-sided: every bin but DC and (for even lengths) Nyquist holds both signs.
        const bool unpaired = k == 0 || (length % 2 == 0 && k == length / 2);
        psd.density[k] *= (unpaired ? 1.0 : 2.0) * scale;
        psd.frequency_hz[k] = static_cast<double>(k) * sample_rate_hz / static_cast<double>(length);
    }
    return psd;
}

AllanDeviation overlappingAllanDeviation(std::span<const double> samples, double sample_interval_s)
{
    if (samples.size() < 3)
        throw std::invalid_argument("Allan deviation needs at least 3 samples, got " +
                                    std::to_string(samples.size()));
    requireFinite(samples, "Allan deviation");
    if (!std::isfinite(sample_interval_s) || !(sample_interval_s > 0.0))
        throw std::invalid_argument("Allan deviation: sample interval must be finite and positive, got " +
                                    std::to_string(sample_interval_s) + " s");

    // Cumulative sums turn each inner sum into x_{j+2m} - 2 x_{j+m} + x_j.
    const std::size_t size = samples.size();
    std::vector<double> cumulative(size + 1, 0.0);
    for (std::size_t i = 0; i < size; ++i)
        cumulative[i + 1] = cumulative[i] + samples[i];

    AllanDeviation allan;
    for (std::size_t m = 1; 2 * m + 1 <= size; m *= 2) {
        const std::size_t terms = size - 2 * m + 1;
        double sum_sq = 0.0;
        for (std::size_t j = 0; j < terms; ++j) {
            const double d = cumulative[j + 2 * m] - 2.0 * cumulative[j + m] + cumulative[j];
            sum_sq += d * d;
        }
        const auto md = static_cast<double>(m);
        allan.tau_s.push_back(md * sample_interval_s);
        allan.deviation.push_back(std::sqrt(sum_sq / (2.0 * md * md * static_cast<double>(terms))));
        allan.term_count.push_back(static_cast<int>(terms));
    }
    return allan;
}

} // namespace starbench
