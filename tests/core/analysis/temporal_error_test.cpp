#include "core/analysis/temporal_error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace starbench {
namespace {

const PixelScale kScale = PixelScale::fromFieldOfView(Angle::degrees(20.0), 2048);

std::vector<CentroidSample> noisyPosition(double x, double y, double sigma_x, double sigma_y, int n,
                                          std::mt19937_64 &rng)
{
    std::normal_distribution<double> nx(0.0, sigma_x);
    std::normal_distribution<double> ny(0.0, sigma_y);
    std::vector<CentroidSample> out;
    for (int i = 0; i < n; ++i)
        out.push_back({x + nx(rng), y + ny(rng)});
    return out;
}

TEST(TemporalError, recoversInjectedNoiseSigma)
{
    std::mt19937_64 rng(7);
    std::vector<std::vector<CentroidSample>> positions;
    for (int i = 0; i < 100; ++i)
        positions.push_back(noisyPosition(100.0 + 15.0 * i, 2000.0 - 12.0 * i, 0.005, 0.0077, 500, rng));
    const auto te = temporalErrorFromPositions(positions, kScale);
    // 100 positions x 500 samples: the mean sigma is within about 0.3 % of the truth.
    EXPECT_NEAR(te.mean_sigma_x_px, 0.005, 0.005 * 0.01);
    EXPECT_NEAR(te.mean_sigma_y_px, 0.0077, 0.0077 * 0.01);
    EXPECT_NEAR(te.three_sigma.x.inArcseconds(), 3.0 * 0.005 * 35.15625, 0.01);
    EXPECT_EQ(te.position_count, 100);
    EXPECT_EQ(te.min_samples_per_position, 500);
    EXPECT_EQ(te.sigma_x_px.size(), 100u);
}

TEST(TemporalError, carriesAnIntervalNoNarrowerThanItsSampleCountAllows)
{
    std::mt19937_64 rng(7);
    std::vector<std::vector<CentroidSample>> positions;
    for (int i = 0; i < 100; ++i)
        positions.push_back(noisyPosition(100.0 + 15.0 * i, 2000.0 - 12.0 * i, 0.005, 0.0077, 500, rng));
    const auto te = temporalErrorFromPositions(positions, kScale);
    // Sampling dof = N positions x (K - 1) = 100 x 499.
    EXPECT_DOUBLE_EQ(te.degrees_of_freedom, 49900.0);
    const ErrorFigure &x = te.three_sigma_figures.x;
    EXPECT_EQ(x.three_sigma, te.three_sigma.x);
    // One sigma everywhere: the spread between positions is the sampling's, so the
    // interval is at most as narrow as dof 49900 makes it (1.96 / sqrt(2 x 49900) = 0.62 %
    // either side), a little wider for the t quantile of 99 dof.
    EXPECT_LE(x.degrees_of_freedom, 49900.0);
    EXPECT_GT(x.degrees_of_freedom, 49900.0 / 2.0);
    EXPECT_LT(x.interval_arcsec.lower, x.three_sigma.inArcseconds());
    EXPECT_GT(x.interval_arcsec.upper, x.three_sigma.inArcseconds());
    EXPECT_GT(x.interval_arcsec.upper / x.three_sigma.inArcseconds(), 1.0060);
    EXPECT_LT(x.interval_arcsec.upper / x.three_sigma.inArcseconds(), 1.0095);
    // The injected truth lies inside both axes' intervals.
    const double truth_x_arcsec = 3.0 * 0.005 * kScale.pixelAngle().inArcseconds();
    const double truth_y_arcsec = 3.0 * 0.0077 * kScale.pixelAngle().inArcseconds();
    EXPECT_LE(x.interval_arcsec.lower, truth_x_arcsec);
    EXPECT_GE(x.interval_arcsec.upper, truth_x_arcsec);
    EXPECT_LE(te.three_sigma_figures.y.interval_arcsec.lower, truth_y_arcsec);
    EXPECT_GE(te.three_sigma_figures.y.interval_arcsec.upper, truth_y_arcsec);
}

TEST(TemporalError, widensItsIntervalWhenSigmaVariesBetweenPositions)
{
    // Half the positions at 0.004 px, half at 0.006 px: the field's mean sigma is 0.005 px,
    // but the sigma_i spread by +-20 %, far more than 500 samples' sampling error (3 %).
    std::mt19937_64 rng(8);
    std::vector<std::vector<CentroidSample>> positions;
    for (int i = 0; i < 100; ++i) {
        const double sigma = i % 2 == 0 ? 0.004 : 0.006;
        positions.push_back(noisyPosition(100.0 + 15.0 * i, 1000.0, sigma, sigma, 500, rng));
    }
    const auto te = temporalErrorFromPositions(positions, kScale);
    EXPECT_NEAR(te.between_position_sd_x_px, 0.001, 0.0001);
    const ErrorFigure &x = te.three_sigma_figures.x;
    // Var of the mean = 0.001^2 / 100 (x (t99 / z)^2): relative SE 2 %, dof about 1200.
    EXPECT_NEAR(x.degrees_of_freedom, 0.5 / (0.02 * 0.02) / (1.984 / 1.960) / (1.984 / 1.960), 150.0);
    const double half_width = 0.5 * (x.interval_arcsec.upper - x.interval_arcsec.lower) / x.three_sigma.inArcseconds();
    EXPECT_NEAR(half_width, 1.984 * 0.02, 0.006);
}

TEST(TemporalError, intervalCoversTheInjectedSigmaAtItsLevel)
{
    // 300 small experiments of 10 positions x 30 samples, one sigma everywhere.
    std::mt19937_64 rng(99);
    const double truth_arcsec = 3.0 * 0.01 * kScale.pixelAngle().inArcseconds();
    int covered = 0;
    constexpr int kTrials = 300;
    for (int trial = 0; trial < kTrials; ++trial) {
        std::vector<std::vector<CentroidSample>> positions;
        for (int i = 0; i < 10; ++i)
            positions.push_back(noisyPosition(500.0 + i, 600.0, 0.01, 0.01, 30, rng));
        const ErrorFigure x = temporalErrorFromPositions(positions, kScale).three_sigma_figures.x;
        covered +=
            (x.interval_arcsec.lower <= truth_arcsec && truth_arcsec <= x.interval_arcsec.upper) ? 1 : 0;
    }
    EXPECT_NEAR(covered / static_cast<double>(kTrials), 0.95, 0.03);
}

TEST(TemporalError, givesTheNStarEquivalentAsSigmaOverRootN)
{
    const std::vector<std::vector<CentroidSample>> positions{
        {{1.0, 5.0}, {1.01, 5.02}, {0.99, 4.98}, {1.0, 5.0}}, {{7.0, 3.0}, {7.02, 3.01}, {6.98, 2.99}}};
    TemporalErrorOptions options;
    options.equivalent_star_count = 9;
    const auto te = temporalErrorFromPositions(positions, kScale, options);
    EXPECT_EQ(te.equivalent_star_count, 9);
    EXPECT_NEAR(te.equivalent_three_sigma.x.three_sigma.inArcseconds(), te.three_sigma.x.inArcseconds() / 3.0,
                1e-12);
    EXPECT_NEAR(te.equivalent_three_sigma.y.interval_arcsec.upper,
                te.three_sigma_figures.y.interval_arcsec.upper / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(te.degrees_of_freedom, 3.0 + 2.0); // sum of (K_i - 1) for K = 4 and 3
    // The default is the paper's 13 stars.
    EXPECT_EQ(temporalErrorFromPositions(positions, kScale).equivalent_star_count, 13);
    options.equivalent_star_count = 0;
    EXPECT_THROW(temporalErrorFromPositions(positions, kScale, options), std::invalid_argument);
    options.equivalent_star_count = 13;
    options.confidence_level = 1.5;
    EXPECT_THROW(temporalErrorFromPositions(positions, kScale, options), std::invalid_argument);
}

TEST(TemporalError, usesTheSampleStandardDeviationPerPosition)
{
    // Samples 1, 2, 3 in x: mean 2, sum of squares 2, n - 1 = 2, sigma 1.
    const std::vector<std::vector<CentroidSample>> positions{{{1.0, 5.0}, {2.0, 5.0}, {3.0, 5.0}}};
    const auto te = temporalErrorFromPositions(positions, kScale);
    EXPECT_DOUBLE_EQ(te.sigma_x_px[0], 1.0);
    EXPECT_DOUBLE_EQ(te.sigma_y_px[0], 0.0);
}

TEST(TemporalError, isStableForLargeCoordinates)
{
    const std::vector<std::vector<CentroidSample>> positions{
        {{2047.0001, 0.0}, {2047.0002, 0.0}, {2047.0003, 0.0}}};
    EXPECT_NEAR(temporalErrorFromPositions(positions, kScale).sigma_x_px[0], 1e-4, 1e-9);
}

TEST(TemporalError, rejectsBadInputNamingTheProblem)
{
    EXPECT_THROW(temporalErrorFromPositions({}, kScale), std::invalid_argument);
    const std::vector<std::vector<CentroidSample>> one_sample{{{1.0, 1.0}, {1.1, 1.0}}, {{1.0, 1.0}}};
    try {
        temporalErrorFromPositions(one_sample, kScale);
        FAIL() << "a position with one sample was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("position 1"), std::string::npos) << e.what();
    }
    const std::vector<std::vector<CentroidSample>> nan_sample{
        {{1.0, 1.0}, {std::numeric_limits<double>::quiet_NaN(), 1.0}}};
    try {
        temporalErrorFromPositions(nan_sample, kScale);
        FAIL() << "a NaN sample was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench
