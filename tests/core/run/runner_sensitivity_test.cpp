#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace starbench {
namespace {

using testing_support::MemorySession;
using testing_support::planOf;
using testing_support::SimRig;
using testing_support::starStep;

PlanStep rung(int index, double magnitude, int captures, const hal::sim::SimConfig &config)
{
    PlanStep step = starStep(index, 1023.5, 1023.5, captures, config);
    step.part = Procedure::Sensitivity;
    step.star_magnitude = magnitude;
    return step;
}

// A star the sensor cannot see is what a sensitivity step measures: the step is done,
// every capture recorded lost, and nothing is retried or skipped. The same star as a
// te-single step fails.
TEST(RunnerSensitivity, aRungLostInTheNoiseIsDoneWithEveryCaptureANonDetection)
{
    hal::sim::SimConfig config;  // the default sensor: shot, read and background noise
    config.seed = 3;
    SimRig rig(config);
    MemorySession session;
    const Plan plan = planOf({rung(0, 7.0, 8, config), rung(1, 12.0, 8, config)}, Procedure::Sensitivity);
    Runner runner(plan, rig.devices(), session);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_skipped, 0);
    const StepRecords bright = session.step(0);
    const StepRecords faint = session.step(1);
    EXPECT_EQ(bright.outcome.status, StepStatus::Done);
    EXPECT_EQ(faint.outcome.status, StepStatus::Done);
    EXPECT_EQ(faint.outcome.attempts, 1);
    ASSERT_EQ(bright.captures.size(), 8u);
    ASSERT_EQ(faint.captures.size(), 8u);
    for (const CaptureRecord &c : bright.captures)
        EXPECT_FALSE(c.flags & kCaptureLost);
    for (const CaptureRecord &c : faint.captures) {
        EXPECT_TRUE(c.flags & kCaptureLost);
        EXPECT_TRUE(std::isnan(c.x_px));
    }
    EXPECT_DOUBLE_EQ(rig.bench.star_simulator->magnitude(), 12.0);

    SimRig other(config);
    MemorySession te_session;
    PlanStep te = rung(0, 12.0, 8, config);
    te.part = Procedure::TeSingle;
    te.star_magnitude = NAN;
    other.bench.star_simulator->setMagnitude(12.0);
    RunOptions options;
    options.max_retries = 0;
    Runner te_runner(planOf({te}), other.devices(), te_session, options);
    const RunSummary te_summary = te_runner.run();
    EXPECT_EQ(te_summary.steps_skipped, 1) << "a te-single step still fails on a star it cannot find";
}

// An acceptance run that includes the ladder goes on to other parts after it: their star
// steps see the star at the magnitude the simulator had before the ladder, not its faintest
// rung.
TEST(RunnerSensitivity, theStepsAfterTheLadderSeeTheStarAtItsMagnitudeBeforeIt)
{
    hal::sim::SimConfig config;
    config.seed = 3;
    SimRig rig(config);
    MemorySession session;
    PlanStep after = starStep(2, 1023.5, 1023.5, 8, config);
    after.part = Procedure::Lsfe;  // a part without magnitudes
    const Plan plan = planOf({rung(0, 7.0, 4, config), rung(1, 12.0, 4, config), after}, Procedure::Acceptance);
    RunOptions options;
    options.max_retries = 0;
    Runner runner(plan, rig.devices(), session, options);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_skipped, 0);
    const StepRecords star = session.step(2);
    EXPECT_EQ(star.outcome.status, StepStatus::Done);
    ASSERT_EQ(star.captures.size(), 8u);
    for (const CaptureRecord &c : star.captures)
        EXPECT_FALSE(c.flags & kCaptureLost);
    EXPECT_DOUBLE_EQ(rig.bench.star_simulator->magnitude(), config.star_magnitude);
}

} // namespace
} // namespace starbench
