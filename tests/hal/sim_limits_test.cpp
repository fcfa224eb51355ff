// Soft and hard limits of the simulated turntable: a target beyond the soft limits is
// refused; a move that would pass a hard limit stops on it with a latched fault that
// clearFault() clears; the limit-hit fault mode leaves the same state; profiles with
// inside-out hard limits are refused naming the key.
#include "hal/api/device_fault.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_profile.h"
#include "hal/sim/sim_world.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

using testing_support::expectInvalid;

// A table whose soft limits (+-40 deg) reach past its hard ones (+-32 deg).
Bench tableWithSoftLimitsBeyondTheHardOnes()
{
    SimConfig c = idealConfig();
    c.turntable.max_speed_deg_s = 50.0;
    c.turntable.acceleration_deg_s2 = 100.0;
    c.turntable.limits = {-40.0, 40.0, -40.0, 40.0};
    return makeSimulatedBench(c);
}

void settle(Bench &bench) { ASSERT_TRUE(bench.turntable->waitUntilStopped(std::chrono::seconds(30))); }

TEST(SimLimits, moveTowardsATargetPastTheHardLimitStopsOnItAndLatches)
{
    Bench bench = tableWithSoftLimitsBeyondTheHardOnes();
    bench.turntable->moveTo({35.0, 3.5});
    settle(bench);
    const TurntableStatus s = bench.turntable->status();
    EXPECT_TRUE(s.faulted);
    EXPECT_FALSE(s.in_position);
    EXPECT_EQ(s.fault_text, "rotation hard limit reached at 32 deg");
    EXPECT_NEAR(s.position.rotation_deg, 32.0, 1e-9);
    EXPECT_NEAR(s.position.tilt_deg, 3.2, 1e-9);  // stopped at the same share of its way
    EXPECT_THROW(bench.turntable->moveTo({0.0, 0.0}), DeviceFault);

    bench.turntable->clearFault();
    EXPECT_FALSE(bench.turntable->status().faulted);
    bench.turntable->moveTo({10.0, 0.0});
    settle(bench);
    EXPECT_TRUE(bench.turntable->status().in_position);
    EXPECT_NEAR(bench.turntable->status().position.rotation_deg, 10.0, 1e-9);
}

TEST(SimLimits, jogPastTheTiltHardLimitStopsThere)
{
    Bench bench = tableWithSoftLimitsBeyondTheHardOnes();
    bench.turntable->moveTo({0.0, -31.0});
    settle(bench);
    EXPECT_FALSE(bench.turntable->status().faulted);
    bench.turntable->jog(TurntableAxis::Tilt, -3.0);
    settle(bench);
    const TurntableStatus s = bench.turntable->status();
    EXPECT_TRUE(s.faulted);
    EXPECT_EQ(s.fault_text, "tilt hard limit reached at -32 deg");
    EXPECT_NEAR(s.position.tilt_deg, -32.0, 1e-9);
    // Cleared, a move back inside works; one further out latches again at once.
    bench.turntable->clearFault();
    bench.turntable->jog(TurntableAxis::Tilt, -1.0);
    settle(bench);
    EXPECT_EQ(bench.turntable->status().fault_text, "tilt hard limit reached at -32 deg");
    bench.turntable->clearFault();
    bench.turntable->jog(TurntableAxis::Tilt, 2.0);
    settle(bench);
    EXPECT_FALSE(bench.turntable->status().faulted);
    EXPECT_NEAR(bench.turntable->status().position.tilt_deg, -30.0, 1e-9);
}

TEST(SimLimits, targetsWithinTheSoftLimitsOfTheDefaultTableNeverReachTheHardOnes)
{
    SimConfig c = idealConfig();
    c.turntable.max_speed_deg_s = 50.0;
    c.turntable.acceleration_deg_s2 = 100.0;
    Bench bench = makeSimulatedBench(c);
    bench.turntable->moveTo({30.0, -30.0});
    settle(bench);
    EXPECT_TRUE(bench.turntable->status().in_position);
    EXPECT_THROW(bench.turntable->moveTo({31.0, 0.0}), DeviceFault);  // soft limit: refused, nothing moves
    EXPECT_FALSE(bench.turntable->status().faulted);
}

