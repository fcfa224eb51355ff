// Monte-Carlo accuracy of the window estimators against the Cramer-Rao bound, on
// simulated 15 x 15 windows with known truth (20 e-/px background, 5 e- read noise).
//
// Each trial's error is normalised by the bound at its own true position, so phases,
// fluxes and widths can share one statistic: ratio = sqrt(mean((err / bound)^2)) over
// the x and y errors. For Gaussian errors its relative standard error is 1 / sqrt(2 n)
// for n normalised errors; 300 trials give n = 600 and +-2.9 %.
#include "core/spots/centroid_estimators.h"
#include "core/spots/cramer_rao.h"
#include "spot_simulation.h"

#include <cstdio>
#include <gtest/gtest.h>

namespace starbench {
namespace {

constexpr int kWindowPx = 15;
constexpr int kTrials = 300;

struct RatioResult {
    double ratio = 0.0;
    int lost = 0;  // trials where the estimator found no spot
};

RatioResult ratioToBound(CentroidEstimator estimator, double sigma_px, double total_e, std::uint64_t seed,
                         double iwc_factor = 0.0)
{
    test::SpotSimulator sim(seed);
    const test::SensorModel &sensor = sim.sensor();
    EstimatorOptions options;
    options.iwc_weight_factor = iwc_factor;
    const PsfModel psf{sigma_px, total_e, sensor.background_e_per_px, sensor.read_noise_e, sensor.gain_e_per_adu};
    double sum_z2 = 0.0;
    int n = 0;
    RatioResult result;
    for (int t = 0; t < kTrials; ++t) {
        const test::StarTruth star{7.0 + sim.uniform(-0.5, 0.5), 7.0 + sim.uniform(-0.5, 0.5), sigma_px, total_e};
        const auto px = sim.renderWindow(kWindowPx, star);
        const auto spot = centroidWindow({px.data(), kWindowPx, kWindowPx, kWindowPx, 0, 0}, estimator, options);
        if (!spot) {
            ++result.lost;
            continue;
        }
        const CentroidBound bound = centroidCramerRaoBound(psf, star.x_px, star.y_px, kWindowPx);
        const double zx = (spot->x_px - star.x_px) / bound.sigma_x_px;
        const double zy = (spot->y_px - star.y_px) / bound.sigma_y_px;
        sum_z2 += zx * zx + zy * zy;
        n += 2;
    }
    result.ratio = std::sqrt(sum_z2 / n);
    return result;
}

TEST(AccuracyVsBound, gaussianFitIsWithinTenPercentOfTheBoundOverTheWholeRange)
{
    std::uint64_t seed = 100;
    for (const double sigma : {0.35, 0.5, 0.7, 1.0, 1.5}) {
        for (const double flux : {1000.0, 6000.0, 40000.0}) {
            const RatioResult r = ratioToBound(CentroidEstimator::GaussianFit, sigma, flux, ++seed);
            std::printf("gauss sigma %.2f px  %6.0f e-  RMS / CRLB %.3f  lost %d\n", sigma, flux, r.ratio, r.lost);
            EXPECT_EQ(r.lost, 0) << "sigma " << sigma << " flux " << flux;
            EXPECT_LE(r.ratio, 1.10) << "sigma " << sigma << " flux " << flux;
            EXPECT_GE(r.ratio, 0.90) << "an estimator cannot beat the bound: sigma " << sigma << " flux " << flux;
        }
    }
}

TEST(AccuracyVsBound, iwcWithAWeightOfOneAndAHalfToTwoPsfSigmaIsWithinTenPercentFromSixTenthsPixel)
{
    std::uint64_t seed = 200;
    for (const double sigma : {0.6, 0.8, 1.0, 1.5}) {
        for (const double flux : {1000.0, 6000.0, 40000.0}) {
            const RatioResult r = ratioToBound(CentroidEstimator::IterativeWeightedCog, sigma, flux, ++seed);
            std::printf("iwc   sigma %.2f px  %6.0f e-  RMS / CRLB %.3f  lost %d\n", sigma, flux, r.ratio, r.lost);
            EXPECT_EQ(r.lost, 0) << "sigma " << sigma << " flux " << flux;
            EXPECT_LE(r.ratio, 1.10) << "sigma " << sigma << " flux " << flux;
            EXPECT_GE(r.ratio, 0.90) << "sigma " << sigma << " flux " << flux;
        }
    }
}

TEST(AccuracyVsBound, iwcWithAWeightOfOnePsfSigmaPeakLocksAndMissesTheBound)
{
    // Fixed weight = 1 x PSF sigma, known width: the sampled fixed point's S-curve is
    // large and the correction cannot undo the variance it costs at high flux.
    const RatioResult narrow = ratioToBound(CentroidEstimator::IterativeWeightedCog, 0.6, 40000.0, 301, 1.0);
    const RatioResult chosen = ratioToBound(CentroidEstimator::IterativeWeightedCog, 0.6, 40000.0, 301, 0.0);
    std::printf("iwc   sigma 0.60 px  40000 e-  weight 1.0 sigma: RMS / CRLB %.3f (automatic %.3f)\n", narrow.ratio,
                chosen.ratio);
    EXPECT_GT(narrow.ratio, 1.15);
    EXPECT_LT(chosen.ratio, narrow.ratio);
}

} // namespace
} // namespace starbench
