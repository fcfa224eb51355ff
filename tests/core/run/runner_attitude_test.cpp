#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace starbench {
namespace {

using testing_support::attitudeStep;
using testing_support::MemorySession;
using testing_support::planOf;
using testing_support::SimRig;

TEST(RunnerAttitudeSeries, recordsTheSamplesAtThePlansRateWithTheTruth)
{
    SimRig rig(hal::sim::idealConfig());
    MemorySession session;
    Plan plan = planOf({attitudeStep(0, 12), attitudeStep(1, 8)}, Procedure::TeStatic);
    plan.parameters.te_static.rate_hz = 4.0;
    Runner runner(plan, rig.devices(), session);
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_done, 2);
    EXPECT_EQ(rig.bench.star_simulator->mode(), hal::StarSimulatorMode::StaticPattern);
    EXPECT_DOUBLE_EQ(rig.bench.star_sensor->attitudeRateHz(), 4.0);

    const std::vector<AttitudeRecord> samples = session.attitudes();
    ASSERT_EQ(samples.size(), 20u);
    EXPECT_TRUE(session.allCaptures().empty());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const AttitudeRecord &s = samples[i];
        EXPECT_EQ(s.step_index, i < 12 ? 0 : 1);
        EXPECT_EQ(s.sample_index, static_cast<int>(i < 12 ? i : i - 12));
        EXPECT_TRUE(s.valid);
        EXPECT_GE(s.star_count, 10);
        ASSERT_TRUE(s.true_q_wxyz.has_value());
        // On the ideal bench the measured attitude is the true one to well under an arcsecond.
        const double dot = std::fabs(s.q_wxyz[0] * (*s.true_q_wxyz)[0] + s.q_wxyz[1] * (*s.true_q_wxyz)[1]
                                     + s.q_wxyz[2] * (*s.true_q_wxyz)[2] + s.q_wxyz[3] * (*s.true_q_wxyz)[3]);
        EXPECT_LT(2.0 * std::acos(std::min(1.0, dot)) * 180.0 / 3.141592653589793 * 3600.0, 1.0);
        if (i > 0) {
            EXPECT_NEAR(s.timestamp_s - samples[i - 1].timestamp_s, 0.25, 1e-9) << i;
        }
    }
    EXPECT_NEAR(session.step(0).outcome.readback_rotation_deg, 0.0, 1e-9);
}

TEST(RunnerAttitudeSeries, movesTheTableToItsTargetWhenItIsElsewhere)
{
    SimRig rig(hal::sim::idealConfig());
    rig.bench.turntable->moveTo({4.0, -2.0});
    ASSERT_TRUE(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(10)));
    MemorySession session;
    Runner runner(planOf({attitudeStep(0, 3)}, Procedure::TeStatic), rig.devices(), session);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    const StepOutcome outcome = session.step(0).outcome;
    EXPECT_EQ(outcome.status, StepStatus::Done);
    EXPECT_NEAR(outcome.readback_rotation_deg, 0.0, 1e-9);
    EXPECT_NEAR(outcome.readback_tilt_deg, 0.0, 1e-9);
    EXPECT_NEAR(rig.bench.turntable->status().position.rotation_deg, 0.0, 1e-9);
}

TEST(RunnerAttitudeSeries, aLampFailureIsADeviceFaultThatSkipsTheStep)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.faults.lamp_failure = true;  // setStarOn throws: a device fault
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.max_retries = 0;
    Runner runner(planOf({attitudeStep(0, 3)}, Procedure::TeStatic), rig.devices(), session, options);
    EXPECT_EQ(runner.run().steps_skipped, 1);
    EXPECT_NE(session.step(0).outcome.reason.find("device fault: star simulator: lamp failure"), std::string::npos)
        << session.step(0).outcome.reason;
}

} // namespace
} // namespace starbench
