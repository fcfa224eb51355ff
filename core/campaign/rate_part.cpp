#include "core/campaign/campaign_parts.h"
#include "core/plan/plan_geometry.h"

#include <cmath>
#include <stdexcept>

namespace starbench {

// Each done step is one sweep. A usable capture is compared with where the nominal camera
// puts the star for the table's readback at the capture's time tag; a lost capture is a
// sample where the tracking did not hold.
void analyseRatePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::Rate, result.notes);
    if (steps.empty())
        throw std::invalid_argument("rate analysis: no step was done");
    const PlanGeometry geometry(data.plan.instrument);
    const double pixel_arcsec = result.pixel_angle_arcsec;
    std::vector<RateSweepData> sweeps;
    for (const PlanStep *step : steps) {
        if (!step->hasRate())
            throw std::invalid_argument("rate analysis: step " + std::to_string(step->index) + " has no rate");
        const auto it = data.captures.find(step->index);
        if (it == data.captures.end() || it->second.recorded == 0) {
            result.notes.push_back("rate: step " + std::to_string(step->index) + " has no captures, left out");
            continue;
        }
        const std::optional<SpotPixel> from = geometry.pixelForTarget(step->target);
        const std::optional<SpotPixel> to = geometry.pixelForTarget(step->sweep_end);
        const double sweep_deg = std::hypot(step->sweep_end.rotation_deg - step->target.rotation_deg,
                                            step->sweep_end.tilt_deg - step->target.tilt_deg);
        const double span_deg = std::max(std::fabs(step->sweep_end.rotation_deg - step->target.rotation_deg),
                                          std::fabs(step->sweep_end.tilt_deg - step->target.tilt_deg));
        if (!from || !to || !(sweep_deg > 0.0))
            throw std::invalid_argument("rate analysis: step " + std::to_string(step->index)
                                        + " sweeps the star off the detector or not at all");
        const double path_px = std::hypot(to->x_px - from->x_px, to->y_px - from->y_px);
        RateSweepData sweep;
        sweep.rate_deg_s = step->rate_deg_s;
        sweep.axis = rateAxisName(step->rate_axis);
        sweep.direction_x = (to->x_px - from->x_px) / path_px;
        sweep.direction_y = (to->y_px - from->y_px) / path_px;
        // The sweep takes span / rate seconds at speed (each axis at the rate).
        sweep.star_speed_arcsec_s = path_px * pixel_arcsec / (span_deg / step->rate_deg_s);
        const StepCentroids &c = it->second;
        for (std::size_t k = 0; k < c.usable.size(); ++k) {
            RateCapture capture;
            const hal::TurntablePosition readback = k < c.usable_readback.size() ? c.usable_readback[k]
                                                                                  : hal::TurntablePosition{NAN, NAN};
            const std::optional<SpotPixel> expected =
                std::isfinite(readback.rotation_deg) && std::isfinite(readback.tilt_deg)
                    ? geometry.pixelForTarget(readback)
                    : std::nullopt;
            if (!expected) {
                sweep.captures.push_back(capture);  // no readback to compare with: not a valid sample
                continue;
            }
            capture.valid = true;
            capture.error_x_arcsec = (c.usable[k].x_px - expected->x_px) * pixel_arcsec;
            capture.error_y_arcsec = (c.usable[k].y_px - expected->y_px) * pixel_arcsec;
            capture.along_deg = ((readback.rotation_deg - step->target.rotation_deg)
                                     * (step->sweep_end.rotation_deg - step->target.rotation_deg)
                                 + (readback.tilt_deg - step->target.tilt_deg)
                                       * (step->sweep_end.tilt_deg - step->target.tilt_deg))
                                / sweep_deg;
            sweep.captures.push_back(capture);
        }
        for (int k = 0; k < c.lost(); ++k)
            sweep.captures.push_back(RateCapture{});
        sweeps.push_back(std::move(sweep));
    }
    if (sweeps.empty())
        throw std::invalid_argument("rate analysis: no done step has captures");
    result.rate = analyseRate(sweeps, options.rate);
    for (const std::string &note : result.rate->notes)
        result.notes.push_back(note);
}

} // namespace starbench
