#include "core/analysis/rate.h"

#include "core/analysis/line_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace starbench {
namespace {

std::string text(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

void validate(const std::vector<RateSweepData> &sweeps, const RateOptions &options)
{
    if (sweeps.empty())
        throw std::invalid_argument("rate analysis: no sweeps");
    for (double level : {options.tracking_threshold, options.confidence_level})
        if (!(level > 0.0 && level < 1.0))
            throw std::invalid_argument("rate analysis: a threshold or level must be in (0, 1), got " + text(level));
    for (std::size_t s = 0; s < sweeps.size(); ++s) {
        const RateSweepData &sweep = sweeps[s];
        const std::string which = "rate analysis: sweep " + std::to_string(s);
        if (sweep.captures.empty())
            throw std::invalid_argument(which + " has no captures");
        if (!(sweep.rate_deg_s > 0.0) || !std::isfinite(sweep.rate_deg_s))
            throw std::invalid_argument(which + ": rate must be a positive number, got " + text(sweep.rate_deg_s));
        if (!(sweep.star_speed_arcsec_s > 0.0) || !std::isfinite(sweep.star_speed_arcsec_s))
            throw std::invalid_argument(which + ": star speed must be a positive number, got "
                                        + text(sweep.star_speed_arcsec_s));
        if (!(std::fabs(std::hypot(sweep.direction_x, sweep.direction_y) - 1.0) < 1e-6))
            throw std::invalid_argument(which + ": the direction must be a unit vector, got (" + text(sweep.direction_x)
                                        + ", " + text(sweep.direction_y) + ")");
        for (const RateCapture &c : sweep.captures)
            if (c.valid && (!std::isfinite(c.error_x_arcsec) || !std::isfinite(c.error_y_arcsec)))
                throw std::invalid_argument(which + ": a valid capture has a non-finite error");
    }
}

// Sum of squared residuals and their count about the least-squares line y = a + b x.
struct LineResiduals {
    double sum_squares = 0.0;
    int degrees_of_freedom = 0;
};

LineResiduals lineResiduals(const std::vector<double> &x, const std::vector<double> &y)
{
    const std::size_t n = x.size();
    if (n < 3)
        return {};
    const LineMoments m = lineMoments(x, y);
    const double b = m.sxx > 0.0 ? m.sxy / m.sxx : 0.0;
    LineResiduals r;
    r.sum_squares = m.residualSumSquares(x, y, b);
    r.degrees_of_freedom = static_cast<int>(n) - (m.sxx > 0.0 ? 2 : 1);
    return r;
}

RateAtAxis summarise(const std::vector<const RateSweepData *> &group)
{
    RateAtAxis at;
    at.rate_deg_s = group.front()->rate_deg_s;
    at.axis = group.front()->axis;
    double sx = 0.0, sy = 0.0, slag = 0.0;
    LineResiduals noise_x, noise_y;
    for (const RateSweepData *sweep : group) {
        std::vector<double> along, ex, ey;
        for (const RateCapture &c : sweep->captures) {
            ++at.samples;
            if (!c.valid)
                continue;
            ++at.valid;
            sx += c.error_x_arcsec;
            sy += c.error_y_arcsec;
            slag -= c.error_x_arcsec * sweep->direction_x + c.error_y_arcsec * sweep->direction_y;
            if (std::isfinite(c.along_deg)) {
                along.push_back(c.along_deg);
                ex.push_back(c.error_x_arcsec);
                ey.push_back(c.error_y_arcsec);
            }
        }
        const LineResiduals rx = lineResiduals(along, ex);
        const LineResiduals ry = lineResiduals(along, ey);
        noise_x.sum_squares += rx.sum_squares;
        noise_x.degrees_of_freedom += rx.degrees_of_freedom;
        noise_y.sum_squares += ry.sum_squares;
        noise_y.degrees_of_freedom += ry.degrees_of_freedom;
    }
    at.valid_share = static_cast<double>(at.valid) / at.samples;
    if (at.valid > 0) {
        at.mean_x_arcsec = sx / at.valid;
        at.mean_y_arcsec = sy / at.valid;
        at.mean_lag_arcsec = slag / at.valid;
    }
    if (noise_x.degrees_of_freedom > 0) {
        at.noise_x_arcsec = 3.0 * std::sqrt(noise_x.sum_squares / noise_x.degrees_of_freedom);
        at.noise_y_arcsec = 3.0 * std::sqrt(noise_y.sum_squares / noise_y.degrees_of_freedom);
        at.noise_degrees_of_freedom = noise_x.degrees_of_freedom;
    }
    return at;
}

// e = B_axis + (-speed * direction) * lag over every valid capture, both detector axes.
void fitLag(const std::vector<RateSweepData> &sweeps, const std::vector<std::string> &axes, const RateOptions &options,
            RateResult &result)
{
    const int parameters = 2 * static_cast<int>(axes.size()) + 1;
    const int lag = parameters - 1;
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(parameters, parameters);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(parameters);
    double ee = 0.0;
    int rows = 0;
    std::map<double, int> speeds;
    for (const RateSweepData &sweep : sweeps) {
        const int g = static_cast<int>(std::find(axes.begin(), axes.end(), sweep.axis) - axes.begin());
        for (const RateCapture &c : sweep.captures) {
            if (!c.valid)
                continue;
            ++speeds[sweep.star_speed_arcsec_s];
            for (int k = 0; k < 2; ++k) {
                Eigen::VectorXd a = Eigen::VectorXd::Zero(parameters);
                a(2 * g + k) = 1.0;
                a(lag) = -sweep.star_speed_arcsec_s * (k == 0 ? sweep.direction_x : sweep.direction_y);
                const double e = k == 0 ? c.error_x_arcsec : c.error_y_arcsec;
                normal += a * a.transpose();
                rhs += a * e;
                ee += e * e;
                ++rows;
            }
        }
    }
    const int dof = rows - parameters;
    if (dof < 1) {
        result.notes.push_back("rate: too few valid captures to fit the lag");
        return;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
    if (lu.rank() < parameters) {
        result.notes.push_back("rate: the lag cannot be told from the static error (one speed and one direction per "
                               "axis); plan more rates");
        return;
    }
    const Eigen::VectorXd solution = lu.solve(rhs);
    const Eigen::MatrixXd inverse = lu.inverse();
    // RSS = e'e - x'A'e for the least-squares x.
    const double rss = std::max(0.0, ee - solution.dot(rhs));
    const double variance = rss / dof;
    const double standard_error_s = std::sqrt(variance * inverse(lag, lag));
    const double t = studentTQuantile(0.5 * (1.0 + options.confidence_level), dof);
    result.lag_ms = 1000.0 * solution(lag);
    result.lag_interval_ms = {result.lag_ms - 1000.0 * t * standard_error_s, result.lag_ms + 1000.0 * t * standard_error_s,
                              options.confidence_level};
    result.lag_degrees_of_freedom = dof;
}

RateTrackingLoss trackingLoss(const std::vector<RateAtAxis> &rates, const std::string &axis, double threshold)
{
    RateTrackingLoss loss;
    loss.axis = axis;
    const RateAtAxis *previous = nullptr;
    for (const RateAtAxis &at : rates) {
        if (at.axis != axis)
            continue;
        if (at.valid_share < threshold) {
            if (!previous) {
                loss.rate_deg_s = at.rate_deg_s;
                loss.note = "lost at the slowest rate, " + text(at.rate_deg_s) + " deg/s";
            } else {
                const double f = (previous->valid_share - threshold) / (previous->valid_share - at.valid_share);
                loss.rate_deg_s = previous->rate_deg_s + f * (at.rate_deg_s - previous->rate_deg_s);
                loss.note = "lost between " + text(previous->rate_deg_s) + " and " + text(at.rate_deg_s) + " deg/s";
            }
            return loss;
        }
        previous = &at;
    }
    loss.note = previous ? "not lost up to " + text(previous->rate_deg_s) + " deg/s" : "no rate";
    return loss;
}

} // namespace

RateResult analyseRate(const std::vector<RateSweepData> &sweeps, const RateOptions &options)
{
    validate(sweeps, options);
    RateResult result;
    result.tracking_threshold = options.tracking_threshold;
    std::vector<std::string> axes;
    for (const RateSweepData &s : sweeps)
        if (std::find(axes.begin(), axes.end(), s.axis) == axes.end())
            axes.push_back(s.axis);
    for (const std::string &axis : axes) {
        std::map<double, std::vector<const RateSweepData *>> by_rate;
        for (const RateSweepData &s : sweeps)
            if (s.axis == axis)
                by_rate[s.rate_deg_s].push_back(&s);
        for (const auto &[rate, group] : by_rate)
            result.rates.push_back(summarise(group));
    }
    fitLag(sweeps, axes, options, result);
    for (const std::string &axis : axes) {
        result.tracking.push_back(trackingLoss(result.rates, axis, options.tracking_threshold));
        const std::optional<double> &lost = result.tracking.back().rate_deg_s;
        if (lost && (!result.tracking_loss_deg_s || *lost < *result.tracking_loss_deg_s))
            result.tracking_loss_deg_s = lost;
    }
    return result;
}

} // namespace starbench
