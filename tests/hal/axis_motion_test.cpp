#include "hal/sim/axis_motion.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::sim {
namespace {

TEST(AxisMotion, longMoveFollowsATrapezoid)
{
    AxisMotion axis(0.0);
    axis.moveTo(30.0, 0.0, 10.0, 20.0);  // ramp 0.5 s (2.5 deg), cruise 2.5 s, ramp 0.5 s
    EXPECT_NEAR(axis.endTimeS(), 3.5, 1e-12);
    EXPECT_NEAR(axis.positionDeg(0.5), 2.5, 1e-12);
    EXPECT_NEAR(axis.velocityDegS(1.0), 10.0, 1e-12);
    EXPECT_NEAR(axis.positionDeg(3.0), 27.5, 1e-12);
    EXPECT_NEAR(axis.positionDeg(3.5), 30.0, 1e-12);
    EXPECT_NEAR(axis.positionDeg(100.0), 30.0, 1e-12);
    EXPECT_TRUE(axis.isMoving(3.4));
    EXPECT_FALSE(axis.isMoving(3.5));
}

TEST(AxisMotion, shortMoveIsTriangular)
{
    AxisMotion axis(1.0);
    axis.moveTo(0.0, 2.0, 10.0, 20.0);  // 1 deg: peak sqrt(20) deg/s, ramps of 0.2236 s
    EXPECT_NEAR(axis.endTimeS(), 2.0 + 2.0 * std::sqrt(1.0 / 20.0), 1e-12);
    EXPECT_NEAR(axis.positionDeg(2.0 + std::sqrt(1.0 / 20.0)), 0.5, 1e-12);
}

TEST(AxisMotion, stopLeavesTheAxisWhereTheDecelerationEnds)
{
    AxisMotion axis(0.0);
    axis.moveTo(30.0, 0.0, 10.0, 20.0);
    const double p = axis.positionDeg(1.0);  // cruising at 10 deg/s
    axis.stop(1.0, 20.0);                     // 0.5 s to rest, 2.5 deg more
    EXPECT_NEAR(axis.targetDeg(), p + 2.5, 1e-12);
    EXPECT_NEAR(axis.positionDeg(1.25), p + 10.0 * 0.25 - 10.0 * 0.25 * 0.25, 1e-12);
    EXPECT_NEAR(axis.positionDeg(5.0), p + 2.5, 1e-12);
    EXPECT_FALSE(axis.isMoving(1.5));
}

TEST(AxisMotion, haltStopsDead)
{
    AxisMotion axis(0.0);
    axis.moveTo(30.0, 0.0, 10.0, 20.0);
    const double p = axis.positionDeg(2.0);
    axis.halt(2.0);
    EXPECT_DOUBLE_EQ(axis.positionDeg(2.1), p);
    EXPECT_FALSE(axis.isMoving(2.0));
}

TEST(AxisMotion, newTargetDuringAMoveDeceleratesThenGoes)
{
    AxisMotion axis(0.0);
    axis.moveTo(30.0, 0.0, 10.0, 20.0);
    const double before = axis.positionDeg(1.0);
    axis.moveTo(0.0, 1.0, 10.0, 20.0);
    // Continuous: no jump at the moment of the new command.
    EXPECT_NEAR(axis.positionDeg(1.0), before, 1e-12);
    EXPECT_NEAR(axis.positionDeg(1.001), before + 0.01, 1e-4);
    EXPECT_NEAR(axis.positionDeg(axis.endTimeS()), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(axis.targetDeg(), 0.0);
}

} // namespace
} // namespace starbench::hal::sim
