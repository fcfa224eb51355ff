#pragma once

#include "core/campaign/campaign_result.h"
#include "core/run/background_run.h"
#include "core/run/runner.h"
#include "core/session/session_store.h"
#include "ui/wizard/part_progress.h"
#include "ui/wizard/provisional_analysis.h"
#include "ui/wizard/wizard_context.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>
#include <QTimer>
#include <atomic>
#include <memory>
#include <optional>

namespace starbench::ui {

// Whether the run page lists a runner event: the run's own (started, paused, held, ended ...)
// and every warning and error; a step's progress is in the bar.
bool runPageListsEvent(const RunEvent &event);

// One test run of a wizard, recorded as `starbench run` records it: the session is
// created with the header core/campaign/run_preparation.h builds, the runner works on a
// BackgroundRun thread, and when every step is in the session is closed and analysed on
// the thread pool (the UI keeps turning meanwhile). The runner's observer runs on the
// run's thread; what it sees is handed to this object's (the UI) thread with queued calls
// and re-emitted there; the committed steps also feed the provisional analysis. Lives on
// the UI thread.
class WizardRun : public QObject {
    Q_OBJECT
public:
    explicit WizardRun(WizardContext &context, QObject *parent = nullptr);
    // Aborts a run still going and waits for its thread: the session keeps its committed
    // steps. Waits for a closing analysis in flight: the session is closed all the same.
    ~WizardRun() override;

    // Creates the session at `path` (refused when it exists) and starts the run on the
    // context's run bench. Throws SessionError, hal::DeviceFault or std::invalid_argument
    // saying why nothing started. `notes` go into the session's event log first.
    // `run_events` (the equipment's, as `starbench run` records them) go in before the notes,
    // stamped with the bench's clock and the wall time.
    void start(const Plan &plan, const SessionIdentity &identity, const QString &notes, const QString &path,
               const std::vector<EventRecord> &run_events = {});

    // Continues an OPEN session (WizardContext::open_resumable's, with the checks of
    // `starbench run --resume`) on its own bench: the committed steps stay, the rest runs.
    // Throws std::invalid_argument for a broken specification file of the unit's model.
    void resume(ResumableRun recorded);
    // The steps that were in the session before a resumed run went on; empty for a new one.
    const std::vector<StepOutcome> &resumedSteps() const { return resumed_; }

    bool isStarted() const { return background_ != nullptr; }
    // The run's thread is still going (not yet the closing analysis).
    bool isRunning() const { return background_ && !run_over_; }
    bool isPaused() const { return progress_.state == RunState::Paused; }
    // The finished run's session is being closed and analysed on a worker.
    bool isAnalysing() const { return analysing_; }
    // Everything is over: the run, and for a finished run its close and analysis.
    bool hasEnded() const { return ended_; }
    void pause();
    void resume();
    void abort();
    // A hold point: the run pauses once `committed_steps` steps in all are committed
    // (checked on the run's thread, so exactly there). Before or during the run; <= 0:
    // none.
    void pauseAfterSteps(int committed_steps) { pause_after_steps_ = committed_steps; }
    // Requests an abort and blocks until the run's thread has stopped the table and ended.
    void abortAndWait();
    // The operator's explicit clear of the run bench's turntable fault, while the run is
    // held for a person (an emergency stop, a limit switch); never called by the run itself.
    // Returns the problem, or an empty text when the table reports no fault any more.
    QString clearTurntableFault();
    // The turntable the run drives (its own bench's or the context's); null before start.
    hal::Turntable *runTurntable() const { return run_bench_ ? run_bench_->turntable.get() : nullptr; }

    const RunProgress &progress() const { return progress_; }
    const std::optional<RunSummary> &summary() const { return summary_; }
    QString sessionPath() const { return session_path_; }
    // The limits the run is judged against and where they came from ("SIM-1 acceptance
    // (:/specs/sim-1.json), 2 set in Settings"; empty with no limits at all).
    const SpecificationLimits &limits() const { return limits_; }
    QString limitsSource() const { return limits_source_; }
    bool sessionClosed() const { return closed_; }
    // Why the run or its analysis failed (a session that could not record, too little data).
    QString problem() const { return problem_; }
    const std::optional<CampaignResult> &result() const { return result_; }
    const std::vector<EnvironmentRecord> &environment() const { return environment_; }
    // The steps committed so far, analysed provisionally while the run goes.
    ProvisionalAnalysis &provisional() { return provisional_; }
    // Each part's status and the analysis', for the run page's step list (partsChanged).
    const PartProgress &parts() const { return parts_; }
    // The final result with its TE centroids, for the plots; null until it is in.
    const std::shared_ptr<const AnalysisSnapshot> &finalSnapshot() const { return final_snapshot_; }

    // Adds the analysis to the session, as `starbench run` does. Throws SessionError.
    void saveResult();
    bool resultSaved() const { return saved_; }
    // Writes the report (HTML or PDF, by the extension). Throws ui::ReportError or
    // std::invalid_argument naming what failed.
    void writeReport(const QString &path, const QStringList &notes);

signals:
    void started();
    void progressChanged(const starbench::RunProgress &progress);
    void stepCommitted(const starbench::StepRecords &step);
    void eventLogged(const starbench::RunEvent &event);
    // The run's thread ended with every step in: the close and analysis begin.
    void analysisStarted();
    void partsChanged();
    // The run has ended (finished, aborted or failed); a finished run is closed and analysed.
    void ended();
    void resultStored();
    void reportWritten(const QString &path);

private:
    struct ClosingAnalysis {
        bool closed = false;
        std::optional<AnalysisSnapshot> snapshot;
        QString problem;
    };

    // The unit's specification under the Settings' limits: sets limits() and limitsSource().
    std::optional<UnitSpecification> judgeBySpecification(const std::string &uut_model);
    // The runner on a BackgroundRun over session_ on run_bench_.
    void launch(const Plan &plan, RunOptions options);
    void collect();
    void analysed();
    void finishEnd();

    WizardContext &context_;
    std::optional<hal::Bench> own_bench_;  // a fresh bench for the run, when the context builds one
    hal::Bench *run_bench_ = nullptr;      // the bench the run drives (own_bench_ or the context's)
    std::unique_ptr<Session> session_;
    std::unique_ptr<Runner> runner_;
    std::unique_ptr<BackgroundRun> background_;
    QTimer poll_;
    std::atomic<int> pause_after_steps_{0};
    std::atomic<int> steps_committed_{0};  // counted on the run's thread
    ProvisionalAnalysis provisional_;
    PartProgress parts_;
    QFutureWatcher<ClosingAnalysis> closing_;
    std::shared_ptr<const AnalysisSnapshot> final_snapshot_;
    RunProgress progress_;
    std::optional<RunSummary> summary_;
    std::optional<CampaignResult> result_;
    std::vector<EnvironmentRecord> environment_;
    QString session_path_;
    SpecificationLimits limits_;
    QString limits_source_;
    QString problem_;
    QString notes_;
    std::vector<StepOutcome> resumed_;
    bool run_over_ = false;  // the run's thread is joined
    bool analysing_ = false;
    bool ended_ = false;
    bool closed_ = false;
    bool saved_ = false;
};

} // namespace starbench::ui
