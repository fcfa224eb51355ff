#include "core/run/lab_conditions.h"
#include "core/units/utc_time.h"
#include "ui/layout/screen_fit.h"
#include "ui/plots/centroid_plot.h"
#include "ui/plots/environment_plot.h"
#include "ui/plots/plot_interaction.h"
#include "ui/wizard/analysis_plots_view.h"
#include "ui/wizard/run_pages.h"
#include "ui/wizard/procedure_run_workflow.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QTableWidget>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

constexpr int kLabPlotMinimumHeight = 200;  // px

QString stateText(RunState state)
{
    switch (state) {
    case RunState::Running: return RunPage::tr("running");
    case RunState::Paused: return RunPage::tr("paused");
    case RunState::Finished: return RunPage::tr("finished");
    case RunState::Aborted: return RunPage::tr("aborted");
    case RunState::Failed: return RunPage::tr("failed");
    case RunState::Held: return RunPage::tr("held for a person");
    }
    return {};
}

} // namespace

RunPage::RunPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Run"));
    setSubTitle(tr("Pause and abort take effect between captures; an aborted run keeps its session and can be resumed."));
    bar_ = new QProgressBar(this);
    bar_->setObjectName(QStringLiteral("runProgress"));
    step_ = new QLabel(this);
    step_->setObjectName(QStringLiteral("stepLabel"));
    eta_ = new QLabel(this);
    eta_->setObjectName(QStringLiteral("etaLabel"));
    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("runStateLabel"));
    state_->setWordWrap(true);
    pause_ = new QPushButton(tr("Pause"), this);
    pause_->setObjectName(QStringLiteral("pauseButton"));
    resume_ = new QPushButton(tr("Resume"), this);
    resume_->setObjectName(QStringLiteral("resumeButton"));
    abort_ = new QPushButton(tr("Abort"), this);
    abort_->setObjectName(QStringLiteral("abortButton"));
    clear_fault_ = new QPushButton(tr("Clear turntable fault"), this);
    clear_fault_->setObjectName(QStringLiteral("clearFaultButton"));
    clear_fault_->setToolTip(tr("Only once the bench is safe: clears an emergency stop or limit fault that the run may not clear itself."));
    clear_fault_->setEnabled(false);
    centroids_ = new CentroidPlot(this);
    centroids_->setObjectName(QStringLiteral("centroidPlot"));
    environment_ = new QwtPlot(this);
    environment_->setObjectName(QStringLiteral("environmentPlot"));
    // Tall enough for its axis titles ("temperature (°C)") to be read whole.
    environment_->setMinimumHeight(kLabPlotMinimumHeight);
    environment_zoom_ = new LivePlotView(*environment_);
    analysis_ = new AnalysisPlotsView(this);
    analysis_->setObjectName(QStringLiteral("liveAnalysis"));
    analysis_->setMinimumHeight(kLabPlotMinimumHeight);  // its plots shrink rather than outgrow the screen
    events_ = new QListWidget(this);
    events_->setObjectName(QStringLiteral("runEvents"));
    events_->setMaximumHeight(80);
    parts_ = new QTableWidget(0, 4, this);
    parts_->setObjectName(QStringLiteral("partSteps"));
    parts_->setHorizontalHeaderLabels({tr("Part"), tr("Status"), tr("Progress"), tr("Detail")});
    parts_->verticalHeader()->hide();
    parts_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    parts_->setSelectionMode(QAbstractItemView::NoSelection);
    parts_->horizontalHeader()->setStretchLastSection(true);
    fitColumnsToContents(*parts_);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(pause_);
    buttons->addWidget(resume_);
    buttons->addWidget(abort_);
    buttons->addWidget(clear_fault_);
    buttons->addStretch();
    auto *labels = new QHBoxLayout;
    labels->addWidget(step_);
    labels->addWidget(eta_);
    labels->addStretch();
    auto *live = new QVBoxLayout;
    live->addWidget(centroids_);
    live->addWidget(environment_);
    auto *plots = new QHBoxLayout;
    plots->addLayout(live, 1);
    plots->addWidget(analysis_, 2);
    auto *controls = new QVBoxLayout;
    controls->addWidget(bar_);
    controls->addLayout(labels);
    controls->addWidget(state_);
    controls->addLayout(buttons);
    controls->addStretch();
    auto *top = new QHBoxLayout;  // the step list beside the controls: no height taken from the plots
    top->addLayout(controls, 1);
    top->addWidget(parts_, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(plots, 1);
    layout->addWidget(events_);

    connect(pause_, &QPushButton::clicked, this, [this] { workflow_.run().pause(); });
    connect(resume_, &QPushButton::clicked, this, [this] { workflow_.run().resume(); });
    connect(abort_, &QPushButton::clicked, this, [this] { workflow_.run().abort(); });
    connect(clear_fault_, &QPushButton::clicked, this, &RunPage::clearFault);
    connect(&workflow_, &ProcedureRunWorkflow::runReplaced, this, [this, plots] {
        // The next unit: its run starts from an empty page.
        centroids_->clear();
        environment_->detachItems();
        environment_->replot();
        auto *fresh = new AnalysisPlotsView(this);
        fresh->setObjectName(QStringLiteral("liveAnalysis"));
        fresh->setMinimumHeight(kLabPlotMinimumHeight);
        delete plots->replaceWidget(analysis_, fresh);
        analysis_->deleteLater();
        analysis_ = fresh;
        events_->clear();
        bindRun();
        emit completeChanged();
    });
    bindRun();
}

