#pragma once

// The star sensor conformance suites: what every StarSensor backend must do, written once
// (see turntable_conformance.h). StarSensorConformance needs only the star sensor on the
// bench; StarSensorAttitudeConformance needs the star simulator too, since an attitude
// output needs a star pattern to look at, and is instantiated only by backends that have
// an attitude stream (recorded frames and cameras have none).
#include "hal/api/device_fault.h"
#include "hal/conformance/bench_factory.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <gtest/gtest.h>

namespace starbench::hal::conformance {

class StarSensorConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.star_sensor);
    }
    StarSensor &sensor() { return *bench_.star_sensor; }
    Bench bench_;
};

TEST_P(StarSensorConformance, describesAPlausibleDetector)
{
    const SensorInfo info = sensor().info();
    EXPECT_GT(info.width_px, 0);
    EXPECT_GT(info.height_px, 0);
    EXPECT_GT(info.field_of_view_deg, 0.0);
    EXPECT_LT(info.field_of_view_deg, 180.0);
    EXPECT_GE(info.adc_bits, 8);
    EXPECT_LE(info.adc_bits, 16);
    EXPECT_GT(info.saturation_adu, 0);
    EXPECT_TRUE(std::isfinite(sensor().temperatureC()));
}

TEST_P(StarSensorConformance, windowCaptureReturnsTheRequestedRegionClippedToTheDetector)
{
    const SensorInfo info = sensor().info();
    ASSERT_GE(info.width_px, 132);  // the windows below fit any detector of that size
    ASSERT_GE(info.height_px, 224);
    const Frame inside = sensor().captureWindow({100, 200, 32, 24});
    EXPECT_EQ(inside.region.x, 100);
    EXPECT_EQ(inside.region.y, 200);
    EXPECT_EQ(inside.region.width, 32);
    EXPECT_EQ(inside.region.height, 24);
    EXPECT_EQ(inside.pixels.size(), 32u * 24u);
    const Frame corner = sensor().captureWindow({info.width_px - 10, -5, 32, 32});
    EXPECT_EQ(corner.region.x, info.width_px - 10);
    EXPECT_EQ(corner.region.y, 0);
    EXPECT_EQ(corner.region.width, 10);
    EXPECT_EQ(corner.region.height, 27);
    EXPECT_EQ(corner.pixels.size(), 270u);
    EXPECT_THROW(sensor().captureWindow({info.width_px + 5, 0, 16, 16}), DeviceFault);
    EXPECT_THROW(sensor().captureWindow({0, 0, 0, 16}), DeviceFault);
}

TEST_P(StarSensorConformance, fullFrameCoversTheDetector)
{
    const SensorInfo info = sensor().info();
    const Frame f = sensor().captureFull();
    EXPECT_EQ(f.region.x, 0);
    EXPECT_EQ(f.region.y, 0);
    EXPECT_EQ(f.region.width, info.width_px);
    EXPECT_EQ(f.region.height, info.height_px);
    EXPECT_EQ(f.pixels.size(), static_cast<std::size_t>(info.width_px) * static_cast<std::size_t>(info.height_px));
}

TEST_P(StarSensorConformance, pixelsStayAtOrBelowTheSaturationLevel)
{
    const SensorInfo info = sensor().info();
    const Frame f = sensor().captureFull();
    ASSERT_FALSE(f.pixels.empty());
    EXPECT_LE(*std::max_element(f.pixels.begin(), f.pixels.end()), info.saturation_adu);
}

TEST_P(StarSensorConformance, capturesCountUpAndTimeMovesOn)
{
    const Frame a = sensor().captureWindow({0, 0, 16, 16});
    const Frame b = sensor().captureWindow({0, 0, 16, 16});
    EXPECT_GT(b.sequence, a.sequence);
    EXPECT_GT(b.timestamp_s, a.timestamp_s);
    if (bench_.clock) {  // stamped on the bench clock: never ahead of it
        EXPECT_LE(b.timestamp_s, bench_.clock->nowS());
    }
}

TEST_P(StarSensorConformance, exposureAndGainAreSetOrRefused)
{
    const double exposure_ms = sensor().exposureMs();
    const double gain = sensor().gainEPerAdu();
    EXPECT_GT(exposure_ms, 0.0);
    EXPECT_GT(gain, 0.0);
    // Out of range: refused by every backend, and nothing changes.
    EXPECT_THROW(sensor().setExposure(0.0), DeviceFault);
    EXPECT_THROW(sensor().setExposure(std::nan("")), DeviceFault);
    EXPECT_THROW(sensor().setGain(-1.0), DeviceFault);
    EXPECT_DOUBLE_EQ(sensor().exposureMs(), exposure_ms);
    EXPECT_DOUBLE_EQ(sensor().gainEPerAdu(), gain);
    const double new_exposure_ms = exposure_ms == 50.0 ? 40.0 : 50.0;
    if (GetParam().sensor_settings_adjustable) {
        sensor().setExposure(new_exposure_ms);
        EXPECT_DOUBLE_EQ(sensor().exposureMs(), new_exposure_ms);
        sensor().setGain(2.0);
        EXPECT_DOUBLE_EQ(sensor().gainEPerAdu(), 2.0);
    } else {
        EXPECT_THROW(sensor().setExposure(new_exposure_ms), DeviceFault);
        EXPECT_THROW(sensor().setGain(gain + 1.0), DeviceFault);
        EXPECT_DOUBLE_EQ(sensor().exposureMs(), exposure_ms);
        EXPECT_DOUBLE_EQ(sensor().gainEPerAdu(), gain);
    }
}

class StarSensorAttitudeConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.star_sensor && bench_.star_simulator);
    }
    Bench bench_;
};

TEST_P(StarSensorAttitudeConformance, attitudeStreamKeepsItsRateFromTheStaticPattern)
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
    EXPECT_THROW(bench_.star_sensor->setAttitudeRate(std::nan("")), DeviceFault);
    EXPECT_DOUBLE_EQ(bench_.star_sensor->attitudeRateHz(), 4.0);
    bench_.star_simulator->setMode(StarSimulatorMode::SingleStar);
    EXPECT_EQ(bench_.star_simulator->mode(), StarSimulatorMode::SingleStar);
}

TEST_P(StarSensorAttitudeConformance, aDarkSimulatorGivesNoValidAttitude)
{
    bench_.star_simulator->setMode(StarSimulatorMode::StaticPattern);
    bench_.star_simulator->setStarOn(false);
    const AttitudeSample dark = bench_.star_sensor->nextAttitude();
    EXPECT_FALSE(dark.valid);
    EXPECT_LT(dark.star_count, 2);
    bench_.star_simulator->setStarOn(true);
    EXPECT_TRUE(bench_.star_sensor->nextAttitude().valid);
}

} // namespace starbench::hal::conformance
