#include "core/campaign/part_drift.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace starbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double value, int decimals)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

// The sensor temperature at a time, linear between the readings around it; NaN outside
// the readings' span or without readings.
double sensorTemperatureAt(const std::vector<EnvironmentRecord> &environment, double time_s)
{
    if (environment.empty() || time_s < environment.front().timestamp_s || time_s > environment.back().timestamp_s)
        return kNaN;
    const auto after = std::lower_bound(environment.begin(), environment.end(), time_s,
                                        [](const EnvironmentRecord &r, double t) { return r.timestamp_s < t; });
    if (after == environment.begin())
        return after->sensor_temperature_c;
    const EnvironmentRecord &b = *after;
    const EnvironmentRecord &a = *(after - 1);
    if (!(b.timestamp_s > a.timestamp_s))
        return b.sensor_temperature_c;
    const double w = (time_s - a.timestamp_s) / (b.timestamp_s - a.timestamp_s);
    return a.sensor_temperature_c + w * (b.sensor_temperature_c - a.sensor_temperature_c);
}

double range(const std::vector<double> &values)
{
    if (values.empty())
        return kNaN;
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    return *high - *low;
}

void warn(PartDrift &drift, std::vector<std::string> &notes, const std::string &text)
{
    drift.warnings.push_back(text);
    notes.push_back("warning: " + drift.part + ": " + text);
}

} // namespace

CentroidSample PartDriftCorrection::offsetOf(int step_index) const
{
    const auto it = offset_px.find(step_index);
    return it == offset_px.end() ? CentroidSample{} : it->second;
}

void PartDriftCorrection::apply(int step_index, std::vector<CentroidSample> &centroids) const
{
    const CentroidSample o = offsetOf(step_index);
    if (o.x_px == 0.0 && o.y_px == 0.0)
        return;
    for (CentroidSample &c : centroids) {
        c.x_px -= o.x_px;
        c.y_px -= o.y_px;
    }
}

double stepTimeS(const SessionData &data, int step_index)
{
    // When the step measured: its captures' mean time; a step recorded without capture
    // times (none usable) falls back on when it finished, about a second later.
    const auto captures = data.captures.find(step_index);
    if (captures != data.captures.end() && std::isfinite(captures->second.meanTimeS()))
        return captures->second.meanTimeS();
    const auto it = data.outcomes.find(step_index);
    return it == data.outcomes.end() ? kNaN : it->second.finished_s;
}

PartDriftCorrection measurePartDrift(const SessionData &data, Procedure part, const std::vector<const PlanStep *> &done,
                                     const DriftOptions &options, const TableShift &table_shift,
                                     std::vector<std::string> &notes)
{
    PartDriftCorrection out;
    out.drift.part = procedureName(part);
    std::vector<DriftVisit> visits;
    double part_start_s = std::numeric_limits<double>::infinity();
    double part_end_s = -std::numeric_limits<double>::infinity();
    for (const PlanStep *step : done) {
        const auto outcome = data.outcomes.find(step->index);
        if (outcome != data.outcomes.end()) {
            part_start_s = std::min(part_start_s, outcome->second.started_s);
            part_end_s = std::max(part_end_s, outcome->second.finished_s);
        }
        if (!step->drift_reference) {
            out.points.push_back(step);
            continue;
        }
        const auto captures = data.captures.find(step->index);
        if (captures == data.captures.end() || captures->second.usable.empty()) {
            notes.push_back(out.drift.part + ": drift reference step " + std::to_string(step->index)
                            + " has no centroid, left out");
            continue;
        }
        DriftVisit visit;
        visit.time_s = stepTimeS(data, step->index);
        for (const CentroidSample &c : captures->second.usable) {
            visit.mean_px.x_px += c.x_px;
            visit.mean_px.y_px += c.y_px;
        }
        visit.mean_px.x_px /= static_cast<double>(captures->second.usable.size());
        visit.mean_px.y_px /= static_cast<double>(captures->second.usable.size());
        const CentroidSample table = table_shift(*step);
        visit.mean_px.x_px -= table.x_px;
        visit.mean_px.y_px -= table.y_px;
        visit.sensor_temperature_c = sensorTemperatureAt(data.environment, visit.time_s);
        visits.push_back(visit);
    }
    std::sort(visits.begin(), visits.end(), [](const DriftVisit &a, const DriftVisit &b) { return a.time_s < b.time_s; });
    out.drift.visits = static_cast<int>(visits.size());

    std::vector<double> lab_c, sensor_c;
    for (const EnvironmentRecord &r : data.environment) {
        if (r.timestamp_s >= part_start_s && r.timestamp_s <= part_end_s) {
            lab_c.push_back(r.temperature_c);
            sensor_c.push_back(r.sensor_temperature_c);
        }
    }
    out.drift.lab_temperature_range_c = range(lab_c);
    out.drift.sensor_temperature_range_c = range(sensor_c);
    const double limit_c = options.max_temperature_range_c;
    auto check_range = [&](const char *what, double range_c) {
        if (std::isfinite(range_c) && range_c > limit_c)
            warn(out.drift, notes,
                 std::string("the ") + what + " temperature ranged over " + fixed(range_c, 2) + " °C during the part (limit "
                     + fixed(limit_c, 2) + " °C)");
    };
    check_range("lab", out.drift.lab_temperature_range_c);
    check_range("sensor", out.drift.sensor_temperature_range_c);

    if (visits.size() < 2) {
        if (!out.points.empty())
            notes.push_back(out.drift.part + ": " + std::to_string(visits.size())
                            + " drift reference visits, so the drift was neither measured nor taken out");
        return out;
    }
    const DriftModel model(std::move(visits));
    out.drift.x = model.x();
    out.drift.y = model.y();
    if (!(part == Procedure::Lsfe ? options.remove_lsfe : options.remove_hsfe))
        return out;
    std::vector<double> times;
    times.reserve(out.points.size());
    for (const PlanStep *step : out.points)
        times.push_back(stepTimeS(data, step->index));
    // Relative to the mean over the points, so the drift goes and the part's mean (its bias) stays.
    const CentroidSample mean = model.meanOffset(times);
    for (std::size_t i = 0; i < out.points.size(); ++i) {
        const CentroidSample o = model.offsetAt(times[i]);
        out.offset_px[out.points[i]->index] = {o.x_px - mean.x_px, o.y_px - mean.y_px};
    }
    out.drift.removed = true;
    return out;
}

