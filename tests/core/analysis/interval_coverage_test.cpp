// The 95 % intervals of TE, HSFE and LSFE cover their truth 93-97 % of the time: seeded
// Monte Carlo draws through the analyses' own reduction functions (interval_coverage.h).
// The longer sweep is in the benchmark (tests/bench/interval_coverage_bench.cpp).
#include "interval_coverage.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace starbench {
namespace {

void expectCoverage(const char *what, double coverage)
{
    EXPECT_GE(coverage, 0.93) << what;
    EXPECT_LE(coverage, 0.97) << what;
}

TEST(IntervalCoverage, teIntervalCoversTheFieldsMeanSigmaWhenSigmaVariesBetweenPositions)
{
    // sigma_i spread +-30 % over the field: the sampling alone (dof N (K - 1)) would give an
    // interval about a quarter as wide as the spread between positions asks for.
    const coverage::AxisCoverage r = coverage::teCoverage({100, 50, 0.005, 0.0077, 0.3}, 600, 21);
    std::printf("TE, sigma varying +-30 %%: coverage X %.3f Y %.3f over %d draws (sampling-only interval %.3f %.3f)\n",
                r.x(), r.y(), r.draws, r.formerX(), r.formerY());
    expectCoverage("TE X", r.x());
    expectCoverage("TE Y", r.y());
    // The sampling-only interval is far too narrow for a field whose sigma varies.
    EXPECT_LT(r.formerX(), 0.8);
}

TEST(IntervalCoverage, teIntervalStillCoversWhenSigmaIsTheSameEverywhere)
{
    const coverage::AxisCoverage r = coverage::teCoverage({40, 30, 0.005, 0.0077, 0.0}, 600, 22);
    std::printf("TE, one sigma: coverage X %.3f Y %.3f over %d draws\n", r.x(), r.y(), r.draws);
    expectCoverage("TE X", r.x());
    expectCoverage("TE Y", r.y());
}

TEST(IntervalCoverage, hsfeIntervalCoversTheRoutesExpectedRms)
{
    const coverage::AxisCoverage r = coverage::hsfeCoverage({0.02, 0.005}, 400, 23);
    std::printf("HSFE, S-curve 0.02 px + noise 0.005 px: coverage X %.3f Y %.3f over %d draws (pooled-dof interval "
                "%.3f %.3f)\n",
                r.x(), r.y(), r.draws, r.formerX(), r.formerY());
    expectCoverage("HSFE X", r.x());
    expectCoverage("HSFE Y", r.y());
}

TEST(IntervalCoverage, lsfeIntervalsCoverTheFieldsFigureForXYAndTotal)
{
    coverage::LsfeCase c;
    c.positions = 800;
    c.samples = 5;
    c.truth_positions = 60000;
    const coverage::LsfeCoverage r = coverage::lsfeCoverage(c, 500, 24);
    std::printf("LSFE (truth X %.4f Y %.4f total %.4f arcsec): coverage X %.3f Y %.3f total %.3f over %d draws "
                "(chi-square N - 1: %.3f %.3f %.3f)\n",
                r.truth_x, r.truth_y, r.truth_total, r.x(), r.y(), r.total(), r.draws, r.formerX(), r.formerY(),
                r.formerTotal());
    expectCoverage("LSFE X", r.x());
    expectCoverage("LSFE Y", r.y());
    expectCoverage("LSFE total", r.total());
}

} // namespace
} // namespace starbench
