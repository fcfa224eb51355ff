#include "core/analysis/lsfe_component.h"

#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

double mean(const std::vector<double> &values)
{
    double sum = 0.0;
    for (double v : values)
        sum += v;
    return sum / static_cast<double>(values.size());
}

// Two-pass sample standard deviation (n - 1).
double sampleStdDev(const std::vector<double> &values)
{
    const double m = mean(values);
    double sum_sq = 0.0;
    for (double v : values)
        sum_sq += (v - m) * (v - m);
    return std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
}

} // namespace

LsfeComponent analyseLsfeComponent(std::vector<double> theta_arcsec, const PolynomialSurfaceDesign &surface,
                                   double confidence_level)
{
    LsfeComponent out;
    SurfaceFit fit = surface.fit(theta_arcsec);
    out.theta_arcsec = std::move(theta_arcsec);
    out.fitted_arcsec = std::move(fit.fitted);
    out.residual_arcsec = std::move(fit.residuals);
    out.surface_coefficients_arcsec = std::move(fit.coefficients);

    const double sigma_arcsec = sampleStdDev(out.theta_arcsec);
    const double t_arcsec = sampleStdDev(out.residual_arcsec);
    // A least-squares fit with a constant term never leaves more scatter than it was
    // given, so sigma >= T up to rounding; the clamp only absorbs that rounding.
    const double lsfe_arcsec = std::sqrt(std::max(0.0, sigma_arcsec * sigma_arcsec - t_arcsec * t_arcsec));
    out.bias = Angle::arcseconds(mean(out.theta_arcsec));
    out.sigma = Angle::arcseconds(sigma_arcsec);
    out.t = Angle::arcseconds(t_arcsec);
    out.lsfe = Angle::arcseconds(lsfe_arcsec);

    // Intervals from each statistic's influence values (see LsfeComponent).
    const std::size_t n = out.theta_arcsec.size();
    const auto coefficients = static_cast<double>(surface.coefficientCount());
    const double theta_mean = out.bias.inArcseconds();
    std::vector<double> psi_sigma(n), psi_t(n), psi_lsfe(n);
    double fitted_m2 = 0.0, fitted_m4 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = out.theta_arcsec[i] - theta_mean;
        const double r = out.residual_arcsec[i];
        psi_sigma[i] = d * d;
        psi_t[i] = r * r;
        psi_lsfe[i] = d * d - r * r;
        const double f = out.fitted_arcsec[i] - theta_mean;
        fitted_m2 += f * f / static_cast<double>(n);
        fitted_m4 += f * f * f * f / static_cast<double>(n);
    }
    out.surface_kurtosis = fitted_m2 > 0.0 ? fitted_m4 / (fitted_m2 * fitted_m2) : 0.0;
    out.sigma_degrees_of_freedom =
        equivalentDegreesOfFreedom(sigma_arcsec, varianceFromInfluence(psi_sigma.data(), n, 1.0));
    out.t_degrees_of_freedom =
        equivalentDegreesOfFreedom(t_arcsec, varianceFromInfluence(psi_t.data(), n, coefficients));
    out.lsfe_degrees_of_freedom =
        equivalentDegreesOfFreedom(lsfe_arcsec, varianceFromInfluence(psi_lsfe.data(), n, coefficients));
    out.sigma_arcsec = sigmaConfidenceInterval(sigma_arcsec, out.sigma_degrees_of_freedom, confidence_level);
    out.t_arcsec = sigmaConfidenceInterval(t_arcsec, out.t_degrees_of_freedom, confidence_level);
    out.lsfe_arcsec = sigmaConfidenceInterval(lsfe_arcsec, out.lsfe_degrees_of_freedom, confidence_level);
    return out;
}

} // namespace starbench
