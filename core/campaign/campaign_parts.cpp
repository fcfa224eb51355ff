#include "core/campaign/campaign_parts.h"

#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

bool usable(const CaptureRecord &c)
{
    return (c.flags & kCaptureLost) == 0 && std::isfinite(c.x_px) && std::isfinite(c.y_px);
}

std::vector<CentroidSample> centroidsOf(const std::vector<CaptureRecord> &captures)
{
    std::vector<CentroidSample> out;
    out.reserve(captures.size());
    for (const CaptureRecord &c : captures)
        if (usable(c))
            out.push_back({c.x_px, c.y_px});
    return out;
}

const std::vector<CaptureRecord> &capturesOf(const SessionData &data, int step_index)
{
    static const std::vector<CaptureRecord> none;
    const auto it = data.captures.find(step_index);
    return it == data.captures.end() ? none : it->second;
}

std::string partError(Procedure part, const std::string &why)
{
    return procedureName(part) + " analysis: " + why;
}

} // namespace

PixelScale pixelScaleOf(const PlanInstrument &instrument)
{
    return PixelScale::fromFieldOfView(Angle::degrees(instrument.field_of_view_deg), instrument.width_px);
}

SessionData SessionData::load(const Session &session, const Plan &plan)
{
    SessionData data;
    data.plan = plan;
    for (const StepOutcome &o : session.steps())
        data.outcomes[o.step_index] = o;
    for (CaptureRecord &c : session.allCaptures()) {
        const int step = c.step_index;
        data.captures[step].push_back(std::move(c));
    }
    data.attitudes = session.attitudes();
    return data;
}

std::vector<const PlanStep *> SessionData::doneSteps(Procedure part, std::vector<std::string> &notes) const
{
    std::vector<const PlanStep *> done;
    int not_run = 0;
    std::vector<int> skipped;
    for (const PlanStep &step : plan.steps) {
        if (step.part != part)
            continue;
        const auto it = outcomes.find(step.index);
        if (it == outcomes.end())
            ++not_run;
        else if (it->second.status == StepStatus::Done)
            done.push_back(&step);
        else
            skipped.push_back(step.index);
    }
    if (not_run > 0)
        notes.push_back(procedureName(part) + ": " + std::to_string(not_run) + " planned steps were not run");
    if (!skipped.empty()) {
        std::string list;
        for (std::size_t i = 0; i < skipped.size() && i < 20; ++i)
            list += (i ? ", " : "") + std::to_string(skipped[i]);
        if (skipped.size() > 20)
            list += ", ...";
        notes.push_back(procedureName(part) + ": " + std::to_string(skipped.size())
                        + " steps skipped or failed, left out (steps " + list + ")");
    }
    return done;
}

std::vector<PartCompleteness> SessionData::completeness() const
{
    std::vector<PartCompleteness> parts;
    for (const PlanStep &step : plan.steps) {
        const std::string name = procedureName(step.part);
        if (parts.empty() || parts.back().part != name) {
            bool seen = false;
            for (const PartCompleteness &p : parts)
                seen = seen || p.part == name;
            if (!seen)
                parts.push_back({name});
        }
        for (PartCompleteness &p : parts) {
            if (p.part != name)
                continue;
            ++p.planned;
            const auto it = outcomes.find(step.index);
            p.done += it != outcomes.end() && it->second.status == StepStatus::Done ? 1 : 0;
        }
    }
    return parts;
}

void analyseTeSinglePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::TeSingle, result.notes);
    std::vector<std::vector<CentroidSample>> series;
    for (const PlanStep *step : steps) {
        const std::vector<CaptureRecord> &captures = capturesOf(data, step->index);
        std::vector<CentroidSample> centroids = centroidsOf(captures);
        const int lost = static_cast<int>(captures.size() - centroids.size());
        if (centroids.size() < 2) {
            result.notes.push_back("te-single: step " + std::to_string(step->index)
                                   + " has fewer than 2 centroids, left out");
            continue;
        }
        TePositionSummary summary;
        summary.step_index = step->index;
        summary.expected_x_px = step->expected_x_px;
        summary.expected_y_px = step->expected_y_px;
        summary.samples = static_cast<int>(centroids.size());
        summary.lost = lost;
        result.te_positions.push_back(summary);
        series.push_back(std::move(centroids));
    }
    if (series.empty())
        throw std::invalid_argument(partError(Procedure::TeSingle, "no position has usable centroids"));
    result.te_single = temporalErrorFromPositions(series, pixelScaleOf(data.plan.instrument), options.te_single);
    for (std::size_t i = 0; i < series.size(); ++i) {
        TePositionSummary &s = result.te_positions[i];
        double sx = 0.0, sy = 0.0;
        for (const CentroidSample &c : series[i]) {
            sx += c.x_px;
            sy += c.y_px;
        }
        s.mean_x_px = sx / static_cast<double>(series[i].size());
        s.mean_y_px = sy / static_cast<double>(series[i].size());
        s.sigma_x_px = result.te_single->sigma_x_px[i];
        s.sigma_y_px = result.te_single->sigma_y_px[i];
    }
}

