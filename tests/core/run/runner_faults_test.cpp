#include "core/run/background_run.h"
#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::Latch;
using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::planOf;
using testing_support::SimRig;
using testing_support::starPlan;

TEST(RunnerFaults, droppedFramesAreRetriedThenTheStepIsSkippedWithTheReason)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.sensor_drop_every = 3;
    rig.world->setFaults(faults);
    MemorySession session;
    RunEvents run_events;
    Runner runner(starPlan(2, 5, config), rig.devices(), session, {}, run_events.recording());
    const RunSummary summary = runner.run();
    EXPECT_EQ(run_events.count(RunEventKind::AttemptFailed), 6);  // 3 attempts of each step
    EXPECT_EQ(run_events.count(RunEventKind::StepRetry), 4);
    EXPECT_EQ(run_events.count(RunEventKind::StepSkipped), 2);
    EXPECT_EQ(run_events.count(RunEventKind::StepDone), 0);

    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_skipped, 2);
    for (int index : {0, 1}) {
        const StepRecords records = session.step(index);
        EXPECT_EQ(records.outcome.status, StepStatus::Skipped);
        EXPECT_EQ(records.outcome.attempts, 3);
        EXPECT_NE(records.outcome.reason.find("device fault: star sensor: frame"), std::string::npos)
            << records.outcome.reason;
        EXPECT_NE(records.outcome.reason.find("dropped"), std::string::npos);
        EXPECT_TRUE(records.captures.empty());  // a failed attempt keeps none of its captures
        EXPECT_TRUE(hasEvent(records.events, "retry 1 of 2 after: device fault"));
    }
}

TEST(RunnerFaults, aTurntableThatDoesNotAnswerHoldsTheRunWithItsStepUncommitted)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.turntable_no_response = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunOptions options;
    options.max_retries = 1;
    RunEvents run_events;
    Runner runner(starPlan(2, 3, config), rig.devices(), session, options, run_events.recording());
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Held);
    EXPECT_GE(run_events.count(RunEventKind::TurntableNotAnswering), 1);
    EXPECT_EQ(run_events.count(RunEventKind::Held), 1);
    EXPECT_EQ(run_events.count(RunEventKind::Finished), 0);
    EXPECT_EQ(summary.steps_skipped, 0);
    EXPECT_TRUE(session.committedStepIndices().empty());
    EXPECT_NE(summary.message.find("turntable: no response"), std::string::npos) << summary.message;
    EXPECT_TRUE(hasEvent(session.events(), "turntable not answering before the retry", EventLevel::Warning));
}

TEST(RunnerFaults, aStalledMoveIsRetriedAfterTheLatchedFaultIsCleared)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.turntable_stall = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunObserver observer;
    observer.event = [&](const RunEvent &e) {
        if (e.kind == RunEventKind::AttemptFailed)
            rig.world->setFaults({});  // the cause is gone; the latched fault is not
    };
    RunEvents run_events;
    Runner runner(starPlan(1, 3, config), rig.devices(), session, {}, run_events.recording(observer));
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(run_events.count(RunEventKind::TurntableFaultCleared), 1);
    const StepRecords records = session.step(0);
    EXPECT_EQ(records.outcome.status, StepStatus::Done);
    EXPECT_EQ(records.outcome.attempts, 2);
    EXPECT_NE(records.outcome.reason.find("retried after: device fault: turntable fault"), std::string::npos)
        << records.outcome.reason;
    EXPECT_NE(records.outcome.reason.find("stall"), std::string::npos);
    EXPECT_EQ(records.captures.size(), 3u);
    EXPECT_TRUE(hasEvent(records.events, "turntable fault cleared before the retry: stall"));
}

TEST(RunnerFaults, theAbortPolicyRecordsTheFailedStepAndStopsTheRun)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.lamp_failure = true;
    rig.world->setFaults(faults);
    MemorySession session;
    RunOptions options;
    options.on_failure = StepFailurePolicy::Abort;
    options.max_retries = 0;
    RunEvents run_events;
    Runner runner(starPlan(3, 3, config), rig.devices(), session, options, run_events.recording());
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Failed);
    ASSERT_EQ(run_events.count(RunEventKind::StepFailed), 1);
    EXPECT_EQ(run_events.of(RunEventKind::StepFailed).front().record.level, EventLevel::Error);
    EXPECT_EQ(run_events.count(RunEventKind::Stopped), 1);
    EXPECT_EQ(run_events.count(RunEventKind::Failed), 0);  // a policy's stop, not an unexpected end
    EXPECT_EQ(summary.steps_failed, 1);
    EXPECT_NE(summary.message.find("step 0 (te-single, star captures) failed after 1 attempts"), std::string::npos)
        << summary.message;
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0}));
    EXPECT_EQ(session.step(0).outcome.status, StepStatus::Failed);
    EXPECT_NE(session.step(0).outcome.reason.find("lamp failure"), std::string::npos);
    EXPECT_TRUE(hasEvent(session.events(), "run stopped", EventLevel::Error));
}

