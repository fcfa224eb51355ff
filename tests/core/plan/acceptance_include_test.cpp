#include "core/json/json_error.h"
#include "core/plan/acceptance_include.h"
#include "core/plan/plan.h"
#include "plan_test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace starbench {
namespace {

using plan_testing::parametersFor;

// An acceptance plan small enough to build quickly, with the ladder included.
PlanParameters smallAcceptance()
{
    PlanParameters p = parametersFor(Procedure::Acceptance, 3);
    p.te_static = {10.0, 5.0, 5.0};
    p.te_single.positions = 4;
    p.te_single.captures = 5;
    p.hsfe.steps_per_route = 4;
    p.lsfe.positions = 20;
    p.sensitivity = {6.0, 8.0, 1.0, 2, 0.6, 5};
    p.acceptance_include = {Procedure::Sensitivity};
    return p;
}

std::string refusal(const PlanParameters &p)
{
    try {
        buildPlan(p, {});
    } catch (const json::JsonFieldError &e) {
        return e.what();
    }
    return "accepted";
}

TEST(AcceptanceInclude, theIncludedLadderFollowsTheMethodsFourAsItsOwnPlan)
{
    const PlanParameters p = smallAcceptance();
    const Plan plan = buildPlan(p, {});
    PlanParameters without = p;
    without.acceptance_include.clear();
    const Plan four = buildPlan(without, {});
    PlanParameters alone = p;
    alone.procedure = Procedure::Sensitivity;
    alone.acceptance_include.clear();
    const Plan ladder = buildPlan(alone, {});
    ASSERT_EQ(plan.steps.size(), four.steps.size() + ladder.steps.size());
    for (std::size_t i = 0; i < four.steps.size(); ++i)
        EXPECT_EQ(plan.steps[i].part, four.steps[i].part);
    for (std::size_t i = 0; i < ladder.steps.size(); ++i) {
        const PlanStep &s = plan.steps[four.steps.size() + i];
        EXPECT_EQ(s.part, Procedure::Sensitivity);
        EXPECT_EQ(s.index, static_cast<int>(four.steps.size() + i));
        EXPECT_EQ(s.star_magnitude, ladder.steps[i].star_magnitude);
        EXPECT_EQ(s.expected_x_px, ladder.steps[i].expected_x_px);
        EXPECT_EQ(s.target.rotation_deg, ladder.steps[i].target.rotation_deg);
        EXPECT_EQ(s.captures, ladder.steps[i].captures);
    }
    EXPECT_EQ(partsOf(p), (std::vector<Procedure>{Procedure::TeStatic, Procedure::TeSingle, Procedure::Hsfe,
                                                  Procedure::Lsfe, Procedure::Sensitivity}));
}

TEST(AcceptanceInclude, theDryRunCountsTheIncludedPartAndChecksItsMagnitudes)
{
    Plan plan = buildPlan(smallAcceptance(), {});
    DryRunReport report = dryRun(plan);
    ASSERT_TRUE(report.ok);
    ASSERT_EQ(report.parts.size(), 5u);
    EXPECT_EQ(report.parts.back().part, Procedure::Sensitivity);
    EXPECT_EQ(report.parts.back().steps, 3 * 2);
    plan.instrument.star_magnitude_max = 7.0;
    report = dryRun(plan);
    EXPECT_FALSE(report.ok) << "magnitude 8 is beyond the simulator's range";
}

// The chamber keeps the thermal profile's last setpoint: a part after it is warned of it,
// a profile that ends the plan is not.
TEST(AcceptanceInclude, theDryRunWarnsOfThePartsThatRunInTheChamberAfterTheProfile)
{
    PlanParameters p = smallAcceptance();
    p.thermal.setpoints_c = {20.0, 35.0, 30.0};
    p.thermal.positions = 1;
    p.acceptance_include = {Procedure::Thermal, Procedure::Rate, Procedure::Sensitivity};
    const auto warned = [](const PlanParameters &parameters) {
        for (const std::string &w : dryRun(buildPlan(parameters, {})).warnings)
            if (w.find("held at its last setpoint") != std::string::npos)
                return w;
        return std::string();
    };
    EXPECT_EQ(warned(p), "thermal: rate, sensitivity run after it with the chamber held at its last setpoint, 30 degC, "
                         "and the lab's temperature limits judge it there");
    p.acceptance_include = {Procedure::Thermal, Procedure::Rate};
    EXPECT_EQ(warned(p), "thermal: rate runs after it with the chamber held at its last setpoint, 30 degC, and the lab's "
                         "temperature limits judge it there");
    p.acceptance_include = {Procedure::Rate, Procedure::Thermal};
    EXPECT_EQ(warned(p), "");
    p.acceptance_include = {};
    p.procedure = Procedure::Thermal;
    EXPECT_EQ(warned(p), "");
}

TEST(AcceptanceInclude, roundTripsThroughJsonAndPlansWithoutItReadAsBefore)
{
    const Plan plan = buildPlan(smallAcceptance(), {});
    const std::string json = planToJson(plan);
    EXPECT_NE(json.find("\"include\""), std::string::npos);
    const Plan back = planFromJson(json);
    EXPECT_EQ(back.parameters.acceptance_include, plan.parameters.acceptance_include);
    plan_testing::expectPlansEqual(plan, back);

    PlanParameters four = smallAcceptance();
    four.acceptance_include.clear();
    const std::string plain = planToJson(buildPlan(four, {}));
    EXPECT_EQ(plain.find("\"include\""), std::string::npos) << "a plan without includes is written as before";
    EXPECT_EQ(plain.find("\"sensitivity\""), std::string::npos);
    EXPECT_TRUE(planFromJson(plain).parameters.acceptance_include.empty());
}

TEST(AcceptanceInclude, badIncludesAreRefusedInTheOneShape)
{
    PlanParameters p = smallAcceptance();
    p.acceptance_include = {Procedure::Sensitivity, Procedure::Hsfe};
    EXPECT_EQ(refusal(p), "plan: parameters.acceptance.include[1]: expected one of sensitivity, rate, thermal, each once, got "
                          "\"hsfe\" (a part of the method, always run)");
    p.acceptance_include = {Procedure::Acceptance};
    EXPECT_EQ(refusal(p), "plan: parameters.acceptance.include[0]: expected one of sensitivity, rate, thermal, each once, got "
                          "\"acceptance\" (the procedure itself)");
    p.acceptance_include = {Procedure::Sensitivity, Procedure::Sensitivity};
    EXPECT_EQ(refusal(p), "plan: parameters.acceptance.include[1]: expected one of sensitivity, rate, thermal, each once, got "
                          "\"sensitivity\" again");
    try {
        acceptanceIncludeFromNames({"sensitivity", "rate-of-nothing"});
        ADD_FAILURE() << "an unknown name was accepted";
    } catch (const json::JsonFieldError &e) {
        EXPECT_EQ(std::string(e.what()), "plan: parameters.acceptance.include[1]: expected one of sensitivity, rate, thermal, each "
                                         "once, got \"rate-of-nothing\" (no such procedure)");
    }
    PlanParameters other = parametersFor(Procedure::Sensitivity);
    other.acceptance_include = {Procedure::Sensitivity};
    EXPECT_NE(refusal(other).find("parameters.acceptance.include: expected no procedures"), std::string::npos)
        << refusal(other);
}

TEST(AcceptanceInclude, aPlanFileWithABadIncludeIsRefusedAsItIsRead)
{
    QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(planToJson(buildPlan(smallAcceptance(), {}))))
                           .object();
    QJsonObject parameters = root["parameters"].toObject();
    parameters["acceptance"] = QJsonObject{{"include", QJsonArray{"sensitivity", "lsfe"}}};
    root["parameters"] = parameters;
    const std::string json = QJsonDocument(root).toJson().toStdString();
    try {
        planFromJson(json);
        ADD_FAILURE() << "a method part was included";
    } catch (const json::JsonFieldError &e) {
        EXPECT_NE(std::string(e.what()).find("parameters.acceptance.include[1]: expected one of sensitivity, rate, thermal"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace starbench
