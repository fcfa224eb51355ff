#include "ui/wizard/provisional_analysis.h"

#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <chrono>
#include <exception>
#include <set>

namespace starbench::ui {
namespace {

bool planHasPart(const Plan &plan, Procedure part)
{
    return std::any_of(plan.steps.begin(), plan.steps.end(), [part](const PlanStep &s) { return s.part == part; });
}

// The recorded data without the HSFE steps of routes still in progress (the drift
// reference visits, which belong to no route, stay).
SessionData withCompleteRoutesOnly(const SessionData &recorded)
{
    std::set<int> incomplete;
    for (const PlanStep &step : recorded.plan.steps)
        if (step.part == Procedure::Hsfe && !step.drift_reference && recorded.outcomes.count(step.index) == 0)
            incomplete.insert(step.route_id);
    if (incomplete.empty())
        return recorded;
    SessionData data = recorded;
    for (const PlanStep &step : recorded.plan.steps)
        if (step.part == Procedure::Hsfe && !step.drift_reference && incomplete.count(step.route_id) != 0) {
            data.outcomes.erase(step.index);
            data.captures.erase(step.index);
        }
    return data;
}

template <typename Analyse>
void analysePart(Analyse analyse, AnalysisSnapshot &snapshot)
{
    try {
        analyse();
    } catch (const std::exception &e) {
        snapshot.part_problems.push_back(e.what());
    }
}

} // namespace

std::vector<std::vector<CentroidSample>> teCentroidsOf(const CampaignResult &result,
                                                       const std::map<int, StepCentroids> &captures)
{
    std::vector<std::vector<CentroidSample>> out;
    out.reserve(result.te_positions.size());
    for (const TePositionSummary &position : result.te_positions) {
        const auto it = captures.find(position.step_index);
        out.push_back(it != captures.end() ? it->second.usable : std::vector<CentroidSample>{});
    }
    return out;
}

AnalysisSnapshot analyseRecordedSteps(const SessionData &recorded, const AnalysisOptions &options)
{
    const auto start = std::chrono::steady_clock::now();
    AnalysisSnapshot snapshot;
    snapshot.steps_recorded = static_cast<int>(recorded.outcomes.size());
    snapshot.steps_total = static_cast<int>(recorded.plan.steps.size());
    CampaignResult &result = snapshot.result;
    result.procedure = procedureName(recorded.plan.parameters.procedure);
    result.options = options;
    result.pixel_angle_arcsec = pixelScaleOf(recorded.plan.instrument).pixelAngle().inArcseconds();
    const Plan &plan = recorded.plan;
    if (planHasPart(plan, Procedure::TeSingle))
        analysePart([&] { analyseTeSinglePart(recorded, options, result); }, snapshot);
    if (planHasPart(plan, Procedure::TeStatic))
        analysePart([&] { analyseTeStaticPart(recorded, options, result); }, snapshot);
    if (planHasPart(plan, Procedure::Hsfe)) {
        // The first routes all run along X: their axis is shown before any Y route is done.
        AnalysisOptions one_axis_so_far = options;
        one_axis_so_far.hsfe.require_both_axes = false;
        analysePart([&] { analyseHsfePart(withCompleteRoutesOnly(recorded), one_axis_so_far, result); }, snapshot);
        result.options = options;
    }
    if (planHasPart(plan, Procedure::Lsfe))
        analysePart([&] { analyseLsfePart(recorded, options, result); }, snapshot);
    if (!result.te_single)
        result.te_positions.clear();  // a part that threw may have left summaries without sigmas
    snapshot.te_centroids = teCentroidsOf(result, recorded.captures);
    snapshot.compute_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return snapshot;
}

ProvisionalAnalysis::ProvisionalAnalysis(QObject *parent) : QObject(parent)
{
    wait_.setSingleShot(true);
    connect(&wait_, &QTimer::timeout, this, &ProvisionalAnalysis::schedule);
    connect(&watcher_, &QFutureWatcher<AnalysisSnapshot>::finished, this, &ProvisionalAnalysis::finished);
}

ProvisionalAnalysis::~ProvisionalAnalysis()
{
    watcher_.waitForFinished();
}

void ProvisionalAnalysis::begin(const Plan &plan)
{
    watcher_.waitForFinished();
    recorded_ = SessionData{};
    recorded_.plan = plan;
    latest_.reset();
    dirty_ = false;
    stopped_ = false;
    catch_up_ = false;
    wait_.stop();
    since_launch_.invalidate();
}

void ProvisionalAnalysis::addStep(const StepRecords &step)
{
    const int index = step.outcome.step_index;
    recorded_.outcomes[index] = step.outcome;
    if (!step.captures.empty())
        recorded_.captures[index] = StepCentroids::of(step.captures);
    recorded_.attitudes.insert(recorded_.attitudes.end(), step.attitudes.begin(), step.attitudes.end());
    dirty_ = true;
    schedule();
}

void ProvisionalAnalysis::stop()
{
    stopped_ = true;
    wait_.stop();
}

void ProvisionalAnalysis::catchUp()
{
    stop();
    catch_up_ = dirty_;
    if (catch_up_ && !watcher_.isRunning()) {
        catch_up_ = false;
        launch();
    }
}

void ProvisionalAnalysis::schedule()
{
    if (!dirty_ || stopped_ || watcher_.isRunning() || wait_.isActive())
        return;
    const qint64 since_ms = since_launch_.isValid() ? since_launch_.elapsed() : interval_ms_;
    if (since_ms >= interval_ms_)
        launch();
    else
        wait_.start(static_cast<int>(interval_ms_ - since_ms));
}

void ProvisionalAnalysis::launch()
{
    dirty_ = false;
    since_launch_.start();
    auto data = std::make_shared<const SessionData>(recorded_);  // the worker's own copy
    watcher_.setFuture(QtConcurrent::run([data] { return analyseRecordedSteps(*data); }));
}

void ProvisionalAnalysis::finished()
{
    latest_ = std::make_shared<const AnalysisSnapshot>(watcher_.result());
    emit updated(latest_);
    if (catch_up_) {
        catch_up_ = false;
        launch();
        return;
    }
    schedule();
}

} // namespace starbench::ui
