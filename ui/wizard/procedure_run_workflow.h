#pragma once

#include "core/campaign/run_preparation.h"
#include "core/geometry/camera_model.h"
#include "ui/planner/pixel_angle_text.h"
#include "ui/planner/planner_fields.h"
#include "ui/wizard/bench_check.h"
#include "ui/wizard/lab_identity.h"
#include "ui/wizard/star_alignment.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_run.h"

#include <QDateTime>
#include <QFutureWatcher>
#include <QMap>
#include <QObject>
#include <optional>

namespace starbench::ui {

class EventLog;
class JogController;
class LiveAcquisition;

// The guided test of one procedure without widgets, in the wizard's order:
// bench check -> lab conditions and identification -> alignment -> parameters with the
// dry run -> run -> results. Each stage says whether the wizard may go on and, if not,
// why. Lives on the UI thread; the pages only show it and forward what the operator does.
class ProcedureRunWorkflow : public QObject {
    Q_OBJECT
public:
    ProcedureRunWorkflow(Procedure procedure, WizardContext &context, QObject *parent = nullptr);
    ~ProcedureRunWorkflow() override;

    Procedure procedure() const { return procedure_; }
    WizardContext &context() { return context_; }
    const CameraModel &camera() const { return camera_; }

    // 1. Bench check, on a worker thread (a frame takes an exposure); benchCheckFinished.
    void startBenchCheck();
    bool benchCheckRunning() const { return check_watcher_.isRunning(); }
    const std::optional<BenchCheckResult> &benchCheck() const { return bench_check_; }
    bool benchCheckPassed() const { return bench_check_ && bench_check_->allPass(); }

    // 2. Lab conditions against the run's limits, and who and what is tested.
    LabStatus readLab() const;
    void setIdentity(const UnitIdentity &identity);
    const UnitIdentity &identity() const { return identity_; }
    // Why the identity may not start a run: a serial that does not match the pattern, or a
    // serial or model that cannot name the unit's folder (UnitFolders::nameProblem).
    QString identityProblem() const { return identityProblemOf(identity_); }
    // With an operator session in the context: the operator is the signed-in one.
    bool operatorFromSignIn() const { return context_.operator_session != nullptr; }
    // The bench check of the equipment named by registry entry (the identity's
    // registered_equipment), as `starbench run --registered-equipment` makes it: each entry
    // resolved from the archive registry, and an item past its calibration due date refused
    // unless the identity allows it. Empty when the run may go on (the items and their events
    // are kept for the run's session), else why, naming the entry or the item.
    QString checkEquipment();

    // 3. Alignment: the live view and the jog of the bench, made on first use.
    void startAlignment();
    void stopAlignment();
    LiveAcquisition &liveAcquisition();
    JogController &jog();
    EventLog &log() { return *log_; }
    // Of the last live frame with a star; nothing before one.
    std::optional<StarOffset> starOffset() const;
    // Moves the table so that the star lands on the principal point; false (with
    // alignmentProblem) when there is no star yet or the table refuses the move.
    bool centreStar();
    QString alignmentProblem() const { return alignment_problem_; }

    // 4. Plan parameters, each by its dotted name; every change rebuilds the plan and its
    // dry run. The planner's fields: the seed, the short-travel order where positions are
    // random (te-single, lsfe), and the parameters of every part of the procedure. The
    // HSFE micro-step is typed as an angle (isTypedAsAngle), the rest as the planner types
    // them. With a memory in the context the fields start from the procedure's last run
    // (a remembered text that is no longer taken is dropped) and the identity from its
    // operator and model.
    // The fields the plan uses now; acceptance's grow with the parts it includes.
    std::vector<const PlannerField *> parameterFields() const;
    // Every field the page offers: parameterFields() and, for acceptance, the fields of every
    // part it can include (shown while that part is included).
    const std::vector<const PlannerField *> &offeredParameterFields() const { return fields_; }
    bool isParameterUsed(const QString &name) const;
    // Acceptance: whether it runs `part` after the method's four (acceptance.include, kept
    // in kAcceptanceIncludable's order; remembered with the texts). setIncluded rebuilds
    // the plan; it throws std::invalid_argument for a part acceptance cannot include or
    // when this wizard's procedure is not acceptance.
    bool isIncluded(Procedure part) const;
    void setIncluded(Procedure part, bool included);
    QString parameterText(const QString &name) const { return texts_.value(name); }
    // Returns why the text is refused for this field; empty when it is taken.
    QString setParameter(const QString &name, const QString &text);
    QString parameterProblem(const QString &name) const { return field_problems_.value(name); }
    // What a field typed as an angle is in pixels ("= 0.2857 px"); empty for other fields
    // and while its text is refused.
    QString parameterEquivalent(const QString &name) const { return equivalents_.value(name); }
    const PlanParameters &parameters() const { return parameters_; }
    // The side of the window in which each step first looks for the star (the run's
    // acquisition_window_px, pixels): wider for a sensor mounted with a larger error.
    // Returns why the text is refused (not an integer, outside window_px..kMaxAcquisitionWindowPx), leaving
    // the run's value as it was; empty when it is taken.
    QString setAcquisitionWindow(const QString &text);
    int acquisitionWindowPx() const { return context_.run_options.acquisition_window_px; }
    const std::optional<PreparedRun> &preview() const { return preview_; }
    // The plan may run: every field taken and the dry run without problems.
    bool planAccepted() const { return planProblem().isEmpty(); }
    QString planProblem() const;

