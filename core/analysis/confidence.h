#pragma once

#include <cstddef>

namespace starbench {

// A two-sided confidence interval of an estimate, in the estimate's unit.
struct ConfidenceInterval {
    double lower = 0.0;
    double upper = 0.0;
    double level = 0.95;
};

// Interval of a standard deviation estimated with `degrees_of_freedom` (chi-square based):
// [sigma * sqrt(dof / chi2_{(1+level)/2}), sigma * sqrt(dof / chi2_{(1-level)/2})].
// Assumes the samples behind sigma are independent and normal, so that
// dof * s^2 / sigma^2 follows chi-square(dof). Throws std::invalid_argument for a
// non-finite or negative sigma, dof < 1 or non-finite, or a level outside (0, 1).
ConfidenceInterval sigmaConfidenceInterval(double sigma, double degrees_of_freedom, double level = 0.95);

// Quantile of the chi-square distribution (accurate to 1e-6 relative for dof >= 1):
// the x with P(chi2(dof) <= x) = probability. Inverts the regularised lower incomplete
// gamma function by safeguarded Newton steps inside a bracketing interval. Throws
// std::invalid_argument for a probability outside (0, 1), or dof < 1 or non-finite.
double chiSquareQuantile(double probability, double degrees_of_freedom);

// Quantile of the standard normal distribution (Newton steps on the erfc-based CDF,
// accurate to 1e-10). Throws std::invalid_argument for a probability outside (0, 1).
double normalQuantile(double probability);

// Quantile of Student's t distribution with `degrees_of_freedom` (>= 1): the
// Cornish-Fisher expansion in 1/dof about the normal quantile (Abramowitz & Stegun
// 26.7.5), accurate to 1e-4 relative for dof >= 5 and to 1 % for dof >= 2. Throws
// std::invalid_argument as normalQuantile, or for dof < 1 or non-finite.
double studentTQuantile(double probability, double degrees_of_freedom);

// The chi-square-equivalent degrees of freedom of a standard deviation s whose square
// has the estimated variance `variance_of_square`: nu = 2 s^4 / Var(s^2), the dof a
// normal-theory s^2 of the same relative spread would have, so that
// sigmaConfidenceInterval(s, nu) is the interval of that spread and the
// Welch-Satterthwaite combination treats the figure like any other. Clamped to
// [1, 1e12] (1e12: no spread seen). Throws std::invalid_argument for a negative or
// non-finite input.
double equivalentDegreesOfFreedom(double sigma, double variance_of_square);

// Var(S) of a statistic S = sum(psi_i) / (n - 1) from its influence values psi_i,
// estimated as n / (n - 1)^2 * sum (psi_i - mean psi)^2 / (n - fitted), where `fitted` is
// the number of parameters estimated before the psi_i were formed (1 for a mean, the
// surface's coefficients for residuals). This is the fourth-moment (kurtosis-aware)
// variance of a variance-like statistic, exact to first order whatever the
// distribution of the values. Throws std::invalid_argument when n <= fitted.
double varianceFromInfluence(const double *psi, std::size_t n, double fitted);

} // namespace starbench
