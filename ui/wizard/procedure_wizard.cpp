#include "ui/wizard/procedure_wizard.h"

#include "ui/layout/screen_fit.h"
#include "ui/wizard/run_pages.h"
#include "ui/wizard/setup_pages.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/wizard_run.h"

#include <QMessageBox>

namespace starbench::ui {

QString procedureTitle(Procedure procedure)
{
    switch (procedure) {
    case Procedure::TeStatic: return ProcedureWizard::tr("Static temporal error test (te-static)");
    case Procedure::TeSingle: return ProcedureWizard::tr("Single-star temporal error test (te-single)");
    case Procedure::Hsfe: return ProcedureWizard::tr("High spatial frequency error test (hsfe)");
    case Procedure::Lsfe: return ProcedureWizard::tr("Low spatial frequency error test (lsfe)");
    case Procedure::Acceptance: return ProcedureWizard::tr("Acceptance test (all procedures)");
    case Procedure::Sensitivity: return ProcedureWizard::tr("Sensitivity and limiting magnitude test (sensitivity)");
    case Procedure::Rate: return ProcedureWizard::tr("Accuracy under angular rate test (rate)");
    case Procedure::Thermal: return ProcedureWizard::tr("Thermal stability test, bias against temperature (thermal)");
    }
    return {};
}

ProcedureWizard::ProcedureWizard(Procedure procedure, WizardContext &context, QWidget *parent)
    : QWizard(parent), workflow_(new ProcedureRunWorkflow(procedure, context, this))
{
    setObjectName(QStringLiteral("testWizard"));
    setWindowTitle(procedureTitle(procedure));
    setOption(QWizard::NoBackButtonOnLastPage);
    setPage(BenchCheckPageId, new BenchCheckPage(*workflow_, this));
    setPage(ConditionsPageId, new ConditionsPage(*workflow_, this));
    setPage(AlignmentPageId, new AlignmentPage(*workflow_, this));
    setPage(ParametersPageId, new ParametersPage(*workflow_, this));
    setPage(RunPageId, new RunPage(*workflow_, this));
    setPage(ResultsPageId, new ResultsPage(*workflow_, this));
    // Room for the run's plots and the results table, within the screen.
    fitToScreen(*this, kPreferredSize);
    connect(workflow_, &ProcedureRunWorkflow::runStarted, this, &ProcedureWizard::runStarted);
    connect(workflow_, &ProcedureRunWorkflow::runFinished, this, &ProcedureWizard::runFinished);
    title_ = procedureTitle(procedure);
    logMilestones(title_);
    connect(workflow_, &ProcedureRunWorkflow::runReplaced, this, [this] { logMilestones(title_); });
}

QString ProcedureWizard::resumeRun(ResumableRun recorded)
{
    // The bench check, identification, alignment and parameters are the recorded run's.
    setStartId(RunPageId);
    return workflow_->resumeRun(std::move(recorded));
}

QString ProcedureWizard::startNextUnit(const QString &serial)
{
    if (workflow_->run().isRunning())
        return tr("The run is still going.");
    if (const QString problem = workflow_->nextUnitProblem(serial); !problem.isEmpty())
        return problem;  // asked before anything about the current unit
    if (!settleUnsavedResult())
        return tr("The result of unit %1 is not settled yet.").arg(workflow_->identity().serial);
    const QString problem = workflow_->startNextUnit(serial);
    if (workflow_->run().isStarted() && currentId() == ResultsPageId)
        back();  // to the run page, which shows the new run
    return problem;
}

void ProcedureWizard::logMilestones(const QString &title)
{
    WizardRun &run = workflow_->run();
    connect(&run, &WizardRun::started, this, [this, title, &run] {
        emit logEntry(EventLog::Level::Info, tr("%1: run started, session %2").arg(title, run.sessionPath()));
    });
    connect(&run, &WizardRun::ended, this, [this, title, &run] {
        if (!run.summary())
            return;
        const bool finished = run.summary()->state == RunState::Finished;
        emit logEntry(finished ? EventLog::Level::Info : EventLog::Level::Warning,
                      tr("%1: run ended: %2").arg(title, QString::fromStdString(run.summary()->message)));
    });
    connect(&run, &WizardRun::resultStored, this, [this, title, &run] {
        emit logEntry(EventLog::Level::Info, tr("%1: result saved in %2").arg(title, run.sessionPath()));
    });
    connect(&run, &WizardRun::reportWritten, this, [this, title](const QString &path) {
        emit logEntry(EventLog::Level::Info, tr("%1: report written: %2").arg(title, path));
    });
}

ProcedureWizard::~ProcedureWizard() = default;

void ProcedureWizard::reject()
{
    WizardRun &run = workflow_->run();
    if (run.isRunning()) {
        const auto answer = QMessageBox::question(
            this, tr("Abort the run?"),
            tr("The run is still going. Abort it? The table stops, the steps recorded so far stay in the session "
               "and the run can be resumed later."),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes)
            return;
        run.abortAndWait();
    } else if (!settleUnsavedResult()) {
        return;
    }
    QWizard::reject();
}

void ProcedureWizard::accept()
{
    if (!settleUnsavedResult())
        return;
    QWizard::accept();
}

bool ProcedureWizard::settleUnsavedResult()
{
    WizardRun &run = workflow_->run();
    if (!run.result() || run.resultSaved())
        return true;
    QMessageBox question(QMessageBox::Question, tr("Save the result?"),
                         tr("The result is not saved in the session yet, so the session would be listed as not "
                            "analysed. Save it before closing?"),
                         QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    question.setObjectName(QStringLiteral("unsavedResultQuestion"));
    question.setDefaultButton(QMessageBox::Save);
    const int answer = question.exec();
    if (answer == QMessageBox::Discard)
        return true;
    if (answer != QMessageBox::Save)
        return false;
    try {
        run.saveResult();
    } catch (const std::exception &e) {
        QMessageBox::warning(this, tr("Save the result?"),
                             tr("The result could not be saved: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    return true;
}

ProcedureWizard *makeProcedureWizard(Procedure procedure, WizardContext &context, QWidget *parent)
{
    return new ProcedureWizard(procedure, context, parent);
}

} // namespace starbench::ui
