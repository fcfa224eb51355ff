#include "core/analysis/hsfe.h"

#include "core/analysis/motion_check.h"

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

const char *axisName(RouteAxis axis) { return axis == RouteAxis::X ? "X" : "Y"; }

double along(const CentroidSample &p, RouteAxis axis) { return axis == RouteAxis::X ? p.x_px : p.y_px; }
double across(const CentroidSample &p, RouteAxis axis) { return axis == RouteAxis::X ? p.y_px : p.x_px; }

std::string routeLabel(std::size_t route) { return "HSFE route " + std::to_string(route); }
std::string stepLabel(std::size_t route, std::size_t step)
{
    return routeLabel(route) + ", step " + std::to_string(step);
}

void validateOptions(const HsfeOptions &options)
{
    if (options.trend_order < 0 || options.trend_order > 5)
        throw std::invalid_argument("HSFE: trend order must be in [0, 5], got "
                                    + std::to_string(options.trend_order));
    if (!(options.max_motion_error_px_per_px > 0.0 && options.max_motion_error_px_per_px <= 1.0))
        throw std::invalid_argument("HSFE: max_motion_error_px_per_px must be in (0, 1], got "
                                    + std::to_string(options.max_motion_error_px_per_px));
    if (!(options.confidence_level > 0.0 && options.confidence_level < 1.0))
        throw std::invalid_argument("HSFE: confidence level must be in (0, 1)");
}

// The mean centroid of a step, after checking the step's values.
CentroidSample meanCentroid(const RouteStep &step, std::size_t route, std::size_t index)
{
    if (step.centroids.empty())
        throw std::invalid_argument(stepLabel(route, index) + " has no centroid");
    if (!std::isfinite(step.commanded_px.x_px) || !std::isfinite(step.commanded_px.y_px))
        throw std::invalid_argument(stepLabel(route, index) + ": the commanded position is not finite");
    if (!std::isfinite(step.energy_adu))
        throw std::invalid_argument(stepLabel(route, index) + ": the spot energy is not finite");
    CentroidSample mean;
    for (std::size_t j = 0; j < step.centroids.size(); ++j) {
        const auto &c = step.centroids[j];
        if (!std::isfinite(c.x_px) || !std::isfinite(c.y_px))
            throw std::invalid_argument(stepLabel(route, index) + ", centroid " + std::to_string(j)
                                        + " is not finite");
        mean.x_px += c.x_px;
        mean.y_px += c.y_px;
    }
    mean.x_px /= static_cast<double>(step.centroids.size());
    mean.y_px /= static_cast<double>(step.centroids.size());
    return mean;
}

// Fits and removes a polynomial trend in the position; the position is centred and
// scaled to [-1, 1] so a route near pixel 2000 stays well conditioned.
void removeTrend(HsfeRouteAnalysis &route, int order)
{
    const auto n = static_cast<Eigen::Index>(route.position_px.size());
    const auto [lo, hi] = std::minmax_element(route.position_px.begin(), route.position_px.end());
    const double mid = 0.5 * (*lo + *hi);
    const double half = 0.5 * (*hi - *lo);
    Eigen::MatrixXd design(n, order + 1);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double s = (route.position_px[static_cast<std::size_t>(i)] - mid) / half;
        double power = 1.0;
        for (int k = 0; k <= order; ++k, power *= s)
            design(i, k) = power;
    }
    const Eigen::Map<const Eigen::VectorXd> raw(route.raw_residual_px.data(), n);
    const Eigen::VectorXd coefficients = design.colPivHouseholderQr().solve(raw);
    const Eigen::VectorXd trend = design * coefficients;
    route.trend_coefficients.assign(coefficients.begin(), coefficients.end());
    route.trend_px.assign(trend.begin(), trend.end());
    double sum_sq = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double r = raw(i) - trend(i);
        route.residual_px.push_back(r);
        sum_sq += r * r;
    }
    route.degrees_of_freedom = static_cast<int>(n) - (order + 1);
    route.rms_px = std::sqrt(sum_sq / route.degrees_of_freedom);
}

// The centroids must follow the commanded motion along the route (motion_check.h).
void checkMotion(const HsfeRouteAnalysis &route, const Eigen::MatrixXd &offsets, std::size_t index,
                 double tolerance_px_per_px)
{
    const Eigen::Map<const Eigen::VectorXd> position(route.position_px.data(),
                                                     static_cast<Eigen::Index>(route.position_px.size()));
    const char *const commanded[] = {axisName(route.axis)};
    const std::string beyond = motionErrorBeyond(fitMotionError(position, offsets), tolerance_px_per_px, commanded);
    if (!beyond.empty())
        throw std::invalid_argument(routeLabel(index) + ": the centroids do not follow the commanded motion: "
                                    + beyond + " (at most " + std::to_string(tolerance_px_per_px)
                                    + " px/px); are the centroids and the commanded positions in the same unit "
                                      "and axes?");
}

