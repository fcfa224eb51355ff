#include "core/campaign/campaign_checks.h"
#include "ui/layout/display_path.h"
#include "ui/layout/screen_fit.h"
#include "ui/report/report_format.h"
#include "ui/wizard/analysis_plots_view.h"
#include "ui/wizard/run_pages.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/procedure_wizard.h"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScopeGuard>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

namespace starbench::ui {
namespace {
constexpr int kFiguresShown = 8;
constexpr int kPlotsMinimumHeight = 260;  // px
} // namespace

ResultsPage::ResultsPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Results"));
    setSubTitle(tr("Figures (arcsec) at the level each states, with pass/fail against the specification limits "
                   "(3σ, compared with each figure's 3σ value)."));
    figures_ = new QTableWidget(0, 7, this);
    figures_->setObjectName(QStringLiteral("figuresTable"));
    figures_->setHorizontalHeaderLabels({tr("Figure"), tr("ECSS term"), tr("Value (″)"), tr("Level"), tr("Interval (″)"),
                                         tr("Limit (″)"), tr("Result")});
    fitColumnsToContents(*figures_);
    figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    plots_ = new AnalysisPlotsView(this);
    plots_->setObjectName(QStringLiteral("resultPlots"));
    // Its plots would ask for more than a laptop's screen has; they shrink to this instead.
    plots_->setMinimumHeight(kPlotsMinimumHeight);
    split_ = new QSplitter(Qt::Vertical, this);
    split_->addWidget(figures_);
    split_->addWidget(plots_);
    split_->setStretchFactor(1, 2);
    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("unitVerdictBanner"));
    verdict_->setWordWrap(true);
    session_ = new QLabel(this);
    session_->setObjectName(QStringLiteral("sessionPathLabel"));
    session_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    session_->setWordWrap(true);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("resultStatus"));
    status_->setWordWrap(true);
    save_ = new QPushButton(tr("Save result"), this);
    save_->setObjectName(QStringLiteral("saveResultButton"));
    report_ = new QPushButton(tr("Report…"), this);
    report_->setObjectName(QStringLiteral("reportButton"));
    next_serial_ = new QLineEdit(this);
    next_serial_->setObjectName(QStringLiteral("nextSerialEdit"));
    next_serial_->setPlaceholderText(tr("next unit's serial"));
    next_unit_ = new QPushButton(tr("Next unit"), this);
    next_unit_->setObjectName(QStringLiteral("nextUnitButton"));
    next_unit_->setToolTip(tr("Tests another unit with the same bench, parameters and operator: only its serial is new."));
    tested_units_ = new QLabel(this);
    tested_units_->setObjectName(QStringLiteral("testedUnitsLabel"));
    tested_units_->setWordWrap(true);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(save_);
    buttons->addWidget(report_);
    buttons->addStretch();
    buttons->addWidget(next_serial_);
    buttons->addWidget(next_unit_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(verdict_);
    layout->addWidget(split_, 1);
    layout->addWidget(session_);
    layout->addLayout(buttons);
    layout->addWidget(status_);
    layout->addWidget(tested_units_);
    connect(save_, &QPushButton::clicked, this, &ResultsPage::save);
    connect(next_unit_, &QPushButton::clicked, this, &ResultsPage::nextUnit);
    connect(next_serial_, &QLineEdit::textChanged, this,
            [this](const QString &text) { next_unit_->setEnabled(!text.trimmed().isEmpty()); });
    next_unit_->setEnabled(false);
    connect(report_, &QPushButton::clicked, this, &ResultsPage::report);
}

