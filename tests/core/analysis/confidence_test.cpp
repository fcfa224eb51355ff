#include "core/analysis/confidence.h"

#include <cmath>
#include "support/expect_invalid.h"

#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

struct TabulatedQuantile {
    double probability;
    double dof;
    double value;
};

// Reference quantiles to 10 significant digits, computed independently by bisection on
// the closed-form chi-square CDF for integer dof (they agree with printed tables to the
// tables' 4-5 digits).
const std::vector<TabulatedQuantile> kTable{
    {0.005, 1.0, 3.927042222e-05},
    {0.025, 1.0, 9.820691171e-04},
    {0.95, 1.0, 3.841458821},
    {0.975, 1.0, 5.023886187},
    {0.995, 1.0, 7.879438577},
    {0.025, 3.0, 0.2157952826},
    {0.975, 3.0, 9.348403604},
    {0.05, 5.0, 1.145476226},
    {0.5, 5.0, 4.351460191},
    {0.025, 10.0, 3.246972780},
    {0.975, 10.0, 20.48317735},
    {0.025, 100.0, 74.22192747},
    {0.975, 100.0, 129.5611972},
    {0.5, 1000.0, 999.3334124},
    {0.975, 1000.0, 1089.530913},
    // Fractional and large dof, from mpmath's regularised incomplete gamma (30 digits).
    {0.025, 1.5, 0.01311302116},
    {0.975, 1.5, 6.275807973},
    {0.5, 7.5, 6.844905470},
    {0.975, 7.5, 16.77828611},
    {0.025, 49900.0, 49282.72155},
    {0.975, 49900.0, 50521.06705},
};

TEST(ChiSquareQuantile, matchesTabulatedValues)
{
    for (const auto &row : kTable) {
        const double q = chiSquareQuantile(row.probability, row.dof);
        EXPECT_NEAR(q / row.value, 1.0, 1e-6) << "p " << row.probability << ", dof " << row.dof;
    }
}

TEST(ChiSquareQuantile, matchesTheClosedFormForTwoDegreesOfFreedom)
{
    for (double p : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999}) {
        const double exact = -2.0 * std::log1p(-p);
        EXPECT_NEAR(chiSquareQuantile(p, 2.0) / exact, 1.0, 1e-9) << "p " << p;
    }
}

TEST(ChiSquareQuantile, increasesWithProbabilityForFractionalDof)
{
    double previous = 0.0;
    for (double p = 0.01; p < 1.0; p += 0.07) {
        const double q = chiSquareQuantile(p, 7.5);
        EXPECT_GT(q, previous);
        previous = q;
    }
}

TEST(SigmaConfidenceInterval, bracketsSigmaAndNarrowsWithDof)
{
    const ConfidenceInterval few = sigmaConfidenceInterval(2.0, 9.0);
    const ConfidenceInterval many = sigmaConfidenceInterval(2.0, 9000.0);
    EXPECT_LT(few.lower, 2.0);
    EXPECT_GT(few.upper, 2.0);
    EXPECT_LT(few.lower, many.lower);
    EXPECT_GT(few.upper, many.upper);
    EXPECT_DOUBLE_EQ(few.level, 0.95);
    // dof 9: sqrt(9 / 19.0228) = 0.6878, sqrt(9 / 2.7004) = 1.8256.
    EXPECT_NEAR(few.lower, 2.0 * 0.68784, 2e-4);
    EXPECT_NEAR(few.upper, 2.0 * 1.82562, 2e-4);
}

TEST(SigmaConfidenceInterval, coversTheTrueSigmaAtItsLevel)
{
    // 2000 repeated experiments of 20 normal samples: about 95 % of the intervals hold
    // the true sigma (binomial standard error 0.5 %).
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 3.0);
    int covered = 0;
    constexpr int kTrials = 2000;
    for (int t = 0; t < kTrials; ++t) {
        std::vector<double> x(20);
        double mean = 0.0;
        for (double &v : x) {
            v = noise(rng);
            mean += v / 20.0;
        }
        double sum_sq = 0.0;
        for (double v : x)
            sum_sq += (v - mean) * (v - mean);
        const ConfidenceInterval ci = sigmaConfidenceInterval(std::sqrt(sum_sq / 19.0), 19.0);
        if (ci.lower <= 3.0 && 3.0 <= ci.upper)
            ++covered;
    }
    EXPECT_NEAR(static_cast<double>(covered) / kTrials, 0.95, 0.02);
}

using testing_support::expectInvalid;

TEST(SigmaConfidenceInterval, rejectsBadInputNamingTheProblem)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectInvalid([] { sigmaConfidenceInterval(1.0, 0.5); }, "degrees of freedom");
    expectInvalid([&] { sigmaConfidenceInterval(1.0, nan); }, "degrees of freedom");
    expectInvalid([&] { sigmaConfidenceInterval(nan, 10.0); }, "sigma");
    expectInvalid([] { sigmaConfidenceInterval(-1.0, 10.0); }, "sigma");
    expectInvalid([] { sigmaConfidenceInterval(1.0, 10.0, 1.0); }, "level");
    expectInvalid([] { chiSquareQuantile(0.0, 3.0); }, "probability");
    expectInvalid([] { chiSquareQuantile(0.5, 0.0); }, "degrees of freedom");
}

} // namespace
} // namespace starbench
