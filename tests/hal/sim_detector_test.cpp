// Physical properties of the simulated detector: background statistics, fixed-pattern
// noise, hot pixels, intra-pixel sensitivity, PSF shape and the thermal focal-plane shift.
#include "core/spots/window_centroid.h"
#include "hal/sim/alias_table.h"
#include "hal/sim/background_model.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_devices.h"
#include "hal/sim/sim_world.h"
#include "hal/sim/spot_renderer.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>

namespace starbench::hal::sim {
namespace {

struct Moments {
    double mean = 0.0;
    double variance = 0.0;
};

Moments momentsOf(const std::vector<std::uint16_t> &v)
{
    Moments m;
    for (auto x : v)
        m.mean += x;
    m.mean /= static_cast<double>(v.size());
    for (auto x : v)
        m.variance += (x - m.mean) * (x - m.mean);
    m.variance /= static_cast<double>(v.size() - 1);
    return m;
}

TEST(SimDetector, aliasTableDrawsEachValueAtItsProbability)
{
    const AliasTable table({10, 11, 12, 13}, {0.1, 0.2, 0.3, 0.4});
    Xoshiro256pp rng(3);
    std::array<int, 4> counts{};
    const int n = 400000;
    for (int i = 0; i < n; ++i)
        ++counts[static_cast<std::size_t>(table.sample(rng) - 10)];
    for (std::size_t k = 0; k < 4; ++k)
        EXPECT_NEAR(counts[k] / double(n), 0.1 * double(k + 1), 0.003);  // ~4 binomial sigma
    EXPECT_THROW(AliasTable({1}, {0.0}), std::invalid_argument);
}

TEST(SimDetector, backgroundPixelsHaveShotPlusReadNoiseStatistics)
{
    SimConfig c;  // 20 e- background + 0.5 e- dark at 22 degC (dark doubles every 7 degC), read noise 5 e-
    c.detector.hot_pixel_fraction = 0.0;
    Bench bench = makeSimulatedBench(c);
    bench.star_simulator->setStarOn(false);
    const Frame f = bench.star_sensor->captureWindow({0, 0, 512, 512});
    const Moments m = momentsOf(f.pixels);
    const double dark_e = 5.0 * std::exp2(2.0 / 7.0) * 0.1;
    const double expected_e = 20.0 + dark_e;
    EXPECT_NEAR(m.mean, 100.0 + expected_e, 0.05);
    // Variance: shot (= mean) + read^2 + 1/12 ADU^2 of rounding.
    EXPECT_NEAR(m.variance, expected_e + 25.0 + 1.0 / 12.0, 0.02 * (expected_e + 25.0));
}

TEST(SimDetector, backgroundTableMatchesTheNoiselessLevelExactly)
{
    const AliasTable t = makeBackgroundTable({20.0, 0.0, 1.0, 100.0, 65535.0, false});
    Xoshiro256pp rng(1);
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(t.sample(rng), 120);
}

TEST(SimDetector, fixedPatternNoiseIsStableAndHasTheConfiguredSpread)
{
    DetectorConfig d;
    d.prnu_pct = 1.0;
    const SpotRenderer a(d, SpotConfig{}, 256, 256, 99);
    const SpotRenderer b(d, SpotConfig{}, 256, 256, 99);
    double sum_sq = 0.0;
    for (int r = 0; r < 256; ++r)
        for (int col = 0; col < 256; ++col) {
            sum_sq += a.prnu(col, r) * a.prnu(col, r);
            ASSERT_EQ(a.prnu(col, r), b.prnu(col, r));
        }
    EXPECT_NEAR(std::sqrt(sum_sq / (256.0 * 256.0)), 0.01, 0.0002);
    EXPECT_NE(a.prnu(3, 4), a.dsnu(3, 4));
}

TEST(SimDetector, hotPixelsGlowInTheDark)
{
    SimConfig c;
    c.optics.width_px = c.optics.height_px = 1000;
    c.detector.hot_pixel_fraction = 2e-5;  // 20 of 1e6
    c.detector.background_e_per_s = 0.0;
    c.detector.read_noise_e = 0.0;
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(c, world);
    bench.star_simulator->setStarOn(false);
    const Frame f = bench.star_sensor->captureFull();
    int glowing = 0;
    for (auto v : f.pixels)
        glowing += v > 100 + 100 ? 1 : 0;  // a hot pixel collects ~200 e- in 100 ms
    EXPECT_EQ(glowing, 20);
}

double centroidErrorX(double fill_factor, double phase_px)
{
    SimConfig c = idealConfig();
    c.detector.fill_factor = fill_factor;
    c.star_magnitude = 4.0;
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(c, world);
    const double f = world->camera().focalLengthPx();
    bench.turntable->moveTo({std::atan((phase_px + 0.5) / f) * 180.0 / std::numbers::pi, 0.0});
    bench.turntable->waitUntilStopped(std::chrono::seconds(5));
    auto &sensor = dynamic_cast<SimStarSensor &>(*bench.star_sensor);
    const Frame frame = sensor.captureWindow({1012, 1012, 24, 24});
    const auto spot = centroidThresholdedCog({frame.pixels.data(), 24, 24, 24, 1012, 1012});
    return spot->x_px - sensor.lastTruth().star_x_px;
}

TEST(SimDetector, smallerFillFactorDeepensThePixelPhaseError)
{
    double full = 0.0;
    double half = 0.0;
    for (double phase : {0.1, 0.2, 0.3, 0.4}) {
        full = std::max(full, std::fabs(centroidErrorX(1.0, phase)));
        half = std::max(half, std::fabs(centroidErrorX(0.3, phase)));
    }
    // At sigma 0.8 px the full pixel's phase error is well under a thousandth of a pixel;
    // a 30 % sensitive area makes it more than twice as large.
    EXPECT_GT(half, 2.0 * full) << "fill factor 1: " << full << " px, 0.3: " << half << " px";
    EXPECT_GT(half, 0.0005);
}

TEST(SimDetector, psfWidthsAreSeparatePerAxis)
{
    SimConfig c = idealConfig();
    c.spot.psf_sigma_x_px = 0.6;
    c.spot.psf_sigma_y_px = 1.4;
    c.star_magnitude = 3.0;
    Bench bench = makeSimulatedBench(c);
    const Frame f = bench.star_sensor->captureWindow({1003, 1003, 41, 41});
    double sx = 0, sy = 0, sum = 0;
    for (int r = 0; r < 41; ++r)
        for (int col = 0; col < 41; ++col) {
            const double w = f.pixels[static_cast<std::size_t>(r * 41 + col)] - 100.0;
            sum += w;
            sx += w * (1003 + col - 1023.5) * (1003 + col - 1023.5);
            sy += w * (1003 + r - 1023.5) * (1003 + r - 1023.5);
        }
    // Second moments of a pixel-integrated Gaussian: sigma^2 + 1/12.
    EXPECT_NEAR(std::sqrt(sx / sum), std::sqrt(0.36 + 1.0 / 12.0), 0.02);
    EXPECT_NEAR(std::sqrt(sy / sum), std::sqrt(1.96 + 1.0 / 12.0), 0.02);
}

TEST(SimDetector, focalPlaneShiftsWithTheSensorTemperature)
{
    SimConfig c;
    c.optics.thermal_shift_x_px_per_c = 0.1;
    c.optics.thermal_reference_c = 22.0;
    c.environment.lab_temperature_c = 25.0;  // the sensor runs 2 degC above: 27 degC, 5 degC warm
    c.environment.temperature_drift_c = 0.0;
    Bench bench = makeSimulatedBench(c);
    auto &sensor = dynamic_cast<SimStarSensor &>(*bench.star_sensor);
    sensor.captureWindow({1000, 1000, 48, 48});
    EXPECT_NEAR(sensor.lastTruth().star_x_px, 1023.5 + 0.5, 0.01);
    EXPECT_NEAR(sensor.lastTruth().star_y_px, 1023.5, 0.01);
}

} // namespace
} // namespace starbench::hal::sim