    // 5. The run, into a new session in the context's folder; false with runProblem.
    bool startRun();
    QString runProblem() const { return run_problem_; }
    WizardRun &run() { return *run_; }
    // {lab folder}/{model}/{serial}/{procedure}-{utc}.starbench (UnitFolders); throws
    // std::invalid_argument for a model or serial that cannot name a folder.
    QString newSessionPath() const;

    // An interrupted run continued (File > Resume): the identity from its header, the run
    // on its own bench (WizardContext::open_resumable). Returns why not, empty when it goes.
    QString resumeRun(ResumableRun recorded);

    // 7. The next unit: the same bench (its check stands), parameters, equipment and
    // operator; only the serial is new, and the notes are cleared. Once the current run
    // has ended, replaces it with a new one (runReplaced) and starts it. Returns why it did
    // not start (the serial's problem, the run's), empty when it did.
    QString startNextUnit(const QString &serial);
    // Why `serial` may not be the next unit's (as identityProblem); empty when it may.
    QString nextUnitProblem(const QString &serial) const;
    // The units tested so far in this wizard, in order, the current one last.
    struct TestedUnit {
        QString serial;
        QString session_path;
        std::optional<UnitVerdict> verdict;  // nothing: no result (aborted, failed)
        bool result_saved = false;
    };
    std::vector<TestedUnit> testedUnits() const;

    // 6. The report: proposed in the reports folder (beside the session when none is set),
    // named after the session (reportFileName).
    QString proposedReportPath() const;

signals:
    void benchCheckFinished();
    void identityChanged();
    void alignmentChanged();
    void previewChanged();
    void runStarted();
    void runFinished();
    // run() is a new WizardRun (the next unit's); the old one is deleted later.
    void runReplaced();

private:
    QString identityProblemOf(const UnitIdentity &identity) const;
    void connectRun();
    void rebuildPreview();
    // Reads one field's text into `parameters` (an angle through its pixels, then
    // `equivalent` says how many); returns why it is refused.
    QString parseField(const PlannerField &field, const QString &text, PlanParameters &parameters,
                       QString &equivalent) const;

    Procedure procedure_;
    WizardContext &context_;
    CameraModel camera_;
    QFutureWatcher<BenchCheckResult> check_watcher_;
    std::optional<BenchCheckResult> bench_check_;
    UnitIdentity identity_;
    std::vector<CalibratedEquipment> equipment_;  // checkEquipment's items, for the session header
    std::vector<EventRecord> equipment_events_;  // and what the session's events record of them
    EventLog *log_;
    LiveAcquisition *live_ = nullptr;
    JogController *jog_ = nullptr;
    QString alignment_problem_;
    std::vector<const PlannerField *> fields_;  // offered
    std::vector<Procedure> included_;           // acceptance.include
    QMap<QString, QString> texts_;
    QMap<QString, QString> field_problems_;
    QMap<QString, AngleFieldText> angle_fields_;
    QMap<QString, QString> equivalents_;
    PlanParameters parameters_;
    std::optional<PreparedRun> preview_;
    QString plan_problem_;
    QString run_problem_;
    QDateTime run_started_utc_;  // the session's creation time
    WizardRun *run_;
    std::vector<TestedUnit> earlier_units_;  // the next-unit loop's units before the current one
};

} // namespace starbench::ui
