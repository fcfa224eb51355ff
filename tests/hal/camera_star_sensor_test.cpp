// CameraStarSensor on VideoCapture's image-sequence backend: 16-bit and 8-bit PNG star
// frames written into a temporary folder and read back as a camera delivers them.
#include "camera_fixture.h"
#include "core/spots/centroid_estimators.h"
#include "hal/api/device_fault.h"
#include "hal/camera/camera_star_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace starbench::hal {
namespace {

using test::CameraFrames;
using test::kFrameHeightPx;
using test::kFrameWidthPx;

constexpr int kFrameCount = 4;

CameraConfig sequenceConfig(const std::string &pattern)
{
    CameraConfig c;
    c.source = pattern;
    c.api = CameraApi::Images;
    c.field_of_view_deg = 20.0;
    c.exposure_ms = 80.0;  // what the frames were taken with
    return c;
}

std::unique_ptr<CameraStarSensor> openSequence(const std::string &pattern)
{
    return openCameraSensor(sequenceConfig(pattern), std::make_shared<test::SteadyClock>());
}

// The Gaussian fit on a 15 x 15 window around the spot's known position.
SpotMeasurement centroidNear(const Frame &frame, test::SpotPosition spot)
{
    const int x0 = static_cast<int>(std::lround(spot.x_px)) - 7 - frame.region.x;
    const int y0 = static_cast<int>(std::lround(spot.y_px)) - 7 - frame.region.y;
    const ImageView16 window{frame.pixels.data() + std::size_t(y0) * std::size_t(frame.region.width) + std::size_t(x0),
                             15, 15, frame.region.width, frame.region.x + x0, frame.region.y + y0};
    const auto measured = centroidWindow(window, CentroidEstimator::GaussianFit);
    if (!measured)
        throw std::runtime_error("no spot found");
    return *measured;
}

std::string faultText(const std::function<void()> &call)
{
    try {
        call();
    } catch (const DeviceFault &e) {
        return e.what();
    }
    return "(no DeviceFault)";
}

TEST(CameraStarSensor, describesTheSequenceAsA16BitDetectorWithTheConfiguredField)
{
    CameraFrames frames;
    frames.write16("frame", kFrameCount);
    const auto sensor = openSequence(frames.pattern("frame"));
    const SensorInfo info = sensor->info();
    EXPECT_EQ(info.width_px, kFrameWidthPx);
    EXPECT_EQ(info.height_px, kFrameHeightPx);
    EXPECT_DOUBLE_EQ(info.field_of_view_deg, 20.0);
    EXPECT_EQ(info.adc_bits, 16);
    EXPECT_EQ(info.saturation_adu, 65535);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 80.0);
    EXPECT_DOUBLE_EQ(sensor->temperatureC(), 20.0);
}

TEST(CameraStarSensor, sixteenBitValuesArriveUnchangedAndTheSpotCentroidsWhereItWasDrawn)
{
    CameraFrames frames;
    const auto written = frames.write16("frame", kFrameCount);
    const auto sensor = openSequence(frames.pattern("frame"));
    for (int i = 0; i < kFrameCount; ++i) {
        const Frame frame = sensor->captureFull();
        ASSERT_EQ(frame.pixels.size(), written[std::size_t(i)].size());
        EXPECT_TRUE(frame.pixels == written[std::size_t(i)]) << "frame " << i << " differs from its file";
        EXPECT_FALSE(frame.truth.has_value());
        const SpotMeasurement spot = centroidNear(frame, test::spotOfFrame(i));
        EXPECT_NEAR(spot.x_px, test::spotOfFrame(i).x_px, 0.01) << "frame " << i;
        EXPECT_NEAR(spot.y_px, test::spotOfFrame(i).y_px, 0.01) << "frame " << i;
    }
}