void RunPage::bindRun()
{
    WizardRun &run = workflow_.run();
    connect(&run, &WizardRun::progressChanged, this, &RunPage::showProgress);
    connect(&run, &WizardRun::stepCommitted, this, &RunPage::addStep);
    connect(&run, &WizardRun::eventLogged, this, &RunPage::addRunEvent);
    connect(&run, &WizardRun::analysisStarted, this, &RunPage::showAnalysing);
    connect(&run, &WizardRun::ended, this, &RunPage::showEnd);
    connect(&run, &WizardRun::partsChanged, this, &RunPage::showParts);
    connect(&run.provisional(), &ProvisionalAnalysis::updated, this,
            [this](const std::shared_ptr<const AnalysisSnapshot> &snapshot) {
                if (!workflow_.run().finalSnapshot())  // one in flight at the end is older than the result
                    analysis_->showSnapshot(*snapshot);
            });
    connect(&run, &WizardRun::started, this, [this] {
        showProgress(workflow_.run().progress());
        showParts();
    });
    showProgress(run.progress());
    showParts();
}

void RunPage::showParts()
{
    const std::vector<PartLine> &lines = workflow_.run().parts().lines();
    parts_->setRowCount(static_cast<int>(lines.size()));
    for (int row = 0; row < static_cast<int>(lines.size()); ++row) {
        const PartLine &line = lines[static_cast<std::size_t>(row)];
        const QString name = line.key == QLatin1String("analysis") ? tr("analysis") : line.key;
        const QStringList cells{name, PartProgress::statusText(line.status), PartProgress::progressText(line),
                                line.detail};
        for (int column = 0; column < cells.size(); ++column) {
            QTableWidgetItem *item = parts_->item(row, column);
            if (!item) {
                item = new QTableWidgetItem;
                parts_->setItem(row, column, item);
            }
            item->setText(cells[column]);
            item->setToolTip(column == 3 ? cells[column] : QString());
        }
        QColor colour = palette().color(QPalette::Text);
        if (line.status == PartStatus::Failed)
            colour = QColor(180, 0, 0);
        else if (line.status == PartStatus::Done)
            colour = QColor(0, 120, 0);
        else if (line.status == PartStatus::Running)
            colour = QColor(0, 60, 160);
        parts_->item(row, 1)->setForeground(colour);
    }
    parts_->setFixedHeight(heightForRows(*parts_, std::max(1, parts_->rowCount())));
}

