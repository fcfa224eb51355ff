#include "core/run/settle.h"

#include "hal/api/device_fault.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>

namespace starbench {
namespace {

using testing_support::SimRig;

constexpr double kArcsec = 1.0 / 3600.0;

TEST(SettleWindow, isFullOnlyOnceTheSamplesSpanTheWindowAndForgetsOlderOnes)
{
    SettleWindow window(0.2);
    window.add(0.0, {1.0 + 10.0 * kArcsec, 0.0});  // an outlier that the window will drop
    for (int i = 1; i < 10; ++i) {
        window.add(0.02 * i, {1.0, 0.0});
        EXPECT_FALSE(window.full()) << i;
    }
    EXPECT_NEAR(window.rotationSpreadArcsec(), 10.0, 1e-6);
    window.add(0.2, {1.0, 0.1 * kArcsec});
    EXPECT_TRUE(window.full());
    EXPECT_NEAR(window.rotationSpreadArcsec(), 10.0, 1e-6);  // 0.0 .. 0.2 still spans the window
    window.add(0.22, {1.0, 0.0});
    EXPECT_TRUE(window.full());
    EXPECT_NEAR(window.rotationSpreadArcsec(), 0.0, 1e-9);   // the outlier at 0.0 is out
    EXPECT_NEAR(window.tiltSpreadArcsec(), 0.1, 1e-6);
    EXPECT_NEAR(window.mean().rotation_deg, 1.0, 1e-12);
}

TEST(WaitUntilSettled, aStillTableSettlesAfterExactlyOneWindow)
{
    SimRig rig(hal::sim::idealConfig());
    rig.bench.turntable->moveTo({2.0, -1.0});
    ASSERT_TRUE(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
    const double stopped_s = rig.bench.clock->nowS();
    const SettleResult result = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 10.0});
    EXPECT_TRUE(result.settled);
    EXPECT_NEAR(result.waited_s, 0.2, 1e-6);
    EXPECT_NEAR(rig.bench.clock->nowS() - stopped_s, 0.2, 1e-6);
    EXPECT_NEAR(result.mean.rotation_deg, 2.0, 1e-9);
    EXPECT_NEAR(result.mean.tilt_deg, -1.0, 1e-9);
}

TEST(WaitUntilSettled, waitsForTheRingingToDieDown)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.turntable.settle_amplitude_arcsec = 20.0;  // decays with 0.05 s, rings at 8 Hz
    SimRig rig(config);
    rig.bench.turntable->moveTo({3.0, 0.0});
    ASSERT_TRUE(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
    const SettleResult result = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 10.0});
    EXPECT_TRUE(result.settled);
    // 2 * 20 arcsec * exp(-t / 0.05 s) < 0.3 arcsec needs t > 0.24 s before the last window.
    EXPECT_GT(result.waited_s, 0.4);
    EXPECT_LT(result.waited_s, 0.8);
    EXPECT_LT(result.rotation_spread_arcsec, 0.3);
}

TEST(WaitUntilSettled, aJitteryTableTimesOutAndAStopRequestEndsTheWait)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.turntable.jitter_rms_arcsec = 5.0;
    SimRig rig(config);
    const double start_s = rig.bench.clock->nowS();
    const SettleResult result = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 1.5});
    EXPECT_FALSE(result.settled);
    EXPECT_FALSE(result.stopped_early);
    EXPECT_GE(rig.bench.clock->nowS() - start_s, 1.5 - 1e-9);
    EXPECT_GT(result.rotation_spread_arcsec, 5.0);

    int polls = 0;
    const SettleResult stopped =
        waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 10.0}, [&] { return ++polls > 3; });
    EXPECT_TRUE(stopped.stopped_early);
    EXPECT_FALSE(stopped.settled);
    EXPECT_NEAR(stopped.waited_s, 0.04, 1e-6);  // polls at 0, 0.02 and 0.04 s
}

TEST(WaitUntilSettled, aLatchedFaultIsADeviceFault)
{
    SimRig rig(hal::sim::idealConfig());
    rig.bench.turntable->emergencyStop();
    EXPECT_THROW(waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {}), hal::DeviceFault);
}

} // namespace
} // namespace starbench