TEST(CameraStarSensor, eightBitValuesAreScaledBy257AndReportedAsEightBits)
{
    CameraFrames frames;
    const auto written = frames.write8("grey", kFrameCount);
    const auto sensor = openSequence(frames.pattern("grey"));
    EXPECT_EQ(sensor->info().adc_bits, 8);
    EXPECT_EQ(sensor->info().saturation_adu, 65535);  // an 8-bit 255, scaled
    const Frame frame = sensor->captureFull();
    ASSERT_EQ(frame.pixels.size(), written[0].size());
    for (std::size_t p = 0; p < frame.pixels.size(); ++p)
        ASSERT_EQ(frame.pixels[p], written[0][p] * 257) << "pixel " << p;
    // Quantised to 8 bits the spot still centroids close to where it was drawn.
    const SpotMeasurement spot = centroidNear(frame, test::spotOfFrame(0));
    EXPECT_NEAR(spot.x_px, test::spotOfFrame(0).x_px, 0.02);
    EXPECT_NEAR(spot.y_px, test::spotOfFrame(0).y_px, 0.02);
}

TEST(CameraStarSensor, colourFramesBecomeLuma)
{
    CameraFrames frames;
    frames.writeColour("colour", 40, 100, 200);  // B, G, R
    const auto sensor = openSequence(frames.pattern("colour"));
    EXPECT_EQ(sensor->info().adc_bits, 8);
    const Frame frame = sensor->captureFull();
    // (0.299 * 200 + 0.587 * 100 + 0.114 * 40) * 257 = 123.06 * 257
    const auto expected = static_cast<std::uint16_t>(std::lround(123.06 * 257.0));
    EXPECT_EQ(frame.pixels.front(), expected);
    EXPECT_EQ(frame.pixels.back(), expected);
}

TEST(CameraStarSensor, aWindowIsCutFromTheFullFrameAndClippedToTheDetector)
{
    CameraFrames frames;
    const auto written = frames.write16("frame", kFrameCount);
    const auto sensor = openSequence(frames.pattern("frame"));
    const Frame inside = sensor->captureWindow({140, 110, 24, 20});
    EXPECT_EQ(inside.region.x, 140);
    EXPECT_EQ(inside.region.y, 110);
    ASSERT_EQ(inside.pixels.size(), 24u * 20u);
    for (int row = 0; row < 20; ++row)
        for (int col = 0; col < 24; ++col)
            ASSERT_EQ(inside.pixels[std::size_t(row) * 24 + std::size_t(col)],
                      written[0][std::size_t(110 + row) * kFrameWidthPx + std::size_t(140 + col)]);
    const SpotMeasurement spot = centroidNear(inside, test::spotOfFrame(0));
    EXPECT_NEAR(spot.x_px, test::spotOfFrame(0).x_px, 0.01);  // detector coordinates, not the window's
    EXPECT_NEAR(spot.y_px, test::spotOfFrame(0).y_px, 0.01);

    const Frame corner = sensor->captureWindow({kFrameWidthPx - 6, -4, 16, 10});
    EXPECT_EQ(corner.region.x, kFrameWidthPx - 6);
    EXPECT_EQ(corner.region.y, 0);
    EXPECT_EQ(corner.region.width, 6);
    EXPECT_EQ(corner.region.height, 6);
    ASSERT_EQ(corner.pixels.size(), 36u);
    EXPECT_EQ(corner.pixels[0], written[1][std::size_t(kFrameWidthPx - 6)]);  // the second frame
    const std::string outside = faultText([&] { sensor->captureWindow({kFrameWidthPx, 0, 8, 8}); });
    EXPECT_NE(outside.find("lies outside the 320 x 256 px detector"), std::string::npos) << outside;
}

TEST(CameraStarSensor, capturesCountUpOnTheBenchClockAndTheEndOfTheSequenceIsAFault)
{
    CameraFrames frames;
    frames.write16("frame", kFrameCount);
    const auto clock = std::make_shared<test::SteadyClock>();
    const auto sensor = openCameraSensor(sequenceConfig(frames.pattern("frame")), clock);
    double last_s = -1.0;
    for (int i = 1; i <= kFrameCount; ++i) {
        const Frame f = sensor->captureWindow({0, 0, 8, 8});
        EXPECT_EQ(f.sequence, static_cast<std::uint64_t>(i));
        EXPECT_GT(f.timestamp_s, last_s);
        // Mid-exposure: half the 80 ms exposure before the frame arrived.
        EXPECT_LE(f.timestamp_s, clock->nowS() - 0.04 + 1e-9);
        last_s = f.timestamp_s;
    }
    const std::string end = faultText([&] { sensor->captureFull(); });
    EXPECT_NE(end.find(frames.pattern("frame")), std::string::npos) << end;
    EXPECT_NE(end.find("no frame left"), std::string::npos) << end;
}

