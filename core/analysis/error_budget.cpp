#include "core/analysis/error_budget.h"

#include "core/geometry/attitude.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

constexpr double kExact = std::numeric_limits<double>::infinity();

// Interval of a figure whose dof came out of a combination (may be infinite: exact).
ErrorFigure figureWithDof(Angle three_sigma, double degrees_of_freedom, double level)
{
    return makeErrorFigure(three_sigma, std::max(1.0, degrees_of_freedom), level);
}

// A figure scaled by a positive factor: value and interval scale, dof stays.
ErrorFigure scaled(const ErrorFigure &figure, double factor)
{
    ErrorFigure out = figure;
    out.three_sigma = figure.three_sigma * factor;
    out.interval_arcsec.lower = figure.interval_arcsec.lower * factor;
    out.interval_arcsec.upper = figure.interval_arcsec.upper * factor;
    return out;
}

} // namespace

Angle rootSumSquare(std::initializer_list<Angle> terms)
{
    double sum_sq_rad2 = 0.0;
    for (Angle term : terms)
        sum_sq_rad2 += term.inRadians() * term.inRadians();
    return Angle::radians(std::sqrt(sum_sq_rad2));
}

Angle scaleToStarCount(Angle single_star_error, int star_count)
{
    if (star_count < 1)
        throw std::invalid_argument("star count must be at least 1, got " + std::to_string(star_count));
    return single_star_error / std::sqrt(static_cast<double>(star_count));
}

AxisErrors scaleToStarCount(AxisErrors single_star_error, int star_count)
{
    return {scaleToStarCount(single_star_error.x, star_count),
            scaleToStarCount(single_star_error.y, star_count)};
}

AxisErrors combineSingleStar(AxisErrors temporal, AxisErrors high_spatial, AxisErrors low_spatial)
{
    return {rootSumSquare({temporal.x, high_spatial.x, low_spatial.x}),
            rootSumSquare({temporal.y, high_spatial.y, low_spatial.y})};
}

ErrorFigure makeErrorFigure(Angle three_sigma, double degrees_of_freedom, double level)
{
    const double value_arcsec = three_sigma.inArcseconds();
    if (!std::isfinite(value_arcsec) || value_arcsec < 0.0)
        throw std::invalid_argument("error figure: 3 sigma must be finite and >= 0, got " +
                                    std::to_string(value_arcsec) + " arcsec");
    ErrorFigure figure;
    figure.three_sigma = three_sigma;
    figure.degrees_of_freedom = degrees_of_freedom;
    if (degrees_of_freedom == kExact) {
        if (!(level > 0.0 && level < 1.0))
            throw std::invalid_argument("error figure: level must lie in (0, 1), got " +
                                        std::to_string(level));
        figure.interval_arcsec = {value_arcsec, value_arcsec, level};
        return figure;
    }
    figure.interval_arcsec = sigmaConfidenceInterval(value_arcsec, degrees_of_freedom, level);
    return figure;
}

ErrorFigure rootSumSquare(std::span<const ErrorFigure> terms)
{
    if (terms.empty())
        throw std::invalid_argument("root sum square needs at least one error figure, got none");
    const double level = terms.front().interval_arcsec.level;
    double sum_sq = 0.0;
    double sum_fourth_over_dof = 0.0;
    double min_dof = kExact;
    for (std::size_t i = 0; i < terms.size(); ++i) {
        if (terms[i].interval_arcsec.level != level)
            throw std::invalid_argument("root sum square: term " + std::to_string(i) + " has level " +
                                        std::to_string(terms[i].interval_arcsec.level) + ", term 0 has " +
                                        std::to_string(level));
        const double s2 = terms[i].three_sigma.inArcseconds() * terms[i].three_sigma.inArcseconds();
        sum_sq += s2;
        if (terms[i].degrees_of_freedom != kExact)
            sum_fourth_over_dof += s2 * s2 / terms[i].degrees_of_freedom;
        min_dof = std::min(min_dof, terms[i].degrees_of_freedom);
    }
    // Welch-Satterthwaite; with every term zero the effective dof is that of the weakest.
    double dof = kExact;
    if (sum_fourth_over_dof > 0.0)
        dof = sum_sq * sum_sq / sum_fourth_over_dof;
    else if (sum_sq == 0.0)
        dof = min_dof;
    return figureWithDof(Angle::arcseconds(std::sqrt(sum_sq)), dof, level);
}