void ResultsPage::initializePage()
{
    WizardRun &run = workflow_.run();
    session_->setText(tr("Session: %1").arg(displayPath(run.sessionPath())));
    const auto &result = run.result();
    save_->setEnabled(result.has_value() && !run.resultSaved());
    report_->setEnabled(result.has_value());
    status_->setText(run.problem());
    figures_->clearSpans();
    figures_->setRowCount(0);
    verdict_->clear();
    verdict_->setStyleSheet(QString());
    next_serial_->clear();
    showTestedUnits();
    if (!result)
        return;
    showVerdict(unitVerdictOf(*result));
    if (run.finalSnapshot())
        plots_->showSnapshot(*run.finalSnapshot());
    const std::vector<ResultFigure> figures = resultFigures(*result);
    figures_->setRowCount(static_cast<int>(figures.size()));
    for (int row = 0; row < static_cast<int>(figures.size()); ++row) {
        const ResultFigure &f = figures[static_cast<std::size_t>(row)];
        auto *label = new QTableWidgetItem(QString::fromStdString(f.label));
        if (f.model_based)
            label->setToolTip(tr("Not measured: %1").arg(QString::fromStdString(f.model)));
        figures_->setItem(row, 0, label);
        figures_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(f.ecss_term)));
        figures_->setItem(row, 2, new QTableWidgetItem(QString::number(f.value_arcsec, 'f', 4)));
        figures_->setItem(row, 3, new QTableWidgetItem(sigmaLevelText(f.level)));
        figures_->setItem(row, 4, new QTableWidgetItem(
                                      f.has_interval ? QStringLiteral("%1 – %2")
                                                           .arg(f.interval_arcsec.lower, 0, 'f', 4)
                                                           .arg(f.interval_arcsec.upper, 0, 'f', 4)
                                                     : QString()));
        for (const SpecificationCheck &check : result->checks) {
            if (check.quantity != f.quantity)
                continue;
            figures_->setItem(row, 5, new QTableWidgetItem(QString::number(check.limit_arcsec, 'f', 4)));
            auto *verdict = new QTableWidgetItem(
                (check.pass ? tr("PASS (%1 %2)") : tr("FAIL (%1 %2)"))
                    .arg(sigmaLevelText(check.level), QString::number(check.value_arcsec, 'f', 4)));
            verdict->setForeground(check.pass ? QColor(0, 120, 0) : QColor(180, 0, 0));
            figures_->setItem(row, 6, verdict);
        }
    }
    // A part that could not be analysed: a row of its own, with the reason, in red.
    for (const PartFailure &failure : result->not_analysed) {
        const int row = figures_->rowCount();
        figures_->insertRow(row);
        figures_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(failure.part)));
        figures_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(failure.reason)));
        figures_->setSpan(row, 1, 1, 5);
        auto *verdict = new QTableWidgetItem(tr("NOT ANALYSED"));
        verdict->setForeground(QColor(180, 0, 0));
        figures_->setItem(row, 6, verdict);
    }
    // A part whose share of valid steps is below the threshold: a row of its own, in red.
    const std::vector<PartCompleteness> invalid = incompleteParts(*result);
    for (const PartCompleteness &part : invalid) {
        const int row = figures_->rowCount();
        figures_->insertRow(row);
        figures_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(part.part)));
        figures_->setItem(row, 1,
                          new QTableWidgetItem(tr("%1 of %2 steps valid (%3 %); a valid part needs %4 %")
                                                   .arg(part.done)
                                                   .arg(part.planned)
                                                   .arg(100.0 * part.share(), 0, 'f', 1)
                                                   .arg(100.0 * result->options.min_valid_share, 0, 'f', 0)));
        figures_->setSpan(row, 1, 1, 5);
        auto *verdict = new QTableWidgetItem(tr("INVALID"));
        verdict->setForeground(QColor(180, 0, 0));
        figures_->setItem(row, 6, verdict);
    }
    // Every figure in view (up to kFiguresShown; more scroll), the plots below them.
    const int table_height = heightForRows(*figures_, std::min(figures_->rowCount(), kFiguresShown));
    figures_->setMinimumHeight(table_height);
    const int total = std::max(split_->height(), table_height + plots_->minimumSizeHint().height());
    split_->setSizes({table_height, total - table_height});
    QStringList problems;
    if (!result->not_analysed.empty())
        problems << tr("Incomplete result: %n part(s) could not be analysed; the others keep their figures.", "",
                       static_cast<int>(result->not_analysed.size()));
    if (!invalid.empty())
        problems << tr("Invalid: %n part(s) rest on too few valid steps.", "", static_cast<int>(invalid.size()));
    if (unitVerdictOf(*result) == UnitVerdict::Fail)
        problems << tr("A figure is beyond its specification limit.");
    QStringList drift_warnings;
    for (const PartDrift &drift : result->drift)
        for (const std::string &w : drift.warnings)
            drift_warnings << QStringLiteral("%1: %2").arg(QString::fromStdString(drift.part), QString::fromStdString(w));
    if (!drift_warnings.isEmpty())
        problems << tr("%n drift warning(s):", "", static_cast<int>(drift_warnings.size())) << drift_warnings.join(QStringLiteral("; "));
    if (!problems.isEmpty())
        status_->setText(problems.join(QLatin1Char(' ')));
}

