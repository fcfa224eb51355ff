#include "core/analysis/error_budget.h"
#include "core/geometry/star_geometry.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr double kExact = std::numeric_limits<double>::infinity();
const Angle kTwentyDegrees = Angle::degrees(20.0);

ErrorFigure figure(double three_sigma_arcsec, double dof)
{
    return makeErrorFigure(Angle::arcseconds(three_sigma_arcsec), dof);
}

TEST(ErrorFigure, exactFiguresHaveACollapsedInterval)
{
    const ErrorFigure exact = figure(2.0, kExact);
    EXPECT_DOUBLE_EQ(exact.interval_arcsec.lower, 2.0);
    EXPECT_DOUBLE_EQ(exact.interval_arcsec.upper, 2.0);
    const ErrorFigure measured = figure(2.0, 50.0);
    const ConfidenceInterval expected = sigmaConfidenceInterval(2.0, 50.0);
    EXPECT_DOUBLE_EQ(measured.interval_arcsec.lower, expected.lower);
    EXPECT_DOUBLE_EQ(measured.interval_arcsec.upper, expected.upper);
    EXPECT_THROW(figure(-1.0, 10.0), std::invalid_argument);
    EXPECT_THROW(figure(std::nan(""), 10.0), std::invalid_argument);
    EXPECT_THROW(figure(1.0, 0.5), std::invalid_argument);
}

TEST(ErrorBudget, rootSumSquareUsesTheWelchSatterthwaiteDof)
{
    const ErrorFigure terms[] = {figure(3.0, 10.0), figure(4.0, 20.0)};
    const ErrorFigure rss = rootSumSquare(terms);
    EXPECT_NEAR(rss.three_sigma.inArcseconds(), 5.0, 1e-12);
    // (9 + 16)^2 / (81 / 10 + 256 / 20) = 625 / 20.9.
    EXPECT_NEAR(rss.degrees_of_freedom, 625.0 / 20.9, 1e-9);
    const ConfidenceInterval expected = sigmaConfidenceInterval(5.0, 625.0 / 20.9);
    EXPECT_NEAR(rss.interval_arcsec.lower, expected.lower, 1e-12);
    EXPECT_NEAR(rss.interval_arcsec.upper, expected.upper, 1e-12);
    // Two equal terms pool their dof; an exact term adds no uncertainty.
    const ErrorFigure equal[] = {figure(1.0, 30.0), figure(1.0, 30.0)};
    EXPECT_NEAR(rootSumSquare(equal).degrees_of_freedom, 60.0, 1e-9);
    const ErrorFigure with_exact[] = {figure(3.0, kExact), figure(4.0, 20.0)};
    EXPECT_NEAR(rootSumSquare(with_exact).degrees_of_freedom, 625.0 / 12.8, 1e-9);
    const ErrorFigure all_exact[] = {figure(3.0, kExact), figure(4.0, kExact)};
    EXPECT_DOUBLE_EQ(rootSumSquare(all_exact).interval_arcsec.upper, 5.0);
}

TEST(ErrorBudget, rootSumSquareIntervalCoversTheTrueCombinationAtItsLevel)
{
    // Two measured terms: true 3 sigma 1" (dof 8) and 2" (dof 25). Draw their estimates
    // as sigma^2 chi2(dof) / dof, combine, and count how often the interval holds sqrt(5).
    std::mt19937_64 rng(8);
    std::chi_squared_distribution<double> chi_a(8.0);
    std::chi_squared_distribution<double> chi_b(25.0);
    int covered = 0;
    constexpr int kTrials = 4000;
    for (int t = 0; t < kTrials; ++t) {
        const ErrorFigure terms[] = {figure(std::sqrt(1.0 * chi_a(rng) / 8.0), 8.0),
                                     figure(std::sqrt(4.0 * chi_b(rng) / 25.0), 25.0)};
        const ErrorFigure rss = rootSumSquare(terms);
        covered +=
            (rss.interval_arcsec.lower <= std::sqrt(5.0) && std::sqrt(5.0) <= rss.interval_arcsec.upper) ? 1
                                                                                                         : 0;
    }
    // Welch-Satterthwaite is an approximation, and the effective dof is itself estimated:
    // coverage within a few percent of the nominal 95 %.
    EXPECT_NEAR(covered / static_cast<double>(kTrials), 0.95, 0.03);
}

TEST(ErrorBudget, rejectsFiguresOfMixedLevelsOrNone)
{
    const ErrorFigure mixed[] = {figure(1.0, 10.0), makeErrorFigure(Angle::arcseconds(1.0), 10.0, 0.68)};
    EXPECT_THROW(rootSumSquare(mixed), std::invalid_argument);
    EXPECT_THROW(rootSumSquare(std::span<const ErrorFigure>{}), std::invalid_argument);
    EXPECT_THROW(scaleToStarCount(figure(1.0, 10.0), 0), std::invalid_argument);
}

