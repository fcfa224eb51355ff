#include "core/spots/cramer_rao.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace starbench {
namespace {

TEST(CramerRao, photonLimitedBoundOfAWideSpotApproachesTheWellSampledFormula)
{
    // Wide spot, no background or read noise: sigma_x -> sqrt(sigma^2 + 1/12) / sqrt(N)
    // (the pixel's 1/12 px^2 is the only sampling cost).
    const PsfModel psf{2.0, 1e6, 0.0, 0.0, 1e-3};
    const CentroidBound bound = centroidCramerRaoBoundKnownPsf(psf, 20.3, 11.1, 31);
    const double well_sampled = std::sqrt(4.0 + 1.0 / 12.0) / 1e3;
    EXPECT_NEAR(bound.sigma_x_px / well_sampled, 1.0, 0.01);
    EXPECT_NEAR(bound.sigma_y_px / well_sampled, 1.0, 0.01);
}

TEST(CramerRao, boundFallsAsOneOverRootFluxWhenPhotonLimited)
{
    const PsfModel faint{0.8, 1e5, 0.0, 0.0, 1e-3};
    const PsfModel bright{0.8, 4e5, 0.0, 0.0, 1e-3};
    const double ratio = centroidCramerRaoBoundKnownPsf(faint, 3.2, 3.0, 15).sigma_x_px
                         / centroidCramerRaoBoundKnownPsf(bright, 3.2, 3.0, 15).sigma_x_px;
    EXPECT_NEAR(ratio, 2.0, 0.01);
}

TEST(CramerRao, readNoiseAndBackgroundRaiseTheBound)
{
    const double clean = centroidCramerRaoBound({0.8, 2000.0, 0.0, 0.0}, 7.2, 7.0, 15).sigma_x_px;
    const double read = centroidCramerRaoBound({0.8, 2000.0, 0.0, 5.0}, 7.2, 7.0, 15).sigma_x_px;
    const double both = centroidCramerRaoBound({0.8, 2000.0, 20.0, 5.0}, 7.2, 7.0, 15).sigma_x_px;
    EXPECT_GT(read, clean * 1.05);
    EXPECT_GT(both, read * 1.05);
}

TEST(CramerRao, estimatingFluxBackgroundAndWidthNeverLowersTheBound)
{
    for (const double phase : {0.0, 0.17, 0.33, 0.5}) {
        const PsfModel psf{0.5, 5000.0, 20.0, 5.0};
        const CentroidBound full = centroidCramerRaoBound(psf, 7.0 + phase, 7.0 - phase, 15);
        const CentroidBound known = centroidCramerRaoBoundKnownPsf(psf, 7.0 + phase, 7.0 - phase, 15);
        EXPECT_GE(full.sigma_x_px, known.sigma_x_px * (1.0 - 1e-12));
        EXPECT_LT(full.sigma_x_px, known.sigma_x_px * 1.5);
    }
}

TEST(CramerRao, aSharpSpotIsHarderToLocateOnAPixelCentreThanOnAPixelEdge)
{
    // At 0.35 px a centred spot keeps most light in one pixel, whose content hardly
    // changes with x; split across an edge, every shift moves light between two pixels.
    // A wide spot does not care.
    const PsfModel sharp{0.35, 5000.0, 20.0, 5.0};
    EXPECT_GT(centroidCramerRaoBound(sharp, 7.0, 7.0, 15).sigma_x_px,
              1.1 * centroidCramerRaoBound(sharp, 7.5, 7.0, 15).sigma_x_px);
    const PsfModel wide{1.5, 5000.0, 20.0, 5.0};
    EXPECT_NEAR(centroidCramerRaoBound(wide, 7.0, 7.0, 15).sigma_x_px,
                centroidCramerRaoBound(wide, 7.5, 7.0, 15).sigma_x_px, 1e-3 * centroidCramerRaoBound(wide, 7.0, 7.0, 15).sigma_x_px);
}

TEST(CramerRao, dependsOnlyOnTheSubPixelPhase)
{
    const PsfModel psf{0.7, 3000.0, 20.0, 5.0};
    EXPECT_NEAR(centroidCramerRaoBound(psf, 7.3, 7.1, 15).sigma_x_px,
                centroidCramerRaoBound(psf, 1007.3, 207.1, 15).sigma_x_px, 1e-12);
}

TEST(CramerRao, rejectsImpossibleModels)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(centroidCramerRaoBound({0.0, 1000.0, 20.0, 5.0}, 7.0, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({nan, 1000.0, 20.0, 5.0}, 7.0, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({0.8, -1.0, 20.0, 5.0}, 7.0, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({0.8, 1000.0, -20.0, 5.0}, 7.0, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({0.8, 1000.0, 20.0, 5.0, 0.0}, 7.0, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({0.8, 1000.0, 20.0, 5.0}, nan, 7.0, 15), std::invalid_argument);
    EXPECT_THROW(centroidCramerRaoBound({0.8, 1000.0, 20.0, 5.0}, 7.0, 7.0, 2), std::invalid_argument);
    try {
        centroidCramerRaoBound({0.8, 1000.0, 20.0, -5.0}, 7.0, 7.0, 15);
        FAIL() << "negative read noise accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("read_noise_e"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench
