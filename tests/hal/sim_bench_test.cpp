// Physical properties of the simulated bench: the star lands where the optics and the
// table put it, flux scales with exposure and brightness, motion takes time, limits and
// faults refuse commands, and the same seed gives the same frames.
#include "core/geometry/turntable_kinematics.h"
#include "core/spots/window_centroid.h"
#include "hal/api/device_fault.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_devices.h"

#include <gtest/gtest.h>
#include <limits>

namespace starbench::hal::sim {
namespace {

SimConfig quietConfig()
{
    SimConfig c;
    c.detector.read_noise_e = 0.0;
    c.detector.background_e_per_s = 0.0;
    c.detector.dark_current_e_per_s = 0.0;
    c.turntable.jitter_rms_arcsec = 0.0;
    c.turntable.settle_amplitude_arcsec = 0.0;
    c.turntable.wander_rms_arcsec = 0.0;
    return c;
}

ImageView16 viewOf(const Frame &f)
{
    return {f.pixels.data(), f.region.width, f.region.height, f.region.width, f.region.x, f.region.y};
}

double sumAboveBias(const Frame &f, double bias)
{
    double s = 0.0;
    for (auto v : f.pixels)
        s += v - bias;
    return s;
}

TEST(SimBench, starLandsWhereTheTableAndOpticsPutIt)
{
    Bench bench = makeSimulatedBench(quietConfig());
    bench.turntable->moveTo({2.0, -1.5});
    ASSERT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(20.0), 2048, 2048);
    const auto expected = camera.project(starDirectionInSensor({Angle::degrees(2.0), Angle::degrees(-1.5)}));
    ASSERT_TRUE(expected);
    const Frame f = bench.star_sensor->captureWindow(
        {static_cast<int>(expected->x()) - 10, static_cast<int>(expected->y()) - 10, 21, 21});
    const auto spot = centroidThresholdedCog(viewOf(f));
    ASSERT_TRUE(spot);
    EXPECT_NEAR(spot->x_px, expected->x(), 0.05);
    EXPECT_NEAR(spot->y_px, expected->y(), 0.05);
    auto &sensor = dynamic_cast<SimStarSensor &>(*bench.star_sensor);
    EXPECT_TRUE(sensor.lastTruth().star_visible);
    EXPECT_NEAR(sensor.lastTruth().star_x_px, expected->x(), 1e-9);
}

// A controller that latches on the exposures gives the table's position at each exposure,
// jitter included, which no readback between exposures equals; one that does not, or a
// time with no exposure, gives nothing.
TEST(SimBench, anExposureLatchGivesTheTablesPositionAtTheExposure)
{
    for (const bool latch : {true, false}) {
        SimConfig c = quietConfig();
        c.turntable.jitter_rms_arcsec = 1.0;
        c.turntable.exposure_latch = latch;
        Bench bench = makeSimulatedBench(c);
        bench.turntable->moveTo({1.0, 0.5});
        ASSERT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
        std::vector<Frame> frames;
        for (int k = 0; k < 3; ++k)
            frames.push_back(bench.star_sensor->captureWindow({1000, 1000, 16, 16}));
        const TurntablePosition readback = bench.turntable->status().position;
        for (const Frame &f : frames) {
            ASSERT_TRUE(f.truth);
            const std::optional<TurntablePosition> latched = bench.turntable->latchedPosition(f.timestamp_s, 1e-3);
            ASSERT_EQ(latched.has_value(), latch);
            if (!latch)
                continue;
            EXPECT_EQ(latched->rotation_deg, f.truth->table_rotation_deg);
            EXPECT_EQ(latched->tilt_deg, f.truth->table_tilt_deg);
            EXPECT_NE(latched->rotation_deg, readback.rotation_deg);  // the jitter differs at each
        }
        EXPECT_NE(frames[0].truth->table_rotation_deg, frames[1].truth->table_rotation_deg);
        // The attitude stream's exposures are latched too.
        const AttitudeSample sample = bench.star_sensor->nextAttitude();
        EXPECT_EQ(bench.turntable->latchedPosition(sample.timestamp_s, 1e-3).has_value(), latch);
        // No exposure 1 s before the first, nor half an exposure from one with a tight tolerance.
        EXPECT_FALSE(bench.turntable->latchedPosition(frames[0].timestamp_s - 1.0, 1e-3));
        EXPECT_FALSE(bench.turntable->latchedPosition(frames[0].timestamp_s + 0.01, 1e-3));
    }
}

TEST(SimBench, fluxScalesWithExposureAndBrightness)
{
    Bench bench = makeSimulatedBench(quietConfig());
    const PixelWindow w{1013, 1013, 21, 21};
    const double base = sumAboveBias(bench.star_sensor->captureWindow(w), 100.0);
    EXPECT_NEAR(base, 5000.0, 5000.0 * 0.05);  // magnitude 6 at 100 ms
    bench.star_sensor->setExposure(200.0);
    EXPECT_NEAR(sumAboveBias(bench.star_sensor->captureWindow(w), 100.0) / base, 2.0, 0.1);
    bench.star_sensor->setExposure(100.0);
    bench.star_simulator->setMagnitude(6.0 - 2.5 * std::log10(4.0));  // four times brighter
    EXPECT_NEAR(sumAboveBias(bench.star_sensor->captureWindow(w), 100.0) / base, 4.0, 0.15);
    bench.star_simulator->setStarOn(false);
    EXPECT_NEAR(sumAboveBias(bench.star_sensor->captureWindow(w), 100.0), 0.0, 30.0);
}

// x + width beyond INT_MAX once overflowed (found by the sensor_request fuzz target): the
// window is clipped to the detector like any other that reaches past it.
TEST(SimBench, aWindowAsWideAsAnIntAllowsIsClippedToTheDetector)
{
    Bench bench = makeSimulatedBench(quietConfig());
    const int huge = std::numeric_limits<int>::max();
    const Frame f = bench.star_sensor->captureWindow({2000, 2010, huge, huge});
    EXPECT_EQ(f.region.x, 2000);
    EXPECT_EQ(f.region.y, 2010);
    EXPECT_EQ(f.region.width, 48);
    EXPECT_EQ(f.region.height, 38);
    EXPECT_EQ(f.pixels.size(), 48u * 38u);
    EXPECT_THROW(bench.star_sensor->captureWindow({huge, 0, huge, 8}), DeviceFault);
    // An end below INT_MIN is before the detector, not wrapped round past it.
    const int lowest = std::numeric_limits<int>::min();
    EXPECT_THROW(bench.star_sensor->captureWindow({-1000, -1000, 2000, lowest + 10}), DeviceFault);
}

TEST(SimBench, starOffTheDetectorDrawsNothing)
{
    Bench bench = makeSimulatedBench(quietConfig());
    bench.turntable->moveTo({15.0, 0.0});  // beyond the 10 deg half field
    ASSERT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
    const Frame f = bench.star_sensor->captureWindow({2000, 1000, 48, 48});
    EXPECT_NEAR(sumAboveBias(f, 100.0), 0.0, 1.0);
    EXPECT_FALSE(dynamic_cast<SimStarSensor &>(*bench.star_sensor).lastTruth().star_visible);
}

TEST(SimBench, motionTakesTheTimeOfItsProfileOnTheVirtualClock)
{
    Bench bench = makeSimulatedBench(quietConfig());
    bench.turntable->moveTo({10.0, 0.0});  // 10 deg at 10 deg/s, 20 deg/s^2: 1.5 s
    EXPECT_TRUE(bench.turntable->status().moving);
    EXPECT_FALSE(bench.turntable->waitUntilStopped(std::chrono::milliseconds(500)));
    EXPECT_TRUE(bench.turntable->status().moving);
    EXPECT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(5)));
    EXPECT_FALSE(bench.turntable->status().moving);
    EXPECT_NEAR(bench.environment->read().timestamp_s, 1.5, 1e-9);
    EXPECT_NEAR(bench.turntable->status().position.rotation_deg, 10.0, 1e-9);
}

