#include "core/analysis/confidence.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace starbench {

namespace {

constexpr int kMaxIterations = 500;

// Both gamma expansions need O(sqrt(a)) terms near x = a, so the cap grows with a.
int termLimit(double a)
{
    return 1000 + static_cast<int>(50.0 * std::sqrt(a));
}
constexpr double kEpsilon = 1e-15;

// Regularised lower incomplete gamma P(a, x) by its power series; converges fast for
// x < a + 1.
double lowerGammaSeries(double a, double x)
{
    double term = 1.0 / a;
    double sum = term;
    const int limit = termLimit(a);
    for (int n = 1; n < limit; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::fabs(term) < std::fabs(sum) * kEpsilon)
            break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularised upper incomplete gamma Q(a, x) by its continued fraction (modified Lentz);
// converges fast for x >= a + 1.
double upperGammaContinuedFraction(double a, double x)
{
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0 / tiny;
    double d = 1.0 / b;
    double h = d;
    const int limit = termLimit(a);
    for (int i = 1; i < limit; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::fabs(d) < tiny)
            d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1.0) < kEpsilon)
            break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// P(chi2(dof) <= x) when `upper_tail` is false, P(chi2(dof) > x) when it is true; each
// tail is computed directly so that probabilities near 1 keep their precision.
double chiSquareTail(double x, double dof, bool upper_tail)
{
    if (x <= 0.0)
        return upper_tail ? 1.0 : 0.0;
    const double a = 0.5 * dof;
    const double half_x = 0.5 * x;
    if (half_x < a + 1.0) {
        const double lower = lowerGammaSeries(a, half_x);
        return upper_tail ? 1.0 - lower : lower;
    }
    const double upper = upperGammaContinuedFraction(a, half_x);
    return upper_tail ? upper : 1.0 - upper;
}

double chiSquareDensity(double x, double dof)
{
    const double a = 0.5 * dof;
    return std::exp((a - 1.0) * std::log(x) - 0.5 * x - a * std::log(2.0) - std::lgamma(a));
}

double wilsonHilfertyQuantile(double probability, double dof)
{
    const double h = 2.0 / (9.0 * dof);
    const double cube_root = 1.0 - h + normalQuantile(probability) * std::sqrt(h);
    return dof * std::pow(std::max(cube_root, 1e-6), 3.0);
}

void requireDof(double degrees_of_freedom, const char *where)
{
    if (!std::isfinite(degrees_of_freedom) || degrees_of_freedom < 1.0) {
        throw std::invalid_argument(std::string(where) +
                                    ": degrees of freedom must be finite and >= 1, got " +
                                    std::to_string(degrees_of_freedom));
    }
}

} // namespace

double normalQuantile(double probability)
{
    if (!(probability > 0.0 && probability < 1.0))
        throw std::invalid_argument("normalQuantile: probability must lie in (0, 1), got " +
                                    std::to_string(probability));
    double z = 0.0;
    for (int i = 0; i < 100; ++i) {
        const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
        const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
        const double step = std::clamp((cdf - probability) / std::max(pdf, 1e-300), -1.0, 1.0);
        z -= step;
        if (std::fabs(step) < 1e-12)
            break;
    }
    return z;
}

double studentTQuantile(double probability, double degrees_of_freedom)
{
    requireDof(degrees_of_freedom, "studentTQuantile");
    const double z = normalQuantile(probability);
    const double n = degrees_of_freedom;
    const double z2 = z * z;
    const double g1 = (z2 + 1.0) * z / 4.0;
    const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
    const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
    const double g4 = ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
    return z + g1 / n + g2 / (n * n) + g3 / (n * n * n) + g4 / (n * n * n * n);
}

