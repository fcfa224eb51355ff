#include "core/analysis/static_temporal_error.h"

#include <cmath>
#include <Eigen/Geometry>
#include "support/expect_invalid.h"

#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

constexpr double kRateHz = 5.0;
constexpr int kThirtyMinutesAt5Hz = 9000;

std::vector<double> uniformTimes(int count, double rate_hz, double start_s = 100.0)
{
    std::vector<double> t;
    for (int i = 0; i < count; ++i)
        t.push_back(start_s + i / rate_hz);
    return t;
}

std::vector<double> whiteNoise(int count, double sigma, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> x(static_cast<std::size_t>(count));
    for (double &v : x)
        v = noise(rng);
    return x;
}

Eigen::Quaterniond smallRotation(double x_arcsec, double y_arcsec, double z_arcsec)
{
    const Eigen::Vector3d theta = Eigen::Vector3d(x_arcsec, y_arcsec, z_arcsec) * Angle::kRadPerArcsec;
    const double angle = theta.norm();
    return angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle))
                       : Eigen::Quaterniond::Identity();
}

bool contains(const ErrorFigure &figure, double value_arcsec)
{
    return figure.interval_arcsec.lower <= value_arcsec && value_arcsec <= figure.interval_arcsec.upper;
}

// The paper's static test: 30 min at 5 Hz of a fixed 13-star pattern. Injected noise of
// 0.05" / 0.07" / 0.28" (1 sigma) per axis, plus a thermal drift of 1.8" / 30 min on X
// and a quadratic one on Z, on top of an arbitrary attitude.
double sampleStdDev(const std::vector<double> &x)
{
    double mean = 0.0;
    for (double v : x)
        mean += v / static_cast<double>(x.size());
    double sum_sq = 0.0;
    for (double v : x)
        sum_sq += (v - mean) * (v - mean);
    return std::sqrt(sum_sq / static_cast<double>(x.size() - 1));
}

struct StaticSeries {
    std::vector<double> time_s;
    std::vector<Eigen::Quaterniond> attitudes;
    std::vector<double> noise_x, noise_y, noise_z; // the injected noise, arcsec
};

// `count` samples at 5 Hz of noise 0.05" / 0.07" / 0.28" (1 sigma) per axis, a linear
// drift of 0.001"/s (1.8" in 30 min) on X and a quadratic one on Z, on top of an
// arbitrary attitude.
StaticSeries driftingStaticSeries(int count, std::uint64_t seed)
{
    const std::vector<double> t = uniformTimes(count, kRateHz);
    StaticSeries series{t,
                        {},
                        whiteNoise(count, 0.05, seed),
                        whiteNoise(count, 0.07, seed + 1000),
                        whiteNoise(count, 0.28, seed + 2000)};
    const Eigen::Quaterniond base(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()));
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double elapsed_s = t[i] - t.front();
        series.attitudes.push_back(smallRotation(series.noise_x[i] + 0.001 * elapsed_s, series.noise_y[i],
                                                 series.noise_z[i] + 1e-6 * elapsed_s * elapsed_s) *
                                   base);
    }
    return series;
}

TEST(StaticTemporalError, recoversTheInjectedNoiseDespiteDrift)
{
    // The paper's static test: 30 min at 5 Hz.
    const StaticSeries series = driftingStaticSeries(kThirtyMinutesAt5Hz, 1);
    StaticTemporalErrorOptions options;
    options.polynomial_order = 2;
    const StaticTemporalError te = staticTemporalErrorFromAttitudes(series.time_s, series.attitudes, options);
    // The detrend removes the drift: what is left is the injected noise itself (its own
    // sample deviation, which differs from the nominal sigma by sampling, see below).
    EXPECT_NEAR(te.x.sigma_arcsec / sampleStdDev(series.noise_x), 1.0, 1e-3);
    EXPECT_NEAR(te.y.sigma_arcsec / sampleStdDev(series.noise_y), 1.0, 1e-3);
    EXPECT_NEAR(te.z.sigma_arcsec / sampleStdDev(series.noise_z), 1.0, 1e-3);
    EXPECT_NEAR(te.x.three_sigma.three_sigma.inArcseconds(), 3.0 * te.x.sigma_arcsec, 1e-12);
    EXPECT_NEAR(te.x.trend_coefficients[1], 0.001, 2e-5); // the drift, arcsec / s
    EXPECT_NEAR(te.z.trend_coefficients[2], 1e-6, 5e-8);  // arcsec / s^2
    EXPECT_EQ(te.sample_count, kThirtyMinutesAt5Hz);
    EXPECT_DOUBLE_EQ(te.degrees_of_freedom, kThirtyMinutesAt5Hz - 3.0);
    EXPECT_NEAR(te.sample_rate_hz, kRateHz, 1e-9);
    EXPECT_EQ(te.x.residual_arcsec.size(), series.time_s.size());
    // 9000 samples: the 95 % interval of 3 sigma is about +-1.5 % wide.
    EXPECT_NEAR(te.x.three_sigma.interval_arcsec.upper / te.x.three_sigma.three_sigma.inArcseconds(), 1.0148,
                1e-3);
}

