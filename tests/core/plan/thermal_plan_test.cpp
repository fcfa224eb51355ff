#include "core/plan/plan.h"

#include "plan_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace starbench {
namespace {

Plan thermalPlan(const ThermalParameters &t = {}, const PlanInstrument &instrument = {})
{
    PlanParameters p;
    p.procedure = Procedure::Thermal;
    p.thermal = t;
    return buildPlan(p, instrument);
}

bool anyContains(const std::vector<std::string> &texts, const std::string &part)
{
    for (const std::string &t : texts)
        if (t.find(part) != std::string::npos)
            return true;
    return false;
}

bool anyProblemContains(const DryRunReport &report, const std::string &part)
{
    for (const DryRunProblem &p : report.problems)
        if (p.message.find(part) != std::string::npos)
            return true;
    return false;
}

TEST(ThermalPlan, theDefaultProfileIsFivePlateausOfThreePositionsInOrder)
{
    const Plan plan = thermalPlan();
    ASSERT_EQ(plan.steps.size(), 5u * 3u);
    EXPECT_TRUE(plan.ordering.empty());
    const std::vector<double> profile{20.0, 30.0, 40.0, 30.0, 20.0};
    std::set<std::pair<double, double>> positions;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        EXPECT_EQ(step.index, static_cast<int>(i));
        EXPECT_EQ(step.part, Procedure::Thermal);
        EXPECT_EQ(step.kind, StepKind::StarCaptures);
        EXPECT_EQ(step.captures, 10);
        EXPECT_FALSE(step.hasStarMagnitude());
        ASSERT_TRUE(step.hasChamberSetpoint());
        EXPECT_EQ(step.plateau, static_cast<int>(i / 3));
        EXPECT_EQ(step.chamber_setpoint_c, profile[i / 3]);
        positions.insert({step.expected_x_px, step.expected_y_px});
    }
    // The same three fixed positions on every plateau, the centre first.
    EXPECT_EQ(positions.size(), 3u);
    EXPECT_DOUBLE_EQ(plan.steps[0].expected_x_px, 1023.5);
    EXPECT_DOUBLE_EQ(plan.steps[3].expected_x_px, 1023.5);
    EXPECT_EQ(plan.steps[1].expected_x_px, plan.steps[13].expected_x_px);
    EXPECT_TRUE(dryRun(plan).ok);
}

