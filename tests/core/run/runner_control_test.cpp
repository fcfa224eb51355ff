#include "core/run/background_run.h"
#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::Latch;
using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::planOf;
using testing_support::SimRig;
using testing_support::starPlan;
using testing_support::starStep;

StepRecords earlierStep(int index)
{
    StepRecords records;
    records.outcome.step_index = index;
    records.outcome.status = index == 0 ? StepStatus::Done : StepStatus::Skipped;
    return records;
}

TEST(RunnerControl, aResumedRunContinuesAfterTheCommittedSteps)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    session.commitStep(earlierStep(0));
    session.commitStep(earlierStep(1));
    const Plan plan = starPlan(5, 3, config);
    std::vector<RunProgress> progress;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) { progress.push_back(p); };
    RunEvents run_events;
    Runner runner(plan, rig.devices(), session, {}, run_events.recording(observer));
    const RunSummary summary = runner.run();

    EXPECT_EQ(run_events.count(RunEventKind::RunResumed), 1);
    EXPECT_EQ(run_events.count(RunEventKind::RunStarted), 0);
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 4);     // step 0 from before and 2, 3, 4
    EXPECT_EQ(summary.steps_skipped, 1);  // step 1 from before
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_TRUE(session.captures(0).empty());
    EXPECT_TRUE(session.captures(1).empty());
    for (int index : {2, 3, 4})
        EXPECT_EQ(session.captures(index).size(), 3u);
    const std::vector<EventRecord> events = session.events();
    EXPECT_TRUE(hasEvent(events, "run resumed: 2 of 5 steps already committed"));
    EXPECT_FALSE(hasEvent(events, "step 0 (te-single, star captures) started"));
    EXPECT_FALSE(hasEvent(events, "step 1 (te-single, star captures) started"));
    ASSERT_FALSE(progress.empty());
    EXPECT_EQ(progress.front().steps_done, 2);
    EXPECT_EQ(progress.front().captures_done, 6);
    EXPECT_EQ(progress.back().steps_done, 5);
}

TEST(RunnerControl, anAbortFromAnotherThreadStopsTheTableMidMoveAndKeepsOnlyWholeSteps)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    Plan plan = starPlan(2, 4, config);
    plan.steps.push_back(starStep(2, 1900.0, 150.0, 4, config));  // a long move from step 1
    Latch step_two_started, abort_requested;
    RunObserver observer;
    observer.event = [&](const RunEvent &e) {
        if (e.kind == RunEventKind::StepStarted && e.step_index == 2) {
            step_two_started.raise();
            abort_requested.wait();
        }
    };
    RunEvents run_events;
    Runner runner(plan, rig.devices(), session, {}, run_events.recording(observer));
    BackgroundRun background(runner);
    background.start();
    step_two_started.wait();
    background.control().requestAbort();
    abort_requested.raise();
    background.join();
    ASSERT_TRUE(background.isFinished());
    const RunSummary summary = background.summary();

    EXPECT_EQ(summary.state, RunState::Aborted);
    EXPECT_NE(summary.message.find("turntable is stopped"), std::string::npos) << summary.message;
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1}));
    EXPECT_EQ(session.captures(0).size(), 4u);
    EXPECT_EQ(session.captures(1).size(), 4u);
    EXPECT_TRUE(session.captures(2).empty());
    const hal::TurntableStatus status = rig.bench.turntable->status();
    EXPECT_FALSE(status.moving);
    EXPECT_FALSE(status.faulted);
    // Stopped on the way: far from the target of step 2.
    EXPECT_GT(std::fabs(status.position.rotation_deg - plan.steps[2].target.rotation_deg), 1.0);
    const std::vector<EventRecord> events = session.events();
    EXPECT_TRUE(hasEvent(events, "step 2 (te-single, star captures) interrupted by the abort: not committed"));
    EXPECT_TRUE(hasEvent(events, "run aborted by the operator", EventLevel::Warning));
    EXPECT_EQ(run_events.count(RunEventKind::Aborted), 1);
    ASSERT_EQ(run_events.count(RunEventKind::StepInterrupted), 1);
    EXPECT_EQ(run_events.of(RunEventKind::StepInterrupted).front().step_index, 2);
}