TEST(StaticTemporalError, intervalCoversTheInjectedSigmaAtItsLevel)
{
    // 400 drifting series of 300 samples (1 min): the true 3 sigma lies inside the 95 %
    // interval of about 95 % of them (binomial standard error 1.1 %).
    int covered_x = 0;
    int covered_z = 0;
    constexpr int kTrials = 400;
    for (int trial = 0; trial < kTrials; ++trial) {
        const StaticSeries series = driftingStaticSeries(300, 5000 + static_cast<std::uint64_t>(trial));
        StaticTemporalErrorOptions options;
        options.polynomial_order = 2;
        const StaticTemporalError te =
            staticTemporalErrorFromAttitudes(series.time_s, series.attitudes, options);
        covered_x += contains(te.x.three_sigma, 3.0 * 0.05) ? 1 : 0;
        covered_z += contains(te.z.three_sigma, 3.0 * 0.28) ? 1 : 0;
    }
    EXPECT_NEAR(covered_x / static_cast<double>(kTrials), 0.95, 0.035);
    EXPECT_NEAR(covered_z / static_cast<double>(kTrials), 0.95, 0.035);
}

TEST(StaticTemporalError, aDriftLeftInInflatesTheError)
{
    const StaticSeries series = driftingStaticSeries(kThirtyMinutesAt5Hz, 1);
    StaticTemporalErrorOptions mean_only;
    mean_only.polynomial_order = 0;
    const StaticTemporalError te =
        staticTemporalErrorFromAttitudes(series.time_s, series.attitudes, mean_only);
    // 1.8" of linear drift has an RMS of 1.8 / sqrt(12) = 0.52", ten times the noise.
    EXPECT_GT(te.x.sigma_arcsec, 0.4);
    EXPECT_FALSE(contains(te.x.three_sigma, 3.0 * 0.05));
}

TEST(StaticTemporalError, acceptsPrecomputedErrorsAndKeepsTheSeries)
{
    const std::vector<double> t = uniformTimes(500, kRateHz);
    const auto noise = whiteNoise(500, 0.1, 9);
    std::vector<AttitudeError> errors;
    for (double v : noise)
        errors.push_back({Angle::arcseconds(v), Angle::arcseconds(2.0 * v), Angle::arcseconds(0.5 + v)});
    const StaticTemporalError te = staticTemporalErrorFromErrors(t, errors);
    EXPECT_NEAR(te.y.sigma_arcsec / te.x.sigma_arcsec, 2.0, 1e-9);
    EXPECT_NEAR(te.z.sigma_arcsec, te.x.sigma_arcsec, 1e-9); // the offset is part of the trend
    EXPECT_EQ(te.errors.size(), 500u);
    EXPECT_FALSE(te.x.psd.density.empty());
    EXPECT_FALSE(te.x.allan.tau_s.empty());
}

TEST(NoiseSpectrum, whiteNoisePsdIsFlatAtTwoSigmaSquaredOverRate)
{
    const double sigma = 0.3;
    const auto x = whiteNoise(kThirtyMinutesAt5Hz, sigma, 21);
    const PowerSpectrum psd = welchPowerSpectrum(x, kRateHz);
    const double expected = 2.0 * sigma * sigma / kRateHz;
    const std::size_t bins = psd.density.size();
    double low = 0.0;
    double high = 0.0;
    std::size_t n_low = 0;
    std::size_t n_high = 0;
    for (std::size_t k = 1; k + 1 < bins; ++k) {
        (k < bins / 2 ? low : high) += psd.density[k];
        ++(k < bins / 2 ? n_low : n_high);
    }
    low /= static_cast<double>(n_low);
    high /= static_cast<double>(n_high);
    EXPECT_NEAR(low / expected, 1.0, 0.05);
    EXPECT_NEAR(high / expected, 1.0, 0.05);
    EXPECT_EQ(psd.segment_length, 1024);
    EXPECT_GT(psd.segment_count, 10);
    EXPECT_DOUBLE_EQ(psd.frequency_hz.back(), kRateHz / 2.0);
}

TEST(NoiseSpectrum, psdIntegratesToTheVarianceAndPeaksAtASine)
{
    // A 0.8 Hz sine of amplitude 1 (variance 0.5) over weak noise.
    const auto t = uniformTimes(4096, kRateHz, 0.0);
    const auto noise = whiteNoise(4096, 0.01, 5);
    std::vector<double> x;
    for (std::size_t i = 0; i < t.size(); ++i)
        x.push_back(std::sin(2.0 * std::numbers::pi * 0.8 * t[i]) + noise[i]);
    const PowerSpectrum psd = welchPowerSpectrum(x, kRateHz, 512);
    double integral = 0.0;
    std::size_t peak = 0;
    for (std::size_t k = 0; k < psd.density.size(); ++k) {
        integral += psd.density[k] * kRateHz / 512.0;
        if (psd.density[k] > psd.density[peak])
            peak = k;
    }
    EXPECT_NEAR(integral, 0.5 + 1e-4, 0.02);
    EXPECT_NEAR(psd.frequency_hz[peak], 0.8, kRateHz / 512.0);
}

