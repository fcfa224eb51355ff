#include "core/campaign/campaign_parts.h"

#include "core/campaign/part_drift.h"

#include "core/geometry/camera_model.h"
#include "core/geometry/turntable_kinematics.h"
#include "core/plan/plan_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <cmath>
#include <limits>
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

// The table's position a part takes at a step (see TableReference), counted in `use`: the
// mean readback of the step's usable captures; in a session older than schema version 3,
// which has none, the settled readback; otherwise, or when asked, the commanded angles.
hal::TurntablePosition referencePosition(const SessionData &data, const PlanStep &step, ReferenceUse &use)
{
    if (use.option == TableReference::Readback) {
        if (const auto mean = capturesOf(data, step.index).meanReadback()) {
            ++use.capture_readback_steps;
            return *mean;
        }
        const auto it = data.outcomes.find(step.index);
        if (data.schema_version < 3 && it != data.outcomes.end() && std::isfinite(it->second.readback_rotation_deg)
            && std::isfinite(it->second.readback_tilt_deg)) {
            ++use.settled_readback_steps;
            return {it->second.readback_rotation_deg, it->second.readback_tilt_deg};
        }
    }
    ++use.commanded_steps;
    return step.target;
}

// The table's part of the attitude at these angles: Ry(rotation) Rx(-tilt).
Eigen::Quaterniond tableRotation(double rotation_deg, double tilt_deg)
{
    constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(rotation_deg * rad_per_deg, Eigen::Vector3d::UnitY()))
           * Eigen::Quaterniond(Eigen::AngleAxisd(-tilt_deg * rad_per_deg, Eigen::Vector3d::UnitX()));
}

// Where the nominal geometry puts the star for `position`, minus where it puts it for
// `from`: the table's deviation in pixels, through the conversion the plan used.
CentroidSample pixelShift(const PlanGeometry &geometry, const hal::TurntablePosition &from,
                          const hal::TurntablePosition &position)
{
    const auto a = geometry.pixelForTarget(from);
    const auto b = geometry.pixelForTarget(position);
    if (!a || !b)
        return {};
    return {b->x_px - a->x_px, b->y_px - a->y_px};
}

// For the drift reference visits: where the table's reference position moved the star from
// the visit's planned pixel, so that the drift is the bench's and not the table's, which
// the part's reference already takes out of each point.
TableShift tableShiftOf(const SessionData &data, const PlanGeometry &geometry, TableReference reference)
{
    return [&data, &geometry, reference](const PlanStep &step) {
        ReferenceUse use;  // not counted: a visit is not one of the part's points
        use.option = reference;
        return pixelShift(geometry, step.target, referencePosition(data, step, use));
    };
}

// The centred moving means of `positions` minus `about` over `window` samples (the window
// shrinks symmetrically at the ends, so each mean stays centred on its sample).
std::vector<hal::TurntablePosition> centredMovingMeans(std::span<const hal::TurntablePosition> positions, int window,
                                                       hal::TurntablePosition about)
{
    const auto n = static_cast<int>(positions.size());
    const int half = std::max(0, window / 2);
    // Prefix sums of the deviations from `about`.
    std::vector<double> sum_rotation(positions.size() + 1, 0.0), sum_tilt(sum_rotation);
    for (int k = 0; k < n; ++k) {
        const hal::TurntablePosition &p = positions[static_cast<std::size_t>(k)];
        sum_rotation[static_cast<std::size_t>(k) + 1] = sum_rotation[static_cast<std::size_t>(k)] + (p.rotation_deg - about.rotation_deg);
        sum_tilt[static_cast<std::size_t>(k) + 1] = sum_tilt[static_cast<std::size_t>(k)] + (p.tilt_deg - about.tilt_deg);
    }
    std::vector<hal::TurntablePosition> means(positions.size());
    for (int k = 0; k < n; ++k) {
        const int reach = std::min({half, k, n - 1 - k});
        const auto lo = static_cast<std::size_t>(k - reach);
        const auto hi = static_cast<std::size_t>(k + reach) + 1;
        const double count = static_cast<double>(hi - lo);
        means[static_cast<std::size_t>(k)] = {(sum_rotation[hi] - sum_rotation[lo]) / count,
                                              (sum_tilt[hi] - sum_tilt[lo]) / count};
    }
    return means;
}

