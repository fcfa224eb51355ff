#include "core/plan/part_plans.h"
#include "core/plan/plan.h"
#include "core/plan/plan_geometry.h"

#include "plan_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace starbench {
namespace {

Plan ratePlan(const RateParameters &r = {}, const PlanInstrument &instrument = {})
{
    PlanParameters p;
    p.procedure = Procedure::Rate;
    p.rate = r;
    return buildPlan(p, instrument);
}

TEST(RatePlan, theDefaultSweepsEachAxisAtSevenRatesThroughTheFieldCentre)
{
    const Plan plan = ratePlan();
    ASSERT_EQ(plan.steps.size(), 3u * 7u);
    const std::vector<double> rates{0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0};
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        EXPECT_EQ(step.index, static_cast<int>(i));
        EXPECT_EQ(step.part, Procedure::Rate);
        EXPECT_EQ(step.kind, StepKind::StarCaptures);
        ASSERT_TRUE(step.hasRate());
        EXPECT_FALSE(step.hasStarMagnitude());
        EXPECT_DOUBLE_EQ(step.rate_deg_s, rates[i % 7]);
        EXPECT_EQ(step.captures, 20);  // 20 samples fit in one crossing at every default rate
        EXPECT_DOUBLE_EQ(step.expected_x_px, 1023.5);
        // Symmetric about the centre, on the step's axes only.
        EXPECT_NEAR(step.target.rotation_deg, -step.sweep_end.rotation_deg, 1e-12);
        EXPECT_NEAR(step.target.tilt_deg, -step.sweep_end.tilt_deg, 1e-12);
        const RateAxis axis = i < 7 ? RateAxis::Azimuth : i < 14 ? RateAxis::Tilt : RateAxis::Both;
        EXPECT_EQ(step.rate_axis, axis);
        EXPECT_EQ(step.target.tilt_deg == 0.0, axis == RateAxis::Azimuth);
        EXPECT_EQ(step.target.rotation_deg == 0.0, axis == RateAxis::Tilt);
        // The sweep: the ramps and the samples at constant speed, one exposure each, and one more.
        const double ramp_deg = step.rate_deg_s * step.rate_deg_s / (2.0 * 20.0);
        const double half_deg = ramp_deg + 0.5 * step.rate_deg_s * 21 * 0.1;
        EXPECT_NEAR(std::max(std::fabs(step.sweep_end.rotation_deg), std::fabs(step.sweep_end.tilt_deg)), half_deg, 1e-12);
    }
    const DryRunReport report = dryRun(plan);
    EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front().message);
    ASSERT_EQ(report.parts.size(), 1u);
    EXPECT_EQ(report.parts[0].captures, 21 * 20);
    // At least the time at constant speed of every sweep: 21 x 2.1 s.
    EXPECT_GT(report.estimated_duration_s, 21 * 2.1);
}

TEST(RatePlan, samplesBeyondOneCrossingTakeSeveralInAlternatingDirections)
{
    RateParameters r;
    r.rates_deg_s = {5.0};
    r.axes = {RateAxis::Azimuth};
    r.samples = 100;
    const PlanInstrument instrument;
    const RateSweepLayout layout = rateSweepLayout(5.0, RateAxis::Azimuth, r.field_fraction, PlanGeometry(instrument), instrument);
    // 0.8 of the half-width is atan(819.2 / f) with f = 1024 / tan(10 deg); 0.5 deg a sample.
    const double half_deg = std::atan(819.2 * std::tan(10.0 * M_PI / 180.0) / 1024.0) * 180.0 / M_PI;
    EXPECT_NEAR(layout.field_half_deg, half_deg, 1e-9);
    EXPECT_EQ(layout.samples_per_crossing, static_cast<int>(std::floor(2.0 * (half_deg - 0.625) / 0.5)) - 1);
    const Plan plan = ratePlan(r);
    const int crossings = (100 + layout.samples_per_crossing - 1) / layout.samples_per_crossing;
    ASSERT_EQ(plan.steps.size(), static_cast<std::size_t>(crossings));
    int total = 0;
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
        const PlanStep &step = plan.steps[k];
        total += step.captures;
        EXPECT_LE(step.captures, layout.samples_per_crossing);
        EXPECT_EQ(step.sweep_end.rotation_deg > step.target.rotation_deg, k % 2 == 0);
        // The star stays within the field fraction the whole sweep.
        EXPECT_LE(std::fabs(step.target.rotation_deg), half_deg + 1e-12);
    }
    EXPECT_EQ(total, 100);
    EXPECT_TRUE(dryRun(plan).ok);
}