TEST(NoiseSpectrum, allanDeviationOfWhiteNoiseFallsAsInverseRootTau)
{
    const double sigma = 0.2;
    const auto x = whiteNoise(1 << 15, sigma, 33);
    const AllanDeviation allan = overlappingAllanDeviation(x, 1.0 / kRateHz);
    ASSERT_GE(allan.tau_s.size(), 10u);
    EXPECT_NEAR(allan.deviation[0] / sigma, 1.0, 0.02); // tau0: the sample deviation
    // Least-squares slope of log(adev) against log(tau) over the well-averaged points.
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < allan.tau_s.size(); ++i) {
        if (allan.term_count[i] < 1000)
            continue;
        const double lx = std::log(allan.tau_s[i]);
        const double ly = std::log(allan.deviation[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++n;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    EXPECT_NEAR(slope, -0.5, 0.05);
    EXPECT_DOUBLE_EQ(allan.tau_s[1], 2.0 / kRateHz);
}

TEST(NoiseSpectrum, allanDeviationOfARandomWalkRises)
{
    auto x = whiteNoise(1 << 14, 1.0, 44);
    for (std::size_t i = 1; i < x.size(); ++i)
        x[i] += x[i - 1];
    const AllanDeviation allan = overlappingAllanDeviation(x, 1.0);
    EXPECT_GT(allan.deviation[6], 4.0 * allan.deviation[0]); // +1/2 slope: 8x at m = 64
}

using testing_support::expectInvalid;

TEST(StaticTemporalError, rejectsBadInputNamingTheProblem)
{
    const auto t = uniformTimes(10, kRateHz);
    std::vector<AttitudeError> errors(10);
    expectInvalid([] { staticTemporalErrorFromErrors({}, {}); }, "got none");
    expectInvalid([] { staticTemporalErrorFromAttitudes({}, {}); }, "got none");
    expectInvalid([&] { staticTemporalErrorFromErrors({t.data(), 9}, errors); }, "9 times but 10");
    StaticTemporalErrorOptions too_high;
    too_high.polynomial_order = 9;
    expectInvalid([&] { staticTemporalErrorFromErrors(t, errors, too_high); },
                  "cannot support a polynomial of order 9");
    StaticTemporalErrorOptions negative;
    negative.polynomial_order = -1;
    expectInvalid([&] { staticTemporalErrorFromErrors(t, errors, negative); }, "order must be >= 0");
    auto nan_errors = errors;
    nan_errors[4].y = Angle::arcseconds(std::numeric_limits<double>::quiet_NaN());
    expectInvalid([&] { staticTemporalErrorFromErrors(t, nan_errors); }, "attitude sample 4");
    auto repeated = t;
    repeated[3] = repeated[2];
    expectInvalid([&] { staticTemporalErrorFromErrors(repeated, errors); }, "time 3");
    auto gap = t;
    for (std::size_t i = 6; i < gap.size(); ++i)
        gap[i] += 1.0; // five samples dropped
    expectInvalid([&] { staticTemporalErrorFromErrors(gap, errors); }, "not uniform");
    std::vector<Eigen::Quaterniond> attitudes(10, Eigen::Quaterniond::Identity());
    attitudes[7].w() = std::numeric_limits<double>::quiet_NaN();
    expectInvalid([&] { staticTemporalErrorFromAttitudes(t, attitudes); }, "attitude 7");
}

TEST(NoiseSpectrum, rejectsBadInputNamingTheProblem)
{
    const std::vector<double> three{1.0, 2.0, 3.0};
    std::vector<double> with_nan(64, 0.0);
    with_nan[10] = std::numeric_limits<double>::quiet_NaN();
    expectInvalid([&] { welchPowerSpectrum(three, 5.0); }, "at least 4");
    expectInvalid([&] { welchPowerSpectrum(with_nan, 5.0); }, "sample 10");
    expectInvalid([&] { welchPowerSpectrum(std::vector<double>(64, 0.0), 0.0); }, "sample rate");
    expectInvalid([&] { welchPowerSpectrum(std::vector<double>(64, 0.0), 5.0, 65); }, "segment length 65");
    expectInvalid([&] { overlappingAllanDeviation({three.data(), 2}, 1.0); }, "at least 3");
    expectInvalid([&] { overlappingAllanDeviation(with_nan, 1.0); }, "sample 10");
    expectInvalid([&] { overlappingAllanDeviation(three, -1.0); }, "sample interval");
}

} // namespace
} // namespace starbench
