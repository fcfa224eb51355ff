// The names a result's sigma levels, combination conventions and table references are
// written and read by: one table each, every value named once, an unknown name refused
// naming the names known.
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_result.h"

#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

TEST(ResultNames, sigmaLevelsRoundTripAndAnUnknownNameIsRefused)
{
    for (SigmaLevel level : kSigmaLevelNames.values())
        EXPECT_EQ(sigmaLevelFromName(sigmaLevelName(level)), level);
    EXPECT_EQ(kSigmaLevelNames.known(), "1sigma, 3sigma, mixed, mean");
    try {
        sigmaLevelFromName("2sigma");
        ADD_FAILURE() << "an unknown sigma level was read";
    } catch (const std::invalid_argument &e) {
        EXPECT_EQ(std::string(e.what()), "sigma level: expected one of 1sigma, 3sigma, mixed, mean, got \"2sigma\"");
    }
}

TEST(ResultNames, conventionsAndReferencesRoundTripThroughTheAnalysisOptions)
{
    for (CombinationConvention convention : kCombinationConventionNames.values()) {
        AnalysisOptions options;
        applyAnalysisOption(options, std::string("combination.convention=") + combinationConventionName(convention));
        EXPECT_EQ(options.combination_convention, convention);
    }
    for (TableReference reference : kTableReferenceNames.values()) {
        AnalysisOptions options;
        applyAnalysisOption(options, std::string("hsfe.reference=") + tableReferenceName(reference));
        EXPECT_EQ(options.hsfe_reference, reference);
    }
    EXPECT_EQ(kCombinationConventionNames.known(), "3sigma, paper");
    EXPECT_EQ(kTableReferenceNames.known(), "readback, commanded");
    AnalysisOptions options;
    EXPECT_THROW(applyAnalysisOption(options, "combination.convention=2sigma"), std::invalid_argument);
    EXPECT_THROW(applyAnalysisOption(options, "hsfe.reference=encoder"), std::invalid_argument);
}

} // namespace
} // namespace starbench
