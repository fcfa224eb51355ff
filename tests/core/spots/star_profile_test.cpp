#include "core/spots/star_profile.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace starbench {
namespace {

constexpr double kGaussianFwhmPerSigma = 2.3548200450309493;  // 2 sqrt(2 ln 2)

// A circular Gaussian sampled at the pixel centres of a size x size window at (origin, origin).
std::vector<std::uint16_t> gaussian(int size, double cx, double cy, double sigma_px, double peak_adu, double bg_adu,
                                    int origin)
{
    std::vector<std::uint16_t> pixels(static_cast<std::size_t>(size * size));
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            const double dx = origin + c - cx;
            const double dy = origin + r - cy;
            const double v = bg_adu + peak_adu * std::exp(-(dx * dx + dy * dy) / (2 * sigma_px * sigma_px));
            pixels[static_cast<std::size_t>(r * size + c)] = static_cast<std::uint16_t>(std::lround(v));
        }
    return pixels;
}

TEST(StarProfile, gaussianFwhmAndHfdAreTwoPointThreeFiveFourEightSigma)
{
    for (const double sigma : {1.5, 2.0, 3.0}) {
        const int origin = 1000;
        const double cx = 1015.3;
        const double cy = 1014.8;
        const auto pixels = gaussian(31, cx, cy, sigma, 20000.0, 100.0, origin);
        const ImageView16 view{pixels.data(), 31, 31, 31, origin, origin};
        const StarProfileMetrics m = measureStarProfile(view, cx, cy, 100.0);
        ASSERT_TRUE(m.valid);
        const double expected = kGaussianFwhmPerSigma * sigma;
        EXPECT_NEAR(m.fwhm_x_px, expected, 0.04 * expected) << "sigma " << sigma;
        EXPECT_NEAR(m.fwhm_y_px, expected, 0.04 * expected) << "sigma " << sigma;
        EXPECT_NEAR(m.hfd_px, expected, 0.02 * expected) << "sigma " << sigma;
        EXPECT_GT(m.peak_adu, 18000.0);
        EXPECT_LE(m.peak_adu, 20000.0);
    }
}

TEST(StarProfile, widerStarHasLargerHfd)
{
    const auto narrow = gaussian(31, 15, 15, 1.5, 10000, 50, 0);
    const auto wide = gaussian(31, 15, 15, 3.0, 10000, 50, 0);
    const double hfd_narrow = measureStarProfile({narrow.data(), 31, 31, 31, 0, 0}, 15, 15, 50).hfd_px;
    const double hfd_wide = measureStarProfile({wide.data(), 31, 31, 31, 0, 0}, 15, 15, 50).hfd_px;
    EXPECT_NEAR(hfd_wide / hfd_narrow, 2.0, 0.05);
}

TEST(StarProfile, halfMaximumWidthOfATriangle)
{
    // 0 1 2 3 4 3 2 1 0: half of 4 (2) is reached at samples 2 and 6.
    EXPECT_DOUBLE_EQ(fullWidthAtHalfMaximum({0, 1, 2, 3, 4, 3, 2, 1, 0}), 4.0);
    EXPECT_DOUBLE_EQ(fullWidthAtHalfMaximum({4, 3, 2, 1, 0}), 0.0);  // no left crossing
}

TEST(StarProfile, flatWindowHasNoStar)
{
    const std::vector<std::uint16_t> flat(121, 300);
    EXPECT_FALSE(measureStarProfile({flat.data(), 11, 11, 11, 0, 0}, 5, 5, 300).valid);
    EXPECT_FALSE(measureStarProfile({flat.data(), 11, 11, 11, 0, 0}, 50, 5, 200).valid);  // centroid outside
}

} // namespace
} // namespace starbench