// Takes the table's motion during a TE single step out of its centroids: each capture's
// readback (smoothed by a centred moving mean over `window` captures, so that the
// readback's own white noise is not added) minus the step's mean readback, in pixels
// through the nominal geometry's local derivative at the mean. Returns false, changing
// nothing, when a capture has no readback.
bool removeTableMotion(const PlanGeometry &geometry, const StepCentroids &captures, int window,
                       std::vector<CentroidSample> &centroids)
{
    const std::vector<hal::TurntablePosition> &readback = captures.usable_readback;
    const auto mean = captures.meanReadback();
    if (!mean || readback.size() != centroids.size() || captures.readback_count != static_cast<int>(readback.size()))
        return false;
    // d(pixel) / d(angle) at the mean, per degree, by central differences over 1 arcsec.
    constexpr double h_deg = 1.0 / 3600.0;
    const CentroidSample d_rotation =
        pixelShift(geometry, {mean->rotation_deg - h_deg, mean->tilt_deg}, {mean->rotation_deg + h_deg, mean->tilt_deg});
    const CentroidSample d_tilt =
        pixelShift(geometry, {mean->rotation_deg, mean->tilt_deg - h_deg}, {mean->rotation_deg, mean->tilt_deg + h_deg});
    const std::vector<hal::TurntablePosition> deviation = centredMovingMeans(readback, window, *mean);
    for (std::size_t k = 0; k < deviation.size(); ++k) {
        const double d_rot_deg = deviation[k].rotation_deg;
        const double d_tilt_deg = deviation[k].tilt_deg;
        CentroidSample &c = centroids[k];
        c.x_px -= (d_rotation.x_px * d_rot_deg + d_tilt.x_px * d_tilt_deg) / (2.0 * h_deg);
        c.y_px -= (d_rotation.y_px * d_rot_deg + d_tilt.y_px * d_tilt_deg) / (2.0 * h_deg);
    }
    return true;
}

// The readbacks of the static pattern's attitude samples smoothed by a centred moving mean
// over `window` samples of the same step (the window shrinks symmetrically at a step's
// ends), so that a readback's own white noise is not added to the attitudes while the
// table's slow motion is still followed. NaN where a sample has no readback.
std::vector<hal::TurntablePosition> smoothedAttitudeReadbacks(const std::vector<AttitudeRecord> &attitudes, int window)
{
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    std::vector<hal::TurntablePosition> out(attitudes.size(), hal::TurntablePosition{kNaN, kNaN});
    std::size_t begin = 0;
    while (begin < attitudes.size()) {
        std::size_t end = begin;
        std::vector<std::size_t> with_readback;  // of this step, in sample order
        std::vector<hal::TurntablePosition> readbacks;
        for (; end < attitudes.size() && attitudes[end].step_index == attitudes[begin].step_index; ++end) {
            const AttitudeRecord &a = attitudes[end];
            if (std::isfinite(a.readback_rotation_deg) && std::isfinite(a.readback_tilt_deg)) {
                with_readback.push_back(end);
                readbacks.push_back({a.readback_rotation_deg, a.readback_tilt_deg});
            }
        }
        const std::vector<hal::TurntablePosition> means = centredMovingMeans(readbacks, window, {0.0, 0.0});
        for (std::size_t k = 0; k < means.size(); ++k)
            out[with_readback[k]] = means[k];
        begin = end;
    }
    return out;
}

} // namespace

PixelScale pixelScaleOf(const PlanInstrument &instrument)
{
    return PixelScale::fromFieldOfView(Angle::degrees(instrument.field_of_view_deg), instrument.width_px);
}

void StepCentroids::add(double x_px, double y_px, double energy_adu, std::uint32_t flags,
                        double readback_rotation_deg, double readback_tilt_deg, double timestamp_s, bool keep_readback)
{
    ++recorded;
    if ((flags & kCaptureLost) != 0 || !std::isfinite(x_px) || !std::isfinite(y_px))
        return;
    usable.push_back({x_px, y_px});
    saturated += (flags & kCaptureSaturated) != 0 ? 1 : 0;
    if (std::isfinite(timestamp_s)) {
        timestamp_sum_s += timestamp_s;
        ++timestamp_count;
        first_timestamp_s = std::isnan(first_timestamp_s) ? timestamp_s : std::min(first_timestamp_s, timestamp_s);
        last_timestamp_s = std::isnan(last_timestamp_s) ? timestamp_s : std::max(last_timestamp_s, timestamp_s);
    }
    usable_energy_adu += energy_adu;
    const bool has_readback = std::isfinite(readback_rotation_deg) && std::isfinite(readback_tilt_deg);
    if (keep_readback) {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        usable_readback.push_back(has_readback ? hal::TurntablePosition{readback_rotation_deg, readback_tilt_deg}
                                               : hal::TurntablePosition{nan, nan});
    }
    if (has_readback) {
        readback_rotation_sum_deg += readback_rotation_deg;
        readback_tilt_sum_deg += readback_tilt_deg;
        ++readback_count;
    }
}

