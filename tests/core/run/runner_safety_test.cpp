// A run meets a fault that only a person may clear, a device that stops answering, a
// frozen table, or a bench that fails step after step: it holds, never clears the fault
// itself, keeps the session resumable, and waits with a growing back-off between retries.
#include "core/run/background_run.h"
#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::Latch;
using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::SimRig;
using testing_support::starPlan;

std::vector<EventRecord> eventsWith(const std::vector<EventRecord> &events, const std::string &text)
{
    std::vector<EventRecord> found;
    for (const EventRecord &e : events)
        if (e.text.find(text) != std::string::npos)
            found.push_back(e);
    return found;
}

// The one predicate the runner, the CLI's clearance prompt and the wizard all ask.
TEST(RunnerSafety, onlyOperatorAndUnclassedFaultsNeedAPerson)
{
    hal::TurntableStatus status;
    EXPECT_FALSE(status.needsAPerson()) << "not faulted";
    status.faulted = true;
    const std::pair<hal::FaultClass, bool> cases[] = {{hal::FaultClass::None, true},
                                                      {hal::FaultClass::Transient, false},
                                                      {hal::FaultClass::Operator, true},
                                                      {hal::FaultClass::Unresponsive, false}};
    for (const auto &[fault_class, needs_a_person] : cases) {
        status.fault_class = fault_class;
        EXPECT_EQ(status.needsAPerson(), needs_a_person) << int(fault_class);
        EXPECT_EQ(status.softwareMayClear(), fault_class == hal::FaultClass::Transient) << int(fault_class);
    }
}

TEST(RunnerSafety, anEmergencyStopHoldsTheRunAndStaysLatched)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    RunObserver observer;
    observer.step_committed = [&](const StepRecords &step) {
        if (step.outcome.step_index == 0)
            rig.world->emergencyStopTable();  // the operator hits the e-stop after the first step
    };
    Runner runner(starPlan(3, 3, config), rig.devices(), session, {}, observer);
    const RunSummary summary = runner.run();

    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_NE(summary.message.find("emergency stop"), std::string::npos) << summary.message;
    EXPECT_NE(summary.message.find("only a person may clear"), std::string::npos) << summary.message;
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0}));  // step 1 waits for the resume
    const hal::TurntableStatus status = rig.bench.turntable->status();
    EXPECT_TRUE(status.faulted);
    EXPECT_EQ(status.fault_text, "emergency stop");
    EXPECT_EQ(status.fault_class, hal::FaultClass::Operator);
    EXPECT_TRUE(status.needsAPerson());
    EXPECT_FALSE(hasEvent(session.events(), "fault cleared"));
    EXPECT_TRUE(hasEvent(session.events(), "run held", EventLevel::Error));
    // Held at once: no retry is spent on a fault no retry may clear.
    EXPECT_EQ(eventsWith(session.events(), "step 1 (te-single, star captures) attempt").size(), 1u);
}

TEST(RunnerSafety, aHeldRunResumesOnceAPersonHasClearedTheFault)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    RunObserver observer;
    observer.step_committed = [&](const StepRecords &step) {
        if (step.outcome.step_index == 0)
            rig.world->emergencyStopTable();
    };
    {
        Runner runner(starPlan(3, 3, config), rig.devices(), session, {}, observer);
        ASSERT_EQ(runner.run().state, RunState::Held);
    }
    Runner again(starPlan(3, 3, config), rig.devices(), session);
    EXPECT_EQ(again.run().state, RunState::Held) << "still latched: the resumed run holds again";
    rig.bench.turntable->clearFault();  // the person's clear
    Runner resumed(starPlan(3, 3, config), rig.devices(), session);
    const RunSummary summary = resumed.run();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 3);
    EXPECT_EQ(session.step(1).outcome.status, StepStatus::Done);
    EXPECT_EQ(session.step(1).captures.size(), 3u);
}

class RunnerSafetyMotionFault : public testing::TestWithParam<std::pair<bool hal::sim::FaultConfig::*, const char *>> {};

TEST_P(RunnerSafetyMotionFault, aLimitSwitchOrFollowingErrorHoldsTheRun)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.*GetParam().first = true;
    rig.world->setFaults(faults);
    MemorySession session;
    Runner runner(starPlan(2, 3, config), rig.devices(), session);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_NE(summary.message.find(GetParam().second), std::string::npos) << summary.message;
    EXPECT_TRUE(session.committedStepIndices().empty());
    EXPECT_TRUE(rig.bench.turntable->status().faulted) << "the run must not clear it";
    EXPECT_FALSE(hasEvent(session.events(), "fault cleared"));
}

INSTANTIATE_TEST_SUITE_P(OperatorFaults, RunnerSafetyMotionFault,
                         testing::Values(std::make_pair(&hal::sim::FaultConfig::turntable_following_error,
                                                        "following error"),
                                         std::make_pair(&hal::sim::FaultConfig::turntable_limit_hit, "hard limit")));

