#include "core/spots/window_centroid.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace starbench {
namespace {

// A noise-free pixel-integrated Gaussian spot over a flat background.
std::vector<std::uint16_t> gaussianWindow(int size, double cx, double cy, double sigma, double total,
                                          double background)
{
    auto fraction = [sigma](int p, double c) {
        const double k = 1.0 / (std::sqrt(2.0) * sigma);
        return 0.5 * (std::erf((p + 0.5 - c) * k) - std::erf((p - 0.5 - c) * k));
    };
    std::vector<std::uint16_t> px(static_cast<std::size_t>(size * size));
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c)
            px[static_cast<std::size_t>(r * size + c)] =
                static_cast<std::uint16_t>(std::lround(background + total * fraction(c, cx) * fraction(r, cy)));
    return px;
}

TEST(WindowCentroid, symmetricSpotOnAPixelCentreIsUnbiased)
{
    const auto px = gaussianWindow(15, 7.0, 7.0, 0.8, 20000.0, 100.0);
    const ImageView16 view{px.data(), 15, 15, 15, 1000, 500};
    const auto spot = centroidThresholdedCog(view);
    ASSERT_TRUE(spot);
    EXPECT_NEAR(spot->x_px, 1007.0, 1e-3);
    EXPECT_NEAR(spot->y_px, 507.0, 1e-3);
    EXPECT_NEAR(spot->background_adu, 100.0, 0.5);
    EXPECT_GT(spot->energy_adu, 19000.0);
    EXPECT_LE(spot->energy_adu, 20100.0);
    EXPECT_FALSE(spot->saturated);
}

TEST(WindowCentroid, followsASubPixelShift)
{
    const auto px = gaussianWindow(15, 7.3, 6.8, 1.0, 30000.0, 100.0);
    const auto spot = centroidThresholdedCog({px.data(), 15, 15, 15, 0, 0});
    ASSERT_TRUE(spot);
    // Thresholded CoG is pulled towards the pixel centre (its S-curve); within 0.05 px here.
    EXPECT_NEAR(spot->x_px, 7.3, 0.05);
    EXPECT_NEAR(spot->y_px, 6.8, 0.05);
    EXPECT_GT(spot->x_px, 7.2);
    EXPECT_LT(spot->y_px, 6.9);
}

TEST(WindowCentroid, flagsSaturation)
{
    const auto px = gaussianWindow(11, 5.0, 5.0, 0.5, 400000.0, 100.0);
    std::vector<std::uint16_t> clipped = px;
    for (auto &v : clipped)
        v = std::min<std::uint16_t>(v, 4095);
    CogOptions options;
    options.saturation_adu = 4095;
    const auto spot = centroidThresholdedCog({clipped.data(), 11, 11, 11, 0, 0}, options);
    ASSERT_TRUE(spot);
    EXPECT_TRUE(spot->saturated);
}

TEST(WindowCentroid, findsNothingInAFlatWindow)
{
    const std::vector<std::uint16_t> flat(15 * 15, 100);
    EXPECT_FALSE(centroidThresholdedCog({flat.data(), 15, 15, 15, 0, 0}));
}

TEST(WindowCentroid, findsNothingInPureNoise)
{
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(120.0, 6.7);
    std::vector<std::uint16_t> px(64 * 64);
    int found = 0;
    for (int trial = 0; trial < 50; ++trial) {
        for (auto &v : px)
            v = static_cast<std::uint16_t>(std::lround(noise(rng)));
        found += centroidThresholdedCog({px.data(), 64, 64, 64, 0, 0}).has_value() ? 1 : 0;
    }
    EXPECT_EQ(found, 0);
}

