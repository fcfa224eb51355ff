#include "core/analysis/surface_fit.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace starbench {
namespace {

// A full cubic in (u, v) with every one of its ten terms present, in arcsec over
// table angles in radians (about +-0.16 rad), offset from zero on purpose.
double cubic(double u, double v)
{
    return 1.7 - 40.0 * u + 25.0 * v + 300.0 * u * u - 120.0 * u * v + 80.0 * v * v + 900.0 * u * u * u
           - 450.0 * u * u * v + 700.0 * u * v * v - 1100.0 * v * v * v;
}

struct Samples {
    std::vector<double> u, v;
};

Samples uniformSamples(int n, unsigned seed, double u_lo = -0.16, double u_hi = 0.15)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> du(u_lo, u_hi);
    std::uniform_real_distribution<double> dv(-0.12, 0.17);
    Samples s;
    for (int i = 0; i < n; ++i) {
        s.u.push_back(du(rng));
        s.v.push_back(dv(rng));
    }
    return s;
}

TEST(SurfaceFit, reproducesAnExactCubicToRoundoff)
{
    const Samples s = uniformSamples(500, 11);
    std::vector<double> z;
    for (std::size_t i = 0; i < s.u.size(); ++i)
        z.push_back(cubic(s.u[i], s.v[i]));
    const PolynomialSurfaceDesign design(s.u, s.v, 3);
    EXPECT_EQ(design.coefficientCount(), 10);
    const SurfaceFit fit = design.fit(z);
    double worst = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i)
        worst = std::max(worst, std::fabs(fit.residuals[i]));
    EXPECT_LT(worst, 1e-9);
    // Off the sample positions too: the surface is the cubic, not just close at the data.
    EXPECT_NEAR(design.evaluate(fit, 0.1, -0.05), cubic(0.1, -0.05), 1e-9);
    EXPECT_NEAR(design.evaluate(fit, -0.15, 0.16), cubic(-0.15, 0.16), 1e-9);
}

TEST(SurfaceFit, reportsASaneConditionNumberForScaledVariables)
{
    // Raw monomials of table angles in radians span 1 .. 1e-3 and would give a
    // condition number near 1e4; centring and scaling keeps it small and unit-free.
    const Samples s = uniformSamples(5000, 12);
    const PolynomialSurfaceDesign design(s.u, s.v, 3);
    EXPECT_GE(design.conditionNumber(), 1.0);
    EXPECT_LT(design.conditionNumber(), 50.0);
    // The same grid in arcseconds gives the same condition number.
    std::vector<double> u_arcsec, v_arcsec;
    for (std::size_t i = 0; i < s.u.size(); ++i) {
        u_arcsec.push_back(s.u[i] * 206264.8);
        v_arcsec.push_back(s.v[i] * 206264.8);
    }
    EXPECT_NEAR(PolynomialSurfaceDesign(u_arcsec, v_arcsec, 3).conditionNumber(), design.conditionNumber(),
                1e-6 * design.conditionNumber());
}

TEST(SurfaceFit, lowerOrderLeavesTheCubicTermsInTheResiduals)
{
    const Samples s = uniformSamples(400, 13);
    std::vector<double> z;
    for (std::size_t i = 0; i < s.u.size(); ++i)
        z.push_back(cubic(s.u[i], s.v[i]));
    const PolynomialSurfaceDesign quadratic(s.u, s.v, 2);
    EXPECT_EQ(quadratic.coefficientCount(), 6);
    const SurfaceFit fit = quadratic.fit(z);
    double ss = 0.0;
    for (double r : fit.residuals)
        ss += r * r;
    EXPECT_GT(std::sqrt(ss / static_cast<double>(z.size())), 0.1);
}

TEST(SurfaceFit, rejectsFewerPositionsThanCoefficients)
{
    const Samples s = uniformSamples(9, 14);
    try {
        PolynomialSurfaceDesign design(s.u, s.v, 3);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("10 coefficients"), std::string::npos) << e.what();
    }
}

TEST(SurfaceFit, rejectsPositionsOnALine)
{
    std::vector<double> u, v;
    for (int i = 0; i < 100; ++i) {
        u.push_back(-0.1 + 0.002 * i);
        v.push_back(0.5 * u.back() + 0.01);
    }
    try {
        PolynomialSurfaceDesign design(u, v, 3);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
    }
    const std::vector<double> same(100, 0.02);
    EXPECT_THROW(PolynomialSurfaceDesign(u, same, 3), std::invalid_argument);
}

TEST(SurfaceFit, rejectsNonFiniteInput)
{
    Samples s = uniformSamples(50, 15);
    const PolynomialSurfaceDesign design(s.u, s.v, 3);
    std::vector<double> z(50, 1.0);
    z[17] = std::numeric_limits<double>::quiet_NaN();
    try {
        (void)design.fit(z);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("position 17"), std::string::npos) << e.what();
    }
    s.v[3] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(PolynomialSurfaceDesign(s.u, s.v, 3), std::invalid_argument);
    EXPECT_THROW((void)design.fit(std::vector<double>(49, 0.0)), std::invalid_argument);
    EXPECT_THROW(PolynomialSurfaceDesign(s.u, s.v, -1), std::invalid_argument);
}

} // namespace
} // namespace starbench
