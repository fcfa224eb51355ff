#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::SimRig;
using testing_support::starPlan;

hal::sim::SimConfig noisyConfig()
{
    hal::sim::SimConfig config;  // the default sensor: shot, read and table noise
    config.seed = 11;
    return config;
}

// A run on a fresh bench of the same configuration, stopped after `steps` steps by giving
// it only the first steps of the plan.
void recordPrefix(const Plan &plan, int steps, Session &session)
{
    SimRig rig(noisyConfig());
    Plan prefix = plan;
    prefix.steps.resize(static_cast<std::size_t>(steps));
    Runner runner(prefix, rig.devices(), session, {});
    ASSERT_EQ(runner.run().state, RunState::Finished);
}

TEST(RunnerReplay, aResumedRunThatReplaysItsCommittedStepsEndsAsAnUninterruptedOne)
{
    const Plan plan = starPlan(4, 12, noisyConfig());
    MemorySession whole;
    {
        SimRig rig(noisyConfig());
        Runner runner(plan, rig.devices(), whole, {});
        ASSERT_EQ(runner.run().state, RunState::Finished);
    }

    MemorySession resumed;
    recordPrefix(plan, 2, resumed);
    RunOptions options;
    options.replay_committed_steps = true;
    SimRig rig(noisyConfig());
    RunEvents run_events;
    Runner runner(plan, rig.devices(), resumed, options, run_events.recording());
    ASSERT_EQ(runner.run().state, RunState::Finished);
    ASSERT_EQ(run_events.count(RunEventKind::ReplayChecked), 1);
    EXPECT_EQ(run_events.of(RunEventKind::ReplayChecked).front().record.level, EventLevel::Info);  // reproduced

    for (int step = 0; step < 4; ++step) {
        const std::vector<CaptureRecord> a = whole.captures(step);
        const std::vector<CaptureRecord> b = resumed.captures(step);
        ASSERT_EQ(a.size(), b.size()) << "step " << step;
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].x_px, b[i].x_px) << "step " << step << " capture " << i;
            EXPECT_EQ(a[i].y_px, b[i].y_px) << "step " << step << " capture " << i;
            EXPECT_EQ(a[i].timestamp_s, b[i].timestamp_s);
        }
    }
    EXPECT_TRUE(hasEvent(resumed.events(), "replayed 2 committed steps on the bench: every capture reproduced"));
}

TEST(RunnerReplay, withoutReplayTheResumedStepsSeeAnotherNoiseRealisation)
{
    const Plan plan = starPlan(3, 12, noisyConfig());
    MemorySession whole;
    {
        SimRig rig(noisyConfig());
        Runner runner(plan, rig.devices(), whole, {});
        ASSERT_EQ(runner.run().state, RunState::Finished);
    }
    MemorySession resumed;
    recordPrefix(plan, 1, resumed);
    SimRig rig(noisyConfig());
    Runner runner(plan, rig.devices(), resumed, {});
    ASSERT_EQ(runner.run().state, RunState::Finished);
    EXPECT_EQ(whole.captures(0)[0].x_px, resumed.captures(0)[0].x_px);  // recorded before the stop
    EXPECT_NE(whole.captures(2)[0].x_px, resumed.captures(2)[0].x_px);  // after it, without replay
}

TEST(RunnerReplay, aReplayOnADifferentBenchIsReportedAsNotReproduced)
{
    const Plan plan = starPlan(3, 8, noisyConfig());
    MemorySession resumed;
    recordPrefix(plan, 2, resumed);
    hal::sim::SimConfig other = noisyConfig();
    other.seed = 12;  // not the bench the steps were recorded on
    SimRig rig(other);
    RunOptions options;
    options.replay_committed_steps = true;
    Runner runner(plan, rig.devices(), resumed, options);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    EXPECT_TRUE(hasEvent(resumed.events(), "2 steps differ from the recording", EventLevel::Warning));
    EXPECT_EQ(resumed.committedStepIndices(), (std::vector<int>{0, 1, 2}));
}

} // namespace
} // namespace starbench
