// Star steps on a sensor that sends no pixels and reports its own centroids (a sensor heard
// through its telemetry): the simulated sensor's tracked star, given with its truth.
#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"

#include "hal/api/device_fault.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

namespace starbench {
namespace {

using testing_support::hasEvent;
using testing_support::MemorySession;
using testing_support::planOf;
using testing_support::SimRig;
using testing_support::starPlan;
using testing_support::starStep;

// The simulated sensor as a telemetry sensor is heard: no pixels, and each output of its
// stream gives the centroids it tracked (the single star, or the pattern's). Outputs
// numbered in `silent` (1: the first) report no star; without `reports`, none at all.
class ReportingSensor final : public hal::StarSensor {
public:
    explicit ReportingSensor(SimRig &rig, bool reports = true) : rig_(rig), reports_(reports) {}
    hal::SensorInfo info() const override
    {
        hal::SensorInfo i = rig_.bench.star_sensor->info();
        i.sends_pixels = false;
        i.reports_centroids = reports_;
        return i;
    }
    void setExposure(double exposure_ms) override { rig_.bench.star_sensor->setExposure(exposure_ms); }
    double exposureMs() const override { return rig_.bench.star_sensor->exposureMs(); }
    void setGain(double gain) override { rig_.bench.star_sensor->setGain(gain); }
    double gainEPerAdu() const override { return rig_.bench.star_sensor->gainEPerAdu(); }
    hal::Frame captureFull() override { throw hal::DeviceFault("no pixels"); }
    hal::Frame captureWindow(const hal::PixelWindow &) override { throw hal::DeviceFault("no pixels"); }
    double temperatureC() const override { return rig_.bench.star_sensor->temperatureC(); }
    void setAttitudeRate(double rate_hz) override { rig_.bench.star_sensor->setAttitudeRate(rate_hz); }
    double attitudeRateHz() const override { return rig_.bench.star_sensor->attitudeRateHz(); }
    hal::AttitudeSample nextAttitude() override { return rig_.bench.star_sensor->nextAttitude(); }
    hal::ReportedStars nextReportedStars() override
    {
        if (!reports_)
            return StarSensor::nextReportedStars();  // the default: throws
        std::vector<std::array<double, 2>> centroids;
        hal::sim::CaptureTruth truth;
        const hal::AttitudeSample sample = rig_.world->nextAttitude(nullptr, &centroids, &truth);
        hal::ReportedStars out;
        out.timestamp_s = sample.timestamp_s;
        out.sequence = ++outputs_;
        if (!silent.count(static_cast<int>(outputs_)))
            for (const auto &c : centroids)
                out.stars.push_back({c[0], c[1]});
        out.truth = hal::FrameTruth{truth.star_visible, truth.star_x_px, truth.star_y_px,
                                    truth.table_at_exposure.rotation_deg, truth.table_at_exposure.tilt_deg};
        return out;
    }
    std::set<int> silent;

private:
    SimRig &rig_;
    bool reports_;
    std::uint64_t outputs_ = 0;
};

RunDevices devicesWith(SimRig &rig, hal::StarSensor &sensor)
{
    return {*rig.bench.turntable, *rig.bench.star_simulator, sensor, *rig.bench.environment, *rig.bench.clock};
}

TEST(RunnerReportedCentroids, theStarStepsRecordTheCentroidsTheSensorReportsFlaggedAsSuch)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    ReportingSensor sensor(rig);
    MemorySession session;
    const Plan plan = starPlan(3, 6, config);
    Runner runner(plan, devicesWith(rig, sensor), session);
    const RunSummary summary = runner.run();

    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_done, 3);
    const double period_s = 1.0 / sensor.attitudeRateHz();
    for (const PlanStep &step : plan.steps) {
        const StepRecords records = session.step(step.index);
        EXPECT_EQ(records.outcome.status, StepStatus::Done);
        ASSERT_EQ(records.captures.size(), 6u);
        for (std::size_t k = 0; k < records.captures.size(); ++k) {
            const CaptureRecord &c = records.captures[k];
            EXPECT_EQ(c.flags, kCaptureReported);
            ASSERT_TRUE(c.truth.has_value());
            EXPECT_NEAR(c.x_px, c.truth->star_x_px, 0.05);
            EXPECT_NEAR(c.y_px, c.truth->star_y_px, 0.05);
            EXPECT_NEAR(c.x_px, step.expected_x_px, 0.5);
            EXPECT_EQ(c.energy_adu, 0.0);  // not reported
            EXPECT_NEAR(c.readback_rotation_deg, step.target.rotation_deg, 1e-6);
            EXPECT_GE(c.timestamp_s, records.outcome.started_s);
            EXPECT_LE(c.timestamp_s, records.outcome.finished_s);
            if (k > 0) {  // one output of the stream each
                EXPECT_EQ(c.frame_sequence, records.captures[k - 1].frame_sequence + 1);
                EXPECT_NEAR(c.timestamp_s - records.captures[k - 1].timestamp_s, period_s, 1e-9);
            }
        }
    }
}

