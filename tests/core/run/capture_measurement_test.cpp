#include "core/run/capture_measurement.h"
#include "core/run/lab_conditions.h"

#include "hal/api/device_fault.h"

#include <gtest/gtest.h>

#include <cmath>

namespace starbench {
namespace {

// A flat 100 ADU window with a 3 x 3 spot centred on (cx, cy) of the detector.
hal::Frame frameWithSpot(const hal::PixelWindow &region, int cx, int cy, std::uint16_t peak)
{
    hal::Frame frame;
    frame.region = region;
    frame.pixels.assign(static_cast<std::size_t>(region.width * region.height), 100);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int col = cx + dx - region.x;
            const int row = cy + dy - region.y;
            if (col >= 0 && row >= 0 && col < region.width && row < region.height)
                frame.pixels[static_cast<std::size_t>(row * region.width + col)] =
                    static_cast<std::uint16_t>(dx == 0 && dy == 0 ? peak : 100 + (peak - 100) / 4);
        }
    frame.timestamp_s = 12.5;
    frame.sequence = 42;
    return frame;
}

TEST(CaptureMeasurement, measuresTheSpotAndCarriesTheFramesTimeSequenceAndTruth)
{
    const hal::PixelWindow window = windowCentredOn(40.4, 60.6, 15);
    EXPECT_EQ(window.x, 33);
    EXPECT_EQ(window.y, 54);
    hal::Frame frame = frameWithSpot(window, 40, 61, 5000);
    frame.truth = hal::FrameTruth{true, 40.0, 61.0, 1.0, 2.0};
    const CaptureRecord c = measureCapture(frame, window, CentroidEstimator::ThresholdedCog, {}, false);
    EXPECT_EQ(c.flags, 0u);
    EXPECT_NEAR(c.x_px, 40.0, 1e-9);
    EXPECT_NEAR(c.y_px, 61.0, 1e-9);
    EXPECT_NEAR(c.energy_adu, 4900.0 + 8 * 1225.0, 1e-6);
    EXPECT_NEAR(c.peak_adu, 4900.0, 1e-9);
    EXPECT_EQ(c.timestamp_s, 12.5);
    EXPECT_EQ(c.frame_sequence, 42u);
    ASSERT_TRUE(c.truth.has_value());
    EXPECT_EQ(c.truth->table_tilt_deg, 2.0);
    EXPECT_TRUE(c.window_pixels.empty());
}

TEST(CaptureMeasurement, flagsLostSaturatedAndEdge)
{
    const hal::PixelWindow window{10, 10, 15, 15};
    const CaptureRecord lost =
        measureCapture(frameWithSpot(window, 100, 100, 5000), window, CentroidEstimator::IterativeWeightedCog, {}, true);
    EXPECT_EQ(lost.flags, static_cast<std::uint32_t>(kCaptureLost));
    EXPECT_TRUE(std::isnan(lost.x_px));
    EXPECT_EQ(lost.window_pixels.size(), 225u);

    EstimatorOptions saturating;
    saturating.saturation_adu = 4000;
    const CaptureRecord saturated =
        measureCapture(frameWithSpot(window, 17, 17, 5000), window, CentroidEstimator::ThresholdedCog, saturating, false);
    EXPECT_TRUE(saturated.flags & kCaptureSaturated);

    const CaptureRecord at_border =
        measureCapture(frameWithSpot(window, 10, 17, 5000), window, CentroidEstimator::ThresholdedCog, {}, false);
    EXPECT_EQ(at_border.flags, static_cast<std::uint32_t>(kCaptureEdge));

    // The detector clipped the window asked for at its corner.
    const hal::PixelWindow asked{-5, -5, 15, 15};
    const CaptureRecord clipped = measureCapture(frameWithSpot({0, 0, 10, 10}, 4, 4, 5000), asked,
                                                 CentroidEstimator::ThresholdedCog, {}, false);
    EXPECT_TRUE(clipped.flags & kCaptureEdge);
    EXPECT_FALSE(clipped.flags & kCaptureLost);
}

TEST(CaptureMeasurement, aFrameWithTheWrongNumberOfPixelsIsADeviceFault)
{
    hal::Frame frame = frameWithSpot({0, 0, 15, 15}, 7, 7, 5000);
    frame.pixels.pop_back();
    EXPECT_THROW(measureCapture(frame, frame.region, CentroidEstimator::ThresholdedCog, {}, false), hal::DeviceFault);
    EXPECT_THROW(findStarInFrame(frame, {}), hal::DeviceFault);
}

TEST(CaptureMeasurement, aReportedCaptureTakesTheStarInTheWindowNearestItsCentre)
{
    hal::ReportedStars reported;
    reported.timestamp_s = 12.5;
    reported.sequence = 41;
    // The window of 15 px centred on (500, 300) covers [492.5, 507.5) x [292.5, 307.5).
    reported.stars = {{520.0, 300.0}, {503.2, 301.0}, {499.6, 299.1}, {std::nan(""), 300.0}, {507.5, 300.0}};
    const auto star = reportedStarIn(reported, 500.2, 299.8, 15);
    ASSERT_TRUE(star.has_value());
    EXPECT_DOUBLE_EQ(star->x_px, 499.6);
    EXPECT_FALSE(reportedStarIn(reported, 540.0, 300.0, 15).has_value());  // 520 lies outside [532.5, 547.5)

    const CaptureRecord c = reportedCapture(reported, 500.2, 299.8, 15, 2048, 2048);
    EXPECT_EQ(c.flags, kCaptureReported);
    EXPECT_DOUBLE_EQ(c.x_px, 499.6);
    EXPECT_DOUBLE_EQ(c.y_px, 299.1);
    EXPECT_DOUBLE_EQ(c.timestamp_s, 12.5);
    EXPECT_EQ(c.frame_sequence, 41u);
    EXPECT_EQ(c.energy_adu, 0.0);
    EXPECT_FALSE(c.truth.has_value());

    // Nothing in the window: lost; a window past the detector's edge: edge, as a clipped frame.
    reported.truth = hal::FrameTruth{true, 3.1, 299.0, 1.0, 2.0};
    const CaptureRecord lost = reportedCapture(reported, 3.0, 299.0, 15, 2048, 2048);
    EXPECT_EQ(lost.flags, kCaptureReported | kCaptureLost | kCaptureEdge);
    EXPECT_TRUE(std::isnan(lost.x_px));
    ASSERT_TRUE(lost.truth.has_value());
    EXPECT_DOUBLE_EQ(lost.truth->star_x_px, 3.1);
    EXPECT_DOUBLE_EQ(lost.truth->table_tilt_deg, 2.0);
}

TEST(LabConditions, judgesTemperatureAndHumidityAgainstTheLimits)
{
    const LabLimits limits;
    const EnvironmentRecord ok = environmentRecordOf({20.0, 50.0, 1013.0, 3.0}, 22.5, limits);
    EXPECT_TRUE(ok.in_range);
    EXPECT_EQ(ok.timestamp_s, 3.0);
    EXPECT_EQ(ok.sensor_temperature_c, 22.5);
    EXPECT_EQ(outOfRangeText(ok, limits), "");
    const EnvironmentRecord cold_dry = environmentRecordOf({16.2, 35.0, 1013.0, 0.0}, 18.0, limits);
    EXPECT_FALSE(cold_dry.in_range);
    EXPECT_EQ(outOfRangeText(cold_dry, limits),
              "lab temperature 16.2 °C below the minimum 17.0 °C; relative humidity 35.0 % below the minimum 40.0 %");
    EXPECT_FALSE(environmentRecordOf({std::nan(""), 50.0, 1013.0, 0.0}, 20.0, limits).in_range);
}

} // namespace
} // namespace starbench
