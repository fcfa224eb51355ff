// The drift reference of HSFE and LSFE: revisited before the first point, after every K
// points and after the last, always at the detector's centre.
#include "core/plan/plan.h"
#include "plan_test_support.h"

#include "support/expect_invalid.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <string>

namespace starbench {
namespace {

using plan_testing::parametersFor;
using testing_support::expectInvalid;

// The indices, within the part's steps, of its drift reference visits.
std::vector<int> visitPlaces(const Plan &plan, Procedure part)
{
    std::vector<int> places;
    int place = 0;
    for (const PlanStep &s : plan.steps) {
        if (s.part != part)
            continue;
        if (s.drift_reference)
            places.push_back(place);
        ++place;
    }
    return places;
}

TEST(DriftReferencePlan, LsfeVisitsTheCentreBeforeAfterAndEveryHundredPoints)
{
    PlanParameters p = parametersFor(Procedure::Lsfe);
    p.lsfe.positions = 250;
    const Plan plan = buildPlan(p, {});
    // 250 points: visits before, after points 100 and 200, and after the last (250).
    ASSERT_EQ(plan.steps.size(), 254u);
    EXPECT_EQ(visitPlaces(plan, Procedure::Lsfe), (std::vector<int>{0, 101, 202, 253}));
    for (const PlanStep &s : plan.steps) {
        if (!s.drift_reference)
            continue;
        EXPECT_EQ(s.expected_x_px, 1023.5);  // the centre of the 2048-pixel detector
        EXPECT_EQ(s.expected_y_px, 1023.5);
        EXPECT_EQ(s.captures, 20);
        EXPECT_EQ(s.kind, StepKind::StarCaptures);
        EXPECT_EQ(s.route_id, 0);
    }
}

TEST(DriftReferencePlan, HsfeVisitsBetweenRoutesAndKeepsEachRouteWhole)
{
    const Plan plan = buildPlan(parametersFor(Procedure::Hsfe), {});
    // 6 routes x 36 steps = 216 points: a visit before, and one after each route.
    ASSERT_EQ(plan.steps.size(), 216u + 7u);
    const std::vector<int> places = visitPlaces(plan, Procedure::Hsfe);
    ASSERT_EQ(places.size(), 7u);
    for (std::size_t k = 0; k < places.size(); ++k)
        EXPECT_EQ(places[k], static_cast<int>(37 * k)) << "visit " << k;
    PlanParameters every_twelve = parametersFor(Procedure::Hsfe);
    every_twelve.hsfe.reference_every = 12;
    EXPECT_EQ(visitPlaces(buildPlan(every_twelve, {}), Procedure::Hsfe).size(), 19u);
    // The routes' own steps stay in route order.
    int route = 1, step = 0;
    for (const PlanStep &s : plan.steps) {
        if (s.drift_reference)
            continue;
        EXPECT_EQ(s.route_id, route);
        EXPECT_EQ(s.route_step, step);
        if (++step == 36) {
            step = 0;
            ++route;
        }
    }
}

TEST(DriftReferencePlan, ZeroPlansNoVisitAndTheOtherPartsHaveNone)
{
    PlanParameters p = parametersFor(Procedure::Acceptance);
    p.lsfe.positions = 300;
    p.lsfe.reference_every = 0;
    const Plan plan = buildPlan(p, {});
    EXPECT_TRUE(visitPlaces(plan, Procedure::Lsfe).empty());
    EXPECT_EQ(visitPlaces(plan, Procedure::Hsfe).size(), 7u);
    EXPECT_TRUE(visitPlaces(plan, Procedure::TeSingle).empty());
    EXPECT_TRUE(visitPlaces(plan, Procedure::TeStatic).empty());
}

TEST(DriftReferencePlan, AnIntervalAsLongAsThePartVisitsOnlyAtTheEnds)
{
    PlanParameters p = parametersFor(Procedure::Lsfe);
    p.lsfe.positions = 150;
    p.lsfe.reference_every = 150;
    EXPECT_EQ(visitPlaces(buildPlan(p, {}), Procedure::Lsfe), (std::vector<int>{0, 151}));
}

TEST(DriftReferencePlan, NegativeIntervalsAreRefusedByName)
{
    PlanParameters p = parametersFor(Procedure::Lsfe);
    p.lsfe.reference_every = -1;
    expectInvalid([&] { buildPlan(p, {}); },
                  "plan: parameters.lsfe.reference_every: expected 0 (no drift reference) or a whole number in 1 .. "
                  "1000000, got -1");
    PlanParameters h = parametersFor(Procedure::Hsfe);
    h.hsfe.reference_every = -3;
    expectInvalid([&] { buildPlan(h, {}); }, "plan: parameters.hsfe.reference_every: expected 0 (no drift reference)");
}

TEST(DriftReferencePlan, RoundTripsThroughJsonAndAVersionOnePlanHasNoVisits)
{
    PlanParameters p = parametersFor(Procedure::Acceptance);
    p.lsfe.positions = 300;
    const Plan plan = buildPlan(p, {});
    const std::string json = planToJson(plan);
    plan_testing::expectPlansEqual(planFromJson(json), plan);

    // The same plan as version 1 wrote it: no reference_every, no drift_reference.
    p.hsfe.reference_every = 0;
    p.lsfe.reference_every = 0;
    QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(planToJson(buildPlan(p, {})))).object();
    root["version"] = 1;
    QJsonObject parameters = root["parameters"].toObject();
    for (const char *part : {"hsfe", "lsfe"}) {
        QJsonObject o = parameters[part].toObject();
        o.remove("reference_every");
        parameters[part] = o;
    }
    root["parameters"] = parameters;
    QJsonArray steps = root["steps"].toArray();
    for (qsizetype i = 0; i < steps.size(); ++i) {
        QJsonObject o = steps[i].toObject();
        o.remove("drift_reference");
        steps[i] = o;
    }
    root["steps"] = steps;
    const std::string v1 = QJsonDocument(root).toJson().toStdString();
    ASSERT_EQ(v1.find("reference"), std::string::npos);
    const Plan old = planFromJson(v1);
    EXPECT_EQ(old.parameters.lsfe.reference_every, 0);
    EXPECT_EQ(old.parameters.hsfe.reference_every, 0);
    plan_testing::expectPlansEqual(old, buildPlan(p, {}));

    // A version 2 plan must say it.
    std::string missing = json;
    const std::size_t key = missing.find("\"drift_reference\": true");
    ASSERT_NE(key, std::string::npos);
    missing.replace(key, 23, "\"drift_referenc\": true");
    expectInvalid([&] { planFromJson(missing); }, "drift_reference: expected true or false, got nothing");
}

} // namespace
} // namespace starbench