TEST(SimBench, targetsOutsideTheLimitsAreRefused)
{
    Bench bench = makeSimulatedBench(quietConfig());
    try {
        bench.turntable->moveTo({45.0, 0.0});
        FAIL() << "a target outside the soft limits was accepted";
    } catch (const DeviceFault &fault) {
        EXPECT_NE(std::string(fault.what()).find("outside the soft limits"), std::string::npos);
    }
    EXPECT_FALSE(bench.turntable->status().moving);
    EXPECT_THROW(bench.turntable->jog(TurntableAxis::Tilt, 31.0), DeviceFault);
}

TEST(SimBench, emergencyStopHaltsAndLatchesAFault)
{
    Bench bench = makeSimulatedBench(quietConfig());
    bench.turntable->moveTo({20.0, 0.0});
    bench.turntable->waitUntilStopped(std::chrono::milliseconds(1000));
    const double at_stop = bench.turntable->status().position.rotation_deg;
    bench.turntable->emergencyStop();
    const TurntableStatus s = bench.turntable->status();
    EXPECT_TRUE(s.faulted);
    EXPECT_FALSE(s.moving);
    EXPECT_NEAR(s.position.rotation_deg, at_stop, 1e-9);
    EXPECT_THROW(bench.turntable->moveTo({0.0, 0.0}), DeviceFault);
    bench.turntable->clearFault();
    EXPECT_NO_THROW(bench.turntable->moveTo({0.0, 0.0}));
}

TEST(SimBench, sameSeedGivesIdenticalFrames)
{
    SimConfig c;  // every noise source on
    c.seed = 42;
    Bench a = makeSimulatedBench(c);
    Bench b = makeSimulatedBench(c);
    const PixelWindow w{1000, 1000, 48, 48};
    EXPECT_EQ(a.star_sensor->captureWindow(w).pixels, b.star_sensor->captureWindow(w).pixels);
    c.seed = 43;
    Bench other = makeSimulatedBench(c);
    EXPECT_NE(a.star_sensor->captureWindow(w).pixels, other.star_sensor->captureWindow(w).pixels);
}

TEST(SimBench, windowOffTheDetectorIsAFault)
{
    Bench bench = makeSimulatedBench(quietConfig());
    EXPECT_THROW(bench.star_sensor->captureWindow({3000, 3000, 16, 16}), DeviceFault);
    const Frame clipped = bench.star_sensor->captureWindow({2040, -4, 16, 16});
    EXPECT_EQ(clipped.region.width, 8);
    EXPECT_EQ(clipped.region.height, 12);
    EXPECT_EQ(clipped.pixels.size(), 96u);
}

TEST(SimBench, darkCurrentDoublesWithTheConfiguredTemperatureStep)
{
    const DetectorConfig d;
    const SpotRenderer renderer(d, SpotConfig{}, 64, 64, 1);
    EXPECT_NEAR(renderer.darkRateEPerS(d.dark_reference_c + d.dark_doubling_c) / renderer.darkRateEPerS(d.dark_reference_c),
                2.0, 1e-12);
}

} // namespace
} // namespace starbench::hal::sim