double StepCentroids::meanTimeS() const
{
    return timestamp_count > 0 ? timestamp_sum_s / timestamp_count : std::numeric_limits<double>::quiet_NaN();
}

std::optional<hal::TurntablePosition> StepCentroids::meanReadback() const
{
    if (readback_count == 0)
        return std::nullopt;
    return hal::TurntablePosition{readback_rotation_sum_deg / readback_count, readback_tilt_sum_deg / readback_count};
}

StepCentroids StepCentroids::of(std::span<const CaptureCentroid> captures, bool keep_readback)
{
    StepCentroids step;
    step.usable.reserve(captures.size());
    for (const CaptureCentroid &c : captures)
        step.add(c.x_px, c.y_px, c.energy_adu, c.flags, c.readback_rotation_deg, c.readback_tilt_deg, c.timestamp_s,
                 keep_readback);
    return step;
}

StepCentroids StepCentroids::of(const std::vector<CaptureRecord> &captures, bool keep_readback)
{
    StepCentroids step;
    step.usable.reserve(captures.size());
    for (const CaptureRecord &c : captures)
        step.add(c.x_px, c.y_px, c.energy_adu, c.flags, c.readback_rotation_deg, c.readback_tilt_deg, c.timestamp_s,
                 keep_readback);
    return step;
}