TEST(CameraStarSensor, aMissingSourceIsAFaultNamingIt)
{
    CameraFrames frames;
    const std::string missing = frames.pattern("absent");
    const std::string text = faultText([&] { openSequence(missing); });
    EXPECT_NE(text.find(missing), std::string::npos) << text;
    EXPECT_NE(text.find("cannot be opened"), std::string::npos) << text;
    CameraConfig device = sequenceConfig("");
    device.device_index = 63;
    device.api = CameraApi::V4l2;
    const std::string device_text =
        faultText([&] { openCameraSensor(device, std::make_shared<test::SteadyClock>()); });
    EXPECT_NE(device_text.find("camera device 63 (v4l2)"), std::string::npos) << device_text;
}

TEST(CameraStarSensor, anUnknownApiNameIsAFaultNamingTheSourceAndTheKnownNames)
{
    EXPECT_EQ(parseCameraApi("gstreamer", "/dev/video0"), CameraApi::Gstreamer);
    EXPECT_EQ(parseCameraApi("images", "frames/frame_%03d.png"), CameraApi::Images);
    const std::string text = faultText([] { parseCameraApi("dshow", "/dev/video0"); });
    EXPECT_NE(text.find("camera /dev/video0"), std::string::npos) << text;
    EXPECT_NE(text.find("\"dshow\""), std::string::npos) << text;
    EXPECT_NE(text.find("any, v4l2, gstreamer, ffmpeg, images"), std::string::npos) << text;
}

TEST(CameraStarSensor, aSequenceRefusesExposureAndGainChangesWithAFault)
{
    CameraFrames frames;
    frames.write16("frame", kFrameCount);
    const auto sensor = openSequence(frames.pattern("frame"));
    const std::string exposure = faultText([&] { sensor->setExposure(20.0); });
    EXPECT_NE(exposure.find("refuses CAP_PROP_EXPOSURE"), std::string::npos) << exposure;
    EXPECT_NE(exposure.find(frames.pattern("frame")), std::string::npos) << exposure;
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 80.0);
    const std::string gain = faultText([&] { sensor->setGain(3.0); });
    EXPECT_NE(gain.find("refuses CAP_PROP_GAIN"), std::string::npos) << gain;
    const std::string range = faultText([&] { sensor->setExposure(-5.0); });
    EXPECT_NE(range.find("exposure must be in (0, 10000] ms, got -5 ms"), std::string::npos) << range;
}

TEST(CameraStarSensor, aCameraHasNoAttitudeOutput)
{
    CameraFrames frames;
    frames.write16("frame", 1);
    const auto sensor = openSequence(frames.pattern("frame"));
    const std::string text = faultText([&] { sensor->nextAttitude(); });
    EXPECT_NE(text.find("no attitude output on a camera source"), std::string::npos) << text;
    EXPECT_THROW(sensor->setAttitudeRate(5.0), DeviceFault);
    EXPECT_DOUBLE_EQ(sensor->attitudeRateHz(), 0.0);
}

TEST(CameraStarSensor, aBadConfigurationNamesItsField)
{
    CameraConfig c = sequenceConfig("frames/frame_%03d.png");
    c.field_of_view_deg = 0.0;
    try {
        c.validate();
        FAIL() << "a zero field of view was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("camera frames/frame_%03d.png (images): field_of_view_deg"),
                  std::string::npos)
            << e.what();
    }
    c.field_of_view_deg = 20.0;
    c.adc_bits = 20;
    EXPECT_THROW(c.validate(), std::invalid_argument);
    c.adc_bits.reset();
    c.source.clear();
    EXPECT_THROW(c.validate(), std::invalid_argument);
}

} // namespace
} // namespace starbench::hal