TEST(SimLimits, limitHitFaultModeLeavesTheSameStateAsAHardLimit)
{
    SimConfig c = idealConfig();
    c.faults.turntable_limit_hit = true;
    c.faults.move_fault_fraction = 0.5;
    std::shared_ptr<SimWorld> world;
    Bench bench = makeSimulatedBench(c, world);
    bench.turntable->moveTo({1.0, 4.0});  // the tilt travels further: its switch trips
    settle(bench);
    const TurntableStatus s = bench.turntable->status();
    EXPECT_TRUE(s.faulted);
    EXPECT_FALSE(s.in_position);
    EXPECT_EQ(s.fault_text, "tilt hard limit reached at 2 deg");
    EXPECT_NEAR(s.position.tilt_deg, 2.0, 1e-9);
    world->setFaults({});
    bench.turntable->clearFault();
    EXPECT_FALSE(bench.turntable->status().faulted);
    bench.turntable->moveTo({1.0, 4.0});
    settle(bench);
    EXPECT_TRUE(bench.turntable->status().in_position);
}

TEST(SimLimits, insideOutHardLimitsAreRefusedNamingTheKey)
{
    expectInvalid([] { parseProfile(R"({"turntable": {"hard_limits": {"rotation_min_deg": 5, "rotation_max_deg": 3}}})",
                                    "p.json"); },
                  "p.json: turntable.hard_limits.rotation_min_deg: expected a number below "
                  "turntable.hard_limits.rotation_max_deg 3 (limits have min < max), got 5");
    SimConfig c;
    expectInvalid([&] { applyOverride(c, "turntable.hard_limits.tilt_max_deg=-40"); },
                  "--set: turntable.hard_limits.tilt_max_deg=-40: turntable.hard_limits.tilt_min_deg: expected a "
                  "number below turntable.hard_limits.tilt_max_deg -40 (limits have min < max), got -32");
    EXPECT_EQ(c.turntable.hard_limits.tilt_max_deg, 32.0);  // refused: unchanged
    // Soft limits past the hard ones are a valid (if unwise) profile.
    const SimProfile p = parseProfile(R"({"turntable": {"limits": {"rotation_max_deg": 40}}})", "p.json");
    EXPECT_EQ(p.config.turntable.limits.rotation_max_deg, 40.0);
    EXPECT_EQ(p.config.turntable.hard_limits.rotation_max_deg, 32.0);
}

// The simulated star simulator states the range its profile gives it, and honours it.
TEST(SimLimits, theStarSimulatorStatesAndHonoursItsConfiguredMagnitudeRange)
{
    SimConfig c = idealConfig();
    applyOverride(c, "star_magnitude_min=3");
    applyOverride(c, "star_magnitude_max=9.5");
    Bench bench = makeSimulatedBench(c);
    const std::optional<MagnitudeRange> range = bench.star_simulator->magnitudeRange();
    ASSERT_TRUE(range);
    EXPECT_EQ(range->brightest, 3.0);
    EXPECT_EQ(range->faintest, 9.5);
    bench.star_simulator->setMagnitude(9.5);
    try {
        bench.star_simulator->setMagnitude(10.0);
        FAIL() << "a magnitude beyond the range was set";
    } catch (const DeviceFault &e) {
        EXPECT_EQ(std::string(e.what()), "star simulator magnitude must be between 3 and 9.5, got 10");
    }
    expectInvalid([&] { applyOverride(c, "star_magnitude_min=10"); },
                  "--set: star_magnitude_min: expected a number below star_magnitude_max 9.5 "
                  "(the range has min < max), got 10");
}

} // namespace
} // namespace starbench::hal::sim
