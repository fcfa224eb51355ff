#pragma once

// Simulated star spots with known truth for the spots tests: a pixel-integrated Gaussian
// with Poisson shot noise (spot and background) and Gaussian read noise, in ADU over a
// bias level, from a seeded generator so every run sees the same numbers.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace starbench::test {

struct SensorModel {
    double background_e_per_px = 20.0;
    double read_noise_e = 5.0;
    double bias_adu = 100.0;       // keeps the noise clear of zero
    double gain_e_per_adu = 1.0;
    double full_well_adu = 65535.0;
};

struct StarTruth {
    double x_px = 0.0;  // in the rendered image's pixel coordinates
    double y_px = 0.0;
    double sigma_px = 1.0;
    double total_e = 10000.0;
};

// Fraction of a unit Gaussian (centre, sigma) inside pixel p: [p - 0.5, p + 0.5].
inline double pixelFraction(int p, double centre_px, double sigma_px)
{
    const double k = 1.0 / (std::numbers::sqrt2 * sigma_px);
    return 0.5 * (std::erf((p + 0.5 - centre_px) * k) - std::erf((p - 0.5 - centre_px) * k));
}

class SpotSimulator {
public:
    explicit SpotSimulator(std::uint64_t seed, SensorModel sensor = {})
        : sensor_(sensor), rng_(seed), state_(seed * 0x9E3779B97F4A7C15ull + 1)
    {
        buildBackgroundTable();
    }

    const SensorModel &sensor() const { return sensor_; }
    std::mt19937_64 &rng() { return rng_; }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

    // A size x size window with the star at (x_px, y_px) of the window, with noise.
    std::vector<std::uint16_t> renderWindow(int size, const StarTruth &star)
    {
        std::vector<std::uint16_t> px(static_cast<std::size_t>(size * size));
        for (int r = 0; r < size; ++r) {
            const double fy = pixelFraction(r, star.y_px, star.sigma_px);
            for (int c = 0; c < size; ++c)
                px[static_cast<std::size_t>(r * size + c)] =
                    noisyPixel(star.total_e * pixelFraction(c, star.x_px, star.sigma_px) * fy);
        }
        return px;
    }

    // The same window without any noise (expected values, rounded to ADU).
    std::vector<std::uint16_t> renderNoiseFree(int size, const StarTruth &star) const
    {
        std::vector<std::uint16_t> px(static_cast<std::size_t>(size * size));
        for (int r = 0; r < size; ++r) {
            const double fy = pixelFraction(r, star.y_px, star.sigma_px);
            for (int c = 0; c < size; ++c)
                px[static_cast<std::size_t>(r * size + c)] = toAdu(
                    sensor_.background_e_per_px + star.total_e * pixelFraction(c, star.x_px, star.sigma_px) * fy);
        }
        return px;
    }

    // A full frame: flat background with its exact noise distribution everywhere, the
    // stars drawn pixel by pixel around them, then the hot pixels set to hot_adu.
    std::vector<std::uint16_t> renderFrame(int width, int height, const std::vector<StarTruth> &stars,
                                           const std::vector<std::pair<int, int>> &hot_pixels = {},
                                           std::uint16_t hot_adu = 0)
    {
        std::vector<std::uint16_t> px(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        for (auto &v : px)
            v = backgroundPixel();
        for (const StarTruth &star : stars) {
            const int reach = static_cast<int>(std::ceil(6.0 * star.sigma_px)) + 2;
            const int c0 = std::max(0, static_cast<int>(star.x_px) - reach);
            const int c1 = std::min(width - 1, static_cast<int>(star.x_px) + reach);
            const int r0 = std::max(0, static_cast<int>(star.y_px) - reach);
            const int r1 = std::min(height - 1, static_cast<int>(star.y_px) + reach);
            for (int r = r0; r <= r1; ++r) {
                const double fy = pixelFraction(r, star.y_px, star.sigma_px);
                for (int c = c0; c <= c1; ++c)
                    px[static_cast<std::size_t>(r) * width + c] =
                        noisyPixel(star.total_e * pixelFraction(c, star.x_px, star.sigma_px) * fy);
            }
        }
        for (const auto &[c, r] : hot_pixels)
            px[static_cast<std::size_t>(r) * width + c] = hot_adu;
        return px;
    }

private:
    std::uint16_t toAdu(double electrons) const
    {
        const double adu = sensor_.bias_adu + electrons / sensor_.gain_e_per_adu;
        return static_cast<std::uint16_t>(std::clamp(std::round(adu), 0.0, sensor_.full_well_adu));
    }

    std::uint16_t noisyPixel(double signal_e)
    {
        const double mean = sensor_.background_e_per_px + signal_e;
        const double photons = mean > 0.0 ? static_cast<double>(std::poisson_distribution<long>(mean)(rng_)) : 0.0;
        return toAdu(photons + sensor_.read_noise_e * normal_(rng_));
    }

    // The background pixel's exact distribution, round(bias + (Poisson(b) + N(0, rn)) / g),
    // as a cumulative table, sampled by inversion: one uniform and a binary search per
    // pixel instead of a Poisson and a normal draw (a 2048 x 2048 frame in ~50 ms).
    void buildBackgroundTable()
    {
        const double b = sensor_.background_e_per_px;
        const double spread = std::sqrt(b + sensor_.read_noise_e * sensor_.read_noise_e) / sensor_.gain_e_per_adu;
        const double centre = sensor_.bias_adu + b / sensor_.gain_e_per_adu;
        table_low_ = static_cast<int>(std::floor(centre - 14.0 * spread - 2.0));
        const int high = static_cast<int>(std::ceil(centre + 14.0 * spread + 2.0));
        const int max_photons = static_cast<int>(b + 20.0 * std::sqrt(b) + 20.0);
        std::vector<double> poisson(static_cast<std::size_t>(max_photons + 1));
        for (int n = 0; n <= max_photons; ++n)
            poisson[static_cast<std::size_t>(n)] = std::exp(n * std::log(std::max(b, 1e-300)) - b - std::lgamma(n + 1.0));
        auto phi = [](double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); };
        double cumulative = 0.0;
        for (int k = table_low_; k <= high; ++k) {
            double p = 0.0;
            for (int n = 0; n <= max_photons; ++n) {
                const double lo = ((k - 0.5 - sensor_.bias_adu) * sensor_.gain_e_per_adu - n) / sensor_.read_noise_e;
                const double hi = ((k + 0.5 - sensor_.bias_adu) * sensor_.gain_e_per_adu - n) / sensor_.read_noise_e;
                p += poisson[static_cast<std::size_t>(n)] * (phi(hi) - phi(lo));
            }
            cumulative += p;
            cdf_.push_back(cumulative);
        }
        for (double &c : cdf_)
            c /= cumulative;
    }

    std::uint16_t backgroundPixel()
    {
        // splitmix64: a fast, well-mixed 64-bit stream for the many background pixels.
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        const double u = static_cast<double>(z >> 11) * 0x1.0p-53;
        const auto index = std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin();
        const int value = table_low_ + static_cast<int>(std::min<std::ptrdiff_t>(index, static_cast<std::ptrdiff_t>(cdf_.size()) - 1));
        return static_cast<std::uint16_t>(std::clamp(value, 0, 65535));
    }

    SensorModel sensor_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::uint64_t state_;
    int table_low_ = 0;
    std::vector<double> cdf_;
};

} // namespace starbench::test
