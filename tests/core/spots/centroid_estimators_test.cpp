#include "core/spots/centroid_estimators.h"
#include "spot_simulation.h"

#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace starbench {
namespace {

constexpr CentroidEstimator kAll[] = {CentroidEstimator::ThresholdedCog, CentroidEstimator::SquaredCog,
                                      CentroidEstimator::IterativeWeightedCog, CentroidEstimator::GaussianFit};

TEST(CentroidEstimators, namesRoundTripAndAnUnknownNameIsNamedInTheError)
{
    for (const auto e : kAll)
        EXPECT_EQ(parseEstimator(estimatorName(e)), e);
    EXPECT_EQ(estimatorName(CentroidEstimator::GaussianFit), "gauss");
    try {
        parseEstimator("moffat");
        FAIL() << "unknown estimator accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_EQ(std::string(e.what()), "centroid estimator: expected one of cog, cog2, iwc, gauss, got \"moffat\"");
    }
    // The table covers the enum, in its order, and names each value once.
    EXPECT_EQ(kCentroidEstimatorNames.values(), std::vector<CentroidEstimator>(std::begin(kAll), std::end(kAll)));
    EXPECT_EQ(kCentroidEstimatorNames.known(), "cog, cog2, iwc, gauss");
    EXPECT_THROW(estimatorName(static_cast<CentroidEstimator>(9)), std::invalid_argument);
}

TEST(CentroidEstimators, windowsLargerThanTheStackScratchSpaceGiveTheSameSpot)
{
    // The estimators keep their scratch space on the stack up to 64 x 64 and fall back to
    // the heap beyond: an 81 x 81 window with the spot placed as in a 15 x 15 one must give
    // the same answer (the border is far from the spot in both).
    const test::SpotSimulator sim(1);
    const auto small = sim.renderNoiseFree(15, {7.23, 6.71, 1.2, 30000.0});
    const auto large = sim.renderNoiseFree(81, {40.23, 39.71, 1.2, 30000.0});
    for (const auto e : kAll) {
        const auto a = centroidWindow({small.data(), 15, 15, 15, 0, 0}, e);
        const auto b = centroidWindow({large.data(), 81, 81, 81, -33, -33}, e);
        ASSERT_TRUE(a && b) << estimatorName(e);
        EXPECT_NEAR(b->x_px, a->x_px, 2e-3) << estimatorName(e);
        EXPECT_NEAR(b->y_px, a->y_px, 2e-3) << estimatorName(e);
        EXPECT_NEAR(b->x_px, 7.23, 0.01) << estimatorName(e);
        EXPECT_EQ(b->pixel_count, a->pixel_count) << estimatorName(e);
    }
}

TEST(CentroidEstimators, everyEstimatorFindsANoiseFreeSpotInDetectorCoordinates)
{
    const test::SpotSimulator sim(1);
    const auto px = sim.renderNoiseFree(15, {7.23, 6.71, 1.0, 30000.0});
    for (const auto e : kAll) {
        const auto spot = centroidWindow({px.data(), 15, 15, 15, 500, 300}, e);
        ASSERT_TRUE(spot) << estimatorName(e);
        EXPECT_NEAR(spot->x_px, 507.23, 0.02) << estimatorName(e);
        EXPECT_NEAR(spot->y_px, 306.71, 0.02) << estimatorName(e);
        EXPECT_NEAR(spot->background_adu, 120.0, 1.0) << estimatorName(e);
        EXPECT_GT(spot->peak_adu, 0.1 * 30000.0) << estimatorName(e);
        EXPECT_GT(spot->snr, 100.0) << estimatorName(e);
        EXPECT_GT(spot->sigma_x_px, 0.0) << estimatorName(e);
        EXPECT_LT(spot->sigma_x_px, 0.02) << estimatorName(e);
        EXPECT_EQ(spot->flags, 0u) << estimatorName(e);
    }
}