void ResultsPage::showVerdict(UnitVerdict verdict)
{
    const UnitIdentity &unit = workflow_.identity();
    const QString who = QStringLiteral("%1 %2").arg(unit.model, unit.serial).trimmed();
    QString text;
    QString colour;
    switch (verdict) {
    case UnitVerdict::Pass:
        text = tr("PASS: every specification check passes.");
        colour = QStringLiteral("#007800");
        break;
    case UnitVerdict::Fail:
        text = tr("FAIL: a figure is beyond its specification limit.");
        colour = QStringLiteral("#b40000");
        break;
    case UnitVerdict::Incomplete:
        text = tr("INCOMPLETE: a part the plan asked for is missing, so the unit has not passed.");
        colour = QStringLiteral("#b40000");
        break;
    case UnitVerdict::NoLimits:
        text = tr("NO VERDICT: no specification limits were given, so none was asked for.");
        colour = QStringLiteral("#505050");
        break;
    }
    const QString source = workflow_.run().limitsSource();
    if (verdict != UnitVerdict::NoLimits && !source.isEmpty())
        text += QLatin1Char(' ') + tr("Limits: %1.").arg(source);
    verdict_->setText(who.isEmpty() ? text : tr("Unit %1 — %2").arg(who, text));
    verdict_->setStyleSheet(QStringLiteral("QLabel { color: white; background: %1; font-weight: bold; padding: 6px; }")
                                .arg(colour));
}

void ResultsPage::save()
{
    try {
        workflow_.run().saveResult();
        save_->setEnabled(false);
        status_->setText(tr("The result is saved in the session."));
    } catch (const std::exception &e) {
        status_->setText(tr("The result could not be saved: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ResultsPage::report()
{
    // Proposed in the reports folder under the session's name; the dialog stays open
    // without blocking the event loop, and writes when a file is chosen.
    auto *dialog = new QFileDialog(this, tr("Write the report"));
    dialog->setObjectName(QStringLiteral("reportFileDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setOption(QFileDialog::DontUseNativeDialog);
    dialog->setNameFilters({tr("PDF report (*.pdf)"), tr("HTML report (*.html)")});
    dialog->setDefaultSuffix(QStringLiteral("pdf"));
    const QString proposed = workflow_.proposedReportPath();
    dialog->setDirectory(QFileInfo(proposed).absolutePath());
    dialog->selectFile(QFileInfo(proposed).fileName());
    connect(dialog, &QFileDialog::fileSelected, this, &ResultsPage::writeReport);
    dialog->open();
}

void ResultsPage::writeReport(const QString &path)
{
    if (path.isEmpty())
        return;
    // The report's plots are drawn by widgets, so it is written here on the UI thread
    // (a few tenths of a second): the cursor says so meanwhile.
    QApplication::setOverrideCursor(Qt::BusyCursor);
    const auto restore = qScopeGuard([] { QApplication::restoreOverrideCursor(); });
    try {
        workflow_.run().writeReport(path, {});
        status_->setText(tr("Report written: %1").arg(path));
    } catch (const std::exception &e) {
        status_->setText(tr("The report could not be written: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ResultsPage::nextUnit()
{
    const QString serial = next_serial_->text().trimmed();
    if (serial.isEmpty())
        return;
    auto *wizard = qobject_cast<ProcedureWizard *>(this->wizard());
    if (!wizard)
        return;
    const QString problem = wizard->startNextUnit(serial);
    if (!problem.isEmpty())
        status_->setText(tr("The next unit did not start: %1").arg(problem));
}

void ResultsPage::showTestedUnits()
{
    const auto units = workflow_.testedUnits();
    if (units.size() < 2) {
        tested_units_->clear();
        return;
    }
    QStringList lines;
    for (const auto &unit : units) {
        QString verdict = tr("no result");
        if (unit.verdict)
            verdict = QString::fromStdString(unitVerdictName(*unit.verdict));
        lines << tr("%1: %2").arg(unit.serial, verdict);
    }
    tested_units_->setText(tr("Units tested: %1").arg(lines.join(QStringLiteral("; "))));
}

} // namespace starbench::ui
