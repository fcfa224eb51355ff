#include "core/analysis/static_temporal_error.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr int kMinSpectrumSamples = 4;

void requireIncreasingTimes(std::span<const double> time_s)
{
    for (std::size_t i = 0; i < time_s.size(); ++i) {
        if (!std::isfinite(time_s[i]))
            throw std::invalid_argument("time " + std::to_string(i) + " is not finite");
        if (i > 0 && !(time_s[i] > time_s[i - 1]))
            throw std::invalid_argument("time " + std::to_string(i) + " (" + std::to_string(time_s[i]) +
                                        " s) does not increase on the previous sample");
    }
}

// 1 / median interval, after checking that every interval is close to it.
double uniformSampleRateHz(std::span<const double> time_s, double max_interval_deviation)
{
    std::vector<double> intervals;
    for (std::size_t i = 1; i < time_s.size(); ++i)
        intervals.push_back(time_s[i] - time_s[i - 1]);
    std::vector<double> sorted = intervals;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                     sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        if (std::fabs(intervals[i] - median) > max_interval_deviation * median)
            throw std::invalid_argument("sampling is not uniform: interval " + std::to_string(i) + " is " +
                                        std::to_string(intervals[i]) + " s against a median of " +
                                        std::to_string(median) + " s");
    }
    return 1.0 / median;
}

void requireOptions(const StaticTemporalErrorOptions &options, std::size_t sample_count)
{
    if (options.polynomial_order < 0)
        throw std::invalid_argument("static temporal error: polynomial order must be >= 0, got " +
                                    std::to_string(options.polynomial_order));
    const auto needed = static_cast<std::size_t>(std::max(options.polynomial_order + 2, kMinSpectrumSamples));
    if (sample_count < needed)
        throw std::invalid_argument("static temporal error: " + std::to_string(sample_count) +
                                    " samples cannot support a polynomial of order " +
                                    std::to_string(options.polynomial_order) + " and a spectrum (need " +
                                    std::to_string(needed) + ")");
    if (!(options.confidence_level > 0.0 && options.confidence_level < 1.0))
        throw std::invalid_argument("static temporal error: confidence level must lie in (0, 1), got " +
                                    std::to_string(options.confidence_level));
    if (!std::isfinite(options.max_interval_deviation) || !(options.max_interval_deviation >= 0.0))
        throw std::invalid_argument("static temporal error: max interval deviation must be finite and >= 0");
}

StaticAxisTemporalError analyseAxis(std::span<const double> time_s, const std::vector<double> &error_arcsec,
                                    const StaticTemporalErrorOptions &options, double sample_rate_hz,
                                    double dof)
{
    StaticAxisTemporalError axis;
    PolynomialFit fit = fitPolynomial(time_s, error_arcsec, options.polynomial_order);
    axis.trend_coefficients = std::move(fit.coefficients);
    axis.residual_arcsec = std::move(fit.residuals);
    double sum_sq = 0.0;
    for (double r : axis.residual_arcsec)
        sum_sq += r * r;
    axis.sigma_arcsec = std::sqrt(sum_sq / dof);
    axis.three_sigma =
        makeErrorFigure(Angle::arcseconds(3.0 * axis.sigma_arcsec), dof, options.confidence_level);
    axis.psd = welchPowerSpectrum(axis.residual_arcsec, sample_rate_hz, options.psd_segment_length);
    axis.allan = overlappingAllanDeviation(axis.residual_arcsec, 1.0 / sample_rate_hz);
    return axis;
}

} // namespace

