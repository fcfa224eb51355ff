#include "core/plan/plan.h"
#include "core/plan/procedure_names.h"
#include "plan_test_support.h"
#include "support/expect_field_error.h"
#include "support/expect_invalid.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace starbench {
namespace {

using plan_testing::expectPlansEqual;
using plan_testing::parametersFor;
using testing_support::expectInvalid;

Plan smallAcceptancePlan()
{
    PlanParameters p = parametersFor(Procedure::Acceptance, 0xFEDCBA9876543210ULL);  // above 2^53
    p.lsfe.positions = 300;
    p.lsfe.jittered_grid = true;
    p.te_static.duration_s = 130.0;
    return buildPlan(p, {});
}

TEST(PlanJson, RoundTripGivesTheSamePlan)
{
    const Plan plan = smallAcceptancePlan();
    const std::string json = planToJson(plan);
    EXPECT_NE(json.find("\"schema\": \"starbench.plan\""), std::string::npos);
    EXPECT_NE(json.find("\"version\": 2"), std::string::npos);
    const Plan back = planFromJson(json);
    expectPlansEqual(plan, back);
    EXPECT_EQ(planToJson(back), json);
}

// The plan is written a step at a time; the text is exactly Qt's indented printing of the
// whole document, as it was when the document was built whole.
TEST(PlanJson, TheTextIsQtsOwnPrintingOfTheDocument)
{
    for (const Procedure procedure : {Procedure::TeSingle, Procedure::TeStatic, Procedure::Hsfe, Procedure::Lsfe}) {
        SCOPED_TRACE(procedureName(procedure));
        const std::string json = planToJson(buildPlan(parametersFor(procedure), {}));
        const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json));
        ASSERT_TRUE(doc.isObject());
        EXPECT_EQ(doc.toJson(QJsonDocument::Indented).toStdString(), json);
    }
    const std::string acceptance = planToJson(smallAcceptancePlan());
    EXPECT_EQ(QJsonDocument::fromJson(QByteArray::fromStdString(acceptance)).toJson(QJsonDocument::Indented).toStdString(),
              acceptance);
    Plan empty = smallAcceptancePlan();
    empty.steps.clear();
    const std::string no_steps = planToJson(empty);
    EXPECT_NE(no_steps.find("\"steps\": ["), std::string::npos);
    EXPECT_EQ(QJsonDocument::fromJson(QByteArray::fromStdString(no_steps)).toJson(QJsonDocument::Indented).toStdString(),
              no_steps);
}

// `json` with the value of the n-th (0-based) occurrence of "key" replaced.
std::string withValue(std::string json, const std::string &key, int occurrence, const std::string &value)
{
    std::size_t at = 0;
    for (int i = 0; i <= occurrence; ++i) {
        at = json.find("\"" + key + "\":", i == 0 ? 0 : at + 1);
        if (at == std::string::npos)
            throw std::logic_error("no occurrence " + std::to_string(occurrence) + " of " + key);
    }
    const std::size_t start = json.find(':', at) + 1;
    std::size_t end = start;
    int depth = 0;
    for (; end < json.size(); ++end) {
        const char c = json[end];
        if (c == '{' || c == '[')
            ++depth;
        else if (c == '}' || c == ']') {
            if (depth == 0)
                break;
            --depth;
        } else if (c == ',' && depth == 0)
            break;
    }
    return json.substr(0, start) + " " + value + json.substr(end);
}

// `json` without the n-th occurrence of "key" and its value.
std::string without(const std::string &json, const std::string &key, int occurrence)
{
    const std::string marked = withValue(json, key, occurrence, "@@");
    const std::size_t at = marked.find("\"" + key + "\": @@");
    std::size_t end = at + key.size() + 6;
    if (marked[end] == ',')
        ++end;
    return marked.substr(0, at) + marked.substr(end);
}

TEST(PlanJson, MalformedInputIsRefusedNamingTheField)
{
    // Keys are written in alphabetical order: "captures" is lsfe's, te_single's, then the
    // steps'; the ordering's "part" comes before the steps'.
    const std::string json = planToJson(buildPlan(parametersFor(Procedure::TeSingle), {}));
    const auto reading = [](std::string text) { return [text] { planFromJson(text); }; };
    expectInvalid(reading("{\"schema\": "), "plan: expected JSON, got malformed JSON at offset");
    expectInvalid(reading("[1, 2]"), "plan: expected a JSON object at the top level, got an array");
    expectInvalid(reading(withValue(json, "schema", 0, "\"starbench.session\"")),
                  "plan: schema: expected \"starbench.plan\", got \"starbench.session\"");
    expectInvalid(reading(withValue(json, "version", 0, "3")),
                  "plan: version: expected a version this build reads, 1 .. 2, got 3");
    expectInvalid(reading(without(json, "seed", 0)),
                  "plan: parameters.seed: expected a whole number in 0 .. 9007199254740992 or a string of digits, got nothing");
    expectInvalid(reading(withValue(json, "rotation_deg", 12, "\"east\"")),
                  "plan: steps[12].target.rotation_deg: expected a number, got a string \"east\"");
    expectInvalid(reading(withValue(json, "captures", 3, "2.5")), "plan: steps[1].captures: expected a whole number, got 2.5");
    expectInvalid(reading(withValue(json, "index", 5, "7")), "plan: steps[5].index: expected 5 (the steps in order), got 7");
    expectInvalid(reading(withValue(json, "procedure", 0, "\"te-dynamic\"")),
                  "plan: parameters.procedure: expected one of te-static, te-single, hsfe, lsfe, acceptance, sensitivity, rate, thermal, got \"te-dynamic\"");
    expectInvalid(reading(withValue(json, "part", 1, "\"lsfe\"")),
                  "plan: steps[0].part: expected a part of a te-single plan, got \"lsfe\"");
    expectInvalid(reading(withValue(json, "kind", 1, "\"photo\"")),
                  "plan: steps[1].kind: expected one of attitude-series, star-captures, got \"photo\"");
    expectInvalid(reading(withValue(json, "target", 3, "[1, 2]")), "plan: steps[3].target: expected an object, got an array");
    expectInvalid(reading(withValue(json, "steps", 0, "{}")), "plan: steps: expected an array, got an object");
    expectInvalid(reading(withValue(json, "width_px", 0, "-5")), 
                  "plan: instrument.width_px: expected a whole number in 1 .. 1000000, got -5");
    expectInvalid(reading(withValue(json, "optimise_order", 0, "1")),
                  "plan: parameters.optimise_order: expected true or false, got a number 1");
    expectInvalid(reading(withValue(json, "positions", 1, "0")), 
                  "plan: parameters.te_single.positions: expected a whole number in 1 .. 1000000, got 0");
    expectInvalid(reading(without(json, "ordered_move_time_s", 0)),
                  "plan: ordering[0].ordered_move_time_s: expected a number, got nothing");
    // The same document unharmed still reads.
    EXPECT_NO_THROW(planFromJson(json));
}

