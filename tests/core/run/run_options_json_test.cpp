#include "core/run/run_policy_names.h"

#include "memory_session.h"
#include "run_test_support.h"
#include "support/expect_field_error.h"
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
    expectInvalid([] { runOptionsFromJson("{\"window_px\": 15,"); }, "run options: expected JSON, got ");
    expectInvalid([] { runOptionsFromJson("[1, 2]"); }, "run options: expected a JSON object at the top level, got an array");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": "15"})"); },
                  "run options: window_px: expected a whole number, got a string \"15\"");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": 15.5})"); },
                  "run options: window_px: expected a whole number, got 15.5");
    expectInvalid([] { runOptionsFromJson(R"({"window_px": 3})"); },
                  "run options: window_px: expected a whole number at least 5 px, got 3 px");
    expectInvalid([] { runOptionsFromJson(R"({"acquisition_window_px": 9})"); },
                  "run options: acquisition_window_px: expected a whole number from window_px (15 px) to");
    expectInvalid([] { runOptionsFromJson(R"({"settle_window_s": -0.2})"); },
                  "run options: settle_window_s: expected a number above 0 s, got -0.2");
    expectInvalid([] { runOptionsFromJson(R"({"settle_window_s": 0.01})"); },
                  "run options: settle_window_s: expected a window spanning at least one poll period");
    expectInvalid([] { runOptionsFromJson(R"({"settle_timeout_s": 0.1})"); },
                  "run options: settle_timeout_s: expected a number at least settle_window_s");
    expectInvalid([] { runOptionsFromJson(R"({"settle_poll_hz": null})"); },
                  "run options: settle_poll_hz: expected a number, got null");
    expectInvalid([] { runOptionsFromJson(R"({"max_retries": -1})"); },
                  "run options: max_retries: expected a whole number in 0 .. 100, got -1");
    expectInvalid([] { runOptionsFromJson(R"({"min_snr": -1})"); }, "run options: min_snr: expected a number at least 0, got -1");
    expectInvalid([] { runOptionsFromJson(R"({"environment_period_s": 0})"); },
                  "run options: environment_period_s: expected a number above 0 s, got 0");
    expectInvalid([] { runOptionsFromJson(R"({"keep_window_images": 1})"); },
                  "run options: keep_window_images: expected true or false, got a number 1");
    expectInvalid([] { runOptionsFromJson(R"({"on_failure": "ignore"})"); },
                  "run options: on_failure: expected one of skip, pause, abort, got \"ignore\"");
    expectInvalid([] { runOptionsFromJson(R"({"out_of_range": 2})"); },
                  "run options: out_of_range: expected a string, got a number 2");
    expectInvalid([] { runOptionsFromJson(R"({"estimator": "median"})"); },
                  "run options: estimator: expected one of cog, cog2, iwc, gauss, got \"median\"");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"temperature_min_c": 30}})"); },
                  "run options: lab.temperature_min_c: expected a number below lab.temperature_max_c (23 degC), got 30 degC");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"humidity_max_pct": 120}})"); },
                  "run options: lab.humidity_min_pct: expected 0 <= lab.humidity_min_pct < lab.humidity_max_pct <= 100 %, "
                  "got 40 % and 120 %");
    expectInvalid([] { runOptionsFromJson(R"({"lab": {"pressure_hpa": 1000}})"); },
                  "run options: lab.pressure_hpa: expected one of temperature_min_c, temperature_max_c, humidity_min_pct, "
                  "humidity_max_pct, got an unknown key");
    expectInvalid([] { runOptionsFromJson(R"({"lab": 20})"); }, "run options: lab: expected an object, got a number 20");
    expectInvalid([] { runOptionsFromJson(R"({"settle_treshold_arcsec": 0.3})"); },
                  "run options: settle_treshold_arcsec: expected one of schema, version, settle_threshold_arcsec,");
    expectInvalid([] { runOptionsFromJson(R"({"schema": "starbench.plan"})"); },
                  "run options: schema: expected \"starbench.run-options\", got \"starbench.plan\"");
    expectInvalid([] { runOptionsFromJson(R"({"version": 2})"); }, "run options: version: expected 1, got 2");
}

// The one error shape, taken apart: source, key path, what was expected, what was there.
TEST(RunOptionsJson, anErrorNamesTheSourceKeyPathExpectedAndGot)
{
    testing_support::expectFieldError([] { runOptionsFromJson(R"({"lab": {"temperature_max_c": "warm"}})"); },
                                      {"run options", "lab.temperature_max_c", "a number", "a string \"warm\""});
    testing_support::expectFieldError([] { runOptionsFromJson(R"({"estimator": "moffat"})"); },
                                      {"run options", "estimator", "one of cog, cog2, iwc, gauss", "\"moffat\""});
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

TEST(RunnerNames, everyPolicyRoundTripsThroughItsNameAndAnUnknownOneIsRefused)
{
    for (OutOfRangePolicy p : kOutOfRangePolicyNames.values())
        EXPECT_EQ(kOutOfRangePolicyNames.parse(outOfRangePolicyName(p), "--lab-policy"), p);
    for (StepFailurePolicy p : kStepFailurePolicyNames.values())
        EXPECT_EQ(kStepFailurePolicyNames.parse(stepFailurePolicyName(p), "--on-failure"), p);
    EXPECT_EQ(kOutOfRangePolicyNames.values().size(), 2u);
    EXPECT_EQ(kStepFailurePolicyNames.values().size(), 3u);
    expectInvalid([] { kStepFailurePolicyNames.parse("retry", "--on-failure"); },
                  "--on-failure: expected one of skip, pause, abort, got \"retry\"");
    expectInvalid([] { kOutOfRangePolicyNames.parse("stop", "--lab-policy"); },
                  "--lab-policy: expected one of warn, pause, got \"stop\"");
    EXPECT_EQ(stepFailurePolicyName(static_cast<StepFailurePolicy>(9)), "unknown");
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
