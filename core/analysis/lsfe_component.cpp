#include "core/analysis/lsfe_component.h"
#include "core/analysis/sample_statistics.h"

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

} // namespace

LsfeStatistics lsfeStatistics(std::span<const double> theta_arcsec, const PolynomialSurfaceDesign &surface)
{
    const SurfaceFit fit = surface.fit(theta_arcsec);
    const double sigma = sampleStdDev(theta_arcsec);
    const double t = sampleStdDev(fit.residuals);
    return {sigma * sigma, t * t, sigma * sigma - t * t};
}

LsfeComponent analyseLsfeComponent(std::vector<double> theta_arcsec, const PolynomialSurfaceDesign &surface,
                                   double confidence_level, const LsfeExtraInfluence *extra_influence)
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
    if (extra_influence)
        for (std::size_t i = 0; i < n; ++i) {
            psi_sigma[i] += extra_influence->sigma2[i];
            psi_t[i] += extra_influence->t2[i];
            psi_lsfe[i] += extra_influence->lsfe2[i];
        }
    out.sigma_degrees_of_freedom =
        equivalentDegreesOfFreedom(sigma_arcsec, varianceFromInfluence(psi_sigma.data(), n, 1.0));
    out.t_degrees_of_freedom =
        equivalentDegreesOfFreedom(t_arcsec, varianceFromInfluence(psi_t.data(), n, coefficients));
    // The fitted values also take up (p - 1) / (N - p) of the residual variance (noise, and
    // whatever the surface cannot follow), so E[LSFE^2] = LSFE_field^2 + (p - 1) T^2 / (N - p):
    // the interval is for the field's figure and is centred on the corrected value (the
    // figure itself stays formula 12).
    const double corrected_lsfe2 =
        std::max(0.0, lsfe_arcsec * lsfe_arcsec
                          - (coefficients - 1.0) / (static_cast<double>(n) - coefficients) * t_arcsec * t_arcsec);
    const double corrected_lsfe_arcsec = std::sqrt(corrected_lsfe2);
    out.lsfe_degrees_of_freedom =
        equivalentDegreesOfFreedom(corrected_lsfe_arcsec, varianceFromInfluence(psi_lsfe.data(), n, coefficients));
    out.sigma_arcsec = sigmaConfidenceInterval(sigma_arcsec, out.sigma_degrees_of_freedom, confidence_level);
    out.t_arcsec = sigmaConfidenceInterval(t_arcsec, out.t_degrees_of_freedom, confidence_level);
    out.lsfe_arcsec = sigmaConfidenceInterval(corrected_lsfe_arcsec, out.lsfe_degrees_of_freedom, confidence_level);
    return out;
}

} // namespace starbench