TEST(PlanJson, AKeyGivenTwiceIsRefusedRatherThanTheLastOneWinning)
{
    const std::string json = planToJson(buildPlan(parametersFor(Procedure::TeSingle), {}));
    const std::size_t seed = json.find("\"seed\"");
    ASSERT_NE(seed, std::string::npos);
    const std::string twice = json.substr(0, seed) + "\"seed\": \"1\", " + json.substr(seed);
    expectInvalid([&] { planFromJson(twice); }, "plan: parameters.seed: expected each key once, got a second \"seed\"");
}

// The steps are parsed one at a time (core/plan/json_array_split.h); a text broken inside a
// step, or after the steps, still names its offset in the whole text.
TEST(PlanJson, BrokenTextNamesItsOffsetInTheWholePlan)
{
    const std::string json = planToJson(buildPlan(parametersFor(Procedure::TeSingle), {}));
    const std::size_t in_step = json.find("\"route_id\"", json.find("\"index\": 3"));
    ASSERT_NE(in_step, std::string::npos);
    const std::string broken_step = json.substr(0, in_step) + "@" + json.substr(in_step);
    // Qt's parser names the offset just past the character it stopped at.
    expectInvalid([&] { planFromJson(broken_step); }, "malformed JSON at offset " + std::to_string(in_step + 1));
    const std::size_t after_steps = json.rfind('}');
    const std::string broken_tail = json.substr(0, after_steps) + ", @}";
    expectInvalid([&] { planFromJson(broken_tail); }, "malformed JSON at offset " + std::to_string(after_steps + 3));
    // An element that is JSON but not an object is named as before.
    const std::size_t first_step = json.find('{', json.find("\"steps\": ["));
    const std::string number_step = json.substr(0, first_step) + "7, " + json.substr(first_step);
    expectInvalid([&] { planFromJson(number_step); }, "plan: steps[0]: expected an object");
}

// The one error shape, taken apart: source, key path with its array index, expected, got.
TEST(PlanJson, AnErrorNamesTheSourceKeyPathExpectedAndGot)
{
    const std::string json = planToJson(buildPlan(parametersFor(Procedure::TeSingle), {}));
    testing_support::expectFieldError([&] { planFromJson(withValue(json, "captures", 5, "\"many\"")); },
                                      {"plan", "steps[3].captures", "a whole number", "a string \"many\""});
    // A range check made once the plan is read: the same shape.
    testing_support::expectFieldError(
        [&] { planFromJson(withValue(json, "field_fraction", 0, "1.5")); },
        {"plan", "parameters.te_single.field_fraction", "a number in 0 .. 1 (0 excluded)", "1.5"});
}

TEST(PlanJson, EveryProcedureAndStepKindRoundTripsThroughItsName)
{
    for (Procedure p : kProcedureNames.values())
        EXPECT_EQ(procedureFromName(procedureName(p)), p);
    for (StepKind k : kStepKindNames.values())
        EXPECT_EQ(stepKindFromName(stepKindName(k)), k);
    EXPECT_EQ(kProcedureNames.values().size(), 8u);
    expectInvalid([] { kProcedureNames.parse("te-dynamic", "procedure"); },
                  "procedure: expected one of te-static, te-single, hsfe, lsfe, acceptance, sensitivity, rate, thermal, got \"te-dynamic\"");
    EXPECT_EQ(procedureName(static_cast<Procedure>(42)), "unknown");
}

TEST(PlanJson, SeedReadsAsAStringOrAWholeNumber)
{
    const std::string json = planToJson(buildPlan(parametersFor(Procedure::Hsfe, 77), {}));
    EXPECT_EQ(planFromJson(json).parameters.seed, 77u);
    EXPECT_EQ(planFromJson(withValue(json, "seed", 0, "123")).parameters.seed, 123u);
    expectInvalid([&] { planFromJson(withValue(json, "seed", 0, "-1")); }, "parameters.seed");
    expectInvalid([&] { planFromJson(withValue(json, "seed", 0, "\"12x\"")); }, "parameters.seed");
}

} // namespace
} // namespace starbench
