// The remote star sensor's link faults against starbench-simd processes this program
// starts: simd killed mid-capture, a new simd on the same ports, replies delayed past
// the timeout, dropped connections, the simulated sensor's own faults, several clients.
#include "hal/api/device_fault.h"
#include "remote_simd.h"

#include <algorithm>
#include <functional>
#include <future>
#include <gtest/gtest.h>
#include <thread>

namespace starbench::testing_support {
namespace {

using Clock = std::chrono::steady_clock;

std::string faultOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const hal::DeviceFault &e) {
        return e.what();
    }
    ADD_FAILURE() << "no DeviceFault";
    return {};
}

TEST(RemoteFaults, simdKilledMidCaptureIsADeviceFaultAtOnceAndANewSimdIsReconnected)
{
    RemoteSimd simd;
    auto sensor = simd.sensor(500);
    sensor->setExposure(3000.0);
    auto capture = std::async(std::launch::async, [&] { return faultOf([&] { sensor->captureWindow({0, 0, 16, 16}); }); });
    // Kill it once simd is carrying out the capture (the 3 s exposure).
    const auto asked_at = Clock::now();
    while (simd.process().control("requests") != "ok sensor-requests-in-progress=1") {
        ASSERT_LT(Clock::now() - asked_at, std::chrono::seconds(2)) << "the capture never reached simd";
        std::this_thread::yield();
    }
    const auto killed_at = Clock::now();
    simd.process().kill();
    ASSERT_EQ(capture.wait_for(std::chrono::seconds(2)), std::future_status::ready) << "the capture hangs";
    EXPECT_LT(Clock::now() - killed_at, std::chrono::milliseconds(500));
    const std::string why = capture.get();
    EXPECT_CONTAINS(why, "star sensor at 127.0.0.1:" + std::to_string(simd.sensorPort()) + ": CaptureWindow:");
    EXPECT_CONTAINS(why, "connection closed by the peer");
    EXPECT_FALSE(sensor->connected());
    EXPECT_CONTAINS(faultOf([&] { sensor->temperatureC(); }), "cannot connect");

    simd.restartOnSamePorts();
    EXPECT_GT(sensor->exposureMs(), 0.0);  // the next call connects again
    EXPECT_TRUE(sensor->connected());
    EXPECT_EQ(sensor->reconnects(), 1);
    EXPECT_EQ(sensor->captureWindow({0, 0, 8, 8}).pixels.size(), 64u);
}

TEST(RemoteFaults, aReplyDelayedPastTheTimeoutIsADeviceFaultAndTheLateReplyIsNotTakenForTheNext)
{
    RemoteSimd simd;
    auto sensor = simd.sensor(200);
    ASSERT_EQ(simd.process().control("fault sensor-delay-ms=600").rfind("ok ", 0), 0u);
    const auto start = Clock::now();
    EXPECT_CONTAINS(faultOf([&] { sensor->gainEPerAdu(); }), "GetGain: no reply within 200 ms");
    EXPECT_LT(Clock::now() - start, std::chrono::milliseconds(500));
    ASSERT_EQ(simd.process().control("fault none").rfind("ok ", 0), 0u);
    sensor->setExposure(42.0);
    EXPECT_DOUBLE_EQ(sensor->exposureMs(), 42.0);  // a Number for this request, not the late gain
    EXPECT_EQ(sensor->reconnects(), 1);
}

TEST(RemoteFaults, aDroppedConnectionIsADeviceFaultAndTheNextCallReconnects)
{
    RemoteSimd simd({"--fault", "sensor-drop-after=3"});
    EXPECT_CONTAINS(simd.process().output(), "sensor-drop-after=3");
    auto sensor = simd.sensor();  // two requests: exposure and attitude rate
    EXPECT_GT(sensor->temperatureC(), -50.0);
    EXPECT_CONTAINS(faultOf([&] { sensor->temperatureC(); }), "GetTemperature: connection closed by the peer");
    EXPECT_GT(sensor->temperatureC(), -50.0);
    EXPECT_EQ(sensor->reconnects(), 1);
    EXPECT_EQ(simd.process().control("fault none"), "ok delay-ms=0 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
}

TEST(RemoteFaults, theSimulatedSensorsFaultsArriveWithTheirTextAndTheLinkStays)
{
    RemoteSimd simd;
    auto sensor = simd.sensor();
    ASSERT_EQ(simd.process().control("sim faults.sensor_drop_every=2"), "ok");
    sensor->captureWindow({0, 0, 8, 8});
    const std::string why = faultOf([&] { sensor->captureWindow({0, 0, 8, 8}); });
    EXPECT_CONTAINS(why, "star sensor at 127.0.0.1:" + std::to_string(simd.sensorPort()) + ": star sensor: frame 2 dropped");
    EXPECT_TRUE(sensor->connected());
    EXPECT_CONTAINS(faultOf([&] { sensor->setAttitudeRate(1000.0); }), "attitude rate");
    EXPECT_EQ(sensor->reconnects(), 0);
}

TEST(RemoteFaults, severalClientsCaptureAtOnce)
{
    RemoteSimd simd;
    auto first = simd.sensor();
    auto second = simd.sensor();
    first->setExposure(20.0);
    auto a = std::async(std::launch::async, [&] {
        std::vector<std::uint64_t> seq;
        for (int i = 0; i < 5; ++i)
            seq.push_back(first->captureWindow({0, 0, 16, 16}).sequence);
        return seq;
    });
    std::vector<std::uint64_t> seq_b;
    for (int i = 0; i < 5; ++i)
        seq_b.push_back(second->captureWindow({100, 100, 16, 16}).sequence);
    std::vector<std::uint64_t> all = a.get();
    all.insert(all.end(), seq_b.begin(), seq_b.end());
    std::sort(all.begin(), all.end());
    EXPECT_EQ(std::unique(all.begin(), all.end()), all.end());  // one detector, ten distinct captures
    EXPECT_DOUBLE_EQ(second->exposureMs(), 20.0);                // the same sensor
}

TEST(RemoteFaults, theSensorPortIsNamedWhenInUseAndSitsNextToTheModbusPortByDefault)
{
    RemoteSimd simd;
    const ProcessResult busy =
        runSimd({"--port", "0", "--sensor-port", std::to_string(simd.sensorPort())}, std::chrono::seconds(5));
    EXPECT_EQ(busy.exit_code, 2);
    EXPECT_CONTAINS(busy.output, "cannot listen for the star sensor on 127.0.0.1:" + std::to_string(simd.sensorPort()));

    // Without --sensor-port the star sensor is served next to the Modbus port.
    const int port = simd.process().port();
    simd.process().stop();
    SimdProcess next({"--port", std::to_string(port)});
    EXPECT_EQ(sensorPortIn(next.output()), port + 1) << next.output();
}

} // namespace
} // namespace starbench::testing_support