double equivalentDegreesOfFreedom(double sigma, double variance_of_square)
{
    if (!std::isfinite(sigma) || sigma < 0.0 || !std::isfinite(variance_of_square) || variance_of_square < 0.0)
        throw std::invalid_argument("equivalentDegreesOfFreedom: sigma and the variance must be finite and >= 0");
    constexpr double kNoSpread = 1e12;
    const double s2 = sigma * sigma;
    if (variance_of_square <= 0.0)
        return s2 > 0.0 ? kNoSpread : 1.0;
    return std::clamp(2.0 * s2 * s2 / variance_of_square, 1.0, kNoSpread);
}

double varianceFromInfluence(const double *psi, std::size_t n, double fitted)
{
    const auto count = static_cast<double>(n);
    if (!(count > fitted) || n < 2)
        throw std::invalid_argument("varianceFromInfluence: " + std::to_string(n) + " values leave no degrees of "
                                    "freedom after " + std::to_string(fitted) + " fitted parameters");
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        mean += psi[i] / count;
    double sum_sq = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        sum_sq += (psi[i] - mean) * (psi[i] - mean);
    return count / ((count - 1.0) * (count - 1.0)) * sum_sq / (count - fitted);
}

double chiSquareQuantile(double probability, double degrees_of_freedom)
{
    requireDof(degrees_of_freedom, "chiSquareQuantile");
    if (!(probability > 0.0 && probability < 1.0)) {
        throw std::invalid_argument("chiSquareQuantile: probability must lie in (0, 1), got " +
                                    std::to_string(probability));
    }
    // Solve on the smaller tail: target is that tail's probability.
    const bool upper_tail = probability > 0.5;
    const double target = upper_tail ? 1.0 - probability : probability;
    // residual(x) increases with x in both cases.
    auto residual = [&](double x) {
        const double tail = chiSquareTail(x, degrees_of_freedom, upper_tail);
        return upper_tail ? target - tail : tail - target;
    };

    // Bracket the root: the CDF is 0 at x = 0; grow the upper end until it passes.
    double low = 0.0;
    double high = degrees_of_freedom + 10.0 * std::sqrt(2.0 * degrees_of_freedom) + 10.0;
    while (residual(high) < 0.0) {
        low = high;
        high *= 2.0;
    }

    // Wilson-Hilferty start (good for large dof), then Newton steps that fall back to
    // bisection whenever they would leave the bracket (needed for small dof).
    double x = 0.5 * (low + high);
    const double guess = wilsonHilfertyQuantile(probability, degrees_of_freedom);
    if (guess > low && guess < high)
        x = guess;

    for (int i = 0; i < kMaxIterations; ++i) {
        const double r = residual(x);
        if (r == 0.0)
            return x;
        if (r < 0.0)
            low = x;
        else
            high = x;
        const double slope = chiSquareDensity(x, degrees_of_freedom);
        double next = x - r / slope;
        if (!(next > low && next < high) || !std::isfinite(next))
            next = 0.5 * (low + high);
        if (std::fabs(next - x) <= 1e-14 * std::max(x, 1e-300))
            return next;
        if (high - low <= 1e-14 * high)
            return 0.5 * (low + high);
        x = next;
    }
    return x;
}

ConfidenceInterval sigmaConfidenceInterval(double sigma, double degrees_of_freedom, double level)
{
    if (!std::isfinite(sigma) || sigma < 0.0) {
        throw std::invalid_argument("sigmaConfidenceInterval: sigma must be finite and >= 0, got " +
                                    std::to_string(sigma));
    }
    requireDof(degrees_of_freedom, "sigmaConfidenceInterval");
    if (!(level > 0.0 && level < 1.0)) {
        throw std::invalid_argument("sigmaConfidenceInterval: level must lie in (0, 1), got " +
                                    std::to_string(level));
    }
    const double chi2_high = chiSquareQuantile(0.5 * (1.0 + level), degrees_of_freedom);
    const double chi2_low = chiSquareQuantile(0.5 * (1.0 - level), degrees_of_freedom);
    ConfidenceInterval interval;
    interval.lower = sigma * std::sqrt(degrees_of_freedom / chi2_high);
    interval.upper = sigma * std::sqrt(degrees_of_freedom / chi2_low);
    interval.level = level;
    return interval;
}

} // namespace starbench