TEST(CentroidEstimators, gaussianFitRecoversWidthAndFlux)
{
    const test::SpotSimulator sim(1);
    const auto px = sim.renderNoiseFree(15, {7.4, 7.1, 0.9, 20000.0});
    const auto spot = centroidWindow({px.data(), 15, 15, 15, 0, 0}, CentroidEstimator::GaussianFit);
    ASSERT_TRUE(spot);
    EXPECT_NEAR(spot->psf_sigma_px, 0.9, 0.005);
    EXPECT_NEAR(spot->energy_adu, 20000.0, 40.0);
    EXPECT_NEAR(spot->background_adu, 120.0, 0.2);
    const auto iwc = centroidWindow({px.data(), 15, 15, 15, 0, 0}, CentroidEstimator::IterativeWeightedCog);
    ASSERT_TRUE(iwc);
    EXPECT_NEAR(iwc->psf_sigma_px, 0.9, 0.01);
    EXPECT_NEAR(iwc->energy_adu, 20000.0, 200.0);
}

TEST(CentroidEstimators, reportedUncertaintyMatchesTheScatter)
{
    // 400 trials: the RMS scatter is known to +-3.5 %.
    for (const auto e : kAll) {
        test::SpotSimulator sim(9);
        double sum_err2 = 0.0;
        double sum_reported2 = 0.0;
        constexpr int kTrials = 400;
        for (int t = 0; t < kTrials; ++t) {
            const test::StarTruth star{7.0 + sim.uniform(-0.5, 0.5), 7.0 + sim.uniform(-0.5, 0.5), 1.0, 5000.0};
            const auto px = sim.renderWindow(15, star);
            const auto spot = centroidWindow({px.data(), 15, 15, 15, 0, 0}, e);
            ASSERT_TRUE(spot);
            sum_err2 += (spot->x_px - star.x_px) * (spot->x_px - star.x_px);
            sum_reported2 += spot->sigma_x_px * spot->sigma_x_px;
        }
        const double ratio = std::sqrt(sum_err2 / sum_reported2);
        if (e == CentroidEstimator::ThresholdedCog) {
            // Its figure ignores pixels crossing the threshold with the noise: a floor.
            EXPECT_GT(ratio, 1.0) << "scatter / reported " << ratio;
            EXPECT_LT(ratio, 1.5) << "scatter / reported " << ratio;
        } else {
            EXPECT_NEAR(ratio, 1.0, 0.15) << estimatorName(e) << ": scatter / reported " << ratio;
        }
    }
}

TEST(CentroidEstimators, flagSaturationAndASpotReachingTheWindowBorder)
{
    test::SensorModel sensor;
    sensor.full_well_adu = 4095;
    const test::SpotSimulator sim(1, sensor);
    const auto px = sim.renderNoiseFree(11, {5.0, 5.0, 0.6, 400000.0});
    EstimatorOptions options;
    options.saturation_adu = 4095;
    for (const auto e : kAll) {
        const auto spot = centroidWindow({px.data(), 11, 11, 11, 0, 0}, e, options);
        ASSERT_TRUE(spot) << estimatorName(e);
        EXPECT_TRUE(spot->saturated) << estimatorName(e);
        EXPECT_TRUE(spot->flags & kSpotSaturated) << estimatorName(e);
    }
    const auto edge = sim.renderNoiseFree(15, {1.0, 7.0, 1.2, 30000.0});
    const auto spot = centroidWindow({edge.data(), 15, 15, 15, 0, 0}, CentroidEstimator::ThresholdedCog);
    ASSERT_TRUE(spot);
    EXPECT_TRUE(spot->flags & kSpotTouchesEdge);
}

TEST(CentroidEstimators, findNothingInPureNoise)
{
    test::SpotSimulator sim(3);
    for (const auto e : kAll) {
        int found = 0;
        for (int t = 0; t < 40; ++t) {
            const auto px = sim.renderWindow(15, {7.0, 7.0, 1.0, 0.0});
            found += centroidWindow({px.data(), 15, 15, 15, 0, 0}, e).has_value() ? 1 : 0;
        }
        EXPECT_EQ(found, 0) << estimatorName(e);
    }
}