SessionData SessionData::load(const Session &session, Plan plan)
{
    SessionData data;
    data.plan = std::move(plan);
    data.schema_version = session.schemaVersion();
    for (const StepOutcome &o : session.steps())
        data.outcomes.emplace_hint(data.outcomes.end(), o.step_index, o);
    // TE single takes the table's motion out capture by capture, and rate compares each
    // capture with its readback: their steps keep every readback.
    std::vector<bool> te_single(data.plan.steps.size(), false);
    for (const PlanStep &step : data.plan.steps)
        if ((step.part == Procedure::TeSingle || step.part == Procedure::Rate) && step.index >= 0 && step.index < static_cast<int>(te_single.size()))
            te_single[static_cast<std::size_t>(step.index)] = true;
    session.forEachStepCentroids([&data, &te_single](int step_index, std::span<const CaptureCentroid> captures) {
        const bool keep = step_index >= 0 && step_index < static_cast<int>(te_single.size())
                          && te_single[static_cast<std::size_t>(step_index)];
        data.captures.emplace_hint(data.captures.end(), step_index, StepCentroids::of(captures, keep));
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
    const PlanGeometry geometry(data.plan.instrument);
    ReferenceUse use;
    use.option = options.te_reference;
    std::vector<std::vector<CentroidSample>> series;
    for (const PlanStep *step : steps) {
        const StepCentroids &captures = capturesOf(data, step->index);
        std::vector<CentroidSample> centroids = captures.usable;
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
        // The table's slow motion during the position is the table's, not the sensor's noise.
        const bool removed = use.option == TableReference::Readback
                             && removeTableMotion(geometry, captures, options.te_readback_window, centroids);
        ++(removed ? use.capture_readback_steps : use.commanded_steps);
        series.push_back(std::move(centroids));
    }
    if (series.empty())
        throw std::invalid_argument(partError(Procedure::TeSingle, "no position has usable centroids"));
    if (use.option == TableReference::Readback && use.commanded_steps > 0)
        result.notes.push_back("te-single: " + std::to_string(use.commanded_steps) + " of "
                               + std::to_string(series.size())
                               + " positions have no readback with every capture; the table's motion is not taken "
                                 "out there");
    result.te_single = temporalErrorFromPositions(series, pixelScaleOf(data.plan.instrument), options.te_single);
    result.te_reference = use;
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
    std::map<int, const PlanStep *> by_index;
    for (const PlanStep *s : steps)
        by_index.emplace(s->index, s);
    ReferenceUse use;
    use.option = options.te_static_reference;
    std::map<int, bool> step_corrected;  // by step: every sample had a readback
    const std::vector<hal::TurntablePosition> readbacks =
        smoothedAttitudeReadbacks(data.attitudes, options.te_static_readback_window);
    for (std::size_t i = 0; i < data.attitudes.size(); ++i) {
        const AttitudeRecord &a = data.attitudes[i];
        if (!std::binary_search(done_indices.begin(), done_indices.end(), a.step_index))
            continue;
        if (!a.valid) {
            ++invalid;
            continue;
        }
        time_s.push_back(a.timestamp_s);
        Eigen::Quaterniond q(a.q_wxyz[0], a.q_wxyz[1], a.q_wxyz[2], a.q_wxyz[3]);
        // The pattern is fixed in the lab and the sensor rides the table: the table's
        // motion away from the step's target, seen by the readback, is taken out of the
        // attitude (simulator frame -> sensor frame, M T(table), T = Ry(rotation) Rx(-tilt)
        // for the method's table, docs/GEOMETRY.md): q T(readback)^-1 T(target).
        const hal::TurntablePosition &readback = readbacks[i];
        const bool has_readback = std::isfinite(readback.rotation_deg) && std::isfinite(readback.tilt_deg);
        const auto [entry, inserted] = step_corrected.emplace(a.step_index, true);
        entry->second = entry->second && has_readback;
        if (use.option == TableReference::Readback && has_readback) {
            const hal::TurntablePosition target = by_index.at(a.step_index)->target;
            q = q * tableRotation(readback.rotation_deg, readback.tilt_deg).conjugate()
                * tableRotation(target.rotation_deg, target.tilt_deg);
        }
        attitudes.push_back(q);
        star_counts.push_back(a.star_count);
    }
    for (const auto &[index, corrected] : step_corrected)
        ++(use.option == TableReference::Readback && corrected ? use.capture_readback_steps : use.commanded_steps);
    if (invalid > 0)
        result.notes.push_back("te-static: " + std::to_string(invalid) + " attitude samples were not valid, left out");
    if (attitudes.size() < 4)
        throw std::invalid_argument(partError(Procedure::TeStatic, "fewer than 4 valid attitude samples"));
    result.te_static = staticTemporalErrorFromAttitudes(time_s, attitudes, options.te_static);
    result.te_static_reference = use;
    toBoresightAxes(*result.te_static);
    std::nth_element(star_counts.begin(), star_counts.begin() + static_cast<long>(star_counts.size() / 2),
                     star_counts.end());
    result.te_static_star_count = star_counts[star_counts.size() / 2];
}

void analyseHsfePart(const SessionData &data, const AnalysisOptions &options, CampaignResult &result)
{
    const PlanGeometry geometry(data.plan.instrument);
    const PartDriftCorrection drift =
        measurePartDrift(data, Procedure::Hsfe, data.doneSteps(Procedure::Hsfe, result.notes), options.drift,
                         tableShiftOf(data, geometry, options.hsfe_reference), result.notes);
    result.drift.push_back(drift.drift);
    std::map<int, std::vector<const PlanStep *>> by_route;
    for (const PlanStep *s : drift.points)
        by_route[s->route_id].push_back(s);
    ReferenceUse use;
    use.option = options.hsfe_reference;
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
            step.centroids = captures.usable;
            drift.apply(s->index, step.centroids);
            if (step.centroids.empty()) {
                result.notes.push_back("hsfe: route " + std::to_string(route_id) + " step "
                                       + std::to_string(s->route_step) + " has no centroid, left out");
                continue;
            }
            // Where the table really put the star: the plan's pixel, moved by the table's
            // deviation from its command.
            const CentroidSample shift = pixelShift(geometry, s->target, referencePosition(data, *s, use));
            step.commanded_px = {s->expected_x_px + shift.x_px, s->expected_y_px + shift.y_px};
            step.energy_adu = captures.usable_energy_adu / static_cast<double>(step.centroids.size());
            route.steps.push_back(std::move(step));
        }
        routes.push_back(std::move(route));
    }
    if (routes.empty())
        throw std::invalid_argument(partError(Procedure::Hsfe, "no route has usable steps"));
    result.hsfe = analyseHsfe(routes, pixelScaleOf(data.plan.instrument), options.hsfe);
    result.hsfe_reference = use;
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
    ReferenceUse use;
    use.option = options.lsfe_reference;
    const PlanGeometry geometry(data.plan.instrument);
    PartDriftCorrection drift =
        measurePartDrift(data, Procedure::Lsfe, data.doneSteps(Procedure::Lsfe, result.notes), options.drift,
                         tableShiftOf(data, geometry, options.lsfe_reference), result.notes);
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
        const hal::TurntablePosition position = referencePosition(data, *s, use);
        std::vector<CentroidSample> centroids = take(s->index);
        drift.apply(s->index, centroids);
        grid.push_back({TableAngles{Angle::degrees(position.rotation_deg), Angle::degrees(position.tilt_deg)},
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
    result.lsfe_reference = use;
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

int FieldPositions::indexOf(const PlanStep &step)
{
    for (std::size_t i = 0; i < pixels_.size(); ++i)
        if (std::fabs(pixels_[i].first - step.expected_x_px) < 1e-6 && std::fabs(pixels_[i].second - step.expected_y_px) < 1e-6)
            return static_cast<int>(i);
    pixels_.emplace_back(step.expected_x_px, step.expected_y_px);
    return static_cast<int>(pixels_.size() - 1);
}

} // namespace starbench
