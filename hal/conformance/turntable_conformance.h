#pragma once

// The turntable conformance suite: what every Turntable backend must do, written once.
// A backend's test file includes this header and instantiates the suite with its
// factory (INSTANTIATE_TEST_SUITE_P(Sim, TurntableConformance, ...)). Moves are a degree
// or less so the suite stays quick on real-time backends too.
#include "hal/api/device_fault.h"
#include "hal/conformance/bench_factory.h"

#include <chrono>
#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::conformance {

class TurntableConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.turntable);
    }
    Turntable &table() { return *bench_.turntable; }
    bool settle() { return table().waitUntilStopped(std::chrono::seconds(20)); }
    Bench bench_;
};

constexpr double kPositionToleranceDeg = 0.001;  // 3.6 arcsec: far above any jitter

TEST_P(TurntableConformance, absoluteMoveReachesItsTarget)
{
    table().moveTo({0.5, -0.25});
    ASSERT_TRUE(settle());
    const TurntableStatus s = table().status();
    EXPECT_NEAR(s.position.rotation_deg, 0.5, kPositionToleranceDeg);
    EXPECT_NEAR(s.position.tilt_deg, -0.25, kPositionToleranceDeg);
    EXPECT_FALSE(s.moving);
    EXPECT_TRUE(s.in_position);
    EXPECT_FALSE(s.faulted);
}

TEST_P(TurntableConformance, jogMovesRelativeToTheTarget)
{
    table().moveTo({0.2, 0.1});
    table().jog(TurntableAxis::Rotation, 0.3);
    table().jog(TurntableAxis::Tilt, -0.2);
    ASSERT_TRUE(settle());
    const TurntableStatus s = table().status();
    EXPECT_NEAR(s.position.rotation_deg, 0.5, kPositionToleranceDeg);
    EXPECT_NEAR(s.position.tilt_deg, -0.1, kPositionToleranceDeg);
}

TEST_P(TurntableConformance, targetOutsideTheSoftLimitsIsRefusedAndNothingMoves)
{
    const TurntableLimits lim = table().limits();
    ASSERT_LT(lim.rotation_min_deg, lim.rotation_max_deg);
    ASSERT_LT(lim.tilt_min_deg, lim.tilt_max_deg);
    EXPECT_THROW(table().moveTo({lim.rotation_max_deg + 1.0, 0.0}), DeviceFault);
    EXPECT_THROW(table().moveTo({0.0, lim.tilt_min_deg - 1.0}), DeviceFault);
    EXPECT_THROW(table().moveTo({std::nan(""), 0.0}), DeviceFault);
    EXPECT_FALSE(table().status().moving);
    EXPECT_NEAR(table().status().position.rotation_deg, 0.0, kPositionToleranceDeg);
}

TEST_P(TurntableConformance, stopEndsAMoveShortOfItsTargetAndHolds)
{
    table().setMotionProfile(1.0, 2.0);
    table().moveTo({1.0, 0.0});
    EXPECT_FALSE(table().waitUntilStopped(std::chrono::milliseconds(400)));
    table().stop();
    ASSERT_TRUE(settle());
    const double held = table().status().position.rotation_deg;
    EXPECT_GT(held, 0.01);
    EXPECT_LT(held, 0.99);
    EXPECT_NEAR(table().status().position.rotation_deg, held, kPositionToleranceDeg);
}

TEST_P(TurntableConformance, slowerProfileTakesLonger)
{
    table().setMotionProfile(0.5, 1.0);
    table().moveTo({1.0, 0.0});
    EXPECT_FALSE(table().waitUntilStopped(std::chrono::milliseconds(500)));
    EXPECT_TRUE(table().status().moving);
    EXPECT_THROW(table().setMotionProfile(0.0, 1.0), DeviceFault);
    EXPECT_THROW(table().setMotionProfile(1.0, -1.0), DeviceFault);
}

TEST_P(TurntableConformance, emergencyStopLatchesAFaultUntilCleared)
{
    table().moveTo({0.5, 0.0});
    table().emergencyStop();
    TurntableStatus s = table().status();
    EXPECT_TRUE(s.faulted);
    EXPECT_FALSE(s.fault_text.empty());
    EXPECT_FALSE(s.moving);
    EXPECT_THROW(table().moveTo({0.0, 0.0}), DeviceFault);
    table().clearFault();
    EXPECT_FALSE(table().status().faulted);
    table().moveTo({0.1, 0.0});
    EXPECT_TRUE(settle());
}

TEST_P(TurntableConformance, homeReturnsToTheReferenceAndMarksTheTableHomed)
{
    table().moveTo({0.3, 0.3});
    ASSERT_TRUE(settle());
    table().home();
    ASSERT_TRUE(settle());
    const TurntableStatus s = table().status();
    EXPECT_TRUE(s.homed);
    EXPECT_NEAR(s.position.rotation_deg, 0.0, kPositionToleranceDeg);
    EXPECT_NEAR(s.position.tilt_deg, 0.0, kPositionToleranceDeg);
}

// A latch (Turntable::latchedPosition) is optional, but never invented: a backend answers
// nothing for a time at which no exposure was taken, and where it latched one, the
// position is the held table's.
TEST_P(TurntableConformance, aLatchedPositionIsNeverInventedAndIsTheTables)
{
    table().moveTo({0.4, -0.2});
    ASSERT_TRUE(settle());
    EXPECT_FALSE(table().latchedPosition(-1e9, 1e-3));
    if (!bench_.star_sensor)
        return;
    const Frame frame = bench_.star_sensor->captureWindow({0, 0, 16, 16});
    if (const std::optional<TurntablePosition> latched = table().latchedPosition(frame.timestamp_s, 1e-3)) {
        EXPECT_NEAR(latched->rotation_deg, 0.4, kPositionToleranceDeg);
        EXPECT_NEAR(latched->tilt_deg, -0.2, kPositionToleranceDeg);
    }
}

} // namespace starbench::hal::conformance
