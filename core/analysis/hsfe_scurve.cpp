#include "core/analysis/hsfe_scurve.h"

#include <Eigen/Core>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace starbench {

double SCurveFit::evaluate(double phase) const
{
    double value = 0.0;
    for (int k = 1; k <= harmonics; ++k) {
        const double arg = 2.0 * std::numbers::pi * k * phase;
        value += sine_px[static_cast<std::size_t>(k - 1)] * std::sin(arg)
                 + cosine_px[static_cast<std::size_t>(k - 1)] * std::cos(arg);
    }
    return value;
}

SCurveFit fitSCurve(std::span<const double> phase, std::span<const double> residual_px, int harmonics,
                    int curve_points, const char *what)
{
    const std::string name(what);
    if (phase.size() != residual_px.size())
        throw std::invalid_argument("S-curve of " + name + ": " + std::to_string(phase.size())
                                    + " phases but " + std::to_string(residual_px.size()) + " residuals");
    if (harmonics < 1 || harmonics > 2)
        throw std::invalid_argument("S-curve of " + name + ": harmonics must be 1 or 2, got "
                                    + std::to_string(harmonics));
    if (curve_points < 2)
        throw std::invalid_argument("S-curve of " + name + ": the plotted curve needs at least 2 points");
    const auto terms = 2 * harmonics;
    const auto n = static_cast<Eigen::Index>(phase.size());
    if (n < terms + 1)
        throw std::invalid_argument("S-curve of " + name + ": " + std::to_string(n)
                                    + " folded points cannot fit " + std::to_string(terms) + " terms");

    Eigen::MatrixXd design(n, terms);
    for (Eigen::Index i = 0; i < n; ++i)
        for (int k = 1; k <= harmonics; ++k) {
            const double arg = 2.0 * std::numbers::pi * k * phase[static_cast<std::size_t>(i)];
            design(i, 2 * (k - 1)) = std::sin(arg);
            design(i, 2 * (k - 1) + 1) = std::cos(arg);
        }
    // Phases bunched at one value (integer-pixel steps) leave the sine and cosine
    // columns dependent: the data says nothing about the S-curve then.
    const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(design).singularValues();
    if (!(singular(terms - 1) > 1e-6 * singular(0)))
        throw std::invalid_argument("S-curve of " + name
                                    + ": the steps do not sample the sub-pixel phase (choose a step "
                                      "that is not a whole number of pixels)");
    const Eigen::Map<const Eigen::VectorXd> r(residual_px.data(), n);
    const Eigen::VectorXd coefficients = design.householderQr().solve(r);

    SCurveFit fit;
    fit.harmonics = harmonics;
    double model_power = 0.0;
    for (int k = 0; k < harmonics; ++k) {
        const double a = coefficients(2 * k);
        const double b = coefficients(2 * k + 1);
        fit.sine_px.push_back(a);
        fit.cosine_px.push_back(b);
        fit.amplitude_px.push_back(std::hypot(a, b));
        fit.phase_rad.push_back(std::atan2(b, a));
        model_power += 0.5 * (a * a + b * b);  // mean of sin^2 and cos^2 over a period
    }
    fit.model_rms_px = std::sqrt(model_power);
    fit.residual_rms_px = std::sqrt((r - design * coefficients).squaredNorm() / static_cast<double>(n));
    for (int i = 0; i < curve_points; ++i) {
        const double p = static_cast<double>(i) / (curve_points - 1);
        fit.curve_phase.push_back(p);
        fit.curve_px.push_back(fit.evaluate(p));
    }
    return fit;
}

} // namespace starbench
