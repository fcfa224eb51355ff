#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace starbench {
namespace {

CampaignResult resultWithLadder()
{
    CampaignResult r;
    r.procedure = "sensitivity";
    SensitivityResult s;
    s.positions = 3;
    s.pixel_angle_arcsec = 35.0;
    s.limiting_magnitude = 7.4;
    for (double m : {6.0, 6.5, 7.0, 7.5}) {
        SensitivityAtMagnitude rung;
        rung.magnitude = m;
        rung.trials = rung.detected = 60;
        rung.nea_x_px = rung.nea_y_px = 0.01 * (m - 5.0);
        rung.nea_x_arcsec = 35.0 * rung.nea_x_px;
        rung.nea_y_arcsec = 35.0 * rung.nea_y_px;
        s.magnitudes.push_back(rung);
    }
    r.sensitivity = s;
    return r;
}

const ResultFigure *figure(const std::vector<ResultFigure> &figures, const std::string &quantity)
{
    const auto it = std::find_if(figures.begin(), figures.end(), [&](const ResultFigure &f) { return f.quantity == quantity; });
    return it == figures.end() ? nullptr : &*it;
}

TEST(SensitivityLimits, theLimitingMagnitudeAndEachRungsNeaAreFiguresWithTheirTerms)
{
    const std::vector<ResultFigure> figures = resultFigures(resultWithLadder());
    const ResultFigure *limit = figure(figures, "sensitivity.limiting_magnitude");
    ASSERT_NE(limit, nullptr);
    EXPECT_DOUBLE_EQ(limit->value_arcsec, 7.4);
    EXPECT_STREQ(limit->unit, "mag");
    EXPECT_TRUE(limit->at_least);
    EXPECT_EQ(limit->ecss_term, "sensitivity (limiting magnitude)");
    const ResultFigure *nea = figure(figures, "sensitivity.nea.x@6.5mag");
    ASSERT_NE(nea, nullptr);
    EXPECT_NEAR(nea->value_arcsec, 35.0 * 0.015, 1e-12);
    EXPECT_EQ(nea->level, SigmaLevel::One);
    EXPECT_EQ(nea->ecss_term, "noise equivalent angle (NEA)");
    EXPECT_NE(figure(figures, "sensitivity.nea.y@7mag"), nullptr);
}

TEST(SensitivityLimits, aLimitingMagnitudePassesWhenAtLeastAsFaintAndAnNeaLimitIsAtThreeSigma)
{
    const CampaignResult r = resultWithLadder();
    const std::vector<SpecificationCheck> checks = checkSpecification(
        r, {{"sensitivity.limiting_magnitude", 7.0}, {"sensitivity.nea.x@7mag", 2.0}, {"sensitivity.nea.y@6mag", 1.0}});
    ASSERT_EQ(checks.size(), 3u);
    for (const SpecificationCheck &c : checks) {
        if (c.quantity == "sensitivity.limiting_magnitude") {
            EXPECT_TRUE(c.pass);  // 7.4 is fainter than 7
            EXPECT_TRUE(c.at_least);
        } else if (c.quantity == "sensitivity.nea.x@7mag") {
            EXPECT_NEAR(c.value_arcsec, 3.0 * 0.7, 1e-12);  // 3 x 0.02 px x 35"
            EXPECT_FALSE(c.pass);
        } else {
            EXPECT_NEAR(c.value_arcsec, 3.0 * 0.35, 1e-12);
            EXPECT_FALSE(c.pass);
        }
    }
    const std::vector<SpecificationCheck> fainter = checkSpecification(r, {{"sensitivity.limiting_magnitude", 7.5}});
    ASSERT_EQ(fainter.size(), 1u);
    EXPECT_FALSE(fainter[0].pass);

    // The stored result keeps the check's direction and unit.
    CampaignResult with_checks = r;
    with_checks.checks = fainter;
    const StoredResult stored = storedResultFromJson(campaignResultToJson(with_checks, "1", "2026-01-01T00:00:00Z"));
    ASSERT_EQ(stored.checks.size(), 1u);
    EXPECT_TRUE(stored.checks[0].at_least);
    EXPECT_STREQ(stored.checks[0].unit, "mag");
    const ResultFigure *limit = figure(stored.figures, "sensitivity.limiting_magnitude");
    ASSERT_NE(limit, nullptr);
    EXPECT_TRUE(limit->at_least);
}

TEST(SensitivityLimits, aMisspelledSensitivityQuantityIsRefusedByName)
{
    EXPECT_FALSE(limitRefusal("sensitivity.nea.x@6mag"));
    EXPECT_FALSE(limitRefusal("sensitivity.nea.y@6.25mag"));
    EXPECT_TRUE(limitRefusal("sensitivity.nea.z@6mag"));
    EXPECT_TRUE(limitRefusal("sensitivity.nea.x@6"));
    EXPECT_TRUE(limitRefusal("sensitivity.limit"));
    EXPECT_EQ(quantityLevel("sensitivity.nea.x@6mag", AnalysisOptions{}), SigmaLevel::One);
}

} // namespace
} // namespace starbench
