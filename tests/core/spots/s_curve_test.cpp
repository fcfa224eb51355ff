// The systematic "S-curve" error of each estimator versus the sub-pixel phase of the
// star, on 15 x 15 windows at 40 000 e- (the table in docs/SPOTS.md comes from here).
#include "core/spots/centroid_estimators.h"
#include "spot_simulation.h"

#include <cstdio>
#include <gtest/gtest.h>

namespace starbench {
namespace {

constexpr int kWindowPx = 15;
constexpr CentroidEstimator kAll[] = {CentroidEstimator::ThresholdedCog, CentroidEstimator::SquaredCog,
                                      CentroidEstimator::IterativeWeightedCog, CentroidEstimator::GaussianFit};

// Bias in x of a noise-free spot at phase (0 = pixel centre, 0.5 = pixel edge).
double noiseFreeBias(CentroidEstimator estimator, double sigma_px, double phase)
{
    const test::SpotSimulator sim(1);
    const test::StarTruth star{7.0 + phase, 7.0, sigma_px, 40000.0};
    const auto px = sim.renderNoiseFree(kWindowPx, star);
    const auto spot = centroidWindow({px.data(), kWindowPx, kWindowPx, kWindowPx, 0, 0}, estimator);
    EXPECT_TRUE(spot.has_value());
    return spot ? spot->x_px - star.x_px : 1.0;
}

double maxAbsBias(CentroidEstimator estimator, double sigma_px)
{
    double worst = 0.0;
    for (int i = 0; i <= 10; ++i)
        worst = std::max(worst, std::fabs(noiseFreeBias(estimator, sigma_px, 0.05 * i)));
    return worst;
}

TEST(SCurve, tableOfTheWorstNoiseFreeBiasOfEveryEstimator)
{
    for (const double sigma : {0.35, 0.5, 0.8, 1.2}) {
        std::printf("S-curve sigma %.2f px:", sigma);
        for (const auto e : kAll)
            std::printf("  %s %.5f", std::string(estimatorName(e)).c_str(), maxAbsBias(e, sigma));
        std::printf("  (max |bias| px)\n");
    }
    EXPECT_LT(maxAbsBias(CentroidEstimator::GaussianFit, 0.8), 0.001);
    EXPECT_LT(maxAbsBias(CentroidEstimator::IterativeWeightedCog, 0.8), 0.001);
    // The thresholded CoGs are pulled towards the pixel centre: a real, visible S-curve.
    EXPECT_GT(maxAbsBias(CentroidEstimator::ThresholdedCog, 0.35), 0.005);
    EXPECT_GT(maxAbsBias(CentroidEstimator::SquaredCog, 0.5), 0.005);
    EXPECT_GT(maxAbsBias(CentroidEstimator::SquaredCog, 0.8), 0.001);
}

TEST(SCurve, isOddInThePhaseAndZeroAtPixelCentreAndEdge)
{
    for (const auto e : kAll) {
        EXPECT_NEAR(noiseFreeBias(e, 0.6, 0.0), 0.0, 1e-4) << estimatorName(e);
        EXPECT_NEAR(noiseFreeBias(e, 0.6, 0.5), 0.0, 1e-4) << estimatorName(e);
        EXPECT_NEAR(noiseFreeBias(e, 0.6, 0.2), -noiseFreeBias(e, 0.6, -0.2), 1e-4) << estimatorName(e);
    }
}

TEST(SCurve, meanErrorWithNoiseStaysBelowAMilliPixelAtSigmaEightTenthsAnd40000Electrons)
{
    // 250 trials per phase: the mean of errors of ~0.004 px RMS is known to +-0.00025 px.
    constexpr int kTrials = 250;
    test::SpotSimulator sim(77);
    for (const auto e : {CentroidEstimator::IterativeWeightedCog, CentroidEstimator::GaussianFit}) {
        for (const double phase : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) {
            double sum = 0.0;
            for (int t = 0; t < kTrials; ++t) {
                const test::StarTruth star{7.0 + phase, 7.0 + sim.uniform(-0.5, 0.5), 0.8, 40000.0};
                const auto px = sim.renderWindow(kWindowPx, star);
                const auto spot = centroidWindow({px.data(), kWindowPx, kWindowPx, kWindowPx, 0, 0}, e);
                ASSERT_TRUE(spot);
                sum += spot->x_px - star.x_px;
            }
            std::printf("S-curve with noise %s phase %.1f: mean error %+.5f px\n",
                        std::string(estimatorName(e)).c_str(), phase, sum / kTrials);
            EXPECT_LT(std::fabs(sum / kTrials), 0.001) << estimatorName(e) << " phase " << phase;
        }
    }
}

} // namespace
} // namespace starbench
