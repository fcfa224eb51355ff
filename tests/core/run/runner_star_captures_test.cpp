#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::MemorySession;
using testing_support::RunEvents;
using testing_support::planOf;
using testing_support::SimRig;
using testing_support::starPlan;
using testing_support::starStep;

TEST(RunnerStarCaptures, threePositionsOnTheIdealBenchRecordEveryCaptureOnTheTruth)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    const Plan plan = starPlan(3, 6, config);
    std::vector<RunProgress> progress;
    int committed = 0;
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) { progress.push_back(p); };
    observer.step_committed = [&](const StepRecords &) { ++committed; };
    RunEvents run_events;
    Runner runner(plan, rig.devices(), session, {}, run_events.recording(observer));
    const RunSummary summary = runner.run();
    EXPECT_EQ(run_events.count(RunEventKind::RunStarted), 1);
    EXPECT_EQ(run_events.count(RunEventKind::Finished), 1);
    EXPECT_EQ(run_events.count(RunEventKind::RunResumed), 0);
    std::vector<int> started, done;
    for (const RunEvent &e : run_events.of(RunEventKind::StepStarted))
        started.push_back(e.step_index);
    for (const RunEvent &e : run_events.of(RunEventKind::StepDone))
        done.push_back(e.step_index);
    EXPECT_EQ(started, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(done, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(run_events.of(RunEventKind::Finished).front().step_index, -1);  // between steps

    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_done, 3);
    EXPECT_EQ(summary.steps_skipped, 0);
    EXPECT_EQ(committed, 3);
    EXPECT_GT(summary.bench_duration_s, 3 * 7 * 0.1);  // at least the exposures
    ASSERT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1, 2}));
    for (const PlanStep &step : plan.steps) {
        const StepRecords records = session.step(step.index);
        EXPECT_EQ(records.outcome.status, StepStatus::Done);
        EXPECT_EQ(records.outcome.attempts, 1);
        EXPECT_NEAR(records.outcome.readback_rotation_deg, step.target.rotation_deg, 1e-9);
        EXPECT_NEAR(records.outcome.readback_tilt_deg, step.target.tilt_deg, 1e-9);
        EXPECT_LT(records.outcome.started_s, records.outcome.finished_s);
        ASSERT_EQ(records.captures.size(), 6u);
        std::uint64_t previous_sequence = 0;
        for (int k = 0; k < 6; ++k) {
            const CaptureRecord &c = records.captures[static_cast<std::size_t>(k)];
            EXPECT_EQ(c.step_index, step.index);
            EXPECT_EQ(c.capture_index, k);
            EXPECT_EQ(c.flags, 0u);
            ASSERT_TRUE(c.truth.has_value());
            EXPECT_NEAR(c.x_px, c.truth->star_x_px, 0.05);
            EXPECT_NEAR(c.y_px, c.truth->star_y_px, 0.05);
            EXPECT_NEAR(c.x_px, step.expected_x_px, 0.5);
            EXPECT_GT(c.energy_adu, 1000.0);
            EXPECT_GT(c.peak_adu, 100.0);
            EXPECT_GT(c.snr, 5.0);
            EXPECT_GT(c.frame_sequence, previous_sequence);
            previous_sequence = c.frame_sequence;
            EXPECT_GE(c.timestamp_s, records.outcome.started_s);
            EXPECT_LE(c.timestamp_s, records.outcome.finished_s);
            EXPECT_TRUE(c.window_pixels.empty());
        }
    }
    // The lab is read at the start, within the default limits, with the sensor's temperature.
    const std::vector<EnvironmentRecord> environment = session.environment();
    ASSERT_FALSE(environment.empty());
    EXPECT_TRUE(environment.front().in_range);
    EXPECT_NEAR(environment.front().temperature_c, 20.0, 1e-9);
    EXPECT_NEAR(environment.front().sensor_temperature_c, 22.0, 1e-6);
    EXPECT_FALSE(session.step(0).environment.empty());
    const std::vector<EventRecord> events = session.events();
    EXPECT_TRUE(hasEvent(events, "run started"));
    EXPECT_TRUE(hasEvent(events, "step 2 (te-single, star captures) started (attempt 1 of 3)"));
    EXPECT_TRUE(hasEvent(events, "run finished"));
    for (const EventRecord &e : events)
        EXPECT_EQ(e.utc.size(), 24u) << e.utc;  // 2025-01-01T00:00:00.000Z

    ASSERT_FALSE(progress.empty());
    EXPECT_EQ(progress.front().steps_done, 0);
    EXPECT_EQ(progress.back().state, RunState::Finished);
    EXPECT_EQ(progress.back().steps_done, 3);
    EXPECT_EQ(progress.back().steps_total, 3);
    EXPECT_EQ(progress.back().captures_done, 18);
    EXPECT_EQ(progress.back().captures_total, 18);
    EXPECT_NEAR(progress.back().bench_elapsed_s, summary.bench_duration_s, 1e-9);
}

TEST(RunnerStarCaptures, theFirstCaptureComesAtLeastOneSettleWindowAfterTheTableStopped)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    const Plan plan = planOf({starStep(0, 1500.0, 700.0, 3, config)});
    // When the same move ends on a twin bench.
    SimRig twin(config);
    twin.bench.turntable->moveTo(plan.steps[0].target);
    ASSERT_TRUE(twin.bench.turntable->waitUntilStopped(std::chrono::seconds(60)));
    const double stopped_s = twin.bench.clock->nowS();
    ASSERT_GT(stopped_s, 0.3);

    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.settle_window_s = 0.5;
    Runner runner(plan, rig.devices(), session, options);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    const std::vector<CaptureRecord> captures = session.captures(0);
    ASSERT_EQ(captures.size(), 3u);
    const double exposure_s = config.exposure_ms / 1000.0;
    // Settled, then one acquisition exposure, then the first capture's mid-exposure.
    const double first_start_s = captures[0].timestamp_s - 0.5 * exposure_s;
    EXPECT_NEAR(first_start_s, stopped_s + 0.5 + exposure_s, 1e-6);
}

