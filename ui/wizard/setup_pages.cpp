#include "ui/wizard/setup_pages.h"

#include "ui/jog/jog_panel.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/procedure_run_workflow.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace starbench::ui {

BenchCheckPage::BenchCheckPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Bench check"));
    setSubTitle(tr("Every device must answer and none may be faulted; the sensor captures one frame (or, heard through its "
                   "telemetry, gives one attitude) as its self-test, and its link may lose no more than the set share "
                   "of frames."));
    table_ = new QTableWidget(0, 3, this);
    table_->setObjectName(QStringLiteral("benchCheckTable"));
    table_->setHorizontalHeaderLabels({tr("Device"), tr("Result"), tr("Details")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("benchCheckVerdict"));
    verdict_->setWordWrap(true);
    recheck_ = new QPushButton(tr("Check again"), this);
    recheck_->setObjectName(QStringLiteral("recheckButton"));
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(table_);
    layout->addWidget(verdict_);
    layout->addWidget(recheck_, 0, Qt::AlignLeft);
    connect(recheck_, &QPushButton::clicked, this, [this] {
        workflow_.startBenchCheck();
        showResult();
    });
    connect(&workflow_, &ProcedureRunWorkflow::benchCheckFinished, this, &BenchCheckPage::showResult);
}

void BenchCheckPage::initializePage()
{
    if (!workflow_.benchCheck())
        workflow_.startBenchCheck();
    showResult();
}

bool BenchCheckPage::isComplete() const
{
    return workflow_.benchCheckPassed();
}

void BenchCheckPage::showResult()
{
    const auto &check = workflow_.benchCheck();
    recheck_->setEnabled(!workflow_.benchCheckRunning());
    table_->setRowCount(check ? static_cast<int>(check->items.size()) : 0);
    if (!check) {
        verdict_->setText(tr("Checking the bench..."));
    } else {
        for (int row = 0; row < static_cast<int>(check->items.size()); ++row) {
            const BenchCheckItem &item = check->items[static_cast<std::size_t>(row)];
            table_->setItem(row, 0, new QTableWidgetItem(item.device));
            auto *verdict = new QTableWidgetItem(item.pass ? tr("pass") : tr("FAIL"));
            verdict->setForeground(item.pass ? QColor(0, 120, 0) : QColor(180, 0, 0));
            table_->setItem(row, 1, verdict);
            table_->setItem(row, 2, new QTableWidgetItem(item.detail));
        }
        verdict_->setText(check->allPass() ? tr("Every device passed.")
                                           : tr("A device failed: clear its fault and check again."));
    }
    emit completeChanged();
}

ConditionsPage::ConditionsPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Lab conditions and unit under test"));
    setSubTitle(tr("The lab is judged against the limits the run uses; the serial number is required."));
    lab_ = new QLabel(this);
    lab_->setObjectName(QStringLiteral("labConditions"));
    lab_->setWordWrap(true);
    lab_timer_ = new QTimer(this);
    lab_timer_->setInterval(1000);
    connect(lab_timer_, &QTimer::timeout, this, &ConditionsPage::refreshLab);
    serial_ = new QLineEdit(this);
    serial_->setObjectName(QStringLiteral("serialEdit"));
    model_ = new QLineEdit(this);
    model_->setObjectName(QStringLiteral("modelEdit"));
    operator_ = new QLineEdit(this);
    operator_->setObjectName(QStringLiteral("operatorEdit"));
    firmware_ = new QLineEdit(this);
    firmware_->setObjectName(QStringLiteral("firmwareEdit"));
    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName(QStringLiteral("notesEdit"));
    notes_->setMaximumHeight(80);
    serial_problem_ = new QLabel(this);
    serial_problem_->setObjectName(QStringLiteral("serialProblem"));
    serial_problem_->setWordWrap(true);
    serial_problem_->setStyleSheet(QStringLiteral("color: #b00000"));
    equipment_ = new QLineEdit(this);
    equipment_->setObjectName(QStringLiteral("registeredEquipmentEdit"));
    equipment_->setPlaceholderText(tr("NAME:SERIAL, as in the archive's equipment registry"));
    allow_expired_ = new QCheckBox(tr("Allow expired equipment (recorded in the session)"), this);
    allow_expired_->setObjectName(QStringLiteral("allowExpiredEquipmentCheck"));
    equipment_problem_ = new QLabel(this);
    equipment_problem_->setObjectName(QStringLiteral("equipmentProblem"));
    equipment_problem_->setWordWrap(true);
    equipment_problem_->setStyleSheet(QStringLiteral("color: #b00000"));
    const UnitIdentity &id = workflow_.identity();
    serial_->setText(id.serial);
    model_->setText(id.model);
    operator_->setText(id.operator_name);
    firmware_->setText(id.firmware);
    notes_->setPlainText(id.notes);
    equipment_->setText(id.registered_equipment);

    auto *form = new QFormLayout;
    form->addRow(tr("Serial number:"), serial_);
    form->addRow(QString(), serial_problem_);
    form->addRow(tr("Model:"), model_);
    form->addRow(tr("Operator:"), operator_);
    form->addRow(tr("Firmware:"), firmware_);
    form->addRow(tr("Notes:"), notes_);
    form->addRow(tr("Equipment:"), equipment_);
    form->addRow(QString(), allow_expired_);
    form->addRow(QString(), equipment_problem_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(lab_);
    layout->addLayout(form);
    for (QLineEdit *edit : {serial_, model_, operator_, firmware_, equipment_})
        connect(edit, &QLineEdit::textChanged, this, &ConditionsPage::takeIdentity);
    connect(allow_expired_, &QCheckBox::toggled, this, &ConditionsPage::takeIdentity);
    connect(notes_, &QPlainTextEdit::textChanged, this, &ConditionsPage::takeIdentity);
    takeIdentity();
}