AxisErrorFigures combineSingleStar(const AxisErrorFigures &temporal, const AxisErrorFigures &high_spatial,
                                   const AxisErrorFigures &low_spatial)
{
    const ErrorFigure x_terms[] = {temporal.x, high_spatial.x, low_spatial.x};
    const ErrorFigure y_terms[] = {temporal.y, high_spatial.y, low_spatial.y};
    return {rootSumSquare(x_terms), rootSumSquare(y_terms)};
}

ErrorFigure scaleToStarCount(const ErrorFigure &single_star_error, int star_count)
{
    ErrorFigure out =
        scaled(single_star_error, 1.0 / std::sqrt(static_cast<double>(std::max(star_count, 1))));
    out.three_sigma = scaleToStarCount(single_star_error.three_sigma, star_count); // rejects N < 1
    return out;
}

AxisErrorFigures scaleToStarCount(const AxisErrorFigures &single_star_error, int star_count)
{
    return {scaleToStarCount(single_star_error.x, star_count),
            scaleToStarCount(single_star_error.y, star_count)};
}

GeometricAttitudeError attitudeErrorFromGeometry(std::span<const Eigen::Vector3d> star_directions,
                                                 const AxisErrorFigures &single_star)
{
    // Isotropic per-star error: the mean of the two variances, with the Welch-Satterthwaite
    // dof of that mean.
    const ErrorFigure pair[] = {single_star.x, single_star.y};
    const ErrorFigure rss = rootSumSquare(pair);
    GeometricAttitudeError result;
    result.per_star_three_sigma = scaled(rss, 1.0 / std::sqrt(2.0));
    const Angle sigma = result.per_star_three_sigma.three_sigma;
    if (!(sigma.inArcseconds() > 0.0))
        throw std::invalid_argument("attitude error from geometry: the single-star error must be positive");

    const Eigen::Matrix3d covariance_rad2 = attitudeErrorCovarianceRad2(star_directions, sigma);
    constexpr double kArcsecPerRad = 1.0 / Angle::kRadPerArcsec;
    result.covariance_arcsec2 = covariance_rad2 * kArcsecPerRad * kArcsecPerRad;
    result.star_directions.assign(star_directions.begin(), star_directions.end());
    const double sigma_arcsec = sigma.inArcseconds();
    result.x = scaled(result.per_star_three_sigma, std::sqrt(result.covariance_arcsec2(0, 0)) / sigma_arcsec);
    result.y = scaled(result.per_star_three_sigma, std::sqrt(result.covariance_arcsec2(1, 1)) / sigma_arcsec);
    result.z = scaled(result.per_star_three_sigma, std::sqrt(result.covariance_arcsec2(2, 2)) / sigma_arcsec);
    const double cross_axis_arcsec =
        std::sqrt(0.5 * (result.covariance_arcsec2(0, 0) + result.covariance_arcsec2(1, 1)));
    result.roll_to_cross_axis_ratio = result.z.three_sigma.inArcseconds() / cross_axis_arcsec;
    return result;
}

ErrorBudget combineErrorBudget(const AxisErrorFigures &temporal, const AxisErrorFigures &high_spatial,
                               const AxisErrorFigures &low_spatial, int star_count,
                               std::span<const Eigen::Vector3d> star_directions)
{
    ErrorBudget budget;
    budget.single_star = combineSingleStar(temporal, high_spatial, low_spatial);
    budget.star_count = star_count;
    budget.n_star = scaleToStarCount(budget.single_star, star_count);
    budget.geometry = attitudeErrorFromGeometry(star_directions, budget.single_star);
    budget.roll_rule_low = 5.0 * std::min(budget.n_star.x.three_sigma, budget.n_star.y.three_sigma);
    budget.roll_rule_high = 8.0 * std::max(budget.n_star.x.three_sigma, budget.n_star.y.three_sigma);
    const Angle z = budget.geometry.z.three_sigma;
    budget.geometry_roll_within_rule = budget.roll_rule_low <= z && z <= budget.roll_rule_high;
    return budget;
}

} // namespace starbench
