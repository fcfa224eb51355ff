#include "core/campaign/campaign_parts.h"

#include "core/campaign/part_drift.h"

#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace starbench {
namespace {

const StepCentroids &capturesOf(const SessionData &data, int step_index)
{
    static const StepCentroids none;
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

void StepCentroids::add(double x_px, double y_px, double energy_adu, std::uint32_t flags)
{
    ++recorded;
    if ((flags & kCaptureLost) != 0 || !std::isfinite(x_px) || !std::isfinite(y_px))
        return;
    usable.push_back({x_px, y_px});
    usable_energy_adu += energy_adu;
}

StepCentroids StepCentroids::of(std::span<const CaptureCentroid> captures)
{
    StepCentroids step;
    step.usable.reserve(captures.size());
    for (const CaptureCentroid &c : captures)
        step.add(c.x_px, c.y_px, c.energy_adu, c.flags);
    return step;
}

StepCentroids StepCentroids::of(const std::vector<CaptureRecord> &captures)
{
    StepCentroids step;
    step.usable.reserve(captures.size());
    for (const CaptureRecord &c : captures)
        step.add(c.x_px, c.y_px, c.energy_adu, c.flags);
    return step;
}

SessionData SessionData::load(const Session &session, Plan plan)
{
    SessionData data;
    data.plan = std::move(plan);
    for (const StepOutcome &o : session.steps())
        data.outcomes.emplace_hint(data.outcomes.end(), o.step_index, o);
    session.forEachStepCentroids([&data](int step_index, std::span<const CaptureCentroid> captures) {
        data.captures.emplace_hint(data.captures.end(), step_index, StepCentroids::of(captures));
    });
    data.attitudes = session.attitudes();
    data.environment = session.environment();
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
        const StepCentroids &captures = capturesOf(data, step->index);
        const std::vector<CentroidSample> &centroids = captures.usable;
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
        summary.lost = captures.lost();
        result.te_positions.push_back(summary);
        series.push_back(centroids);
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
    const PartDriftCorrection drift = measurePartDrift(
        data, Procedure::Hsfe, data.doneSteps(Procedure::Hsfe, result.notes), options.drift, result.notes);
    result.drift.push_back(drift.drift);
    std::map<int, std::vector<const PlanStep *>> by_route;
    for (const PlanStep *s : drift.points)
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
            const StepCentroids &captures = capturesOf(data, s->index);
            RouteStep step;
            step.commanded_px = {s->expected_x_px, s->expected_y_px};
            step.centroids = captures.usable;
            drift.apply(s->index, step.centroids);
            if (step.centroids.empty()) {
                result.notes.push_back("hsfe: route " + std::to_string(route_id) + " step "
                                       + std::to_string(s->route_step) + " has no centroid, left out");
                continue;
            }
            step.energy_adu = captures.usable_energy_adu / static_cast<double>(step.centroids.size());
            route.steps.push_back(std::move(step));
        }
        routes.push_back(std::move(route));
    }
    if (routes.empty())
        throw std::invalid_argument(partError(Procedure::Hsfe, "no route has usable steps"));
    result.hsfe = analyseHsfe(routes, pixelScaleOf(data.plan.instrument), options.hsfe);
}

namespace {

// Gives the pages of blocks just freed back to the system: glibc keeps a heap's freed
// small blocks (map nodes) resident otherwise, beside the large arrays that follow.
void returnFreedMemory()
{
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

// `take` gives the usable centroids of a step: copied from a shared SessionData, moved
// out of one the caller no longer needs, so that they are never held twice. `release`
// runs once the grid holds them, before the analysis's own arrays are made.
template <typename Take, typename Release>
void analyseLsfeGrid(const SessionData &data, const AnalysisOptions &options, CampaignResult &result, Take take,
                     Release release)
{
    PartDriftCorrection drift = measurePartDrift(data, Procedure::Lsfe, data.doneSteps(Procedure::Lsfe, result.notes),
                                                 options.drift, result.notes);
    const std::vector<const PlanStep *> &steps = drift.points;
    std::vector<LsfeGridPosition> grid;
    std::vector<double> times_s;  // of the grid's points
    grid.reserve(steps.size());
    times_s.reserve(steps.size());
    std::size_t samples = 0;
    for (const PlanStep *s : steps) {
        const std::size_t count = capturesOf(data, s->index).usable.size();
        if (samples == 0)
            samples = count;
        if (count < 2 || count != samples) {
            // The analysis needs the same M everywhere; a position that lost captures is left out.
            result.notes.push_back("lsfe: step " + std::to_string(s->index) + " has " + std::to_string(count)
                                   + " centroids instead of " + std::to_string(samples) + ", left out");
            continue;
        }
        std::vector<CentroidSample> centroids = take(s->index);
        drift.apply(s->index, centroids);
        grid.push_back({TableAngles{Angle::degrees(s->target.rotation_deg), Angle::degrees(s->target.tilt_deg)},
                        std::move(centroids)});
        times_s.push_back(stepTimeS(data, s->index));
    }
    if (grid.empty())
        throw std::invalid_argument(partError(Procedure::Lsfe, "no position has usable centroids"));
    drift.offset_px.clear();
    release();
    const PlanInstrument &inst = data.plan.instrument;
    const LsfeInstrument instrument{
        CameraModel::fromFieldOfView(Angle::degrees(inst.field_of_view_deg), inst.width_px, inst.height_px),
        pixelScaleOf(inst)};
    result.drift.push_back(drift.drift);
    result.lsfe = analyseLsfe(grid, instrument, options.lsfe);
    addResidualTimeCorrelation(result.drift.back(), *result.lsfe, times_s, options.drift, result.notes);
}

} // namespace

void analyseLsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    analyseLsfeGrid(
        data, options, result, [&data](int step_index) { return capturesOf(data, step_index).usable; }, [] {});
}

void analyseLsfePart(SessionData &&data, const AnalysisOptions &options, CampaignResult &result)
{
    // Each step's entry goes as its centroids are taken, and the outcomes once the grid is
    // made (the plan stays: the caller reads its instrument): at 200 000 positions that is
    // 40 MB less at the peak of the analysis.
    analyseLsfeGrid(
        data, options, result,
        [&data](int step_index) { return std::move(data.captures.extract(step_index).mapped().usable); },
        [&data] {
            data.outcomes.clear();
            data.captures.clear();
            data.attitudes = {};
            returnFreedMemory();
        });
}

} // namespace starbench