void ConditionsPage::initializePage()
{
    if (OperatorSession *session = workflow_.context().operator_session) {
        // The signed-in operator runs the test: changed by signing in again, not here.
        operator_->setReadOnly(true);
        operator_->setText(session->name());
        operator_->setToolTip(session->isSignedIn()
                                  ? tr("Signed in as %1 (%2); File > Sign in changes it.").arg(session->name(), session->role())
                                  : tr("Nobody is signed in: File > Sign in."));
    }
    refreshLab();
    lab_timer_->start();
}

void ConditionsPage::cleanupPage()
{
    lab_timer_->stop();
}

bool ConditionsPage::validatePage()
{
    if (!workflow_.identityProblem().isEmpty())
        return false;
    // The equipment's bench check reads the archive, so it runs when the operator goes on.
    const QString problem = workflow_.checkEquipment();
    equipment_problem_->setText(problem);
    if (!problem.isEmpty())
        return false;
    lab_timer_->stop();
    return true;
}

bool ConditionsPage::isComplete() const
{
    return workflow_.identityProblem().isEmpty();
}

void ConditionsPage::refreshLab()
{
    const LabStatus lab = workflow_.readLab();
    const LabLimits &limits = workflow_.context().run_options.lab;
    if (!lab.read_ok) {
        lab_->setText(tr("Environment monitor: no reading (%1)").arg(lab.problem));
        return;
    }
    const QString values = tr("Lab: %1 °C (limits %2 to %3), %4 %RH (limits %5 to %6), %7 hPa")
                               .arg(lab.reading.temperature_c, 0, 'f', 2)
                               .arg(limits.temperature_min_c, 0, 'f', 1)
                               .arg(limits.temperature_max_c, 0, 'f', 1)
                               .arg(lab.reading.relative_humidity_pct, 0, 'f', 1)
                               .arg(limits.humidity_min_pct, 0, 'f', 0)
                               .arg(limits.humidity_max_pct, 0, 'f', 0)
                               .arg(lab.reading.pressure_hpa, 0, 'f', 1);
    lab_->setText(lab.in_range ? tr("%1: in range.").arg(values)
                               : tr("%1: OUT OF RANGE: %2.").arg(values, lab.problem));
}

void ConditionsPage::takeIdentity()
{
    workflow_.setIdentity({serial_->text(), model_->text(), operator_->text(), firmware_->text(), notes_->toPlainText(),
                           equipment_->text(), allow_expired_->isChecked()});
    equipment_problem_->clear();
    const QString problem = workflow_.identityProblem();
    serial_problem_->setText(problem);
    serial_->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("border: 1px solid #b00000"));
    emit completeChanged();
}

AlignmentPage::AlignmentPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Alignment"));
    setSubTitle(tr("Bring the star onto the principal point: jog the table, or let the camera model centre it."));
    live_view_ = new LiveViewWidget(this);
    offset_ = new QLabel(this);
    offset_->setObjectName(QStringLiteral("starOffsetLabel"));
    offset_->setWordWrap(true);
    centre_ = new QPushButton(tr("Centre the star"), this);
    centre_->setObjectName(QStringLiteral("centreStarButton"));
    auto *side_widget = new QWidget;
    auto *side = new QVBoxLayout(side_widget);
    side->setContentsMargins(0, 0, 0, 0);
    side->addWidget(new JogPanel(workflow_.jog(), side_widget));
    side->addWidget(centre_);
    side->addWidget(offset_);
    side->addStretch();
    // The jog scrolls on a screen too short for it (a 1366 x 768 laptop).
    auto *side_scroll = new QScrollArea(this);
    side_scroll->setObjectName(QStringLiteral("alignmentControls"));
    side_scroll->setWidget(side_widget);
    side_scroll->setWidgetResizable(true);
    side_scroll->setFrameShape(QFrame::NoFrame);
    side_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    side_scroll->setMinimumWidth(side_widget->sizeHint().width() +
                                 side_scroll->verticalScrollBar()->sizeHint().width());
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(live_view_, 1);
    layout->addWidget(side_scroll);
    connect(centre_, &QPushButton::clicked, this, [this] { workflow_.centreStar(); });
    connect(&workflow_.liveAcquisition(), &LiveAcquisition::frameReady, live_view_, &LiveViewWidget::showFrame);
    connect(&workflow_, &ProcedureRunWorkflow::alignmentChanged, this, &AlignmentPage::showOffset);
    showOffset();
}

void AlignmentPage::initializePage()
{
    workflow_.startAlignment();
    showOffset();
}

void AlignmentPage::cleanupPage()
{
    workflow_.stopAlignment();
}

bool AlignmentPage::validatePage()
{
    workflow_.stopAlignment();
    return true;
}

void AlignmentPage::showOffset()
{
    QString text;
    if (const std::optional<StarOffset> offset = workflow_.starOffset())
        text = tr("Star offset from the principal point: dx %1 px, dy %2 px (%3 px)")
                   .arg(offset->dx_px, 0, 'f', 2)
                   .arg(offset->dy_px, 0, 'f', 2)
                   .arg(offset->lengthPx(), 0, 'f', 2);
    else
        text = tr("No star in the live view yet.");
    if (!workflow_.alignmentProblem().isEmpty())
        text += QStringLiteral("\n") + workflow_.alignmentProblem();
    offset_->setText(text);
}

} // namespace starbench::ui
