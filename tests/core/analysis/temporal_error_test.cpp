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