PolynomialFit fitPolynomial(std::span<const double> time_s, std::span<const double> values, int order)
{
    if (order < 0)
        throw std::invalid_argument("polynomial order must be >= 0, got " + std::to_string(order));
    if (time_s.size() != values.size())
        throw std::invalid_argument("polynomial fit: " + std::to_string(time_s.size()) + " times but " +
                                    std::to_string(values.size()) + " values");
    const auto terms = static_cast<std::size_t>(order) + 1;
    if (values.size() < terms + 1)
        throw std::invalid_argument("polynomial fit: " + std::to_string(values.size()) +
                                    " samples cannot support order " + std::to_string(order) + " (need " +
                                    std::to_string(terms + 1) + ")");
    requireIncreasingTimes(time_s);
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw std::invalid_argument("polynomial fit: value " + std::to_string(i) + " is not finite");

    const double t0 = time_s.front();
    const double span_s = time_s.back() - t0;
    const auto rows = static_cast<Eigen::Index>(values.size());
    const auto cols = static_cast<Eigen::Index>(terms);
    Eigen::MatrixXd design(rows, cols);
    Eigen::VectorXd rhs(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
        const double u = (time_s[static_cast<std::size_t>(i)] - t0) / span_s;
        double power = 1.0;
        for (Eigen::Index k = 0; k < cols; ++k, power *= u)
            design(i, k) = power;
        rhs(i) = values[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd scaled = design.colPivHouseholderQr().solve(rhs);
    const Eigen::VectorXd fitted = design * scaled;

    PolynomialFit fit;
    double span_power = 1.0;
    for (Eigen::Index k = 0; k < cols; ++k, span_power *= span_s)
        fit.coefficients.push_back(scaled(k) / span_power); // c_k(t) = c_k(u) / span^k
    for (Eigen::Index i = 0; i < rows; ++i)
        fit.residuals.push_back(rhs(i) - fitted(i));
    return fit;
}

StaticTemporalError staticTemporalErrorFromErrors(std::span<const double> time_s,
                                                  std::span<const AttitudeError> errors,
                                                  const StaticTemporalErrorOptions &options)
{
    if (errors.empty())
        throw std::invalid_argument("static temporal error needs an attitude series, got none");
    if (time_s.size() != errors.size())
        throw std::invalid_argument("static temporal error: " + std::to_string(time_s.size()) +
                                    " times but " + std::to_string(errors.size()) + " attitude samples");
    requireOptions(options, errors.size());
    requireIncreasingTimes(time_s);
    std::vector<double> x_arcsec, y_arcsec, z_arcsec;
    for (std::size_t i = 0; i < errors.size(); ++i) {
        const AttitudeError &e = errors[i];
        if (!std::isfinite(e.x.inRadians()) || !std::isfinite(e.y.inRadians()) ||
            !std::isfinite(e.z.inRadians()))
            throw std::invalid_argument("static temporal error: attitude sample " + std::to_string(i) +
                                        " is not finite");
        x_arcsec.push_back(e.x.inArcseconds());
        y_arcsec.push_back(e.y.inArcseconds());
        z_arcsec.push_back(e.z.inArcseconds());
    }

    StaticTemporalError result;
    result.time_s.assign(time_s.begin(), time_s.end());
    result.errors.assign(errors.begin(), errors.end());
    result.sample_count = static_cast<int>(errors.size());
    result.polynomial_order = options.polynomial_order;
    result.degrees_of_freedom = static_cast<double>(errors.size()) - (options.polynomial_order + 1.0);
    result.sample_rate_hz = uniformSampleRateHz(time_s, options.max_interval_deviation);
    result.x = analyseAxis(time_s, x_arcsec, options, result.sample_rate_hz, result.degrees_of_freedom);
    result.y = analyseAxis(time_s, y_arcsec, options, result.sample_rate_hz, result.degrees_of_freedom);
    result.z = analyseAxis(time_s, z_arcsec, options, result.sample_rate_hz, result.degrees_of_freedom);
    return result;
}

StaticTemporalError staticTemporalErrorFromAttitudes(std::span<const double> time_s,
                                                     std::span<const Eigen::Quaterniond> attitudes,
                                                     const StaticTemporalErrorOptions &options)
{
    if (attitudes.empty())
        throw std::invalid_argument("static temporal error needs an attitude series, got none");
    if (time_s.size() != attitudes.size())
        throw std::invalid_argument("static temporal error: " + std::to_string(time_s.size()) +
                                    " times but " + std::to_string(attitudes.size()) + " attitudes");
    requireOptions(options, attitudes.size()); // before the mean, so order errors read as such
    const AttitudeErrorSeries series = attitudeErrorsAboutMean(attitudes);
    StaticTemporalError result = staticTemporalErrorFromErrors(time_s, series.errors, options);
    result.mean_attitude = series.mean;
    return result;
}

void toBoresightAxes(StaticTemporalError &result)
{
    std::swap(result.x, result.y);
}

} // namespace starbench
