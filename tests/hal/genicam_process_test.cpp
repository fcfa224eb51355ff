// The genicam backend against Aravis's stock GigE Vision fake camera process
// (arv-fake-gv-camera-0.8 -i 127.0.0.1), started and killed by each test: opening by id,
// serial or address, the features it refuses, Mono8 and the software trigger, packet loss
// and a camera that disappears. The conformance suite is genicam_conformance_test.cpp.
#include "genicam_fake.h"
#include "hal/api/device_fault.h"
#include "hal/camera/genicam_star_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace starbench::hal {
using test::isWholeRamp;
using test::stockFakeConfig;

namespace {

TEST(GenicamFakeProcess, opensByIdSerialOrAddressAndReportsTheDevicesReplies)
{
    test::FakeCameraProcess process(test::fakeSerial("O"));
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = stockFakeConfig(process.serial());
    for (const std::string &name : {process.serial(), "Aravis-Fake-" + process.serial(), std::string("127.0.0.1")}) {
        c.device = name;
        const auto sensor = openGenicamSensor(c, clock);
        EXPECT_EQ(sensor->device().serial, process.serial()) << name;
        EXPECT_EQ(sensor->pixelFormat(), "Mono16");
        EXPECT_EQ(sensor->info().width_px, 512);
        EXPECT_EQ(sensor->info().adc_bits, 16);
        EXPECT_EQ(sensor->info().saturation_adu, 65535);
    }
    const auto sensor = openGenicamSensor(c, clock);
    bool saw_exposure = false;
    for (const GenicamFeatureReply &r : sensor->replies())
        if (r.feature == "ExposureTimeAbs") {
            saw_exposure = true;
            EXPECT_DOUBLE_EQ(r.applied, 10000.0);
            EXPECT_DOUBLE_EQ(r.min, 10.0);  // the fake's limits, us
            EXPECT_DOUBLE_EQ(r.max, 1e7);
        }
    EXPECT_TRUE(saw_exposure);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 10.0);
    EXPECT_THROW(sensor->setAttitudeRate(5.0), DeviceFault);
    EXPECT_THROW(sensor->nextAttitude(), DeviceFault);
    const SensorLinkStatus link = sensor->linkStatus();
    EXPECT_TRUE(link.has_link);
    EXPECT_TRUE(link.connected);
    EXPECT_NE(link.link.find("GigEVision"), std::string::npos) << link.link;
}

TEST(GenicamFakeProcess, refusedOrMissingFeaturesAreFaultsThatNameThem)
{
    test::FakeCameraProcess process(test::fakeSerial("R"));
    const auto clock = std::make_shared<test::WallClock>();
    const auto expect_fault = [&](GenicamConfig c, const std::string &named) {
        try {
            openGenicamSensor(c, clock);
            ADD_FAILURE() << "opened with " << named;
        } catch (const DeviceFault &e) {
            EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
        }
    };
    GenicamConfig c = stockFakeConfig(process.serial());
    c.gain = 11.0;  // GainRaw tops out at 10
    expect_fault(c, "GainRaw 11 is outside the device's limits 0 .. 10");
    c = stockFakeConfig(process.serial());
    c.region = GenicamRegion{0, 0, 4096, 512};
    expect_fault(c, "Width 4096 is outside the device's limits");
    c = stockFakeConfig(process.serial());
    c.pixel_format = "Mono12p";  // not offered by the stock fake
    expect_fault(c, "PixelFormat = Mono12p");
    c = stockFakeConfig(process.serial());
    c.frame_rate_hz.reset();
    c.trigger = GenicamTrigger::Hardware;
    c.trigger_source = "Line7";  // the fake has Software and Line0 only
    expect_fault(c, "TriggerSource = Line7 (offered: Line0, Software)");
    c = stockFakeConfig(process.serial());
    c.device = "no-such-camera-" + process.serial();
    try {
        openGenicamSensor(c, clock);
        ADD_FAILURE() << "opened a camera that is not there";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable());
        EXPECT_NE(std::string(e.what()).find(process.serial()), std::string::npos) << "lists the cameras seen: " << e.what();
    }
    const auto sensor = openGenicamSensor(stockFakeConfig(process.serial()), clock);
    EXPECT_THROW(sensor->setExposure(20000.0), DeviceFault);  // beyond 10 s
    // 0.2 e-/ADU needs GainRaw 20, beyond its limits.
    try {
        sensor->setGain(0.2);
        ADD_FAILURE() << "gain 0.2 e-/ADU accepted";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("0.2 e-/ADU needs GainRaw 20, outside the device's limits 0 .. 10"),
                  std::string::npos) << e.what();
    }
    // 12 e-/ADU needs GainRaw 1/3, which the integer feature rounds to 0, where a linear
    // scale has no conversion gain: refused, and the gain put back.
    try {
        sensor->setGain(12.0);
        ADD_FAILURE() << "gain 12 e-/ADU accepted";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("reads back 0"), std::string::npos) << e.what();
    }
    EXPECT_DOUBLE_EQ(sensor->gainEPerAdu(), 1.0);
    EXPECT_DOUBLE_EQ(sensor->deviceGain(), 4.0);
}