HsfeRouteAnalysis analyseRoute(const HsfeRoute &route, std::size_t index, const HsfeOptions &options)
{
    const auto min_steps = static_cast<std::size_t>(options.trend_order + 2);
    if (route.steps.size() < min_steps)
        throw std::invalid_argument(routeLabel(index) + " has " + std::to_string(route.steps.size())
                                    + " steps; a trend of order " + std::to_string(options.trend_order)
                                    + " needs at least " + std::to_string(min_steps));
    HsfeRouteAnalysis out;
    out.axis = route.axis;
    Eigen::MatrixXd offsets(static_cast<Eigen::Index>(route.steps.size()), 2);
    double across_min = 0.0, across_max = 0.0;
    for (std::size_t j = 0; j < route.steps.size(); ++j) {
        const RouteStep &step = route.steps[j];
        const CentroidSample mean = meanCentroid(step, index, j);
        offsets.row(static_cast<Eigen::Index>(j)) << mean.x_px - step.commanded_px.x_px,
            mean.y_px - step.commanded_px.y_px;
        const double position = along(step.commanded_px, route.axis);
        const double cross = across(step.commanded_px, route.axis);
        across_min = j == 0 ? cross : std::min(across_min, cross);
        across_max = j == 0 ? cross : std::max(across_max, cross);
        out.position_px.push_back(position);
        out.raw_residual_px.push_back(along(mean, route.axis) - position);
        out.phase.push_back(position - std::floor(position));
        out.energy_adu.push_back(step.energy_adu);
    }
    const auto [lo, hi] = std::minmax_element(out.position_px.begin(), out.position_px.end());
    const double length_px = *hi - *lo;
    if (!(length_px > 0.0) || across_max - across_min > length_px)
        throw std::invalid_argument(routeLabel(index) + " is declared along " + axisName(route.axis)
                                    + " but its commanded positions do not move along " + axisName(route.axis)
                                    + " (span " + std::to_string(length_px) + " px along, "
                                    + std::to_string(across_max - across_min) + " px across)");
    checkMotion(out, offsets, index, options.max_motion_error_px_per_px);
    removeTrend(out, options.trend_order);
    return out;
}

HsfeAxisResult analyseAxis(RouteAxis axis, const std::vector<HsfeRouteAnalysis> &routes, PixelScale scale,
                           const HsfeOptions &options)
{
    HsfeAxisResult out;
    out.axis = axis;
    for (std::size_t i = 0; i < routes.size(); ++i) {
        if (routes[i].axis != axis)
            continue;
        out.route_indices.push_back(static_cast<int>(i));
        out.sigma_px += routes[i].rms_px;
        out.degrees_of_freedom += routes[i].degrees_of_freedom;
        out.folded_phase.insert(out.folded_phase.end(), routes[i].phase.begin(), routes[i].phase.end());
        out.folded_residual_px.insert(out.folded_residual_px.end(), routes[i].residual_px.begin(),
                                      routes[i].residual_px.end());
    }
    const auto route_count = static_cast<double>(out.route_indices.size());
    out.sigma_px /= route_count;
    out.three_sigma = scale.toAngle(3.0 * out.sigma_px);
    const std::string what = std::string("HSFE axis ") + axisName(axis);
    out.s_curve = fitSCurve(out.folded_phase, out.folded_residual_px, options.harmonics, options.curve_points,
                            what.c_str());
    // The interval from the noise about the S-curve (see HsfeAxisResult::three_sigma_arcsec).
    const double noise_var_px2 = out.s_curve.residual_rms_px * out.s_curve.residual_rms_px;
    double variance_px2 = 0.0;
    for (int index : out.route_indices) {
        const HsfeRouteAnalysis &route = routes[static_cast<std::size_t>(index)];
        double s_curve_sum_sq = 0.0;
        for (double phase : route.phase) {
            const double m = out.s_curve.evaluate(phase);
            s_curve_sum_sq += m * m;
        }
        const auto dof = static_cast<double>(route.degrees_of_freedom);
        const double var_rms2 = (4.0 * noise_var_px2 * s_curve_sum_sq + 2.0 * noise_var_px2 * noise_var_px2 * dof)
                                / (dof * dof);
        if (route.rms_px > 0.0)
            variance_px2 += var_rms2 / (4.0 * route.rms_px * route.rms_px) / (route_count * route_count);
    }
    out.interval_degrees_of_freedom = variance_px2 > 0.0
                                          ? std::clamp(out.sigma_px * out.sigma_px / (2.0 * variance_px2), 1.0, 1e12)
                                          : out.degrees_of_freedom;
    out.three_sigma_arcsec = sigmaConfidenceInterval(out.three_sigma.inArcseconds(), out.interval_degrees_of_freedom,
                                                     options.confidence_level);
    return out;
}

} // namespace

HsfeResult analyseHsfe(std::span<const HsfeRoute> routes, PixelScale scale, const HsfeOptions &options)
{
    validateOptions(options);
    if (routes.empty())
        throw std::invalid_argument("HSFE needs at least one route, got none");
    HsfeResult result;
    result.pixel_angle = scale.pixelAngle();
    result.trend_order = options.trend_order;
    bool has_x = false, has_y = false;
    for (std::size_t i = 0; i < routes.size(); ++i) {
        result.routes.push_back(analyseRoute(routes[i], i, options));
        (routes[i].axis == RouteAxis::X ? has_x : has_y) = true;
    }
    if (options.require_both_axes && !(has_x && has_y))
        throw std::invalid_argument(std::string("HSFE needs routes along both X and Y, but all ")
                                    + std::to_string(routes.size()) + " routes are along "
                                    + (has_x ? "X" : "Y"));
    if (has_x)
        result.x = analyseAxis(RouteAxis::X, result.routes, scale, options);
    if (has_y)
        result.y = analyseAxis(RouteAxis::Y, result.routes, scale, options);
    return result;
}

} // namespace starbench