TEST(RunnerReportedCentroids, anOutputWithoutTheStarIsALostCaptureAndMostLostFailsTheAttempt)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    ReportingSensor sensor(rig);
    // Output 1 acquires; of the six captures (outputs 2-7), 3 and 5 report nothing.
    sensor.silent = {3, 5};
    MemorySession session;
    Runner runner(planOf({starStep(0, 900.0, 1100.0, 6, config)}), devicesWith(rig, sensor), session);
    ASSERT_EQ(runner.run().state, RunState::Finished);
    const std::vector<CaptureRecord> captures = session.captures(0);
    ASSERT_EQ(captures.size(), 6u);
    int lost = 0;
    for (const CaptureRecord &c : captures) {
        EXPECT_NE(c.flags & kCaptureReported, 0u);
        if (c.flags & kCaptureLost) {
            ++lost;
            EXPECT_TRUE(std::isnan(c.x_px));
        }
    }
    EXPECT_EQ(lost, 2);
    EXPECT_TRUE(captures[1].flags & kCaptureLost);
    EXPECT_TRUE(captures[3].flags & kCaptureLost);

    // Outputs 2-5 of the first attempt silent: 4 of 6 lost fails it; the retry's acquisition
    // finds nothing either, then the star is back.
    SimRig rig2(config);
    ReportingSensor sensor2(rig2);
    sensor2.silent = {2, 3, 4, 5, 8};
    MemorySession session2;
    RunOptions options;
    options.on_failure = StepFailurePolicy::Skip;
    Runner runner2(planOf({starStep(0, 900.0, 1100.0, 6, config)}), devicesWith(rig2, sensor2), session2, options);
    ASSERT_EQ(runner2.run().state, RunState::Finished);
    const StepRecords records = session2.step(0);
    EXPECT_EQ(records.outcome.status, StepStatus::Done);
    EXPECT_EQ(records.outcome.attempts, 3);
    EXPECT_TRUE(hasEvent(records.events, "attempt 1 of 3 failed: 4 of 6 captures lost (no star reported in the window)",
                         EventLevel::Warning));
    EXPECT_TRUE(hasEvent(records.events, "attempt 2 of 3 failed: star not found in the 64 px acquisition window around "
                                         "(900.0, 1100.0) px: the sensor reported 0 stars, none in it",
                         EventLevel::Warning));
    EXPECT_EQ(records.captures.size(), 6u);
}

TEST(RunnerReportedCentroids, aSensorThatReportsNoStarIsSkippedByThePolicyWithTheReason)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    ReportingSensor sensor(rig);
    for (int output = 1; output <= 100; ++output)
        sensor.silent.insert(output);  // it sees no star, whatever the bench shows it
    MemorySession session;
    RunOptions options;
    options.on_failure = StepFailurePolicy::Skip;
    Runner runner(starPlan(1, 4, config), devicesWith(rig, sensor), session, options);
    const RunSummary summary = runner.run();
    EXPECT_EQ(summary.state, RunState::Finished);
    EXPECT_EQ(summary.steps_skipped, 1);
    const StepRecords records = session.step(0);
    EXPECT_EQ(records.outcome.status, StepStatus::Skipped);
    EXPECT_NE(records.outcome.reason.find("the sensor reported 0 stars, none in it"), std::string::npos)
        << records.outcome.reason;
    EXPECT_TRUE(records.captures.empty());
}

TEST(RunnerReportedCentroids, aSensorWithNeitherPixelsNorCentroidsFailsTheStarStepSayingSo)
{
    const hal::sim::SimConfig config = hal::sim::idealConfig();
    SimRig rig(config);
    ReportingSensor sensor(rig, false);
    EXPECT_THROW(sensor.nextReportedStars(), hal::DeviceFault);
    MemorySession session;
    RunOptions options;
    options.on_failure = StepFailurePolicy::Skip;
    options.max_retries = 0;
    Runner runner(starPlan(1, 4, config), devicesWith(rig, sensor), session, options);
    EXPECT_EQ(runner.run().steps_skipped, 1);
    EXPECT_NE(session.step(0).outcome.reason.find("sends no pixels and reports no star centroids"), std::string::npos)
        << session.step(0).outcome.reason;
}

} // namespace
} // namespace starbench
