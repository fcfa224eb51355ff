// A unit model's specification file: what it accepts, the one shape of its errors, the
// model it is found by, and how an explicit limit replaces its own.
#include "core/campaign/unit_specification.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace starbench {
namespace {

std::string errorOf(const std::string &json)
{
    try {
        parseUnitSpecification(json, "lab/st-16.json");
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(accepted)";
}

const char *const kGood = R"({"schema": "starbench.unit_specification", "version": 1, "model": " ST-16 ",
    "title": "ST-16 acceptance", "limits": {"te_single.x": 1.5, "lsfe_3sigma.y": 9, "bias.vector": 0.5}})";

TEST(UnitSpecification, aGoodFileGivesItsModelTitleAndLimits)
{
    const UnitSpecification spec = parseUnitSpecification(kGood, "st-16.json");
    EXPECT_EQ(spec.model, "ST-16");
    EXPECT_EQ(spec.title, "ST-16 acceptance");
    EXPECT_EQ(spec.source, "st-16.json");
    ASSERT_EQ(spec.limits.size(), 3u);
    EXPECT_DOUBLE_EQ(spec.limits.at("te_single.x"), 1.5);
    EXPECT_DOUBLE_EQ(spec.limits.at("lsfe_3sigma.y"), 9.0);
    EXPECT_DOUBLE_EQ(spec.limits.at("bias.vector"), 0.5);
}

TEST(UnitSpecification, everyErrorNamesTheFileTheKeyWhatWasExpectedAndWhatCame)
{
    const std::string head = R"({"schema": "starbench.unit_specification", "version": 1, "model": "ST-16", )";
    EXPECT_EQ(errorOf(head + R"("limits": {"hsfe.x": -1}})"),
              "lab/st-16.json: limits.hsfe.x: expected a number above 0 arcsec, got -1");
    EXPECT_EQ(errorOf(head + R"("limits": {"hsfe.x": "1"}})"),
              "lab/st-16.json: limits.hsfe.x: expected a number above 0 arcsec, got a string \"1\"");
    EXPECT_EQ(errorOf(head + R"("limits": {}})"),
              "lab/st-16.json: limits: expected an object of quantity: 3-sigma arcsec, got an empty object");
    EXPECT_EQ(errorOf(head + R"("limit": {"hsfe.x": 1}})"),
              "lab/st-16.json: limit: expected one of schema, version, model, title, limits, got an unknown key");
    EXPECT_EQ(errorOf(R"({"schema": "starbench.profile", "version": 1})"),
              "lab/st-16.json: schema: expected \"starbench.unit_specification\", got a string \"starbench.profile\"");
    EXPECT_EQ(errorOf(R"({"schema": "starbench.unit_specification", "version": 2})"),
              "lab/st-16.json: version: expected 1, got a number 2");
    EXPECT_EQ(errorOf(R"({"schema": "starbench.unit_specification", "version": 1, "model": "  ", "limits": {}})"),
              "lab/st-16.json: model: expected the unit model's name, got a string \"  \"");
    EXPECT_NE(errorOf(head + R"("limits": {"hsfe.z": 1}})").find("lab/st-16.json: limits.hsfe.z: expected one of te_single.x, "),
              std::string::npos);
    EXPECT_NE(errorOf(head + R"("limits": {"hsfe.z": 1}})").find("n_star.z, got an unknown quantity"), std::string::npos);
    // The former mean-error-angle limit is refused with the reason, as on the command line.
    EXPECT_NE(errorOf(head + R"("limits": {"bias.total": 1}})").find("limits.bias.total: expected a quantity that takes a limit, got one that takes none: bias.total is "
                                                                       "no longer a limit"),
              std::string::npos);
    EXPECT_EQ(errorOf("[1, 2]"), "lab/st-16.json: expected a JSON object at the top level, got an array");
    EXPECT_NE(errorOf(head + R"("limits": {"hsfe.x": 1, "hsfe.x": 2}})").find("lab/st-16.json: limits.hsfe.x: expected each key once, got a second \"hsfe.x\""),
              std::string::npos);
}

TEST(UnitSpecification, theModelIsFoundIgnoringCaseAndOuterBlanksAndTwoClaimsAreRefused)
{
    UnitSpecification a = parseUnitSpecification(kGood, "a.json");
    UnitSpecification other = a;
    other.model = "ST-200";
    other.source = "b.json";
    const std::vector<UnitSpecification> specs{a, other};
    ASSERT_TRUE(findUnitSpecification(specs, "st-16").has_value());
    EXPECT_EQ(findUnitSpecification(specs, "  St-16\t")->source, "a.json");
    EXPECT_EQ(findUnitSpecification(specs, "ST-200")->source, "b.json");
    EXPECT_FALSE(findUnitSpecification(specs, "ST-1").has_value());
    EXPECT_FALSE(findUnitSpecification(specs, "").has_value());  // no model, no specification
    UnitSpecification twin = a;
    twin.source = "c.json";
    try {
        findUnitSpecification({a, other, twin}, "ST-16");
        FAIL() << "two specifications of one model were accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "two specifications for the model \"ST-16\": a.json and c.json");
    }
}

TEST(UnitSpecification, anExplicitLimitReplacesTheFilesForItsQuantityAndAddsTheOthers)
{
    const UnitSpecification spec = parseUnitSpecification(kGood, "a.json");
    const SpecificationLimits limits = limitsWithSpecification(spec, {{"te_single.x", 3.0}, {"hsfe.y", 0.7}});
    ASSERT_EQ(limits.size(), 4u);
    EXPECT_DOUBLE_EQ(limits.at("te_single.x"), 3.0);
    EXPECT_DOUBLE_EQ(limits.at("hsfe.y"), 0.7);
    EXPECT_DOUBLE_EQ(limits.at("lsfe_3sigma.y"), 9.0);
    EXPECT_EQ(limitsWithSpecification(std::nullopt, {{"hsfe.y", 0.7}}).size(), 1u);
}

} // namespace
} // namespace starbench