TEST(RunnerFaults, thePausePolicyWaitsForTheOperatorThenTriesTheStepAgain)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    hal::sim::FaultConfig faults;
    faults.lamp_failure = true;
    rig.world->setFaults(faults);
    MemorySession session;
    Latch paused;
    std::string message;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) {
        if (p.state == RunState::Paused && !paused.isRaised()) {
            message = p.message;
            paused.raise();
        }
    };
    RunOptions options;
    options.on_failure = StepFailurePolicy::Pause;
    options.max_retries = 1;
    Runner runner(starPlan(2, 3, config), rig.devices(), session, options, observer);
    BackgroundRun background(runner);
    background.start();
    paused.wait();
    EXPECT_NE(message.find("step 0 (te-single, star captures) failed after 2 attempts"), std::string::npos) << message;
    EXPECT_NE(message.find("resume to try it again"), std::string::npos);
    EXPECT_TRUE(session.committedStepIndices().empty());
    rig.world->setFaults({});  // the operator replaces the lamp
    background.control().resume();
    ASSERT_TRUE(background.waitFor(std::chrono::seconds(20)));
    const RunSummary summary = background.summary();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 2);
    const StepOutcome outcome = session.step(0).outcome;
    EXPECT_EQ(outcome.status, StepStatus::Done);
    EXPECT_EQ(outcome.attempts, 3);
    // The failed attempts' events were written while the step waited.
    EXPECT_TRUE(hasEvent(session.events(), "attempt 2 of 2 failed: device fault: star simulator: lamp failure"));
}

// A lab monitor whose driver fails in a way no device contract foresees.
class BrokenEnvironmentMonitor : public hal::EnvironmentMonitor {
public:
    hal::EnvironmentReading read() override { throw std::runtime_error("environment driver: bad checksum"); }
};

TEST(RunnerFaults, anUnexpectedErrorFailsTheRunStopsTheTableAndSaysWhat)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    BrokenEnvironmentMonitor environment;
    RunDevices devices = rig.devices();
    const RunDevices broken{devices.turntable, devices.star_simulator, devices.star_sensor, environment, devices.clock};
    MemorySession session;
    RunEvents run_events;
    Runner runner(starPlan(2, 3, config), broken, session, {}, run_events.recording());
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Failed);
    EXPECT_NE(summary.message.find("bad checksum"), std::string::npos) << summary.message;
    ASSERT_EQ(run_events.count(RunEventKind::Failed), 1);
    EXPECT_EQ(run_events.of(RunEventKind::Failed).front().record.level, EventLevel::Error);
    EXPECT_EQ(run_events.count(RunEventKind::Finished), 0);
    EXPECT_FALSE(rig.bench.turntable->status().moving);
    EXPECT_TRUE(hasEvent(session.events(), "bad checksum", EventLevel::Error));  // a run-level event: in the session
}

TEST(RunnerEnvironment, anOutOfRangeLabIsRecordedWithAWarning)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.environment.lab_temperature_c = 30.0;
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.environment_period_s = 0.5;
    RunEvents run_events;
    Runner runner(starPlan(2, 20, config), rig.devices(), session, options, run_events.recording());
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 2);
    EXPECT_GE(run_events.count(RunEventKind::LabOutOfRange), 2);
    const std::vector<EnvironmentRecord> readings = session.environment();
    ASSERT_GE(readings.size(), 6u);
    for (const EnvironmentRecord &r : readings) {
        EXPECT_FALSE(r.in_range);
        EXPECT_NEAR(r.temperature_c, 30.0, 1e-9);
        EXPECT_NEAR(r.sensor_temperature_c, 32.0, 1e-6);
    }
    for (int index : {0, 1}) {
        // One reading as the step starts, the next after the move (the period has passed),
        // then one every period, read at the first capture after it: 5 captures of 0.1 s.
        const std::vector<EnvironmentRecord> step = session.step(index).environment;
        ASSERT_GE(step.size(), 4u) << index;
        EXPECT_GE(step[1].timestamp_s - step[0].timestamp_s, 0.5);
        for (std::size_t i = 2; i < step.size(); ++i) {
            EXPECT_GE(step[i].timestamp_s - step[i - 1].timestamp_s, 0.5 - 1e-9);
            EXPECT_LE(step[i].timestamp_s - step[i - 1].timestamp_s, 0.6 + 1e-9);
        }
    }
    EXPECT_FALSE(session.step(0).environment.empty());
    EXPECT_FALSE(session.step(1).environment.empty());
    EXPECT_TRUE(hasEvent(session.step(0).events,
                         "lab conditions out of range: lab temperature 30.0 °C above the maximum 23.0 °C",
                         EventLevel::Warning));
}

TEST(RunnerEnvironment, withThePausePolicyAnOutOfRangeLabPausesTheRunSayingWhy)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.environment.relative_humidity_pct = 90.0;
    SimRig rig(config);
    MemorySession session;
    std::mutex mutex;
    std::vector<std::string> pauses;
    RunControl *control = nullptr;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) {
        if (p.state == RunState::Paused) {
            std::lock_guard lock(mutex);
            pauses.push_back(p.message);
        }
    };
    RunOptions options;
    options.out_of_range = OutOfRangePolicy::Pause;
    Runner runner(starPlan(2, 3, config), rig.devices(), session, options, observer);
    control = &runner.control();
    BackgroundRun background(runner);
    background.start();
    // Resume each pause (one per reading) until the run ends.
    while (!background.waitFor(std::chrono::milliseconds(5))) {
        std::lock_guard lock(mutex);
        if (!pauses.empty() && control->pauseRequested())
            control->resume();
    }
    EXPECT_EQ(background.summary().state, RunState::Finished);
    ASSERT_FALSE(pauses.empty());
    EXPECT_EQ(pauses.front(), "lab conditions out of range: relative humidity 90.0 % above the maximum 80.0 %");
    EXPECT_TRUE(hasEvent(session.events(), "run paused: lab conditions out of range"));
    EXPECT_FALSE(session.environment().front().in_range);
}

} // namespace
} // namespace starbench
