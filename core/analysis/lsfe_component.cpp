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

    const auto n = static_cast<double>(out.theta_arcsec.size());
    const auto coefficients = static_cast<double>(surface.coefficientCount());
    out.sigma_arcsec = sigmaConfidenceInterval(sigma_arcsec, n - 1.0, confidence_level);
    out.t_arcsec = sigmaConfidenceInterval(t_arcsec, n - coefficients, confidence_level);
    out.lsfe_arcsec = sigmaConfidenceInterval(lsfe_arcsec, n - 1.0, confidence_level);
    return out;
}

} // namespace starbench