TEST(ThermalPlan, badParametersAreRefusedByName)
{
    const auto refused = [](ThermalParameters t, const std::string &field) {
        try {
            thermalPlan(t);
            ADD_FAILURE() << "accepted " << field;
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    };
    ThermalParameters t;
    t.setpoints_c = {25.0};
    refused(t, "parameters.thermal.setpoints_c: expected 2 .. 1000 setpoints");
    t = {};
    t.setpoints_c = {25.0, 25.0};
    refused(t, "thermal.setpoints_c: expected at least two different temperatures");
    t = {};
    t.setpoints_c = {20.0, NAN};
    refused(t, "thermal.setpoints_c[1]");
    t = {};
    t.settle_rate_c_per_min = 0.0;
    refused(t, "thermal.settle_rate_c_per_min");
    t = {};
    t.settle_hold_s = 5.0;  // shorter than the sampling interval
    refused(t, "thermal.settle_hold_s");
    t = {};
    t.settle_timeout_s = 100.0;  // shorter than the hold
    refused(t, "thermal.settle_timeout_s");
    t = {};
    t.positions = 0;
    refused(t, "thermal.positions");
    t = {};
    t.captures = 0;
    refused(t, "thermal.captures");
}

TEST(ThermalPlan, theDryRunChecksTheChambersRangeAndRefusesALabSensor)
{
    Plan plan = thermalPlan();
    plan.instrument.environment_takes_setpoint = true;
    plan.instrument.chamber_setpoint_min_c = 25.0;
    plan.instrument.chamber_setpoint_max_c = 35.0;
    DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    // 20 twice below, 40 once above, at each of the three positions.
    EXPECT_EQ(report.problems.size(), 3u * 3u);
    EXPECT_TRUE(anyProblemContains(report, "setpoint 20 degC is below the chamber's lowest, 25 degC"));
    EXPECT_TRUE(anyProblemContains(report, "setpoint 40 degC is above the chamber's highest, 35 degC"));

    plan.instrument.chamber_setpoint_min_c = -40.0;
    plan.instrument.chamber_setpoint_max_c = 80.0;
    EXPECT_TRUE(dryRun(plan).ok);

    plan.instrument.environment_takes_setpoint = false;
    report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    ASSERT_EQ(report.problems.size(), 1u);
    EXPECT_EQ(report.problems[0].step_index, -1);
    EXPECT_TRUE(anyProblemContains(report, "takes no temperature setpoint (a lab sensor, not a chamber)"));
}

TEST(ThermalPlan, theTimeEstimateCountsEachPlateausSettling)
{
    ThermalParameters t;
    Plan plan = thermalPlan(t);
    // No time constant: each plateau counted at its timeout, and said so.
    DryRunReport report = dryRun(plan);
    EXPECT_TRUE(anyContains(report.warnings, "each plateau is counted at its settle timeout of 7200 s"));
    EXPECT_GT(report.estimated_duration_s, 5 * 7200.0);
    EXPECT_LT(report.estimated_duration_s, 5 * 7200.0 + 600.0);

    // tau 900 s: a 10 C step changes at 0.667 C/min at first, below 0.05 after
    // 900 ln(13.33) = 2331 s, then the 300 s hold; the first plateau only holds.
    plan.instrument.thermal_time_constant_s = 900.0;
    const double ten_c_s = 900.0 * std::log(10.0 * 60.0 / 900.0 / 0.05) + 300.0;
    EXPECT_NEAR(thermalSettleEstimateS(10.0, t, plan.instrument), ten_c_s, 1e-9);
    EXPECT_NEAR(thermalSettleEstimateS(-10.0, t, plan.instrument), ten_c_s, 1e-9);
    EXPECT_EQ(thermalSettleEstimateS(0.0, t, plan.instrument), 300.0);
    report = dryRun(plan);
    EXPECT_FALSE(anyContains(report.warnings, "settle timeout"));
    EXPECT_GT(report.estimated_duration_s, 300.0 + 4 * ten_c_s);
    EXPECT_LT(report.estimated_duration_s, 300.0 + 4 * ten_c_s + 600.0);
    ASSERT_EQ(report.parts.size(), 1u);
    EXPECT_EQ(report.parts[0].captures, 5 * 3 * 10);

    // A profile that never revisits a setpoint cannot show a hysteresis.
    t.setpoints_c = {20.0, 30.0, 40.0};
    EXPECT_TRUE(anyContains(dryRun(thermalPlan(t)).warnings, "the hysteresis cannot be measured"));
}

TEST(ThermalPlan, theJsonRoundTripKeepsTheProfileAndAStraySetpointIsRefused)
{
    ThermalParameters t;
    t.setpoints_c = {15.0, 25.5, 35.0, 25.5};
    t.settle_rate_c_per_min = 0.02;
    t.settle_hold_s = 120.0;
    t.settle_interval_s = 5.0;
    t.settle_timeout_s = 3600.0;
    t.positions = 2;
    t.off_axis_fraction = 0.4;
    t.captures = 7;
    const Plan plan = thermalPlan(t);
    const std::string json = planToJson(plan);
    const Plan back = planFromJson(json);
    plan_testing::expectPlansEqual(plan, back);
    EXPECT_EQ(back.steps.size(), 4u * 2u);

    // Another procedure's plan carries neither the profile nor setpoints.
    PlanParameters te;
    te.te_single.positions = 3;
    te.te_single.captures = 5;
    const std::string te_json = planToJson(buildPlan(te, PlanInstrument{}));
    EXPECT_EQ(te_json.find("thermal"), std::string::npos);
    EXPECT_EQ(te_json.find("chamber_setpoint_c"), std::string::npos);

    std::string without = json;
    const std::size_t at = without.find("\"chamber_setpoint_c\"");
    ASSERT_NE(at, std::string::npos);
    without.replace(at, std::string("\"chamber_setpoint_c\"").size(), "\"chamber_setpoint_x\"");
    try {
        planFromJson(without);
        ADD_FAILURE() << "a thermal step without its setpoint was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("chamber_setpoint_c"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench
