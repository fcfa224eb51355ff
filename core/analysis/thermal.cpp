#include "core/analysis/thermal.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

double mean(const std::vector<double> &values)
{
    return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

void requireFinite(double value, const std::string &what)
{
    if (!std::isfinite(value))
        throw std::invalid_argument("thermal analysis: " + what + " is not finite");
}

// One step reduced to its mean: the data point of the fits.
struct Point {
    int position = 0;
    int plateau = 0;
    double setpoint_c = 0.0;
    double temperature_c = 0.0;
    bool down_leg = false;
    double bias_arcsec[2] = {0.0, 0.0};
};

struct Fit {
    Eigen::VectorXd coefficients;
    Eigen::MatrixXd covariance;
    double rms = std::numeric_limits<double>::quiet_NaN();
    double dof = 0.0;
};

// Least squares of `axis`'s bias on per-position intercepts, (T - T0), optionally
// (T - T0)^2, and the down-leg indicator when `with_leg`. Columns: positions, then slope,
// then [quadratic], then [leg].
Fit fitAxis(const std::vector<Point> &points, int positions, double t0, int axis, bool quadratic, bool with_leg)
{
    const int columns = positions + 1 + (quadratic ? 1 : 0) + (with_leg ? 1 : 0);
    const auto rows = static_cast<Eigen::Index>(points.size());
    Eigen::MatrixXd design = Eigen::MatrixXd::Zero(rows, columns);
    Eigen::VectorXd bias(rows);
    for (Eigen::Index i = 0; i < rows; ++i) {
        const Point &p = points[static_cast<std::size_t>(i)];
        const double dt = p.temperature_c - t0;
        int c = positions;
        design(i, p.position) = 1.0;
        design(i, c++) = dt;
        if (quadratic)
            design(i, c++) = dt * dt;
        if (with_leg)
            design(i, c++) = p.down_leg ? 1.0 : 0.0;
        bias(i) = p.bias_arcsec[axis];
    }
    Fit fit;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
    if (qr.rank() < columns)
        return fit;  // too few distinct temperatures for this model: left NaN
    fit.coefficients = qr.solve(bias);
    const Eigen::VectorXd residuals = bias - design * fit.coefficients;
    fit.dof = static_cast<double>(rows - columns);
    const double sum_sq = residuals.squaredNorm();
    fit.rms = std::sqrt(sum_sq / static_cast<double>(rows));
    const double variance = fit.dof > 0.0 ? sum_sq / fit.dof : std::numeric_limits<double>::quiet_NaN();
    fit.covariance = variance * (design.transpose() * design).inverse();
    return fit;
}

ConfidenceInterval tInterval(double value, double variance, double dof, double level)
{
    if (!(dof >= 1.0) || !std::isfinite(variance))
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), level};
    const double half = studentTQuantile(0.5 + 0.5 * level, dof) * std::sqrt(std::max(variance, 0.0));
    return {value - half, value + half, level};
}

ThermalAxis analyseAxis(const std::vector<Point> &points, int positions, double t0, int axis, bool with_leg,
                        const ThermalOptions &options, int &pairs)
{
    ThermalAxis result;
    const double level = options.confidence_level;
    const Fit linear = fitAxis(points, positions, t0, axis, false, with_leg);
    if (linear.coefficients.size() > 0) {
        result.coefficient_arcsec_per_c = linear.coefficients(positions);
        result.coefficient_interval =
            tInterval(result.coefficient_arcsec_per_c, linear.covariance(positions, positions), linear.dof, level);
        result.linear_rms_arcsec = linear.rms;
    }
    const Fit quadratic = fitAxis(points, positions, t0, axis, true, with_leg);
    if (quadratic.coefficients.size() > 0) {
        result.quadratic_slope_arcsec_per_c = quadratic.coefficients(positions);
        result.quadratic_arcsec_per_c2 = quadratic.coefficients(positions + 1);
        result.quadratic_interval = tInterval(result.quadratic_arcsec_per_c2,
                                              quadratic.covariance(positions + 1, positions + 1), quadratic.dof, level);
        result.quadratic_rms_arcsec = quadratic.rms;
    }
    // The matched differences: each position's down-leg and up-leg points at one setpoint.
    std::vector<double> differences;
    const double slope = std::isfinite(result.coefficient_arcsec_per_c) ? result.coefficient_arcsec_per_c : 0.0;
    for (const Point &down : points) {
        if (!down.down_leg)
            continue;
        double up_bias = 0.0, up_temperature = 0.0;
        int up_count = 0;
        for (const Point &up : points) {
            if (!up.down_leg && up.position == down.position
                && std::fabs(up.setpoint_c - down.setpoint_c) <= options.same_temperature_c) {
                up_bias += up.bias_arcsec[axis];
                up_temperature += up.temperature_c;
                ++up_count;
            }
        }
        if (up_count == 0)
            continue;
        differences.push_back(down.bias_arcsec[axis] - up_bias / up_count
                              - slope * (down.temperature_c - up_temperature / up_count));
    }
    pairs = static_cast<int>(differences.size());
    if (!differences.empty()) {
        const double m = mean(differences);
        result.hysteresis_arcsec = m;
        double sum_sq = 0.0;
        for (double d : differences)
            sum_sq += (d - m) * (d - m);
        const double n = static_cast<double>(differences.size());
        const double variance_of_mean = n > 1.0 ? sum_sq / (n - 1.0) / n : std::numeric_limits<double>::quiet_NaN();
        result.hysteresis_interval = tInterval(m, variance_of_mean, n - 1.0, level);
    }
    return result;
}

} // namespace

ThermalResult analyseThermal(const std::vector<ThermalStep> &steps, double pixel_angle_arcsec,
                             const ThermalOptions &options)
{
    if (steps.empty())
        throw std::invalid_argument("thermal analysis: no steps");
    if (!(pixel_angle_arcsec > 0.0) || !std::isfinite(pixel_angle_arcsec))
        throw std::invalid_argument("thermal analysis: pixel angle must be positive, got "
                                    + std::to_string(pixel_angle_arcsec));
    if (!(options.confidence_level > 0.0 && options.confidence_level < 1.0))
        throw std::invalid_argument("thermal analysis: confidence level must be in (0, 1), got "
                                    + std::to_string(options.confidence_level));
    int positions = 0;
    std::map<int, double> setpoint_of_plateau;
    for (const ThermalStep &s : steps) {
        const std::string where = "step at plateau " + std::to_string(s.plateau) + ", position " + std::to_string(s.position);
        if (s.x_px.empty() || s.x_px.size() != s.y_px.size())
            throw std::invalid_argument("thermal analysis: " + where + " has " + std::to_string(s.x_px.size())
                                        + " x and " + std::to_string(s.y_px.size())
                                        + " y centroids, expected the same number, at least 1");
        if (s.position < 0 || s.plateau < 0)
            throw std::invalid_argument("thermal analysis: " + where + ": a negative index");
        requireFinite(s.setpoint_c, where + ": the setpoint");
        requireFinite(s.sensor_temperature_c, where + ": the sensor temperature");
        for (std::size_t k = 0; k < s.x_px.size(); ++k) {
            requireFinite(s.x_px[k], where + ": centroid x " + std::to_string(k));
            requireFinite(s.y_px[k], where + ": centroid y " + std::to_string(k));
        }
        positions = std::max(positions, s.position + 1);
        setpoint_of_plateau[s.plateau] = s.setpoint_c;
    }

    // The legs: a plateau below the one before it starts (or continues) the down leg.
    std::map<int, bool> down_of_plateau;
    bool down = false;
    double previous_c = setpoint_of_plateau.begin()->second;
    for (const auto &[plateau, setpoint_c] : setpoint_of_plateau) {
        if (setpoint_c < previous_c - options.same_temperature_c)
            down = true;
        else if (setpoint_c > previous_c + options.same_temperature_c)
            down = false;
        down_of_plateau[plateau] = down;
        previous_c = setpoint_c;
    }

    // Each position's first plateau is its zero of bias.
    std::map<int, std::pair<int, std::array<double, 2>>> reference_of_position;
    for (const ThermalStep &s : steps) {
        auto it = reference_of_position.find(s.position);
        if (it == reference_of_position.end() || s.plateau < it->second.first)
            reference_of_position[s.position] = {s.plateau, {mean(s.x_px), mean(s.y_px)}};
    }
    for (int p = 0; p < positions; ++p) {
        for (const auto &entry : setpoint_of_plateau) {
            const int plateau = entry.first;
            const bool seen = std::any_of(steps.begin(), steps.end(), [&](const ThermalStep &s) {
                return s.position == p && s.plateau == plateau;
            });
            if (!seen)
                throw std::invalid_argument("thermal analysis: position " + std::to_string(p)
                                            + " was not measured on plateau " + std::to_string(plateau));
        }
    }

    std::vector<Point> points;
    for (const ThermalStep &s : steps) {
        const auto &reference = reference_of_position.at(s.position).second;
        Point p{s.position, s.plateau, s.setpoint_c, s.sensor_temperature_c, down_of_plateau.at(s.plateau), {}};
        p.bias_arcsec[0] = (mean(s.x_px) - reference[0]) * pixel_angle_arcsec;
        p.bias_arcsec[1] = (mean(s.y_px) - reference[1]) * pixel_angle_arcsec;
        points.push_back(p);
    }

    ThermalResult result;
    result.positions = positions;
    result.pixel_angle_arcsec = pixel_angle_arcsec;
    for (const auto &[plateau, setpoint_c] : setpoint_of_plateau) {
        ThermalPlateau summary{plateau, setpoint_c, 0.0, down_of_plateau.at(plateau), 0.0, 0.0};
        int n = 0;
        for (const Point &p : points) {
            if (p.plateau != plateau)
                continue;
            summary.sensor_temperature_c += p.temperature_c;
            summary.bias_x_arcsec += p.bias_arcsec[0];
            summary.bias_y_arcsec += p.bias_arcsec[1];
            ++n;
        }
        summary.sensor_temperature_c /= n;
        summary.bias_x_arcsec /= n;
        summary.bias_y_arcsec /= n;
        result.plateaus.push_back(summary);
    }
    result.reference_temperature_c = result.plateaus.front().sensor_temperature_c;
    const auto [coolest, warmest] = std::minmax_element(
        result.plateaus.begin(), result.plateaus.end(),
        [](const ThermalPlateau &a, const ThermalPlateau &b) { return a.sensor_temperature_c < b.sensor_temperature_c; });
    if (warmest->sensor_temperature_c - coolest->sensor_temperature_c < options.same_temperature_c)
        throw std::invalid_argument("thermal analysis: every plateau is at the same temperature, "
                                    + std::to_string(coolest->sensor_temperature_c) + " C: no coefficient to fit");

    const bool both_legs = std::any_of(result.plateaus.begin(), result.plateaus.end(),
                                       [](const ThermalPlateau &p) { return p.down_leg; });
    const double t0 = result.reference_temperature_c;
    result.x = analyseAxis(points, positions, t0, 0, both_legs, options, result.hysteresis_pairs);
    result.y = analyseAxis(points, positions, t0, 1, both_legs, options, result.hysteresis_pairs);
    const int columns = positions + 1 + (both_legs ? 1 : 0);
    result.degrees_of_freedom = static_cast<double>(points.size()) - columns;
    if (result.degrees_of_freedom < 1.0)
        result.notes.push_back("the linear fit has no residual degrees of freedom: no interval of the coefficient");
    if (!std::isfinite(result.x.quadratic_arcsec_per_c2))
        result.notes.push_back("fewer than three distinct temperatures: no quadratic fit");
    if (!both_legs)
        result.notes.push_back("the profile has no down leg: no hysteresis");
    else if (result.hysteresis_pairs == 0)
        result.notes.push_back("no setpoint was visited on both legs: no hysteresis");
    else if (result.hysteresis_pairs == 1)
        result.notes.push_back("one setpoint-position pair on both legs: the hysteresis has no interval");
    return result;
}

} // namespace starbench