void analyseTeStaticPart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::TeStatic, result.notes);
    std::vector<int> done_indices;
    for (const PlanStep *s : steps)
        done_indices.push_back(s->index);
    std::vector<double> time_s;
    std::vector<Eigen::Quaterniond> attitudes;
    std::vector<int> star_counts;
    int invalid = 0;
    for (const AttitudeRecord &a : data.attitudes) {
        if (!std::binary_search(done_indices.begin(), done_indices.end(), a.step_index))
            continue;
        if (!a.valid) {
            ++invalid;
            continue;
        }
        time_s.push_back(a.timestamp_s);
        attitudes.emplace_back(a.q_wxyz[0], a.q_wxyz[1], a.q_wxyz[2], a.q_wxyz[3]);
        star_counts.push_back(a.star_count);
    }
    if (invalid > 0)
        result.notes.push_back("te-static: " + std::to_string(invalid) + " attitude samples were not valid, left out");
    if (attitudes.size() < 4)
        throw std::invalid_argument(partError(Procedure::TeStatic, "fewer than 4 valid attitude samples"));
    result.te_static = staticTemporalErrorFromAttitudes(time_s, attitudes, options.te_static);
    toBoresightAxes(*result.te_static);
    std::nth_element(star_counts.begin(), star_counts.begin() + static_cast<long>(star_counts.size() / 2),
                     star_counts.end());
    result.te_static_star_count = star_counts[star_counts.size() / 2];
}

void analyseHsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::Hsfe, result.notes);
    std::map<int, std::vector<const PlanStep *>> by_route;
    for (const PlanStep *s : steps)
        by_route[s->route_id].push_back(s);
    std::vector<HsfeRoute> routes;
    for (auto &[route_id, route_steps] : by_route) {
        std::sort(route_steps.begin(), route_steps.end(),
                  [](const PlanStep *a, const PlanStep *b) { return a->route_step < b->route_step; });
        HsfeRoute route;
        const double span_x = std::abs(route_steps.back()->expected_x_px - route_steps.front()->expected_x_px);
        const double span_y = std::abs(route_steps.back()->expected_y_px - route_steps.front()->expected_y_px);
        route.axis = span_x >= span_y ? RouteAxis::X : RouteAxis::Y;
        for (const PlanStep *s : route_steps) {
            const std::vector<CaptureRecord> &captures = capturesOf(data, s->index);
            RouteStep step;
            step.commanded_px = {s->expected_x_px, s->expected_y_px};
            double energy = 0.0;
            for (const CaptureRecord &c : captures) {
                if (!usable(c))
                    continue;
                step.centroids.push_back({c.x_px, c.y_px});
                energy += c.energy_adu;
            }
            if (step.centroids.empty()) {
                result.notes.push_back("hsfe: route " + std::to_string(route_id) + " step "
                                       + std::to_string(s->route_step) + " has no centroid, left out");
                continue;
            }
            step.energy_adu = energy / static_cast<double>(step.centroids.size());
            route.steps.push_back(std::move(step));
        }
        routes.push_back(std::move(route));
    }
    if (routes.empty())
        throw std::invalid_argument(partError(Procedure::Hsfe, "no route has usable steps"));
    result.hsfe = analyseHsfe(routes, pixelScaleOf(data.plan.instrument), options.hsfe);
}

void analyseLsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const std::vector<const PlanStep *> steps = data.doneSteps(Procedure::Lsfe, result.notes);
    std::vector<LsfeGridPosition> grid;
    std::size_t samples = 0;
    for (const PlanStep *s : steps) {
        std::vector<CentroidSample> centroids = centroidsOf(capturesOf(data, s->index));
        if (samples == 0)
            samples = centroids.size();
        if (centroids.size() < 2 || centroids.size() != samples) {
            // The analysis needs the same M everywhere; a position that lost captures is left out.
            result.notes.push_back("lsfe: step " + std::to_string(s->index) + " has " + std::to_string(centroids.size())
                                   + " centroids instead of " + std::to_string(samples) + ", left out");
            continue;
        }
        grid.push_back({TableAngles{Angle::degrees(s->target.rotation_deg), Angle::degrees(s->target.tilt_deg)},
                        std::move(centroids)});
    }
    if (grid.empty())
        throw std::invalid_argument(partError(Procedure::Lsfe, "no position has usable centroids"));
    const PlanInstrument &inst = data.plan.instrument;
    const LsfeInstrument instrument{
        CameraModel::fromFieldOfView(Angle::degrees(inst.field_of_view_deg), inst.width_px, inst.height_px),
        pixelScaleOf(inst)};
    result.lsfe = analyseLsfe(grid, instrument, options.lsfe);
}

} // namespace starbench
