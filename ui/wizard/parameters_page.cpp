#include "ui/planner/detector_map_widget.h"
#include "ui/wizard/run_pages.h"
#include "ui/wizard/test_run_workflow.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <QWizard>
#include <algorithm>
#include <cmath>

namespace starbench::ui {

QString formatBenchTime(double seconds)
{
    const long long total = std::llround(std::max(0.0, seconds));
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg((total / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

ParametersPage::ParametersPage(TestRunWorkflow &workflow, QWidget *parent) : QWizardPage(parent), workflow_(workflow)
{
    setTitle(tr("Parameters and dry run"));
    setSubTitle(tr("The plan is rebuilt and dry-run at every change; nothing moves until Start."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Start"));
    auto *form = new QFormLayout;
    for (const PlanParameterField &field : workflow_.parameterFields()) {
        const QString name = field.name;
        if (field.kind == PlanParameterField::Kind::Flag) {
            auto *box = new QCheckBox(this);
            box->setObjectName(QStringLiteral("param:") + name);
            box->setChecked(workflow_.parameterText(name) == QLatin1String("true"));
            connect(box, &QCheckBox::toggled, this, [this, name](bool on) {
                workflow_.setParameter(name, on ? QStringLiteral("true") : QStringLiteral("false"));
            });
            form->addRow(field.label, box);
            continue;
        }
        auto *edit = new QLineEdit(workflow_.parameterText(name), this);
        edit->setObjectName(QStringLiteral("param:") + name);
        edit->setToolTip(name);
        connect(edit, &QLineEdit::textChanged, this, [this, name, edit](const QString &text) {
            const QString problem = workflow_.setParameter(name, text);
            edit->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("border: 1px solid #b00000"));
            edit->setToolTip(problem.isEmpty() ? name : problem);
        });
        form->addRow(field.label, edit);
    }
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("dryRunStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    map_box_ = new QVBoxLayout;
    auto *left = new QVBoxLayout;
    left->addLayout(form);
    left->addWidget(status_);
    left->addStretch();
    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addLayout(map_box_);
    connect(&workflow_, &TestRunWorkflow::previewChanged, this, &ParametersPage::showPreview);
    showPreview();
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

    // The detector map keeps a trail and has no way to clear it: a new map per plan, its
    // trail drawn through the pixels of the plan's star steps.
    delete map_;
    auto *map = new DetectorMapWidget(workflow_.camera(), this);
    map->setObjectName(QStringLiteral("planMap"));
    if (preview)
        for (const PlanStep &step : preview->plan.steps)
            if (step.kind == StepKind::StarCaptures)
                map->showTablePosition(step.target);
    map_ = map;
    map_box_->addWidget(map_);
    emit completeChanged();
}

} // namespace starbench::ui
