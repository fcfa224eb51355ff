#include "core/run/runner.h"

#include "memory_session.h"
#include "run_test_support.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using testing_support::expectInvalid;

RunOptions unusualOptions()
{
    RunOptions o;
    o.settle_threshold_arcsec = 0.45;
    o.settle_window_s = 0.35;
    o.settle_poll_hz = 40.0;
    o.settle_timeout_s = 7.5;
    o.move_timeout_s = 90.0;
    o.position_tolerance_arcsec = 2.5;
    o.window_px = 11;
    o.acquisition_window_px = 48;
    o.min_snr = 7.25;
    o.estimator = CentroidEstimator::GaussianFit;
    o.lab = {18.5, 22.5, 35.0, 70.0};
    o.out_of_range = OutOfRangePolicy::Pause;
    o.environment_period_s = 30.0;
    o.max_retries = 4;
    o.on_failure = StepFailurePolicy::Abort;
    o.keep_window_images = true;
    return o;
}

TEST(RunOptionsJson, roundTripsEveryField)
{
    const RunOptions o = unusualOptions();
    const std::string json = runOptionsToJson(o);
    EXPECT_NE(json.find("\"schema\": \"starbench.run-options\""), std::string::npos) << json;
    const RunOptions back = runOptionsFromJson(json);
    EXPECT_EQ(back.settle_threshold_arcsec, o.settle_threshold_arcsec);
    EXPECT_EQ(back.settle_window_s, o.settle_window_s);
    EXPECT_EQ(back.settle_poll_hz, o.settle_poll_hz);
    EXPECT_EQ(back.settle_timeout_s, o.settle_timeout_s);
    EXPECT_EQ(back.move_timeout_s, o.move_timeout_s);
    EXPECT_EQ(back.position_tolerance_arcsec, o.position_tolerance_arcsec);
    EXPECT_EQ(back.window_px, o.window_px);
    EXPECT_EQ(back.acquisition_window_px, o.acquisition_window_px);
    EXPECT_EQ(back.min_snr, o.min_snr);
    EXPECT_EQ(back.estimator, o.estimator);
    EXPECT_EQ(back.lab.temperature_min_c, o.lab.temperature_min_c);
    EXPECT_EQ(back.lab.temperature_max_c, o.lab.temperature_max_c);
    EXPECT_EQ(back.lab.humidity_min_pct, o.lab.humidity_min_pct);
    EXPECT_EQ(back.lab.humidity_max_pct, o.lab.humidity_max_pct);
    EXPECT_EQ(back.out_of_range, o.out_of_range);
    EXPECT_EQ(back.environment_period_s, o.environment_period_s);
    EXPECT_EQ(back.max_retries, o.max_retries);
    EXPECT_EQ(back.on_failure, o.on_failure);
    EXPECT_EQ(back.keep_window_images, o.keep_window_images);
    EXPECT_EQ(runOptionsToJson(back), json);
}

TEST(RunOptionsJson, missingFieldsTakeTheDefaults)
{
    const RunOptions o = runOptionsFromJson(R"({"max_retries": 0, "lab": {"temperature_max_c": 25}})");
    EXPECT_EQ(o.max_retries, 0);
    EXPECT_EQ(o.lab.temperature_max_c, 25.0);
    EXPECT_EQ(o.lab.temperature_min_c, 17.0);
    EXPECT_EQ(o.settle_threshold_arcsec, 0.3);
    EXPECT_EQ(o.on_failure, StepFailurePolicy::Skip);
    EXPECT_EQ(o.estimator, CentroidEstimator::IterativeWeightedCog);
}

TEST(RunOptionsJson, rejectsBadJsonWrongTypesAndValuesNamingTheField)
{
    expectInvalid([] { runOptionsFromJson("{\"window_px\": 15,"); }, "not valid JSON");
    expectInvalid([] { runOptionsFromJson("[1, 2]"); }, "JSON object");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": "15"})"); }, "window_px must be a number, got a string");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": 15.5})"); }, "window_px must be an integer");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": 3})"); }, "window_px must be at least 5");
    expectInvalid([] { runOptionsFromJson(R"({"acquisition_window_px": 9})"); }, "acquisition_window_px");
    expectInvalid([] { runOptionsFromJson(R"({"settle_window_s": -0.2})"); }, "settle_window_s must be a positive");
    expectInvalid([] { runOptionsFromJson(R"({"settle_window_s": 0.01})"); }, "settle_window_s must span");
    expectInvalid([] { runOptionsFromJson(R"({"settle_timeout_s": 0.1})"); }, "settle_timeout_s must be at least");
    expectInvalid([] { runOptionsFromJson(R"({"settle_poll_hz": null})"); }, "settle_poll_hz must be a number, got null");
    expectInvalid([] { runOptionsFromJson(R"({"max_retries": -1})"); }, "max_retries must be between 0 and 100");
    expectInvalid([] { runOptionsFromJson(R"({"min_snr": -1})"); }, "min_snr");
    expectInvalid([] { runOptionsFromJson(R"({"environment_period_s": 0})"); }, "environment_period_s");
    expectInvalid([] { runOptionsFromJson(R"({"keep_window_images": 1})"); }, "keep_window_images must be a boolean");
    expectInvalid([] { runOptionsFromJson(R"({"on_failure": "ignore"})"); }, "on_failure must be \"skip\"");
    expectInvalid([] { runOptionsFromJson(R"({"out_of_range": 2})"); }, "out_of_range must be a string");
    expectInvalid([] { runOptionsFromJson(R"({"estimator": "median"})"); }, "estimator is not an estimator");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"temperature_min_c": 30}})"); }, "lab.temperature_min_c");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"humidity_max_pct": 120}})"); }, "lab.humidity_max_pct");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"pressure_hpa": 1000}})"); }, "unknown run option lab.pressure_hpa");
    expectInvalid([] { runOptionsFromJson(R"({"lab": 20})"); }, "lab must be an object");
    expectInvalid([] { runOptionsFromJson(R"({"settle_treshold_arcsec": 0.3})"); },
                  "unknown run option settle_treshold_arcsec");
    expectInvalid([] { runOptionsFromJson(R"({"schema": "starbench.plan"})"); }, "schema must be");
    expectInvalid([] { runOptionsFromJson(R"({"version": 2})"); }, "version must be 1");
}

TEST(RunnerConstruction, refusesBadOptionsAndPlansNamingWhatIsWrong)
{
    testing_support::SimRig rig(hal::sim::idealConfig());
    testing_support::MemorySession session;
    const Plan good = testing_support::starPlan(2, 3, hal::sim::idealConfig());
    RunOptions nan_threshold;
    nan_threshold.settle_threshold_arcsec = std::nan("");
    expectInvalid([&] { Runner(good, rig.devices(), session, nan_threshold); }, "settle_threshold_arcsec");
    Plan twice = good;
    twice.steps[1].index = 0;
    expectInvalid([&] { Runner(twice, rig.devices(), session); }, "index 0 appears twice");
    Plan empty_step = good;
    empty_step.steps[0].captures = 0;
    expectInvalid([&] { Runner(empty_step, rig.devices(), session); }, "plan step 0: captures must be at least 1");
}

TEST(RunnerNames, nameEveryPolicyAndState)
{
    EXPECT_EQ(outOfRangePolicyName(OutOfRangePolicy::Pause), "pause");
    EXPECT_EQ(stepFailurePolicyName(StepFailurePolicy::Abort), "abort");
    EXPECT_EQ(runStateName(RunState::Aborted), "aborted");
    EXPECT_EQ(runStateName(RunState::Paused), "paused");
}

} // namespace
} // namespace starbench
