// Full-frame detection on simulated 2048 x 2048 frames: 20 stars at random sub-pixel
// positions, flat background (20 e-/px, 5 e- read noise) and a few hot pixels.
#include "core/spots/cramer_rao.h"
#include "core/spots/detection.h"
#include "spot_simulation.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <limits>

namespace starbench {
namespace {

constexpr int kFramePx = 2048;

std::vector<test::StarTruth> randomStars(test::SpotSimulator &sim, int count, double sigma_px, double min_e,
                                         double max_e)
{
    std::vector<test::StarTruth> stars;
    while (static_cast<int>(stars.size()) < count) {
        const test::StarTruth s{sim.uniform(20.0, kFramePx - 21.0), sim.uniform(20.0, kFramePx - 21.0), sigma_px,
                                min_e * std::pow(max_e / min_e, sim.uniform(0.0, 1.0))};
        const bool clear = std::none_of(stars.begin(), stars.end(), [&](const test::StarTruth &o) {
            return std::hypot(o.x_px - s.x_px, o.y_px - s.y_px) < 60.0;
        });
        if (clear)
            stars.push_back(s);
    }
    return stars;
}

std::vector<std::pair<int, int>> hotPixels(test::SpotSimulator &sim, int count)
{
    std::vector<std::pair<int, int>> hot;
    for (int i = 0; i < count; ++i)
        hot.emplace_back(static_cast<int>(sim.uniform(0.0, kFramePx - 1.0)),
                         static_cast<int>(sim.uniform(0.0, kFramePx - 1.0)));
    return hot;
}

// Matches detections to the truth (nearest within 1.5 px); counts misses and false ones,
// and accumulates the errors normalised by the Cramer-Rao bound.
struct MatchTally {
    int missed = 0;
    int false_detections = 0;
    double sum_z2 = 0.0;
    int n = 0;
    double ratio() const { return std::sqrt(sum_z2 / n); }
};

void match(const std::vector<test::StarTruth> &stars, const DetectionResult &found, const test::SensorModel &sensor,
           int window_px, MatchTally &tally)
{
    std::vector<bool> used(found.spots.size(), false);
    for (const test::StarTruth &star : stars) {
        int best = -1;
        double best_d = 1.5;
        for (std::size_t i = 0; i < found.spots.size(); ++i) {
            const double d = std::hypot(found.spots[i].x_px - star.x_px, found.spots[i].y_px - star.y_px);
            if (d < best_d) {
                best_d = d;
                best = static_cast<int>(i);
            }
        }
        if (best < 0) {
            ++tally.missed;
            continue;
        }
        used[static_cast<std::size_t>(best)] = true;
        const PsfModel psf{star.sigma_px, star.total_e, sensor.background_e_per_px, sensor.read_noise_e};
        const CentroidBound bound = centroidCramerRaoBound(psf, star.x_px, star.y_px, window_px);
        const SpotMeasurement &spot = found.spots[static_cast<std::size_t>(best)];
        const double zx = (spot.x_px - star.x_px) / bound.sigma_x_px;
        const double zy = (spot.y_px - star.y_px) / bound.sigma_y_px;
        tally.sum_z2 += zx * zx + zy * zy;
        tally.n += 2;
    }
    tally.false_detections += static_cast<int>(std::count(used.begin(), used.end(), false));
}

TEST(Detection, findsEveryStarFromAThousandElectronsWithoutFalseDetectionsAndNearTheBound)
{
    // 5 frames per width x 20 stars: the IWC ratio (widths >= 0.6 px) rests on 600
    // normalised errors (+-2.9 %), the fit's on 800 (+-2.5 %).
    test::SpotSimulator sim(2024);
    MatchTally iwc;
    MatchTally fit;
    for (const double sigma : {0.4, 0.7, 1.0, 1.4}) {
        for (int f = 0; f < 5; ++f) {
            const auto stars = randomStars(sim, 20, sigma, 1000.0, 40000.0);
            const auto hot = hotPixels(sim, 6);
            const auto px = sim.renderFrame(kFramePx, kFramePx, stars, hot, 3000);
            const ImageView16 frame{px.data(), kFramePx, kFramePx, kFramePx, 0, 0};
            DetectionOptions options;
            options.estimator = CentroidEstimator::GaussianFit;
            const DetectionResult by_fit = detectSpots(frame, options);
            match(stars, by_fit, sim.sensor(), options.window_px, fit);
            EXPECT_NEAR(by_fit.background_adu, 120.0, 0.5);
            EXPECT_NEAR(by_fit.noise_adu, std::sqrt(45.0), 0.3);
            EXPECT_GE(by_fit.rejected_components, 6);  // the hot pixels at least
            if (sigma >= 0.6) {
                options.estimator = CentroidEstimator::IterativeWeightedCog;
                match(stars, detectSpots(frame, options), sim.sensor(), options.window_px, iwc);
            }
        }
    }
    std::printf("full frames: gauss RMS / CRLB %.3f (%d errors), iwc %.3f (%d errors)\n", fit.ratio(), fit.n,
                iwc.ratio(), iwc.n);
    EXPECT_EQ(fit.missed, 0);
    EXPECT_EQ(fit.false_detections, 0);
    EXPECT_EQ(iwc.missed, 0);
    EXPECT_EQ(iwc.false_detections, 0);
    EXPECT_LE(fit.ratio(), 1.10);
    EXPECT_LE(iwc.ratio(), 1.10);
}

TEST(Detection, findsEveryThousandElectronStarAtTheNarrowestAndWidestPsf)
{
    test::SpotSimulator sim(31);
    for (const double sigma : {0.35, 1.5}) {
        for (int f = 0; f < 2; ++f) {
            const auto stars = randomStars(sim, 20, sigma, 1000.0, 1000.0);
            const auto px = sim.renderFrame(kFramePx, kFramePx, stars, hotPixels(sim, 6), 3000);
            DetectionOptions options;
            options.estimator = CentroidEstimator::GaussianFit;
            MatchTally tally;
            match(stars, detectSpots({px.data(), kFramePx, kFramePx, kFramePx, 0, 0}, options), sim.sensor(),
                  options.window_px, tally);
            EXPECT_EQ(tally.missed, 0) << "sigma " << sigma;
            EXPECT_EQ(tally.false_detections, 0) << "sigma " << sigma;
        }
    }
}

TEST(Detection, findsNothingInANoiseFrameExceptWhatIsThere)
{
    test::SpotSimulator sim(5);
    const auto px = sim.renderFrame(kFramePx, kFramePx, {}, hotPixels(sim, 10), 60000);
    const DetectionResult result = detectSpots({px.data(), kFramePx, kFramePx, kFramePx, 0, 0});
    EXPECT_TRUE(result.spots.empty());
    EXPECT_GE(result.rejected_components, 10);
}

TEST(Detection, flagsSaturatedStarsAndOnesCutByTheFrameEdge)
{
    test::SensorModel sensor;
    sensor.full_well_adu = 4095;
    test::SpotSimulator sim(6, sensor);
    const std::vector<test::StarTruth> stars{{300.3, 400.6, 0.8, 200000.0}, {2.2, 1000.4, 1.0, 20000.0}};
    const auto px = sim.renderFrame(1024, 1024 + 512, stars);
    DetectionOptions options;
    options.saturation_adu = 4095;
    const DetectionResult result = detectSpots({px.data(), 1024, 1536, 1024, 0, 0}, options);
    ASSERT_EQ(result.spots.size(), 2u);
    const SpotMeasurement &bright = result.spots[0];
    EXPECT_NEAR(bright.x_px, 300.3, 0.2);
    EXPECT_TRUE(bright.flags & kSpotSaturated);
    EXPECT_TRUE(bright.saturated);
    const SpotMeasurement &edge = result.spots[1];
    EXPECT_NEAR(edge.y_px, 1000.4, 0.1);
    EXPECT_TRUE(edge.flags & kSpotTouchesEdge);
    EXPECT_FALSE(edge.flags & kSpotSaturated);
}

TEST(Detection, repairsAHotPixelBesideAStarAndFlagsIt)
{
    test::SpotSimulator sim(7);
    const std::vector<test::StarTruth> stars{{500.4, 500.7, 1.0, 10000.0}};
    const auto clean = sim.renderFrame(1024, 1024, stars);
    auto px = clean;
    px[503 * 1024 + 502] = 20000;  // 3 px from the star, inside its window
    DetectionOptions options;
    options.estimator = CentroidEstimator::GaussianFit;
    const DetectionResult result = detectSpots({px.data(), 1024, 1024, 1024, 0, 0}, options);
    ASSERT_EQ(result.spots.size(), 1u);
    EXPECT_TRUE(result.spots[0].flags & kSpotHotPixel);
    const DetectionResult reference = detectSpots({clean.data(), 1024, 1024, 1024, 0, 0}, options);
    ASSERT_EQ(reference.spots.size(), 1u);
    EXPECT_NEAR(result.spots[0].x_px, reference.spots[0].x_px, 0.02);
    EXPECT_NEAR(result.spots[0].y_px, reference.spots[0].y_px, 0.02);
}

TEST(Detection, badPixelMaskHidesMaskedPixelsAndFlagsSpotsThatHadOne)
{
    test::SpotSimulator sim(8);
    const std::vector<test::StarTruth> stars{{200.5, 300.2, 1.0, 20000.0}};
    auto px = sim.renderFrame(512, 512, stars);
    std::vector<std::uint8_t> mask(512 * 512, 0);
    // A bright defect cluster (3 x 1) away from the star, and one bad pixel in its wing.
    for (int c = 100; c < 103; ++c) {
        px[50 * 512 + c] = 9000;
        mask[50 * 512 + c] = 1;
    }
    mask[301 * 512 + 202] = 1;
    px[301 * 512 + 202] = 0;
    DetectionOptions options;
    const DetectionResult unmasked = detectSpots({px.data(), 512, 512, 512, 0, 0}, options);
    EXPECT_EQ(unmasked.spots.size(), 2u);  // the defect looks like a star
    options.bad_pixel_mask = mask.data();
    options.bad_pixel_mask_size_px = mask.size();
    const DetectionResult masked = detectSpots({px.data(), 512, 512, 512, 0, 0}, options);
    ASSERT_EQ(masked.spots.size(), 1u);
    EXPECT_NEAR(masked.spots[0].x_px, 200.5, 0.05);
    EXPECT_NEAR(masked.spots[0].y_px, 300.2, 0.05);
    EXPECT_TRUE(masked.spots[0].flags & kSpotBadPixel);
}

TEST(Detection, subtractsADarkFrameWithStructure)
{
    test::SpotSimulator sim(9);
    const std::vector<test::StarTruth> stars{{100.3, 120.8, 0.9, 8000.0}};
    auto px = sim.renderFrame(256, 256, stars);
    std::vector<std::uint16_t> dark(256 * 256, 0);
    for (int r = 0; r < 256; ++r)
        for (int c = 0; c < 256; ++c) {
            // A warm column and a ramp, the kind of pattern a dark frame removes.
            const auto d = static_cast<std::uint16_t>((c == 40 ? 400 : 0) + r / 4);
            dark[static_cast<std::size_t>(r * 256 + c)] = d;
            px[static_cast<std::size_t>(r * 256 + c)] = static_cast<std::uint16_t>(px[static_cast<std::size_t>(r * 256 + c)] + d);
        }
    const ImageView16 frame{px.data(), 256, 256, 256, 0, 0};
    const ImageView16 dark_view{dark.data(), 256, 256, 256, 0, 0};
    DetectionOptions options;
    EXPECT_GT(detectSpots(frame, options).spots.size(), 1u);  // the warm column shows up
    options.dark_frame = &dark_view;
    const DetectionResult result = detectSpots(frame, options);
    ASSERT_EQ(result.spots.size(), 1u);
    EXPECT_NEAR(result.spots[0].x_px, 100.3, 0.05);
    EXPECT_NEAR(result.spots[0].y_px, 120.8, 0.05);
}

TEST(Detection, worksOnEightBitFrames)
{
    // 8-bit data through the same view: values 0..255, gain 40 e-/ADU, noise ~0.3 ADU.
    test::SensorModel sensor;
    sensor.gain_e_per_adu = 40.0;
    sensor.bias_adu = 10.0;
    sensor.full_well_adu = 255.0;
    test::SpotSimulator sim(10, sensor);
    const std::vector<test::StarTruth> stars{{50.6, 60.2, 1.2, 30000.0}, {150.1, 30.9, 1.2, 15000.0}};
    const auto px = sim.renderFrame(200, 100, stars);
    DetectionOptions options;
    options.saturation_adu = 255;
    options.background_sample_step_px = 4;
    options.estimator_options.gain_e_per_adu = 40.0;
    const DetectionResult result = detectSpots({px.data(), 200, 100, 200, 0, 0}, options);
    ASSERT_EQ(result.spots.size(), 2u);
    EXPECT_NEAR(result.spots[0].x_px, 50.6, 0.05);
    EXPECT_NEAR(result.spots[1].x_px, 150.1, 0.05);
    EXPECT_LT(result.noise_adu, 1.0);
}

TEST(Detection, rejectsBadFramesOptionsMasksAndDarksByName)
{
    const std::vector<std::uint16_t> px(64 * 64, 100);
    const ImageView16 frame{px.data(), 64, 64, 64, 0, 0};
    auto expectNamed = [](auto call, const char *text) {
        try {
            call();
            ADD_FAILURE() << text << " accepted";
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    };
    expectNamed([&] { detectSpots({}); }, "non-empty frame");
    expectNamed([&] { detectSpots({px.data(), 10, 10, 10, 0, 0}); }, "smaller than");
    DetectionOptions o;
    o.threshold_sigma = std::numeric_limits<double>::quiet_NaN();
    expectNamed([&] { detectSpots(frame, o); }, "threshold_sigma");
    o = {};
    o.min_area_px = 10;
    o.max_area_px = 5;
    expectNamed([&] { detectSpots(frame, o); }, "min_area_px");
    o = {};
    o.window_px = 14;
    expectNamed([&] { detectSpots(frame, o); }, "window_px");
    o = {};
    const std::vector<std::uint8_t> mask(100, 0);
    o.bad_pixel_mask = mask.data();
    o.bad_pixel_mask_size_px = mask.size();
    expectNamed([&] { detectSpots(frame, o); }, "mask");
    o = {};
    const ImageView16 small_dark{px.data(), 32, 32, 64, 0, 0};
    o.dark_frame = &small_dark;
    expectNamed([&] { detectSpots(frame, o); }, "dark frame");
    o = {};
    o.estimator_options.gain_e_per_adu = -1.0;
    expectNamed([&] { detectSpots(frame, o); }, "gain_e_per_adu");
}

} // namespace
} // namespace starbench