bool RunPage::isComplete() const
{
    return workflow_.run().hasEnded();
}

void RunPage::showProgress(const RunProgress &progress)
{
    bar_->setRange(0, std::max(1, progress.steps_total));
    bar_->setValue(progress.steps_done);
    step_->setText(tr("step %1 / %2").arg(std::min(progress.steps_done + 1, progress.steps_total)).arg(progress.steps_total));
    eta_->setText(tr("ETA %1 (bench time)").arg(formatBenchTime(progress.eta_s)));
    QString state = stateText(progress.state);
    if (!progress.message.empty())
        state += QStringLiteral(": ") + QString::fromStdString(progress.message);
    state_->setText(state);
    const bool running = workflow_.run().isRunning();
    pause_->setEnabled(running && progress.state == RunState::Running);
    resume_->setEnabled(running && progress.state == RunState::Paused);
    abort_->setEnabled(running);
    clear_fault_->setEnabled(running && progress.held);
    if (!progress.held && hold_notice_)
        hold_notice_->close();
    if (progress.held && !hold_notice_) {
        // Window-modal and not blocking: the run waits, the page stays live behind it.
        hold_notice_ = new QMessageBox(QMessageBox::Warning, tr("Run held"),
                                       tr("The run is held and waits for you:\n%1\n\nMake the bench safe and clear the cause "
                                          "(Clear turntable fault for an emergency stop or a limit switch), then Resume.")
                                           .arg(QString::fromStdString(progress.message)),
                                       QMessageBox::Ok, this);
        hold_notice_->setObjectName(QStringLiteral("holdNotice"));
        hold_notice_->setAttribute(Qt::WA_DeleteOnClose);
        hold_notice_->open();
    }
}

void RunPage::clearFault()
{
    const QString problem = workflow_.run().clearTurntableFault();
    const QString text = problem.isEmpty() ? tr("turntable fault cleared by the operator; resume when ready") : problem;
    listEvent(EventRecord{0.0, utcNow(UtcPrecision::Milliseconds), EventLevel::Warning, text.toStdString()});
}

void RunPage::addStep(const StepRecords &step)
{
    for (const CaptureRecord &c : step.captures)
        if (std::isfinite(c.x_px) && std::isfinite(c.y_px))
            centroids_->addCentroid(c.timestamp_s, c.x_px, c.y_px);
    const auto &readings = workflow_.run().environment();
    if (!readings.empty() && !step.environment.empty()) {
        buildEnvironmentPlot(*environment_, readings, workflow_.context().run_options.lab);
        environment_zoom_->update();
    }
}

void RunPage::addRunEvent(const RunEvent &event)
{
    if (runPageListsEvent(event))
        listEvent(event.record);
}

void RunPage::listEvent(const EventRecord &event)
{
    auto *item = new QListWidgetItem(QString::fromStdString(event.text), events_);
    if (event.level != EventLevel::Info)
        item->setForeground(event.level == EventLevel::Error ? QColor(180, 0, 0) : QColor(160, 100, 0));
    events_->scrollToBottom();
}

void RunPage::showAnalysing()
{
    showProgress(workflow_.run().progress());
    state_->setText(tr("Analysing… every step is in; the session is being closed and analysed."));
}

void RunPage::showEnd()
{
    WizardRun &run = workflow_.run();
    showProgress(run.progress());
    if (run.finalSnapshot())
        analysis_->showSnapshot(*run.finalSnapshot());
    if (!run.problem().isEmpty())
        state_->setText(run.problem());
    else if (run.summary())
        state_->setText(tr("Finished: %1 steps done, %2 skipped, %3 failed; bench time %4. The session is closed.")
                            .arg(run.summary()->steps_done)
                            .arg(run.summary()->steps_skipped)
                            .arg(run.summary()->steps_failed)
                            .arg(formatBenchTime(run.summary()->bench_duration_s)));
    emit completeChanged();
}

} // namespace starbench::ui