TEST(ErrorBudget, starCountScalingScalesTheIntervalAndKeepsTheDof)
{
    const ErrorFigure single = figure(2.37, 500.0);
    const ErrorFigure nine = scaleToStarCount(single, 9);
    EXPECT_NEAR(nine.three_sigma.inArcseconds(), 0.79, 1e-12);
    EXPECT_NEAR(nine.interval_arcsec.lower, single.interval_arcsec.lower / 3.0, 1e-12);
    EXPECT_NEAR(nine.interval_arcsec.upper, single.interval_arcsec.upper / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(nine.degrees_of_freedom, 500.0);
}

TEST(StarGeometry, thirteenStarPatternIsSymmetric)
{
    const auto stars = thirteenStarGeometry(kTwentyDegrees);
    ASSERT_EQ(stars.size(), 13u);
    const AxisErrorFigures one{figure(1.0, kExact), figure(1.0, kExact)};
    const GeometricAttitudeError e = attitudeErrorFromGeometry(stars, one);
    EXPECT_NEAR(e.x.three_sigma.inArcseconds(), e.y.three_sigma.inArcseconds(), 1e-12);
    EXPECT_NEAR(e.covariance_arcsec2(0, 1), 0.0, 1e-12);
    EXPECT_NEAR(e.covariance_arcsec2(0, 2), 0.0, 1e-12);
    // Cross-axis error barely above sigma / sqrt(13): the stars are all near the boresight.
    EXPECT_GT(e.x.three_sigma.inArcseconds(), 1.0 / std::sqrt(13.0));
    EXPECT_LT(e.x.three_sigma.inArcseconds(), 1.02 / std::sqrt(13.0));
}

TEST(StarGeometry, rollFromGeometryOfATwentyDegreeFieldMatchesTheFiveToEightRule)
{
    // Averaged over 200 seeded geometries of 13 uniformly spread stars, Z / X is about 7:
    // for stars filling a square of half-width h, roll is sensed by the off-axis distance
    // (rms sqrt(2/3) h = 0.144 rad), so Z / X ~ 1 / 0.144.
    const AxisErrorFigures one{figure(1.0, kExact), figure(1.0, kExact)};
    double ratio_sum = 0.0;
    int inside = 0;
    constexpr int kGeometries = 200;
    for (int seed = 0; seed < kGeometries; ++seed) {
        const auto stars = uniformStarGeometry(13, kTwentyDegrees, static_cast<std::uint64_t>(seed));
        const double ratio = attitudeErrorFromGeometry(stars, one).roll_to_cross_axis_ratio;
        ratio_sum += ratio;
        inside += (ratio >= 5.0 && ratio <= 8.0) ? 1 : 0;
    }
    const double mean_ratio = ratio_sum / kGeometries;
    EXPECT_GT(mean_ratio, 6.5);
    EXPECT_LT(mean_ratio, 8.0);
    // Most single geometries fall inside the rule; a clustered draw can exceed 8.
    EXPECT_GT(inside, kGeometries * 3 / 4);
    // A narrower field senses roll worse: 10 deg roughly doubles the ratio.
    const double narrow =
        attitudeErrorFromGeometry(thirteenStarGeometry(Angle::degrees(10.0)), one).roll_to_cross_axis_ratio;
    const double wide =
        attitudeErrorFromGeometry(thirteenStarGeometry(kTwentyDegrees), one).roll_to_cross_axis_ratio;
    EXPECT_NEAR(narrow / wide, 2.0, 0.05);
}

TEST(ErrorBudget, combinesThePapersTermsWithIntervalsAndTheGeometricRoll)
{
    // The paper's terms, with dof from plausible sample counts: TE 100 x 499, HSFE about
    // 950 route steps, LSFE 5000 positions less a 10-term surface.
    const AxisErrorFigures te{figure(0.528, 49900.0), figure(0.81, 49900.0)};
    const AxisErrorFigures hsfe{figure(0.5984, 954.0), figure(0.6688, 954.0)};
    const AxisErrorFigures lsfe{figure(2.23, 4990.0), figure(2.25, 4990.0)};
    const auto stars = thirteenStarGeometry(kTwentyDegrees);
    const ErrorBudget budget = combineErrorBudget(te, hsfe, lsfe, 9, stars);
    EXPECT_NEAR(budget.single_star.x.three_sigma.inArcseconds(), 2.37, 0.005);
    EXPECT_NEAR(budget.single_star.y.three_sigma.inArcseconds(), 2.48, 0.005);
    EXPECT_LT(budget.single_star.x.interval_arcsec.lower, 2.37);
    EXPECT_GT(budget.single_star.x.interval_arcsec.upper, 2.37);
    EXPECT_GT(budget.single_star.x.degrees_of_freedom, 4990.0); // LSFE dominates
    EXPECT_NEAR(budget.n_star.x.three_sigma.inArcseconds(), 0.79, 0.005);
    EXPECT_NEAR(budget.n_star.y.three_sigma.inArcseconds(), 0.83, 0.005);
    EXPECT_NEAR(budget.roll_rule_low.inArcseconds(), 5.0 * budget.n_star.x.three_sigma.inArcseconds(), 1e-12);
    EXPECT_NEAR(budget.roll_rule_high.inArcseconds(), 8.0 * budget.n_star.y.three_sigma.inArcseconds(),
                1e-12);
    const double z = budget.geometry.z.three_sigma.inArcseconds();
    EXPECT_EQ(budget.geometry_roll_within_rule,
              budget.roll_rule_low.inArcseconds() <= z && z <= budget.roll_rule_high.inArcseconds());
    EXPECT_GT(budget.geometry.z.interval_arcsec.upper, z);
    EXPECT_EQ(budget.geometry.star_directions.size(), 13u);
}

TEST(StarGeometry, rejectsTooFewOrCollinearStarsAndZeroError)
{
    const AxisErrorFigures one{figure(1.0, kExact), figure(1.0, kExact)};
    const AxisErrorFigures zero{figure(0.0, kExact), figure(0.0, kExact)};
    const auto stars = thirteenStarGeometry(kTwentyDegrees);
    EXPECT_THROW(attitudeErrorFromGeometry({stars.data(), 1}, one), std::invalid_argument);
    const std::vector<Eigen::Vector3d> collinear{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
    EXPECT_THROW(attitudeErrorFromGeometry(collinear, one), std::invalid_argument);
    EXPECT_THROW(attitudeErrorFromGeometry(stars, zero), std::invalid_argument);
}

} // namespace
} // namespace starbench
