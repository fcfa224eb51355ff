#include "ui/planner/detector_map_widget.h"
#include "ui/wizard/run_pages.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/procedure_title.h"
#include "core/plan/acceptance_include.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QVBoxLayout>
#include <QWizard>
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace starbench::ui {
namespace {

// The planner's label with its part, as the wizard lists every part's fields in one form.
QString fieldLabel(const PlannerField &field)
{
    const QString label = isTypedAsAngle(field.key) ? angleFieldLabel() : field.label();
    if (!field.part)
        return label;
    switch (*field.part) {
    case Procedure::TeStatic: return ParametersPage::tr("Static TE: %1").arg(label);
    case Procedure::TeSingle: return ParametersPage::tr("Single-star TE: %1").arg(label);
    case Procedure::Hsfe: return ParametersPage::tr("HSFE: %1").arg(label);
    case Procedure::Lsfe: return ParametersPage::tr("LSFE: %1").arg(label);
    case Procedure::Sensitivity: return ParametersPage::tr("Sensitivity: %1").arg(label);
    case Procedure::Rate: return ParametersPage::tr("Angular rate: %1").arg(label);
    case Procedure::Thermal: return ParametersPage::tr("Thermal: %1").arg(label);
    case Procedure::Acceptance: break;
    }
    return label;
}

} // namespace

QString formatBenchTime(double seconds)
{
    const long long total = std::llround(std::max(0.0, seconds));
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg((total / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

ParametersPage::ParametersPage(ProcedureRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Parameters and dry run"));
    setSubTitle(tr("The plan is rebuilt and dry-run at every change; nothing moves until Start."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Start"));
    form_ = new QFormLayout;
    QFormLayout *form = form_;
    if (workflow_.procedure() == Procedure::Acceptance)
        addIncludes(*form);
    for (const PlannerField *field : workflow_.offeredParameterFields())
        editors_.insert(field->key, makeEditor(*field, *form, fieldLabel(*field)));
    // Not a plan parameter but the run's: where each step first looks for the star.
    auto *acquisition = new QLineEdit(QString::number(workflow_.acquisitionWindowPx()), this);
    acquisition->setObjectName(QStringLiteral("run:acquisition_window_px"));
    acquisition->setToolTip(tr("Side of the window in which each step first finds the star; widen it for a sensor "
                               "mounted with a larger error."));
    connect(acquisition, &QLineEdit::textChanged, this, [this, acquisition](const QString &text) {
        const QString problem = workflow_.setAcquisitionWindow(text);
        acquisition->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("border: 1px solid #b00000"));
        if (!problem.isEmpty())
            acquisition->setToolTip(problem);
    });
    form->addRow(tr("Acquisition window (px)"), acquisition);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("dryRunStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    map_ = new DetectorMapWidget(workflow_.camera(), this);
    map_->setObjectName(QStringLiteral("planMap"));
    // The fields scroll when the screen is too short for every part's (acceptance).
    auto *fields = new QWidget;
    fields->setLayout(form);
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("parameterFields"));
    scroll->setWidget(fields);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *left = new QVBoxLayout;
    left->addWidget(scroll, 1);
    left->addWidget(status_);
    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addWidget(map_);
    connect(&workflow_, &ProcedureRunWorkflow::previewChanged, this, &ParametersPage::showPreview);
    showUsedRows();
    showPreview();
}

QWidget *ParametersPage::makeEditor(const PlannerField &field, QFormLayout &form, const QString &label)
{
    const QString name = field.key;
    if (field.kind == PlannerFieldKind::Flag) {
        auto *box = new QCheckBox(this);
        box->setObjectName(QStringLiteral("param:") + name);
        box->setChecked(workflow_.parameterText(name) == QLatin1String("true"));
        connect(box, &QCheckBox::toggled, this, [this, name](bool on) {
            workflow_.setParameter(name, on ? QStringLiteral("true") : QStringLiteral("false"));
        });
        form.addRow(label, box);
        return box;
    }
    if (field.kind == PlannerFieldKind::Choices) {
        auto *row = new QWidget(this);
        row->setObjectName(QStringLiteral("param:") + name);
        row->setToolTip(name);
        auto *boxes = new QHBoxLayout(row);
        boxes->setContentsMargins(0, 0, 0, 0);
        const QStringList chosen = chosenNames(workflow_.parameterText(name));
        auto checks = std::make_shared<std::vector<std::pair<QString, QCheckBox *>>>();
        for (const PlannerChoice &choice : field.choices) {
            auto *check = new QCheckBox(choice.label(), row);
            check->setObjectName(QStringLiteral("paramChoice:%1:%2").arg(name, choice.name));
            check->setChecked(chosen.contains(choice.name));
            boxes->addWidget(check);
            checks->emplace_back(choice.name, check);
        }
        boxes->addStretch(1);
        for (const auto &entry : *checks)
            connect(entry.second, &QCheckBox::toggled, this, [this, &field, row, checks] {
                QStringList on;
                for (const auto &[choice_name, box] : *checks)
                    if (box->isChecked())
                        on << choice_name;
                const QString problem = workflow_.setParameter(field.key, choicesText(field, on));
                row->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("QCheckBox { color: #b00000; }"));
                row->setToolTip(problem.isEmpty() ? field.key : problem);
            });
        form.addRow(label, row);
        return row;
    }
    auto *edit = new QLineEdit(workflow_.parameterText(name), this);
    edit->setObjectName(QStringLiteral("param:") + name);
    edit->setToolTip(name);
    // An angle shows its pixel equivalent beside it.
    QLabel *equivalent = nullptr;
    if (isTypedAsAngle(name)) {
        equivalent = new QLabel(workflow_.parameterEquivalent(name), this);
        equivalent->setObjectName(QStringLiteral("paramEquivalent:") + name);
    }
    connect(edit, &QLineEdit::textChanged, this, [this, name, edit, equivalent](const QString &text) {
        const QString problem = workflow_.setParameter(name, text);
        edit->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("border: 1px solid #b00000"));
        edit->setToolTip(problem.isEmpty() ? name : problem);
        if (equivalent)
            equivalent->setText(workflow_.parameterEquivalent(name));
    });
    if (!equivalent) {
        form.addRow(label, edit);
        return edit;
    }
    // The edit and its equivalent in one widget, the row's field that showUsedRows shows or hides.
    auto *row = new QWidget(this);
    auto *pair = new QHBoxLayout(row);
    pair->setContentsMargins(0, 0, 0, 0);
    pair->addWidget(edit, 1);
    pair->addWidget(equivalent);
    form.addRow(label, row);
    return row;
}

void ParametersPage::addIncludes(QFormLayout &form)
{
    auto *row = new QWidget(this);
    auto *boxes = new QVBoxLayout(row);
    boxes->setContentsMargins(0, 0, 0, 0);
    for (Procedure part : kAcceptanceIncludable) {
        const QString name = QString::fromStdString(procedureName(part));
        auto *check = new QCheckBox(procedureTitle(part), row);
        check->setObjectName(QStringLiteral("include:") + name);
        check->setToolTip(QStringLiteral("acceptance.include: ") + name);
        check->setChecked(workflow_.isIncluded(part));
        connect(check, &QCheckBox::toggled, this, [this, part](bool on) {
            workflow_.setIncluded(part, on);
            showUsedRows();
        });
        boxes->addWidget(check);
    }
    form.addRow(tr("Acceptance also runs"), row);
}

void ParametersPage::showUsedRows()
{
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it)
        form_->setRowVisible(it.value(), workflow_.isParameterUsed(it.key()));
}

bool ParametersPage::isComplete() const
{
    return workflow_.planAccepted();
}

bool ParametersPage::validatePage()
{
    if (workflow_.startRun())
        return true;
    status_->setText(workflow_.runProblem());
    return false;
}

void ParametersPage::showPreview()
{
    const auto &preview = workflow_.preview();
    QString text;
    if (preview) {
        const DryRunReport &dry = preview->dry_run;
        text = tr("%1 steps, %2 captures, estimated bench time %3, table travel %4°.")
                   .arg(preview->plan.steps.size())
                   .arg(dry.captures)
                   .arg(formatBenchTime(dry.estimated_duration_s))
                   .arg(dry.travel_deg, 0, 'f', 1);
        for (const std::string &warning : dry.warnings)
            text += QStringLiteral("\n") + tr("Warning: %1").arg(QString::fromStdString(warning));
    }
    if (!workflow_.planAccepted())
        text += (text.isEmpty() ? QString() : QStringLiteral("\n")) + workflow_.planProblem();
    status_->setText(text);
    status_->setStyleSheet(workflow_.planAccepted() ? QString() : QStringLiteral("color: #b00000"));

    // The whole plan over the detector: TE crosses, numbered HSFE routes, LSFE points.
    map_->showPlan(preview ? std::make_shared<const Plan>(preview->plan) : nullptr);
    emit completeChanged();
}

} // namespace starbench::ui
