#pragma once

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

} // namespace starbench
