#include "core/campaign/campaign_parts.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace starbench {
namespace {

// Readings this close around a step's captures belong to them: the runner takes one just
// before the first and one just after the last.
constexpr double kReadingMarginS = 5.0;

// The sensor's mean temperature over the readings around the captures; the chamber's air
// where the sensor reports none. NaN with no reading.
double temperatureDuring(const StepCentroids &c, const std::vector<EnvironmentRecord> &environment,
                         bool &from_chamber)
{
    double sensor_sum = 0.0, air_sum = 0.0;
    int sensor_count = 0, air_count = 0;
    for (const EnvironmentRecord &r : environment) {
        if (r.timestamp_s < c.first_timestamp_s - kReadingMarginS || r.timestamp_s > c.last_timestamp_s + kReadingMarginS)
            continue;
        if (std::isfinite(r.sensor_temperature_c)) {
            sensor_sum += r.sensor_temperature_c;
            ++sensor_count;
        } else if (std::isfinite(r.temperature_c)) {
            air_sum += r.temperature_c;
            ++air_count;
        }
    }
    from_chamber = sensor_count == 0 && air_count > 0;
    if (sensor_count > 0)
        return sensor_sum / sensor_count;
    return air_count > 0 ? air_sum / air_count : std::numeric_limits<double>::quiet_NaN();
}

} // namespace

// Each done step is one field position on one plateau: its usable centroids, and the
// sensor's temperature from the environment readings the runner took around its captures.
// Positions are numbered in the plan's order by their expected pixel.
void analyseThermalPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::Thermal, result.notes);
    if (steps.empty())
        throw std::invalid_argument("thermal analysis: no step was done");
    FieldPositions positions;
    std::vector<ThermalStep> measured;
    bool noted_chamber = false;
    for (const PlanStep *step : steps) {
        if (!step->hasChamberSetpoint())
            throw std::invalid_argument("thermal analysis: step " + std::to_string(step->index)
                                        + " has no chamber setpoint");
        const int position = positions.indexOf(*step);
        const auto it = data.captures.find(step->index);
        if (it == data.captures.end() || it->second.usable.empty()) {
            result.notes.push_back("thermal: step " + std::to_string(step->index) + " has no usable captures, left out");
            continue;
        }
        const StepCentroids &c = it->second;
        bool from_chamber = false;
        const double temperature_c = temperatureDuring(c, data.environment, from_chamber);
        if (!std::isfinite(temperature_c)) {
            result.notes.push_back("thermal: step " + std::to_string(step->index)
                                   + " has no temperature reading with its captures, left out");
            continue;
        }
        if (from_chamber && !noted_chamber) {
            result.notes.push_back("thermal: the sensor reports no temperature; the chamber's air stands in for it");
            noted_chamber = true;
        }
        ThermalStep t;
        t.plateau = step->plateau;
        t.setpoint_c = step->chamber_setpoint_c;
        t.position = position;
        t.sensor_temperature_c = temperature_c;
        for (const CentroidSample &s : c.usable) {
            t.x_px.push_back(s.x_px);
            t.y_px.push_back(s.y_px);
        }
        measured.push_back(std::move(t));
    }
    if (measured.empty())
        throw std::invalid_argument("thermal analysis: no done step has usable captures and a temperature");
    result.thermal = analyseThermal(measured, result.pixel_angle_arcsec, options.thermal);
    for (const std::string &note : result.thermal->notes)
        result.notes.push_back(note);
}

} // namespace starbench
