// The unit's overall verdict from a result's checks and completeness: a failed check is
// FAIL whatever else is missing, a missing part is INCOMPLETE even when every check passes,
// and no limits give no verdict rather than a PASS.
#include "core/campaign/campaign_result.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

SpecificationCheck check(bool pass)
{
    SpecificationCheck c;
    c.quantity = "te_single.x";
    c.value_arcsec = pass ? 0.5 : 1.5;
    c.limit_arcsec = 1.0;
    c.pass = pass;
    return c;
}

CampaignResult complete()
{
    CampaignResult r;
    r.completeness = {{"te-single", 100, 100}, {"hsfe", 216, 214}};
    return r;
}

TEST(UnitVerdict, everyCheckPassingOnACompleteResultIsAPass)
{
    CampaignResult r = complete();
    r.checks = {check(true), check(true)};
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::Pass);
    EXPECT_EQ(unitVerdictName(unitVerdictOf(r)), "PASS");
}

TEST(UnitVerdict, oneFailedCheckFailsTheUnitEvenWhenAPartIsMissing)
{
    CampaignResult r = complete();
    r.checks = {check(true), check(false)};
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::Fail);
    r.not_analysed = {{"lsfe", "too few positions"}};
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::Fail);
    EXPECT_EQ(unitVerdictName(unitVerdictOf(r)), "FAIL");
}

TEST(UnitVerdict, aPartNotAnalysedOrShortOfStepsIsIncompleteThoughEveryCheckPasses)
{
    CampaignResult not_analysed = complete();
    not_analysed.checks = {check(true)};
    not_analysed.not_analysed = {{"combination", "lacks LSFE"}};
    EXPECT_EQ(unitVerdictOf(not_analysed), UnitVerdict::Incomplete);

    CampaignResult short_of_steps = complete();
    short_of_steps.checks = {check(true)};
    short_of_steps.completeness.push_back({"lsfe", 5000, 4000});  // 80 %, below the 90 % default
    EXPECT_EQ(unitVerdictOf(short_of_steps), UnitVerdict::Incomplete);
    EXPECT_EQ(unitVerdictName(unitVerdictOf(short_of_steps)), "INCOMPLETE");
}

TEST(UnitVerdict, noLimitsGiveNoVerdictNotAPass)
{
    CampaignResult r = complete();
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::NoLimits);
    EXPECT_EQ(unitVerdictName(UnitVerdict::NoLimits), "NO VERDICT");
    r.not_analysed = {{"hsfe", "routes too short"}};
    EXPECT_EQ(unitVerdictOf(r), UnitVerdict::Incomplete);
}

} // namespace
} // namespace starbench