TEST(GenicamFakeProcess, mono8AndSoftwareTrigger)
{
    test::FakeCameraProcess process(test::fakeSerial("T"));
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = stockFakeConfig(process.serial());
    c.pixel_format = "Mono8";
    c.frame_rate_hz.reset();
    c.trigger = GenicamTrigger::Software;
    const auto sensor = openGenicamSensor(c, clock);
    EXPECT_EQ(sensor->info().adc_bits, 8);
    EXPECT_EQ(sensor->info().saturation_adu, 255);
    const double before_s = clock->nowS();
    const Frame a = sensor->captureFull();
    const Frame b = sensor->captureFull();
    EXPECT_GE(a.timestamp_s, before_s - 0.5 * c.exposure_ms.value() / 1000.0);
    EXPECT_GT(b.timestamp_s, a.timestamp_s);
    EXPECT_LE(*std::max_element(a.pixels.begin(), a.pixels.end()), 255);
    EXPECT_TRUE(isWholeRamp(a));
    // Each capture fired one frame: the stream delivered no more than were asked for.
    EXPECT_LE(sensor->counters().completed, 2u);
}

TEST(GenicamFakeProcess, lostPacketsAreCountedAndIncompleteFramesSkipped)
{
    // 512 x 512 Mono16 is some 350 packets a frame: at 1 in 1000 lost, about 3 frames in
    // 10 lose one. The stock fake does not offer packet resend (Aravis then asks for none),
    // so those frames stay incomplete.
    test::FakeCameraProcess process(test::fakeSerial("L"), 1.0);
    const auto clock = std::make_shared<test::WallClock>();
    GenicamConfig c = stockFakeConfig(process.serial());
    c.frame_rate_hz = 100.0;
    c.exposure_ms = 1.0;
    const auto sensor = openGenicamSensor(c, clock);
    int captured = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while ((sensor->counters().skipped < 3 || captured < 10) && std::chrono::steady_clock::now() < deadline) {
        const Frame f = sensor->captureFull();
        ++captured;
        ASSERT_TRUE(isWholeRamp(f)) << "frame " << f.sequence << " was delivered with missing packets";
    }
    const GenicamStreamCounters counts = sensor->counters();
    EXPECT_GE(counts.skipped, 3u);
    EXPECT_GT(counts.missing_packets, 0u);
    EXPECT_FALSE(counts.resend_enabled);
    EXPECT_EQ(counts.resend_requests, 0u);
    EXPECT_EQ(counts.resent_packets, 0u);
    EXPECT_FALSE(counts.last_skip_status.empty());
    const SensorLinkStatus link = sensor->linkStatus();
    EXPECT_EQ(link.frames_bad, counts.skipped);
    EXPECT_GT(link.badShare(), 0.0);
    EXPECT_NE(sensor->describeLink().find("0 resend requests, 0 resent (the device offers no resend)"), std::string::npos)
        << sensor->describeLink();
    EXPECT_NE(link.link.find(std::to_string(counts.missing_packets) + " missing"), std::string::npos) << link.link;
}

TEST(GenicamFakeProcess, aCameraThatDisappearsIsAnUnreachableFaultWithinBoundedTime)
{
    test::FakeCameraProcess process(test::fakeSerial("K"));
    const auto clock = std::make_shared<test::WallClock>();
    const GenicamConfig c = stockFakeConfig(process.serial());
    const auto sensor = openGenicamSensor(c, clock);
    EXPECT_EQ(sensor->captureFull().pixels.size(), 512u * 512u);
    process.kill();
    const auto killed = std::chrono::steady_clock::now();
    try {
        // Frames already on the way may still come; then nothing does.
        for (int i = 0; i < 100; ++i)
            sensor->captureFull();
        FAIL() << "frames kept coming from a killed camera";
    } catch (const DeviceFault &e) {
        EXPECT_TRUE(e.unreachable()) << e.what();
        EXPECT_NE(std::string(e.what()).find("does not answer"), std::string::npos) << e.what();
    }
    const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
    EXPECT_LT(waited_s, 10.0);  // the frame timeout (1 s) plus the control channel's retries
    const SensorLinkStatus link = sensor->linkStatus();
    EXPECT_FALSE(link.connected);
    EXPECT_FALSE(link.fault.empty());
}

} // namespace
} // namespace starbench::hal