TEST(RatePlan, badParametersAreRefusedByName)
{
    const auto refused = [](RateParameters r, const std::string &field, const PlanInstrument &in = {}) {
        try {
            ratePlan(r, in);
            ADD_FAILURE() << "accepted " << field;
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    };
    RateParameters r;
    r.rates_deg_s = {};
    refused(r, "parameters.rate.rates_deg_s: expected 1 to 100 rates");
    r = {};
    r.rates_deg_s = {1.0, -2.0};
    refused(r, "parameters.rate.rates_deg_s[1]");
    r = {};
    r.rates_deg_s = {1.0, 60.0};  // a 90 deg ramp at 20 deg/s2: the star is gone before the rate holds
    refused(r, "parameters.rate.rates_deg_s[1]: expected a rate at which the star, about azimuth");
    r = {};
    r.axes = {RateAxis::Tilt, RateAxis::Tilt};
    refused(r, "parameters.rate.axes[1]");
    r = {};
    r.samples = 2;
    refused(r, "parameters.rate.samples");
    r = {};
    r.field_fraction = 0.0;
    refused(r, "parameters.rate.field_fraction");
}

TEST(RatePlan, theDryRunChecksTheTablesSpeedAndTravelLimits)
{
    Plan plan = ratePlan();
    plan.instrument.max_speed_deg_s = 1.0;  // the plan's 2 and 5 deg/s are beyond it, on each axis
    DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    int speed = 0;
    for (const DryRunProblem &p : report.problems)
        speed += p.message.find("beyond the table's speed limit 1 deg/s") != std::string::npos ? 1 : 0;
    EXPECT_EQ(speed, 3 * 2);

    plan = ratePlan();
    plan.instrument.limits = {-3.0, 3.0, -30.0, 30.0};  // the fast azimuth sweeps run past 3 deg
    report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    bool travel = false;
    for (const DryRunProblem &p : report.problems)
        travel = travel || p.message.find("rotation") != std::string::npos;
    EXPECT_TRUE(travel);

    plan = ratePlan();
    plan.instrument.centroids = CentroidSource::Reported;
    EXPECT_FALSE(dryRun(plan).ok);

    RateParameters few;
    few.rates_deg_s = {1.0, 2.0};
    few.samples = 5;
    const DryRunReport warned = dryRun(ratePlan(few));
    EXPECT_TRUE(warned.ok);
    EXPECT_EQ(warned.warnings.size(), 2u);
}

TEST(RatePlan, theJsonRoundTripKeepsTheSweeps)
{
    RateParameters r;
    r.rates_deg_s = {0.3, 3.0};
    r.axes = {RateAxis::Both, RateAxis::Azimuth};
    r.samples = 40;
    r.field_fraction = 0.7;
    const Plan plan = ratePlan(r);
    const std::string json = planToJson(plan);
    const Plan back = planFromJson(json);
    plan_testing::expectPlansEqual(plan, back);

    // Another procedure's plan carries no rate.
    PlanParameters te;
    te.te_single.positions = 3;
    te.te_single.captures = 5;
    const std::string te_json = planToJson(buildPlan(te, PlanInstrument{}));
    EXPECT_EQ(te_json.find("rate_deg_s"), std::string::npos);

    std::string bad = json;
    const std::size_t at = bad.find("\"both\"");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, 6, "\"roll\"");
    try {
        planFromJson(bad);
        ADD_FAILURE() << "an unknown axis was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("expected one of azimuth, tilt, both, got \"roll\""), std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace starbench