TEST(CentroidEstimators, rejectTooSmallWindowsAndImpossibleOptionsByName)
{
    const std::vector<std::uint16_t> px(15 * 15, 100);
    const ImageView16 window{px.data(), 15, 15, 15, 0, 0};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto expectNamed = [&](const EstimatorOptions &options, const char *name) {
        for (const auto e : kAll) {
            try {
                centroidWindow(window, e, options);
                ADD_FAILURE() << name << " accepted by " << estimatorName(e);
            } catch (const std::invalid_argument &err) {
                EXPECT_NE(std::string(err.what()).find(name), std::string::npos) << err.what();
            }
        }
    };
    EstimatorOptions o;
    o.threshold_sigma = nan;
    expectNamed(o, "threshold_sigma");
    o = {};
    o.gain_e_per_adu = 0.0;
    expectNamed(o, "gain_e_per_adu");
    o = {};
    o.max_iterations = 0;
    expectNamed(o, "max_iterations");
    o = {};
    o.psf_sigma_px = -1.0;
    expectNamed(o, "psf_sigma_px");
    o = {};
    o.iwc_weight_factor = nan;
    expectNamed(o, "iwc_weight_factor");
    for (const auto e : kAll) {
        EXPECT_THROW(centroidWindow({}, e), std::invalid_argument) << estimatorName(e);
        EXPECT_THROW(centroidWindow({px.data(), 2, 2, 2, 0, 0}, e), std::invalid_argument) << estimatorName(e);
        EXPECT_THROW(centroidWindow({px.data(), 15, 15, 10, 0, 0}, e), std::invalid_argument) << estimatorName(e);
    }
    EXPECT_THROW(centroidWindow({px.data(), 4, 4, 4, 0, 0}, CentroidEstimator::GaussianFit), std::invalid_argument);
}

TEST(CentroidEstimators, iwcWeightFactorIsNarrowForBackgroundLimitedAndWideForPhotonLimitedSpots)
{
    // 1 px spot, 5 ADU noise: at 300 ADU the background dominates the variance and a
    // narrow weight wins; at 10^7 ADU the shot noise does and the widest one wins.
    const double faint = iwcWeightFactorFor(1.0, 300.0, 5.0, 1.0);
    const double bright = iwcWeightFactorFor(1.0, 1e7, 5.0, 1.0);
    EXPECT_LE(faint, 1.4);
    EXPECT_DOUBLE_EQ(bright, 2.3);
    EXPECT_LT(faint, bright);
    // Brighter never asks for a narrower weight.
    double previous = 0.0;
    for (const double flux : {300.0, 1000.0, 3000.0, 10000.0, 30000.0, 1e5, 1e6}) {
        const double factor = iwcWeightFactorFor(1.0, flux, 5.0, 1.0);
        EXPECT_GE(factor, previous) << flux;
        previous = factor;
    }
    // A 0.35 px spot: every factor but the widest leaves the weighted product narrower
    // than 0.55 px, where the sampling S-curve steepens.
    EXPECT_DOUBLE_EQ(iwcWeightFactorFor(0.35, 300.0, 5.0, 1.0), 2.3);
    EXPECT_THROW(iwcWeightFactorFor(0.0, 300.0, 5.0, 1.0), std::invalid_argument);
    EXPECT_THROW(iwcWeightFactorFor(1.0, -1.0, 5.0, 1.0), std::invalid_argument);
    EXPECT_THROW(iwcWeightFactorFor(1.0, 300.0, std::nan(""), 1.0), std::invalid_argument);
    EXPECT_THROW(iwcWeightFactorFor(1.0, 300.0, 5.0, 0.0), std::invalid_argument);
}

} // namespace
} // namespace starbench
