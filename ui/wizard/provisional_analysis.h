#pragma once

#include "core/campaign/campaign_parts.h"
#include "core/campaign/campaign_result.h"
#include "core/session/session_records.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>
#include <string>
#include <vector>

namespace starbench::ui {

// What the analysis plots of a run show: the parts analysed so far (or the final
// result), the TE centroids of every analysed position for the scatter, and why a part
// has no figure yet.
struct AnalysisSnapshot {
    CampaignResult result;
    std::vector<std::vector<CentroidSample>> te_centroids;  // one per result.te_positions entry
    std::vector<std::string> part_problems;                 // "lsfe analysis: ..." for a part not analysed
    int steps_recorded = 0;  // steps with an outcome (done, skipped or failed)
    int steps_total = 0;
    bool final = false;      // the closed session's analysis, not a provisional one
    double compute_ms = 0.0; // wall time the analysis took
};

// The part analyses of core/campaign (the ones analyseSession runs) over the steps
// recorded so far. A part whose data cannot support its analysis yet is left out with
// its reason. HSFE uses only its complete routes: a route's trend is fitted over the
// whole route. With every step recorded the figures equal analyseSession's.
AnalysisSnapshot analyseRecordedSteps(const SessionData &recorded, const AnalysisOptions &options = {});

// The usable centroids of every TE position of `result`, from the recorded captures.
std::vector<std::vector<CentroidSample>> teCentroidsOf(const CampaignResult &result,
                                                       const std::map<int, StepCentroids> &captures);

// Provisional analyses of a run while it records: the committed steps are collected
// here (on the UI thread), and copies of them are analysed on the thread pool, at most
// one at a time and at most once per interval; the newest steps always go into the next
// one, so a slow analysis never queues stale work. Lives on the UI thread.
class ProvisionalAnalysis : public QObject {
    Q_OBJECT
public:
    static constexpr int kDefaultIntervalMs = 1000;

    explicit ProvisionalAnalysis(QObject *parent = nullptr);
    // Waits for an analysis in flight (it only uses its own copy of the data).
    ~ProvisionalAnalysis() override;

    // Starts over for a new run of `plan`.
    void begin(const Plan &plan);
    void addStep(const StepRecords &step);
    // No further analyses (the run has ended with a final result to come); one in flight
    // still reports.
    void stop();
    // The run has ended without a final result: one last analysis of every recorded step,
    // at once (after the one in flight), then no more.
    void catchUp();
    void setMinimumIntervalMs(int interval_ms) { interval_ms_ = interval_ms; }

    const SessionData &recorded() const { return recorded_; }
    int stepsRecorded() const { return static_cast<int>(recorded_.outcomes.size()); }
    bool isAnalysing() const { return watcher_.isRunning(); }
    // The newest provisional analysis; null before the first.
    const std::shared_ptr<const AnalysisSnapshot> &latest() const { return latest_; }

signals:
    void updated(const std::shared_ptr<const starbench::ui::AnalysisSnapshot> &snapshot);

private:
    void schedule();
    void launch();
    void finished();

    SessionData recorded_;
    std::shared_ptr<const AnalysisSnapshot> latest_;
    QFutureWatcher<AnalysisSnapshot> watcher_;
    QTimer wait_;           // the rest of the interval since the last analysis started
    QElapsedTimer since_launch_;
    int interval_ms_ = kDefaultIntervalMs;
    bool dirty_ = false;    // steps came in since the last analysis started
    bool stopped_ = false;
    bool catch_up_ = false; // the last analysis goes as soon as the one in flight reports
};

} // namespace starbench::ui