// Median (mean of the middle two when even) of a copy, by sorting: the reference.
double sortedMedian(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(WindowCentroid, borderLevelIsTheMedianAndMadOfTheBorderForNarrowAndWideBorders)
{
    // Narrow borders (noise of a few ADU) take the histogram path, wide ones (a bright
    // source on the border, > 1024 ADU span) the selection path; odd and even border
    // lengths; both must give the sorted median and 1.4826 x MAD.
    std::mt19937_64 rng(7);
    for (const int width : {5, 6, 15}) {
        for (const double spread : {0.4, 3.0, 40.0, 2000.0}) {
            for (int trial = 0; trial < 20; ++trial) {
                const int height = width + trial % 2;
                std::normal_distribution<double> noise(500.0 + 3000.0 * (spread > 1000.0), spread);
                std::vector<std::uint16_t> px(static_cast<std::size_t>(width * height));
                for (auto &v : px)
                    v = static_cast<std::uint16_t>(std::clamp(std::lround(noise(rng)), 0l, 65535l));
                std::vector<double> border;
                for (int r = 0; r < height; ++r)
                    for (int c = 0; c < width; ++c)
                        if (r == 0 || c == 0 || r == height - 1 || c == width - 1)
                            border.push_back(px[static_cast<std::size_t>(r * width + c)]);
                const double median = sortedMedian(border);
                std::vector<double> deviations;
                for (const double v : border)
                    deviations.push_back(std::fabs(v - median));
                const BorderLevel level = windowBorderLevel({px.data(), width, height, width, 0, 0});
                EXPECT_DOUBLE_EQ(level.background_adu, median) << width << " x " << height << " spread " << spread;
                EXPECT_DOUBLE_EQ(level.noise_adu, std::max(1.4826 * sortedMedian(deviations), 0.5))
                    << width << " x " << height << " spread " << spread;
            }
        }
    }
}

TEST(WindowCentroid, allocationFreeMeasurementMatchesFindThresholdedSpot)
{
    const auto px = gaussianWindow(15, 7.3, 6.6, 1.1, 20000.0, 100.0);
    const ImageView16 view{px.data(), 15, 15, 15, 40, 60};
    const auto found = findThresholdedSpot(view, {});
    std::vector<int> indices(15 * 15, -1);
    const auto summary = measureThresholdedSpot(view, {}, indices.data());
    ASSERT_TRUE(found && summary);
    EXPECT_DOUBLE_EQ(summary->cog.x_px, found->cog.x_px);
    EXPECT_DOUBLE_EQ(summary->cog.y_px, found->cog.y_px);
    ASSERT_EQ(summary->cog.pixel_count, static_cast<int>(found->pixel_indices.size()));
    EXPECT_TRUE(std::equal(found->pixel_indices.begin(), found->pixel_indices.end(), indices.begin()));
    // The radial moment of a wide noise-free spot is about 2 (sigma^2 + 1/12), a little
    // less as the threshold cuts the wings.
    EXPECT_NEAR(summary->radial_moment_px2, 2.0 * (1.1 * 1.1 + 1.0 / 12.0), 0.25);
    EXPECT_LT(summary->radial_moment_px2, 2.0 * (1.1 * 1.1 + 1.0 / 12.0));
}

TEST(WindowCentroid, rejectsATooSmallWindow)
{
    const std::vector<std::uint16_t> tiny(4, 100);
    EXPECT_THROW(centroidThresholdedCog({tiny.data(), 2, 2, 2, 0, 0}), std::invalid_argument);
    EXPECT_THROW(centroidThresholdedCog({}), std::invalid_argument);
}

TEST(BrightestPixel, isReportedInDetectorCoordinates)
{
    std::vector<std::uint16_t> px(20 * 10, 5);
    px[3 * 20 + 17] = 900;
    const PixelLocation peak = findBrightestPixel({px.data(), 20, 10, 20, 100, 200});
    EXPECT_EQ(peak.x, 117);
    EXPECT_EQ(peak.y, 203);
    EXPECT_EQ(peak.value, 900);
    EXPECT_THROW(findBrightestPixel({}), std::invalid_argument);
}

} // namespace
} // namespace starbench
