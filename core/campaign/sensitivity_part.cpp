#include "core/campaign/campaign_parts.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace starbench {

// Each done step is one rung at one position; its recorded captures are the trials, the
// usable ones (a spot found, a finite centroid) the detections. The session keeps the
// energies of a step as their sum, so each detection carries the step's mean; a step with
// a saturated capture marks all its detections saturated (its NEA would be the clipped
// spot's).
void analyseSensitivityPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::Sensitivity, result.notes);
    if (steps.empty())
        throw std::invalid_argument("sensitivity analysis: no step was done");
    FieldPositions positions;  // in the plan's order
    std::vector<SensitivityStep> trials;
    for (const PlanStep *step : steps) {
        if (!step->hasStarMagnitude())
            throw std::invalid_argument("sensitivity analysis: step " + std::to_string(step->index)
                                        + " has no star magnitude");
        const auto it = data.captures.find(step->index);
        if (it == data.captures.end() || it->second.recorded == 0) {
            result.notes.push_back("sensitivity: step " + std::to_string(step->index) + " has no captures, left out");
            continue;
        }
        const StepCentroids &c = it->second;
        SensitivityStep trial;
        trial.magnitude = step->star_magnitude;
        trial.position = positions.indexOf(*step);
        const double mean_energy_adu = c.usable.empty() ? 0.0 : c.usable_energy_adu / static_cast<double>(c.usable.size());
        for (const CentroidSample &s : c.usable)
            trial.captures.push_back({s.x_px, s.y_px, true, c.saturated > 0, mean_energy_adu});
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        for (int k = 0; k < c.lost(); ++k)
            trial.captures.push_back({nan, nan, false, false, 0.0});
        trials.push_back(std::move(trial));
    }
    if (trials.empty())
        throw std::invalid_argument("sensitivity analysis: no done step has captures");
    result.sensitivity = analyseSensitivity(trials, result.pixel_angle_arcsec, options.sensitivity);
    for (const std::string &note : result.sensitivity->notes)
        result.notes.push_back(note);
}

} // namespace starbench
