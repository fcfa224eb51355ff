#include "core/plan/plan.h"

#include "plan_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace starbench {
namespace {

Plan sensitivityPlan(const SensitivityParameters &s = {})
{
    PlanParameters p;
    p.procedure = Procedure::Sensitivity;
    p.sensitivity = s;
    return buildPlan(p, PlanInstrument{});
}

TEST(SensitivityPlan, theDefaultLadderIsThirteenMagnitudesAtThreePositionsBrightestFirst)
{
    const Plan plan = sensitivityPlan();
    ASSERT_EQ(plan.steps.size(), 3u * 13u);
    EXPECT_TRUE(plan.ordering.empty());
    std::set<std::pair<double, double>> positions;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep &step = plan.steps[i];
        EXPECT_EQ(step.index, static_cast<int>(i));
        EXPECT_EQ(step.part, Procedure::Sensitivity);
        EXPECT_EQ(step.kind, StepKind::StarCaptures);
        EXPECT_EQ(step.captures, 20);
        ASSERT_TRUE(step.hasStarMagnitude());
        EXPECT_DOUBLE_EQ(step.star_magnitude, 2.0 + 0.5 * static_cast<double>(i % 13));
        positions.insert({step.expected_x_px, step.expected_y_px});
    }
    EXPECT_EQ(positions.size(), 3u);
    // The centre first; then two off-axis positions 0.6 of the half-width from it, on the diagonal.
    EXPECT_DOUBLE_EQ(plan.steps[0].expected_x_px, 1023.5);
    EXPECT_DOUBLE_EQ(plan.steps[0].expected_y_px, 1023.5);
    EXPECT_NEAR(plan.steps[0].target.rotation_deg, 0.0, 1e-12);
    EXPECT_NEAR(plan.steps[0].target.tilt_deg, 0.0, 1e-12);
    const double r = 0.6 * 1024.0;
    EXPECT_NEAR(std::hypot(plan.steps[13].expected_x_px - 1023.5, plan.steps[13].expected_y_px - 1023.5), r, 1e-9);
    EXPECT_NEAR(plan.steps[13].expected_x_px - 1023.5, r / std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(plan.steps[26].expected_x_px - 1023.5, -r / std::sqrt(2.0), 1e-9);
    EXPECT_TRUE(dryRun(plan).ok);
}

TEST(SensitivityPlan, theMagnitudesReachTheFaintEndThroughRounding)
{
    EXPECT_EQ(sensitivityMagnitudes({2.0, 8.0, 0.5, 3, 0.6, 20}).size(), 13u);
    EXPECT_EQ(sensitivityMagnitudes({0.0, 1.0, 0.1, 3, 0.6, 20}).size(), 11u);
    EXPECT_EQ(sensitivityMagnitudes({5.0, 5.0, 0.5, 3, 0.6, 20}).size(), 1u);
    EXPECT_EQ(sensitivityMagnitudes({2.0, 3.2, 0.5, 3, 0.6, 20}).back(), 3.0);
}

TEST(SensitivityPlan, badParametersAreRefusedByName)
{
    const auto refused = [](SensitivityParameters s, const std::string &field) {
        try {
            sensitivityPlan(s);
            ADD_FAILURE() << "accepted " << field;
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    };
    SensitivityParameters s;
    s.magnitude_max = 1.0;
    refused(s, "sensitivity.magnitude_max");
    s = {};
    s.magnitude_step = 0.0;
    refused(s, "sensitivity.magnitude_step");
    s = {};
    s.magnitude_min = NAN;
    refused(s, "sensitivity.magnitude_min");
    s = {};
    s.magnitude_step = 1e-5;
    refused(s, "sensitivity.magnitude_step");
    s = {};
    s.captures = 1;
    refused(s, "sensitivity.captures");
    s = {};
    s.positions = 0;
    refused(s, "sensitivity.positions");
    s = {};
    s.off_axis_fraction = 1.0;
    refused(s, "sensitivity.off_axis_fraction");
}

TEST(SensitivityPlan, theDryRunChecksTheSimulatorsMagnitudeRangeAndWarnsOfFewCaptures)
{
    SensitivityParameters s;
    s.captures = 10;
    Plan plan = sensitivityPlan(s);
    plan.instrument.star_magnitude_min = 3.0;
    plan.instrument.star_magnitude_max = 7.0;
    const DryRunReport report = dryRun(plan);
    EXPECT_FALSE(report.ok);
    // Magnitudes 2, 2.5 too bright and 7.5, 8 too faint, at each of the three positions.
    EXPECT_EQ(report.problems.size(), 3u * 4u);
    EXPECT_NE(report.problems.front().message.find("brighter than the star simulator's brightest, 3"),
              std::string::npos)
        << report.problems.front().message;
    bool warned = false;
    for (const std::string &w : report.warnings)
        warned = warned || w.find("K = 10") != std::string::npos;
    EXPECT_TRUE(warned);
    ASSERT_EQ(report.parts.size(), 1u);
    EXPECT_EQ(report.parts[0].part, Procedure::Sensitivity);
    EXPECT_EQ(report.parts[0].captures, 3 * 13 * 10);
    // A ladder inside the range passes.
    plan.instrument.star_magnitude_min = 2.0;
    plan.instrument.star_magnitude_max = 8.0;
    EXPECT_TRUE(dryRun(plan).ok);
}

TEST(SensitivityPlan, theJsonRoundTripKeepsTheLadderAndAMissingMagnitudeIsRefused)
{
    SensitivityParameters s{3.0, 9.0, 0.25, 4, 0.5, 30};
    const Plan plan = sensitivityPlan(s);
    const std::string json = planToJson(plan);
    const Plan back = planFromJson(json);
    plan_testing::expectPlansEqual(plan, back);
    EXPECT_EQ(back.steps.size(), 4u * 25u);

    // Another procedure's plan carries neither the ladder nor magnitudes.
    PlanParameters te;
    te.te_single.positions = 3;
    te.te_single.captures = 5;
    const std::string te_json = planToJson(buildPlan(te, PlanInstrument{}));
    EXPECT_EQ(te_json.find("sensitivity"), std::string::npos);
    EXPECT_EQ(te_json.find("star_magnitude"), std::string::npos);

    std::string without = json;
    const std::size_t at = without.find("\"star_magnitude\": 3");
    ASSERT_NE(at, std::string::npos);
    without.replace(at, std::string("\"star_magnitude\"").size(), "\"star_magnitude_x\"");
    try {
        planFromJson(without);
        ADD_FAILURE() << "a sensitivity step without its magnitude was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("star_magnitude"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench
