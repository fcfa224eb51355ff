// The genicam backend's trigger and packet resends against an in-process ArvGvFakeCamera
// rendering a star, each test with a fake camera of its own (its options differ):
// - hardware trigger: captures follow pulses on Line0, not the camera's frame rate;
// - resends: the stream asks for lost packets again, and frames the camera never
//   completes are reported and skipped, never centroided.
#include "core/spots/centroid_estimators.h"
#include "core/spots/image_view.h"
#include "genicam_fake.h"
#include "hal/api/device_fault.h"
#include "hal/camera/genicam_star_sensor.h"

#include <arv.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal {
namespace {

GenicamConfig linkConfig(const std::string &serial)
{
    GenicamConfig c = test::starFakeConfig(serial);
    c.exposure_ms = 2.0;
    c.frame_rate_hz.reset();  // the trigger or the fake's own rate sets the pace
    return c;
}

std::optional<SpotMeasurement> spotNear(const Frame &f, double x_px, double y_px)
{
    const int x0 = static_cast<int>(std::lround(x_px)) - 7;
    const int y0 = static_cast<int>(std::lround(y_px)) - 7;
    ImageView16 view{f.pixels.data() + static_cast<std::size_t>(y0) * f.region.width + x0, 15, 15, f.region.width, x0, y0};
    return centroidWindow(view, CentroidEstimator::IterativeWeightedCog);
}

TEST(GenicamHardwareTrigger, capturesComeAtThePulseRateAndStartAfterTheirRequest)
{
    const test::FakeStar truth{100.3, 140.7, 5.0e6};
    test::StarFakeCamera camera(test::fakeSerial("H"), truth, {}, {}, test::StarFakeOptions{.line0_pulsed_by_test = true});
    // The fake looks at its trigger line every 5 ms; its own frame rate is 200 Hz, far above
    // the 10 Hz pulse train, so frames at 10 Hz can only come from the pulses.
    camera.setTriggerFrequency(200.0);
    camera.writeRegister(ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US, 5000);
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = linkConfig(camera.serial());
    c.trigger = GenicamTrigger::Hardware;
    c.trigger_source = "Line0";
    c.frame_timeout_ms = 400;
    const auto sensor = openGenicamSensor(c, clock);

    // No pulse, no frame: the capture ends at its timeout naming the line.
    try {
        (void)sensor->captureFull();
        ADD_FAILURE() << "a frame came with no pulse on Line0";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("Line0"), std::string::npos) << e.what();
    }
    EXPECT_EQ(camera.framesRendered(), 0u);

    constexpr double kPulseRateHz = 10.0;
    constexpr int kCaptures = 10;
    camera.startPulses(kPulseRateHz);
    // Until it has sent a frame the fake looks at its line only every 100 ms: the first
    // frame is late on its pulse, so the spacing is measured from the second on.
    (void)sensor->captureFull();
    std::vector<double> device_s;
    for (int i = 0; i < kCaptures; ++i) {
        const double request_s = clock->nowS();
        const Frame f = sensor->captureFull();
        // The frame's exposure (timestamp_s is mid-exposure) began after the request.
        EXPECT_GE(f.timestamp_s - 0.5 * c.exposure_ms.value() / 1000.0, request_s) << "capture " << i;
        EXPECT_LE(f.timestamp_s, clock->nowS());
        const std::optional<SpotMeasurement> spot = spotNear(f, truth.x_px, truth.y_px);
        ASSERT_TRUE(spot.has_value()) << "no star in capture " << i;
        EXPECT_NEAR(spot->x_px, truth.x_px, 0.05);
        device_s.push_back(static_cast<double>(sensor->lastDeviceTimestampNs()) * 1e-9);
    }
    camera.stopPulses();
    // Back-to-back captures take consecutive pulses: the device timestamps are 1/f apart,
    // within the fake's 5 ms look at its line. Never closer (the camera's own 200 Hz does
    // not start frames), and on most intervals one period exactly; a pulse the host's
    // scheduling delayed, or a capture it made miss one, shows as a longer interval.
    int one_period = 0;
    for (std::size_t i = 1; i < device_s.size(); ++i) {
        const double spacing_s = device_s[i] - device_s[i - 1];
        EXPECT_GT(spacing_s, 1.0 / kPulseRateHz - 0.02) << "between captures " << i - 1 << " and " << i;
        one_period += std::abs(spacing_s - 1.0 / kPulseRateHz) < 0.02 ? 1 : 0;
    }
    EXPECT_GE(one_period, kCaptures - 3) << "captures at 1/f of " << kCaptures - 1;
    // Every frame the camera sent was started by a pulse.
    EXPECT_LE(camera.framesRendered(), camera.pulsesSent());
    EXPECT_GE(camera.framesRendered(), device_s.size());
}

// The fake camera does not implement packet resend: this test advertises the capability
// in the fake's GVCP capability register, so the backend's stream asks for every lost
// packet again and none ever comes. The frames that lose a packet can then never be
// completed.
TEST(GenicamResend, resendRequestsAreCountedAndFramesNeverCompletedAreSkipped)
{
    const test::FakeStar truth{128.4, 128.6, 1.0e7};
    test::StarFakeCamera camera(test::fakeSerial("R"), truth, {}, {}, test::StarFakeOptions{.advertise_packet_resend = true});
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = linkConfig(camera.serial());
    c.frame_rate_hz = 100.0;
    const auto sensor = openGenicamSensor(c, clock);
    ASSERT_TRUE(sensor->counters().resend_enabled) << "the stream did not take the advertised resend capability";
    camera.setLostPacketRatio(0.004);  // about 1 in 2 frames of 128 KiB lose a packet
    int captured = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while ((sensor->counters().skipped < 5 || captured < 10) && std::chrono::steady_clock::now() < deadline) {
        const Frame f = sensor->captureFull();
        ++captured;
        const std::optional<SpotMeasurement> spot = spotNear(f, truth.x_px, truth.y_px);
        ASSERT_TRUE(spot.has_value());
        EXPECT_NEAR(spot->x_px, truth.x_px, 0.05);
        EXPECT_NEAR(spot->y_px, truth.y_px, 0.05);
    }
    camera.setLostPacketRatio(0.0);
    const GenicamStreamCounters counts = sensor->counters();
    EXPECT_GE(counts.skipped, 5u);
    EXPECT_FALSE(counts.last_skip_status.empty());
    EXPECT_GT(counts.resend_requests, 0u);
    EXPECT_EQ(counts.resent_packets, 0u);  // the fake never resends
    const SensorLinkStatus link = sensor->linkStatus();
    EXPECT_EQ(link.frames_bad, counts.skipped);
    EXPECT_EQ(link.frames_good, counts.completed);
    EXPECT_NE(link.link.find(" resends asked, 0 resent)"), std::string::npos) << link.link;
    EXPECT_NE(sensor->describeLink().find("0 resent"), std::string::npos) << sensor->describeLink();
}

} // namespace
} // namespace starbench::hal