TEST(RunnerStarCaptures, aTableThatNeverSettlesFailsEachAttemptAndIsSkippedWithTheReason)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.turntable.jitter_rms_arcsec = 5.0;
    SimRig rig(config);
    MemorySession session;
    const Plan plan = starPlan(2, 4, config);
    RunOptions options;
    options.settle_timeout_s = 1.0;
    options.on_failure = StepFailurePolicy::Skip;
    Runner runner(plan, rig.devices(), session, options);
    const RunSummary summary = runner.run();

    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_skipped, 2);
    EXPECT_EQ(summary.steps_done, 0);
    for (int index : {0, 1}) {
        const StepRecords records = session.step(index);
        EXPECT_EQ(records.outcome.status, StepStatus::Skipped);
        EXPECT_EQ(records.outcome.attempts, 3);
        EXPECT_NE(records.outcome.reason.find("not settled within 1.0 s"), std::string::npos) << records.outcome.reason;
        EXPECT_TRUE(records.captures.empty());
        // Three attempts, each waiting out the timeout.
        EXPECT_GE(records.outcome.finished_s - records.outcome.started_s, 3.0);
        EXPECT_TRUE(hasEvent(records.events, "retry 2 of 2", EventLevel::Info));
        EXPECT_TRUE(hasEvent(records.events, "attempt 3 of 3 failed: not settled", EventLevel::Warning));
        EXPECT_TRUE(hasEvent(records.events, "skipped after 3 attempts", EventLevel::Warning));
    }
}

TEST(RunnerStarCaptures, onANoisyBenchTheCentroidsScatterAboutTheTruth)
{
    hal::sim::SimConfig config;  // every noise source of the default bench, table jitter included
    config.seed = 11;
    SimRig rig(config);
    MemorySession session;
    const Plan plan = starPlan(2, 20, config);
    Runner runner(plan, rig.devices(), session);
    const RunSummary summary = runner.run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    ASSERT_EQ(summary.steps_done, 2);
    for (int index : {0, 1}) {
        const std::vector<CaptureRecord> captures = session.captures(index);
        ASSERT_EQ(captures.size(), 20u);
        double mean_dx = 0.0, mean_dy = 0.0;
        for (const CaptureRecord &c : captures) {
            EXPECT_EQ(c.flags & kCaptureLost, 0u);
            EXPECT_NEAR(c.x_px, c.truth->star_x_px, 0.3);
            mean_dx += (c.x_px - c.truth->star_x_px) / 20.0;
            mean_dy += (c.y_px - c.truth->star_y_px) / 20.0;
        }
        EXPECT_LT(std::hypot(mean_dx, mean_dy), 0.05);
        // The readback settled within the threshold of the target.
        const StepOutcome outcome = session.step(index).outcome;
        EXPECT_NEAR(outcome.readback_rotation_deg, plan.steps[static_cast<std::size_t>(index)].target.rotation_deg,
                    1.0 / 3600.0);
    }
}

TEST(RunnerStarCaptures, keepsTheWindowImagesWhenAsked)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.keep_window_images = true;
    options.window_px = 11;
    options.estimator = CentroidEstimator::GaussianFit;
    Runner runner(planOf({starStep(0, 800.0, 900.0, 2, config)}), rig.devices(), session, options);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    for (const CaptureRecord &c : session.captures(0)) {
        EXPECT_EQ(c.window_width, 11);
        EXPECT_EQ(c.window_height, 11);
        EXPECT_EQ(c.window_x, 795);
        EXPECT_EQ(c.window_y, 895);
        ASSERT_EQ(c.window_pixels.size(), 121u);
        EXPECT_GT(*std::max_element(c.window_pixels.begin(), c.window_pixels.end()), 500);
        EXPECT_NEAR(c.x_px, c.truth->star_x_px, 0.01);
    }
}

TEST(RunnerStarCaptures, aStarOutsideTheAcquisitionWindowIsNotFound)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    MemorySession session;
    PlanStep step = starStep(0, 1000.0, 1000.0, 3, config);
    step.expected_x_px = 1200.0;  // the star lands 200 px left of where the plan looks
    RunOptions options;
    options.max_retries = 0;
    Runner runner(planOf({step}), rig.devices(), session, options);
    EXPECT_EQ(runner.run().steps_skipped, 1);
    const StepOutcome outcome = session.step(0).outcome;
    EXPECT_EQ(outcome.status, StepStatus::Skipped);
    EXPECT_EQ(outcome.attempts, 1);
    EXPECT_NE(outcome.reason.find("star not found in the 64 px acquisition window around (1200.0, 1000.0) px"),
              std::string::npos)
        << outcome.reason;
}

TEST(RunnerStarCaptures, aSaturatedSpotFailsTheStep)
{
    hal::sim::SimConfig config = hal::sim::idealConfig();
    config.faults.sensor_saturate = true;
    SimRig rig(config);
    MemorySession session;
    RunOptions options;
    options.max_retries = 1;
    Runner runner(planOf({starStep(0, 1000.0, 1000.0, 3, config)}), rig.devices(), session, options);
    EXPECT_EQ(runner.run().steps_skipped, 1);
    const StepOutcome outcome = session.step(0).outcome;
    EXPECT_EQ(outcome.attempts, 2);
    EXPECT_NE(outcome.reason.find("saturated"), std::string::npos) << outcome.reason;
    EXPECT_TRUE(session.captures(0).empty());
}

} // namespace
} // namespace starbench
