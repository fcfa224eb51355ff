#pragma once

// The environment monitor conformance suite: what every EnvironmentMonitor backend must
// do, written once (see turntable_conformance.h). It needs the monitor and the bench
// clock its readings are stamped on.
#include "hal/conformance/bench_factory.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::hal::conformance {

class EnvironmentMonitorConformance : public testing::TestWithParam<BenchFactory> {
protected:
    void SetUp() override
    {
        bench_ = GetParam().make();
        ASSERT_TRUE(bench_.environment && bench_.clock);
    }
    EnvironmentMonitor &monitor() { return *bench_.environment; }
    Clock &clock() { return *bench_.clock; }
    Bench bench_;
};

// Physical ranges wide enough for any lab a star sensor is tested in.
TEST_P(EnvironmentMonitorConformance, readingsAreFiniteAndPhysical)
{
    const EnvironmentReading r = monitor().read();
    ASSERT_TRUE(std::isfinite(r.temperature_c));
    ASSERT_TRUE(std::isfinite(r.relative_humidity_pct));
    ASSERT_TRUE(std::isfinite(r.pressure_hpa));
    ASSERT_TRUE(std::isfinite(r.timestamp_s));
    EXPECT_GT(r.temperature_c, -50.0);
    EXPECT_LT(r.temperature_c, 80.0);
    EXPECT_GE(r.relative_humidity_pct, 0.0);
    EXPECT_LE(r.relative_humidity_pct, 100.0);
    EXPECT_GT(r.pressure_hpa, 300.0);
    EXPECT_LT(r.pressure_hpa, 1100.0);
}

TEST_P(EnvironmentMonitorConformance, readingsAreStampedOnTheBenchClockAndFresh)
{
    const EnvironmentReading a = monitor().read();
    const double read_a_s = clock().nowS();
    EXPECT_LE(a.timestamp_s, read_a_s);
    EXPECT_LT(read_a_s - a.timestamp_s, 1.0) << "the reading is stale";
    clock().sleepFor(0.3);
    const EnvironmentReading b = monitor().read();
    const double read_b_s = clock().nowS();
    EXPECT_GT(b.timestamp_s, a.timestamp_s) << "no new reading in 0.3 s";
    EXPECT_LE(b.timestamp_s, read_b_s);
    EXPECT_LT(read_b_s - b.timestamp_s, 1.0) << "the reading is stale";
}

// A lab changes slowly: two readings a moment apart agree closely.
TEST_P(EnvironmentMonitorConformance, aLabChangesSlowly)
{
    const EnvironmentReading a = monitor().read();
    clock().sleepFor(0.2);
    const EnvironmentReading b = monitor().read();
    EXPECT_NEAR(b.temperature_c, a.temperature_c, 0.5);
    EXPECT_NEAR(b.relative_humidity_pct, a.relative_humidity_pct, 2.0);
    EXPECT_NEAR(b.pressure_hpa, a.pressure_hpa, 1.0);
}

// A chamber takes a setpoint and reports it; a lab sensor refuses one with a DeviceFault
// and reports none.
TEST_P(EnvironmentMonitorConformance, aSetpointIsTakenByAChamberAndRefusedByALabSensor)
{
    const double setpoint_c = monitor().read().temperature_c + 1.0;
    if (monitor().hasSetpoint()) {
        monitor().setSetpointC(setpoint_c);
        ASSERT_TRUE(monitor().setpointC());
        EXPECT_DOUBLE_EQ(*monitor().setpointC(), setpoint_c);
    } else {
        EXPECT_THROW(monitor().setSetpointC(setpoint_c), DeviceFault);
        EXPECT_FALSE(monitor().setpointC());
    }
}

} // namespace starbench::hal::conformance