TEST(RunnerControl, aPauseFromAnotherThreadHoldsTheRunBetweenStepsUntilResumed)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    const Plan plan = starPlan(3, 3, config);
    Latch first_committed, pause_requested, paused;
    std::string paused_message;
    RunObserver observer;
    observer.step_committed = [&](const StepRecords &records) {
        if (records.outcome.step_index == 0) {
            first_committed.raise();
            pause_requested.wait();
        }
    };
    observer.progress = [&](const RunProgress &p) {
        if (p.state == RunState::Paused) {
            paused_message = p.message;
            paused.raise();
        }
    };
    RunEvents run_events;
    Runner runner(plan, rig.devices(), session, {}, run_events.recording(observer));
    BackgroundRun background(runner);
    background.start();
    first_committed.wait();
    background.control().requestPause();
    pause_requested.raise();
    paused.wait();

    EXPECT_EQ(paused_message, "paused by the operator");
    const double paused_at_s = rig.bench.clock->nowS();
    EXPECT_FALSE(background.waitFor(std::chrono::milliseconds(50)));
    EXPECT_FALSE(background.isFinished());
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0}));
    EXPECT_DOUBLE_EQ(rig.bench.clock->nowS(), paused_at_s);  // nothing moves or exposes
    background.control().resume();
    ASSERT_TRUE(background.waitFor(std::chrono::seconds(20)));
    const RunSummary summary = background.summary();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1, 2}));
    const std::vector<EventRecord> events = session.events();
    EXPECT_TRUE(hasEvent(events, "run paused: paused by the operator"));
    EXPECT_TRUE(hasEvent(events, "run resumed"));
    EXPECT_EQ(run_events.count(RunEventKind::Paused), 1);
    EXPECT_EQ(run_events.count(RunEventKind::Continued), 1);
}

TEST(RunnerControl, theEtaFollowsTheBenchTimePerCaptureSoFar)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    const Plan plan = starPlan(4, 5, config);
    std::vector<RunProgress> after_commit;
    RunObserver observer;
    bool committed = false;
    observer.step_committed = [&](const StepRecords &) { committed = true; };
    observer.progress = [&](const RunProgress &p) {
        if (committed)
            after_commit.push_back(p);
        committed = false;
    };
    Runner runner(plan, rig.devices(), session, {}, observer);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    ASSERT_EQ(after_commit.size(), 4u);
    const StepOutcome first = session.step(0).outcome;
    // Three steps of the same size to go, at the first step's bench time per capture.
    EXPECT_NEAR(after_commit[0].eta_s, 3.0 * (first.finished_s - first.started_s), 1e-6);
    EXPECT_GT(after_commit[0].eta_s, after_commit[1].eta_s);
    EXPECT_GT(after_commit[1].eta_s, after_commit[2].eta_s);
    EXPECT_EQ(after_commit[3].eta_s, 0.0);
    EXPECT_EQ(after_commit[1].captures_done, 10);
}

TEST(RunnerControl, aLongStepReportsItsProgressAboutOnceABenchSecond)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    std::vector<RunProgress> within;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) {
        if (p.current_step == 0 && p.steps_done == 0)
            within.push_back(p);
    };
    // 40 captures of 0.1 s: about four reports within the step.
    Runner runner(planOf({starStep(0, 1000.0, 1000.0, 40, config)}), rig.devices(), session, {}, observer);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    ASSERT_GE(within.size(), 3u);
    ASSERT_LE(within.size(), 5u);
    for (std::size_t i = 1; i < within.size(); ++i) {
        EXPECT_GT(within[i].captures_done, within[i - 1].captures_done);
        EXPECT_GE(within[i].bench_elapsed_s - within[i - 1].bench_elapsed_s, 1.0 - 1e-9);
        EXPECT_LT(within[i].eta_s, within[i - 1].eta_s);
    }
    EXPECT_LT(within.back().captures_done, 40);
    EXPECT_EQ(within.back().captures_total, 40);
}

TEST(RunnerControl, aSessionThatCannotRecordStopsTheRunWithSessionError)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    RunObserver observer;
    observer.event = [&](const RunEvent &e) {
        if (e.kind == RunEventKind::StepStarted && e.step_index == 0)
            session.failWrites(true);
    };
    Runner runner(starPlan(2, 2, config), rig.devices(), session, {}, observer);
    EXPECT_THROW(runner.run(), SessionError);
    EXPECT_TRUE(session.committedStepIndices().empty());
    EXPECT_FALSE(rig.bench.turntable->status().moving);
}

TEST(RunnerControl, aBackgroundRunDestroyedWhilePausedAbortsAndJoins)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    Latch paused;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) {
        if (p.state == RunState::Paused)
            paused.raise();
    };
    Runner runner(starPlan(2, 2, config), rig.devices(), session, {}, observer);
    runner.control().requestPause();
    {
        BackgroundRun background(runner);
        EXPECT_THROW(background.summary(), std::logic_error);
        background.start();
        EXPECT_THROW(background.start(), std::logic_error);
        paused.wait();
        EXPECT_THROW(background.summary(), std::logic_error);
    }
    EXPECT_TRUE(runner.control().abortRequested());
    EXPECT_TRUE(session.committedStepIndices().empty());
    EXPECT_TRUE(hasEvent(session.events(), "run aborted"));
}

} // namespace
} // namespace starbench
