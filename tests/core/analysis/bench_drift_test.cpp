#include "core/analysis/bench_drift.h"

#include "support/expect_invalid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace starbench {
namespace {

using testing_support::expectInvalid;

DriftVisit visit(double time_s, double x_px, double y_px, double celsius = std::nan(""))
{
    return DriftVisit{time_s, celsius, {x_px, y_px}};
}

TEST(DriftModel, InterpolatesBetweenVisitsAndHoldsBeyondThem)
{
    const DriftModel model({visit(100, 10.0, 5.0), visit(200, 10.4, 4.0), visit(400, 10.0, 4.0)});
    EXPECT_NEAR(model.offsetAt(50).x_px, 0.0, 1e-12);    // before the first: its own value
    EXPECT_NEAR(model.offsetAt(100).x_px, 0.0, 1e-12);
    EXPECT_NEAR(model.offsetAt(150).x_px, 0.2, 1e-12);   // halfway to +0.4
    EXPECT_NEAR(model.offsetAt(150).y_px, -0.5, 1e-12);
    EXPECT_NEAR(model.offsetAt(300).x_px, 0.2, 1e-12);   // halfway back
    EXPECT_NEAR(model.offsetAt(300).y_px, -1.0, 1e-12);
    EXPECT_NEAR(model.offsetAt(1000).x_px, 0.0, 1e-12);  // after the last: held
    EXPECT_NEAR(model.offsetAt(1000).y_px, -1.0, 1e-12);

    const std::vector<double> times{100, 150, 200};
    EXPECT_NEAR(model.meanOffset(times).x_px, 0.2, 1e-12);
    EXPECT_NEAR(model.meanOffset(times).y_px, -0.5, 1e-12);
}

TEST(DriftModel, TheSpanAndTheSlopesOfALinearDriftAreItsOwn)
{
    // 0.3 px per hour in X, -0.05 px per degree in Y while the sensor warms 0.5 degree per hour.
    std::vector<DriftVisit> visits;
    for (int k = 0; k <= 10; ++k) {
        const double t = 360.0 * k;
        const double celsius = 22.0 + 0.5 * t / 3600.0;
        visits.push_back(visit(t, 100.0 + 0.3 * t / 3600.0, 50.0 - 0.05 * (celsius - 22.0), celsius));
    }
    const DriftModel model(visits);
    EXPECT_NEAR(model.x().span_px, 0.3, 1e-12);
    ASSERT_TRUE(model.x().per_hour.estimated);
    EXPECT_NEAR(model.x().per_hour.px_per_unit, 0.3, 1e-12);
    EXPECT_NEAR(model.x().per_hour.standard_error, 0.0, 1e-12);
    ASSERT_TRUE(model.y().per_celsius.estimated);
    EXPECT_NEAR(model.y().per_celsius.px_per_unit, -0.05, 1e-12);
    EXPECT_NEAR(model.y().per_hour.px_per_unit, -0.025, 1e-12);  // the same drift seen against time
}

TEST(DriftModel, ATemperatureThatDoesNotVaryGivesNoCoefficient)
{
    const DriftModel steady({visit(0, 1, 1, 22.0), visit(10, 1.1, 1, 22.0), visit(20, 1.2, 1, 22.0)});
    EXPECT_FALSE(steady.x().per_celsius.estimated);
    EXPECT_TRUE(steady.x().per_hour.estimated);
    const DriftModel unrecorded({visit(0, 1, 1), visit(10, 1.1, 1), visit(20, 1.2, 1)});
    EXPECT_FALSE(unrecorded.x().per_celsius.estimated);
}

TEST(DriftSlope, TheStandardErrorIsTheTextbookOne)
{
    // Residuals +-1 about a slope of 2.
    const std::vector<double> x{0, 1, 2, 3, 4, 5};
    std::vector<double> y;
    for (double v : x)
        y.push_back(2.0 * v + (static_cast<int>(v) % 2 == 0 ? 1.0 : -1.0));
    const DriftSlope s = fitSlope(x, y);
    ASSERT_TRUE(s.estimated);
    // numpy.polyfit(x, y, 1) and sqrt(sum r^2 / (n - 2) / Sxx) give these.
    EXPECT_NEAR(s.px_per_unit, 1.8285714285714283, 1e-12);
    EXPECT_NEAR(s.standard_error, 0.27994168488950605, 1e-12);
    EXPECT_FALSE(fitSlope(std::vector<double>{1, 2}, std::vector<double>{1, 2}).estimated);
}

TEST(DriftCorrelation, IsPearsonsAndZeroForAConstant)
{
    const std::vector<double> a{1, 2, 3, 4};
    EXPECT_NEAR(correlation(a, std::vector<double>{2, 4, 6, 8}), 1.0, 1e-12);
    EXPECT_NEAR(correlation(a, std::vector<double>{8, 6, 4, 2}), -1.0, 1e-12);
    EXPECT_NEAR(correlation(a, std::vector<double>{1, -1, -1, 1}), 0.0, 1e-12);
    EXPECT_EQ(correlation(a, std::vector<double>{3, 3, 3, 3}), 0.0);
    expectInvalid([&] { (void)correlation(a, std::vector<double>{1}); }, "different lengths");
}

TEST(DriftModel, RefusesTooFewOrDisorderedOrNonFiniteVisits)
{
    expectInvalid([] { DriftModel({visit(0, 1, 1)}); }, "at least 2 reference visits");
    expectInvalid([] { DriftModel({visit(10, 1, 1), visit(10, 1, 1)}); }, "visit 1 is not later");
    expectInvalid([] { DriftModel({visit(0, 1, 1), visit(10, std::nan(""), 1)}); }, "visit 1 is not finite");
}

} // namespace
} // namespace starbench
