#pragma once

#include "core/plan/plan.h"
#include "ui/log/event_log.h"
#include "ui/wizard/procedure_title.h"
#include "ui/wizard/wizard_context.h"

#include <QSize>
#include <QWizard>

namespace starbench::ui {

class ProcedureRunWorkflow;

// The guided test of one procedure: bench check, lab and identification, alignment,
// parameters with the dry run, run, results. The logic is ProcedureRunWorkflow's; the pages
// show it. Closing it during a run asks first, then aborts the run safely and keeps the
// session (resumable with `starbench run --resume`); closing it, or Finish, with a result
// that is not saved in the session asks whether to save it.
class ProcedureWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { BenchCheckPageId, ConditionsPageId, AlignmentPageId, ParametersPageId, RunPageId, ResultsPageId };

    ProcedureWizard(Procedure procedure, WizardContext &context, QWidget *parent = nullptr);
    ~ProcedureWizard() override;
    ProcedureRunWorkflow &workflow() { return *workflow_; }
    // The size it opens at, shrunk to fit a smaller screen (fitToScreen).
    static constexpr QSize kPreferredSize{1280, 900};

    // Cancel, Escape and the window's close button come here.
    void reject() override;
    // Finish comes here.
    void accept() override;

    // File > Resume: continues `recorded` (its procedure's wizard) from the run page, as
    // `starbench run --resume` would. Returns why not (the wizard then only shows why).
    QString resumeRun(ResumableRun recorded);

    // The results page's Next unit: a result not saved yet is settled first (as Finish
    // does), then the next unit's run starts with the same bench, parameters and operator
    // and the run page shows it. Returns why it did not (empty when it started; "kept
    // open" when the operator cancelled the question).
    QString startNextUnit(const QString &serial);

signals:
    // While the run owns the sensor nothing else may capture (a simulated world's random
    // stream would change): the main window pauses its live acquisition in between.
    void runStarted();
    void runFinished();
    // What the workstation's log keeps of a test: its run's start and end, the result
    // saved, the report written.
    void logEntry(starbench::ui::EventLog::Level level, const QString &text);

private:
    // A result not yet saved in the session: asks to save it (Save, Discard or Cancel).
    // False when the wizard is to stay open.
    bool settleUnsavedResult();
    void logMilestones(const QString &title);
    QString title_;

    ProcedureRunWorkflow *workflow_;
};

// The wizard of `procedure` on the context's bench. `context` must outlive it.
ProcedureWizard *makeProcedureWizard(Procedure procedure, WizardContext &context, QWidget *parent = nullptr);

} // namespace starbench::ui