TEST(RunnerSafety, anUnreachableTableHoldsTheRunAfterRetriesThatBackOff)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.turntable_no_response = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunOptions options;
    options.retry_backoff_s = 1.0;
    options.retry_backoff_max_s = 1.5;
    Runner runner(starPlan(4, 3, config), rig.devices(), session, options);
    const RunSummary summary = runner.run();

    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_NE(summary.message.find("not answering after 3 attempts"), std::string::npos) << summary.message;
    EXPECT_NE(summary.message.find("turntable: no response"), std::string::npos) << summary.message;
    EXPECT_TRUE(session.committedStepIndices().empty()) << "no step is skipped for a bench that is away";
    const std::vector<EventRecord> started = eventsWith(session.events(), "step 0 (te-single, star captures) started");
    ASSERT_EQ(started.size(), 3u);
    // 1.0 s before the first retry, then doubled but capped at 1.5 s (bench clock).
    EXPECT_GE(started[1].timestamp_s - started[0].timestamp_s, 1.0);
    EXPECT_GE(started[2].timestamp_s - started[1].timestamp_s, 1.5);
    EXPECT_LT(started[2].timestamp_s - started[1].timestamp_s, 2.0);
}

TEST(RunnerSafety, stepsThatFailOneAfterAnotherHoldTheRunInsteadOfSkippingTheRest)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.lamp_failure = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunOptions options;
    options.max_retries = 0;
    options.max_consecutive_failed_steps = 3;
    Runner runner(starPlan(6, 3, config), rig.devices(), session, options);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_NE(summary.message.find("3 steps in a row failed"), std::string::npos) << summary.message;
    EXPECT_NE(summary.message.find("lamp failure"), std::string::npos) << summary.message;
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1}));
    EXPECT_EQ(summary.steps_skipped, 2);
}

TEST(RunnerSafety, aFrozenTableIsCaughtWithinTheFrozenTimeNotTheMoveTimeout)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.turntable_freeze = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunOptions options;  // move_timeout_s 120 s, frozen_after_s 3 s
    const double start_s = rig.bench.clock->nowS();
    Runner runner(starPlan(2, 3, config), rig.devices(), session, options);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_NE(summary.message.find("turntable frozen"), std::string::npos) << summary.message;
    // Three attempts of about 3 s each plus the back-off, and the stop: far from 3 x 120 s.
    EXPECT_LT(rig.bench.clock->nowS() - start_s, 3 * 4.0 + 0.5 + 1.0 + 4.0);
    EXPECT_TRUE(session.committedStepIndices().empty());
}

TEST(RunnerSafety, anAbortDuringAFrozenMoveEndsTheRunInSeconds)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.clock = hal::sim::ClockMode::RealTime;
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.turntable_freeze = true;
    rig.world->setFaults(faults);
    MemorySession session;
    Latch moving;
    RunObserver observer;
    observer.event = [&](const RunEvent &e) {
        if (e.kind == RunEventKind::StepStarted)
            moving.raise();
    };
    RunOptions options;
    options.frozen_after_s = 2.0;
    Runner runner(starPlan(1, 3, config), rig.devices(), session, options, observer);
    BackgroundRun background(runner);
    background.start();
    moving.wait();
    const auto abort_at = std::chrono::steady_clock::now();
    runner.control().requestAbort();  // before the freeze could be noticed
    background.join();
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - abort_at).count();
    const RunSummary summary = background.summary();
    EXPECT_EQ(summary.state, RunState::Aborted) << summary.message;
    // The move wait sees the abort within a slice (0.25 s); the wait for the stop gives up
    // on the frozen table after frozen_after_s and says so, instead of the 120 s move timeout.
    EXPECT_LT(took_s, 1.0 + options.frozen_after_s + 3.0);
    EXPECT_NE(summary.message.find("turntable frozen during the stop"), std::string::npos) << summary.message;
    EXPECT_TRUE(hasEvent(session.events(), "interrupted by the abort"));
}

TEST(RunnerSafety, inTheWindowAHoldPausesForThePersonAndResumesAfterTheClear)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    Latch held;
    std::string message;
    RunObserver observer;
    observer.step_committed = [&](const StepRecords &step) {
        if (step.outcome.step_index == 0)
            rig.world->emergencyStopTable();
    };
    observer.progress = [&](const RunProgress &p) {
        if (p.held && !held.isRaised()) {
            message = p.message;
            held.raise();
        }
    };
    RunOptions options;
    options.on_hold = HoldAction::Pause;
    RunEvents run_events;
    Runner runner(starPlan(3, 3, config), rig.devices(), session, options, run_events.recording(observer));
    BackgroundRun background(runner);
    background.start();
    held.wait();
    EXPECT_NE(message.find("emergency stop"), std::string::npos) << message;
    EXPECT_TRUE(rig.bench.turntable->status().faulted);
    rig.bench.turntable->clearFault();  // the operator's Clear fault
    runner.control().resume();
    background.join();
    const RunSummary summary = background.summary();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 3);
    EXPECT_TRUE(hasEvent(session.events(), "resumed by a person after"));
    EXPECT_EQ(run_events.count(RunEventKind::Held), 1);
    EXPECT_EQ(run_events.count(RunEventKind::ResumedAfterHold), 1);
}

} // namespace
} // namespace starbench
