#pragma once

// Conformance suites for the star sensor, the star simulator and the environment
// monitor: what every backend must do, written once (see turntable_conformance.h).
#include "hal/api/device_fault.h"
#include "hal/conformance/bench_factory.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::conformance {

class DeviceConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.star_sensor && bench_.star_simulator && bench_.environment);
    }
    Bench bench_;
};

TEST_P(DeviceConformance, sensorDescribesAPlausibleDetector)
{
    const SensorInfo info = bench_.star_sensor->info();
    EXPECT_GT(info.width_px, 0);
    EXPECT_GT(info.height_px, 0);
    EXPECT_GT(info.field_of_view_deg, 0.0);
    EXPECT_LT(info.field_of_view_deg, 180.0);
    EXPECT_GE(info.adc_bits, 8);
    EXPECT_LE(info.adc_bits, 16);
    EXPECT_TRUE(std::isfinite(bench_.star_sensor->temperatureC()));
}

TEST_P(DeviceConformance, windowCaptureReturnsTheRequestedRegionClippedToTheDetector)
{
    const SensorInfo info = bench_.star_sensor->info();
    const Frame inside = bench_.star_sensor->captureWindow({100, 200, 32, 24});
    EXPECT_EQ(inside.region.x, 100);
    EXPECT_EQ(inside.region.y, 200);
    EXPECT_EQ(inside.region.width, 32);
    EXPECT_EQ(inside.region.height, 24);
    EXPECT_EQ(inside.pixels.size(), 32u * 24u);
    const Frame corner = bench_.star_sensor->captureWindow({info.width_px - 10, -5, 32, 32});
    EXPECT_EQ(corner.region.width, 10);
    EXPECT_EQ(corner.region.height, 27);
    EXPECT_EQ(corner.pixels.size(), 270u);
    EXPECT_THROW(bench_.star_sensor->captureWindow({info.width_px + 5, 0, 16, 16}), DeviceFault);
}

TEST_P(DeviceConformance, fullFrameCoversTheDetector)
{
    const SensorInfo info = bench_.star_sensor->info();
    const Frame f = bench_.star_sensor->captureFull();
    EXPECT_EQ(f.region.width, info.width_px);
    EXPECT_EQ(f.region.height, info.height_px);
    EXPECT_EQ(f.pixels.size(), static_cast<std::size_t>(info.width_px) * static_cast<std::size_t>(info.height_px));
}

TEST_P(DeviceConformance, capturesCountUpAndTimeMovesOn)
{
    const Frame a = bench_.star_sensor->captureWindow({0, 0, 16, 16});
    const Frame b = bench_.star_sensor->captureWindow({0, 0, 16, 16});
    EXPECT_GT(b.sequence, a.sequence);
    EXPECT_GT(b.timestamp_s, a.timestamp_s);
}

TEST_P(DeviceConformance, exposureAndGainAreSetOrRefused)
{
    bench_.star_sensor->setExposure(50.0);
    EXPECT_DOUBLE_EQ(bench_.star_sensor->exposureMs(), 50.0);
    EXPECT_THROW(bench_.star_sensor->setExposure(0.0), DeviceFault);
    EXPECT_THROW(bench_.star_sensor->setExposure(std::nan("")), DeviceFault);
    EXPECT_DOUBLE_EQ(bench_.star_sensor->exposureMs(), 50.0);
    bench_.star_sensor->setGain(2.0);
    EXPECT_DOUBLE_EQ(bench_.star_sensor->gainEPerAdu(), 2.0);
    EXPECT_THROW(bench_.star_sensor->setGain(-1.0), DeviceFault);
}

TEST_P(DeviceConformance, starSimulatorSwitchesAndSetsItsMagnitude)
{
    bench_.star_simulator->setStarOn(false);
    EXPECT_FALSE(bench_.star_simulator->isStarOn());
    bench_.star_simulator->setStarOn(true);
    EXPECT_TRUE(bench_.star_simulator->isStarOn());
    bench_.star_simulator->setMagnitude(5.5);
    EXPECT_DOUBLE_EQ(bench_.star_simulator->magnitude(), 5.5);
    EXPECT_THROW(bench_.star_simulator->setMagnitude(40.0), DeviceFault);
    EXPECT_DOUBLE_EQ(bench_.star_simulator->magnitude(), 5.5);
}

TEST_P(DeviceConformance, attitudeStreamKeepsItsRateFromTheStaticPattern)
{
    bench_.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    EXPECT_EQ(bench_.star_simulator->mode(), StarSimulatorMode::StaticPattern);
    EXPECT_GE(bench_.star_simulator->catalogue().size(), 2u);
    bench_.star_sensor->setAttitudeRate(4.0);
    EXPECT_DOUBLE_EQ(bench_.star_sensor->attitudeRateHz(), 4.0);
    const AttitudeSample a = bench_.star_sensor->nextAttitude();
    const AttitudeSample b = bench_.star_sensor->nextAttitude();
    EXPECT_TRUE(a.valid);
    EXPECT_GE(a.star_count, 2);
    EXPECT_NEAR(b.timestamp_s - a.timestamp_s, 0.25, 0.05);
    EXPECT_NEAR(a.q_w * a.q_w + a.q_x * a.q_x + a.q_y * a.q_y + a.q_z * a.q_z, 1.0, 1e-9);
    EXPECT_THROW(bench_.star_sensor->setAttitudeRate(-1.0), DeviceFault);
    bench_.star_simulator->setMode(StarSimulatorMode::SingleStar);
    EXPECT_EQ(bench_.star_simulator->mode(), StarSimulatorMode::SingleStar);
}

TEST_P(DeviceConformance, environmentReadingsArePlausibleAndTimed)
{
    const EnvironmentReading a = bench_.environment->read();
    bench_.star_sensor->captureWindow({0, 0, 8, 8});  // lets time pass
    const EnvironmentReading b = bench_.environment->read();
    EXPECT_GT(a.temperature_c, -50.0);
    EXPECT_LT(a.temperature_c, 80.0);
    EXPECT_GE(a.relative_humidity_pct, 0.0);
    EXPECT_LE(a.relative_humidity_pct, 100.0);
    EXPECT_GT(a.pressure_hpa, 100.0);
    EXPECT_GE(b.timestamp_s, a.timestamp_s);
}

} // namespace starbench::hal::conformance
