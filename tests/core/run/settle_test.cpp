#include "core/run/settle.h"

#include "hal/api/device_fault.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <random>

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

// A window of `n` polls at 50 Hz of one axis's readback (arcsec about 1 deg); tilt still.
SettleWindow windowOf(int n, const std::function<double(int k, double t_s)> &rotation_arcsec)
{
    SettleWindow window(0.2);
    for (int k = 0; k < n; ++k) {
        const double t_s = 0.02 * k;
        window.add(t_s, {1.0 + rotation_arcsec(k, t_s) * kArcsec, -1.0});
    }
    return window;
}

TEST(SettleWindow, whiteJitterAtRestIsAtRestThoughItsPeakToPeakExceedsTheThreshold)
{
    // 0.15" of white jitter: peak to peak over 11 polls about 0.5", beyond the 0.3"
    // threshold, while the line through the window is known to 0.14".
    std::mt19937_64 rng(7);
    std::normal_distribution<double> jitter(0.0, 0.15);
    int at_rest = 0, spread_beyond = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const SettleWindow window = windowOf(11, [&](int, double) { return jitter(rng); });
        ASSERT_TRUE(window.full());
        at_rest += window.atRest(0.3) ? 1 : 0;
        spread_beyond += window.rotationSpreadArcsec() >= 0.3 ? 1 : 0;
        const SettleAxisStatistics s = window.statistics(hal::TurntableAxis::Rotation);
        EXPECT_LT(s.standard_error_arcsec, 0.1);
        EXPECT_LT(s.motion_standard_error_arcsec, 0.25);
    }
    EXPECT_GT(spread_beyond, 180);  // the old peak-to-peak test fails nearly every window
    EXPECT_GT(at_rest, 120);        // the filtered one passes most (and a step soon, see below)
}

TEST(SettleWindow, aTableStillMovingOrRingingIsNotAtRest)
{
    std::mt19937_64 rng(11);
    std::normal_distribution<double> jitter(0.0, 0.2);
    // Creeping at 3"/s (0.6" over the window) under the same jitter.
    int creeping = 0, ringing = 0;
    for (int trial = 0; trial < 100; ++trial) {
        creeping += windowOf(11, [&](int, double t) { return 3.0 * t + jitter(rng); }).atRest(0.3) ? 1 : 0;
        // Ringing at 8 Hz with 1" amplitude, a little jitter on top.
        ringing += windowOf(11, [&](int, double t) { return std::cos(2.0 * M_PI * 8.0 * t) + 0.3 * jitter(rng); })
                           .atRest(0.3)
                       ? 1
                       : 0;
    }
    EXPECT_LT(creeping, 5);
    EXPECT_EQ(ringing, 0);
    // Without jitter, a drift of 0.5" over the window is seen at once, the mean exactly known.
    const SettleWindow drift = windowOf(11, [](int k, double) { return 0.05 * k; });
    const SettleAxisStatistics s = drift.statistics(hal::TurntableAxis::Rotation);
    EXPECT_NEAR(s.motion_arcsec, 0.5, 1e-6);
    EXPECT_NEAR(s.motion_standard_error_arcsec, 0.0, 1e-6);
    EXPECT_FALSE(drift.atRest(0.3));
    // A ringing dying down, too small for the line to see: its scatter falls over the window.
    const SettleWindow dying =
        windowOf(11, [](int, double t) { return 0.4 * std::exp(-t / 0.05) * std::cos(2.0 * M_PI * 8.0 * t); });
    const SettleAxisStatistics d = dying.statistics(hal::TurntableAxis::Rotation);
    EXPECT_GT(d.first_half_rms_arcsec, 2.5 * d.second_half_rms_arcsec);
    EXPECT_FALSE(dying.atRest(0.3));
    EXPECT_TRUE(windowOf(11, [](int, double) { return 0.0; }).atRest(0.3));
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
    // The ringing, 20 arcsec * exp(-t / 0.05 s), dies down over the window until its RMS in
    // the window's first half is below a quarter of the threshold: t > 0.25 s before it.
    EXPECT_GT(result.waited_s, 0.4);
    EXPECT_LT(result.waited_s, 0.8);
    EXPECT_LT(std::fabs(result.rotation.motion_arcsec), 0.3);
    EXPECT_LT(result.rotation.first_half_rms_arcsec, 0.075);
    EXPECT_LT(result.rotation_spread_arcsec, 0.3);
}

TEST(WaitUntilSettled, aTableAtRestWithWhiteJitterSettlesAfterAboutOneWindow)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.turntable.jitter_rms_arcsec = 0.2;  // the paper's stability spec is 0.3"
    SimRig rig(config);
    for (int move = 0; move < 20; ++move) {
        rig.bench.turntable->moveTo({0.5 * move, -0.25 * move});
        ASSERT_TRUE(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
        const SettleResult result = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 10.0});
        EXPECT_TRUE(result.settled) << move;
        EXPECT_LT(result.waited_s, 1.5) << move;
        EXPECT_NEAR(result.mean.rotation_deg, 0.5 * move, 0.2 * kArcsec) << move;
    }
}

TEST(WaitUntilSettled, aNoisierTableSettlesWithALongerWindow)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.turntable.jitter_rms_arcsec = 0.5;
    SimRig rig(config);
    // Over 0.2 s (11 polls) the line through the readback is known to about 0.5": it cannot
    // tell a table at rest within 0.3" from one that is not.
    const SettleResult short_window = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 0.2, 50.0, 2.0});
    EXPECT_FALSE(short_window.settled);
    EXPECT_GT(short_window.rotation.motion_standard_error_arcsec, 0.3);
    // Over 2 s (101 polls) it is known to about 0.17".
    const SettleResult long_window = waitUntilSettled(*rig.bench.turntable, *rig.bench.clock, {0.3, 2.0, 50.0, 8.0});
    EXPECT_TRUE(long_window.settled);
    EXPECT_LT(long_window.rotation.motion_standard_error_arcsec, 0.25);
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
