#include "archive_test_support.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_read.h"

#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using session_testing::sampleHeader;

TEST_F(ArchiveTest, trendAndControlLimitsMatchAHandComputation)
{
    // Twelve units; the twelfth is first analysed at 1.0 and then again at 2.50, which the
    // trend takes (a session's latest analysis).
    const std::vector<double> lsfe_x = {1.00, 1.02, 0.98, 1.01, 0.99, 1.03,
                                        0.97, 1.00, 1.02, 0.98, 1.01, 1.00};
    auto c = connect();
    for (std::size_t i = 0; i < lsfe_x.size(); ++i) {
        SessionHeader h = sampleHeader();
        h.identity.uut_serial = "SN-" + std::to_string(1000 + i);
        h.identity.created_utc =
            "2025-06-" + std::string(i + 1 < 10 ? "0" : "") + std::to_string(i + 1) + "T08:00:00Z";
        const std::string path = recordSession("u" + std::to_string(i) + ".starbench", h, 1, 2, lsfe_x[i]);
        if (i == lsfe_x.size() - 1)
            storage_->open(path, SessionOpenMode::ReadOnly)
                ->addAnalysis(AnalysisRecord{0, "te-single", "{}", resultJson({{"lsfe.x", 2.50}}, false),
                                             "0.9.1", "2025-07-01T00:00:00Z"});
        archive::pushSession(*c, path);
    }
    const archive::Trend t = archive::trend(*c, "lsfe.x");
    ASSERT_EQ(t.points.size(), 12u);
    // By hand: sum 13.51, mean 13.51 / 12; squared deviations sum 2.063691...; / 11; sqrt.
    EXPECT_NEAR(t.mean_arcsec, 1.1258333333333332, 1e-12);
    EXPECT_NEAR(t.sigma_arcsec, 0.4331377763868367, 1e-12);
    EXPECT_NEAR(t.upper_control_arcsec, 2.4252466624938434, 1e-12);
    EXPECT_NEAR(t.lower_control_arcsec, -0.17357999582717687, 1e-12);
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(t.points[i].serial, "SN-" + std::to_string(1000 + i)); // by creation time
        EXPECT_EQ(t.points[i].out_of_control, i == 11);
        ASSERT_TRUE(t.points[i].lower_arcsec && t.points[i].upper_arcsec);
        EXPECT_DOUBLE_EQ(*t.points[i].lower_arcsec, 0.5);
        ASSERT_TRUE(t.points[i].limit_arcsec);
        EXPECT_DOUBLE_EQ(*t.points[i].limit_arcsec, 3.0);
    }
    EXPECT_DOUBLE_EQ(t.points[11].value_arcsec, 2.50);

    // The filters: one unit's history; the sessions whose latest checks failed; a date range.
    archive::SessionFilter one;
    one.serial = "SN-1003";
    const archive::Trend unit = archive::trend(*c, "lsfe.x", one);
    ASSERT_EQ(unit.points.size(), 1u);
    EXPECT_DOUBLE_EQ(unit.points[0].value_arcsec, 1.01);
    EXPECT_FALSE(unit.points[0].out_of_control); // one point has no spread to be out of
    archive::SessionFilter failed;
    failed.passed = false;
    const auto failures = archive::listSessions(*c, failed);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_EQ(failures[0].serial, "SN-1011");
    archive::SessionFilter june;
    june.since_utc = "2025-06-03";
    june.until_utc = "2025-06-05";
    EXPECT_EQ(archive::listSessions(*c, june).size(), 2u);
    EXPECT_EQ(archive::listSessions(*c).size(), 12u);
    EXPECT_TRUE(archive::trend(*c, "no.such").points.empty());
}

} // namespace
} // namespace starbench::archive_testing