void addResidualTimeCorrelation(PartDrift &drift, const LsfeResult &lsfe, const std::vector<double> &times_s,
                                const DriftOptions &options, std::vector<std::string> &notes)
{
    if (times_s.size() != lsfe.x.residual_arcsec.size() || times_s.size() != lsfe.y.residual_arcsec.size())
        return;
    drift.residual_time_correlation_x = correlation(lsfe.x.residual_arcsec, times_s);
    drift.residual_time_correlation_y = correlation(lsfe.y.residual_arcsec, times_s);
    for (const auto &[axis, r] : {std::pair{"X", *drift.residual_time_correlation_x},
                                  std::pair{"Y", *drift.residual_time_correlation_y}}) {
        if (std::abs(r) > options.max_residual_time_correlation)
            warn(drift, notes,
                 std::string("the ") + axis + " residuals of the surface fit correlate with time (r = " + fixed(r, 3)
                     + ", limit " + fixed(options.max_residual_time_correlation, 3)
                     + "): a drift the reference visits did not take out");
    }
}

std::string driftSummary(const PartDrift &drift, double pixel_angle_arcsec)
{
    std::string line = drift.part + ": " + std::to_string(drift.visits) + " reference visits";
    if (drift.visits < 2) {
        line += ", drift not measured";
    } else {
        line += drift.removed ? ", drift taken out" : ", drift measured, not taken out (drift.remove_" + drift.part + "=false)";
        auto slope = [pixel_angle_arcsec](const DriftSlope &s, const char *unit) {
            return s.estimated ? ", " + fixed(s.px_per_unit * pixel_angle_arcsec, 4) + " ± "
                                     + fixed(s.standard_error * pixel_angle_arcsec, 4) + " " + unit
                               : std::string();
        };
        for (const auto &[name, axis] : {std::pair{"X", &drift.x}, std::pair{"Y", &drift.y}})
            line += std::string("; ") + name + " span " + fixed(axis->span_px * pixel_angle_arcsec, 4) + " arcsec"
                    + slope(axis->per_hour, "arcsec/h") + slope(axis->per_celsius, "arcsec/°C");
    }
    if (std::isfinite(drift.lab_temperature_range_c))
        line += "; lab range " + fixed(drift.lab_temperature_range_c, 2) + " °C";
    if (std::isfinite(drift.sensor_temperature_range_c))
        line += ", sensor range " + fixed(drift.sensor_temperature_range_c, 2) + " °C";
    return line;
}

} // namespace starbench
