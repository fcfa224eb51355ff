#include "ui/planner/planner_form.h"

#include "ui/planner/planner_model.h"
#include "core/plan/acceptance_include.h"
#include "core/plan/procedure_names.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <limits>
#include <optional>

namespace starbench::ui {
namespace {
const QString kInvalidStyle = QStringLiteral("background-color: #ffd6d6;");

QString groupOf(const PlannerField &field)
{
    return field.part ? QString::fromStdString(procedureName(*field.part)) : QString();
}

// The title of the box of a part's fields; the plan's own fields have no part.
QString groupTitle(const std::optional<Procedure> &part)
{
    if (!part)
        return PlannerForm::tr("Plan");
    switch (*part) {
    case Procedure::TeStatic: return PlannerForm::tr("TE, static pattern");
    case Procedure::TeSingle: return PlannerForm::tr("TE, single star");
    case Procedure::Hsfe: return PlannerForm::tr("HSFE routes");
    case Procedure::Sensitivity: return PlannerForm::tr("Sensitivity ladder");
    case Procedure::Rate: return PlannerForm::tr("Rate sweeps");
    case Procedure::Thermal: return PlannerForm::tr("Thermal profile");
    case Procedure::Lsfe:
    case Procedure::Acceptance: break;
    }
    return PlannerForm::tr("LSFE points");
}
} // namespace

PlannerForm::PlannerForm(PlannerModel &model, QWidget *parent) : QWidget(parent), model_(model)
{
    auto *layout = new QVBoxLayout(this);
    procedure_ = new QComboBox(this);
    procedure_->setObjectName(QStringLiteral("plannerProcedure"));
    for (Procedure p : kProcedureNames.values())
        procedure_->addItem(QString::fromStdString(procedureName(p)), static_cast<int>(p));
    procedure_->setCurrentIndex(procedure_->findData(static_cast<int>(model_.procedure())));
    auto *top = new QFormLayout;
    top->addRow(tr("Procedure"), procedure_);
    auto *includes = new QVBoxLayout;
    for (Procedure p : kAcceptanceIncludable) {
        auto *check = new QCheckBox(QString::fromStdString(procedureName(p)), this);
        check->setObjectName(QStringLiteral("plannerInclude:") + QString::fromStdString(procedureName(p)));
        check->setChecked(model_.isIncluded(p));
        connect(check, &QCheckBox::toggled, this, [this, p](bool on) { model_.setIncluded(p, on); });
        includes->addWidget(check);
        includes_[static_cast<int>(p)] = check;
    }
    top->addRow(tr("Acceptance also runs"), includes);
    layout->addLayout(top);
    connect(procedure_, &QComboBox::currentIndexChanged, this,
            [this](int index) { model_.setProcedure(static_cast<Procedure>(procedure_->itemData(index).toInt())); });

    for (const PlannerField &field : plannerFields()) {
        const QString group = groupOf(field);
        if (!groups_.contains(group)) {
            auto *box = new QGroupBox(groupTitle(field.part), this);
            box->setLayout(new QFormLayout);
            layout->addWidget(box);
            groups_[group] = box;
        }
        auto *form = static_cast<QFormLayout *>(groups_[group]->layout());
        auto *reason = new QLabel(this);
        reason->setObjectName(QStringLiteral("plannerError:") + field.key);
        reason->setWordWrap(true);
        reason->setStyleSheet(QStringLiteral("color: #b00020;"));
        reason->hide();
        reasons_[field.key] = reason;
        editors_[field.key] = makeEditor(field.key);
        editors_[field.key]->setToolTip(field.key);
        form->addRow(field.label(), editors_[field.key]);
        form->addRow(QString(), reason);
    }
    layout->addStretch(1);
    connect(&model_, &PlannerModel::changed, this, &PlannerForm::showValidation);
    showValidation();
}

QWidget *PlannerForm::makeEditor(const QString &key)
{
    const PlannerField &field = *findPlannerField(key);
    const QString name = QStringLiteral("plannerField:") + key;
    QWidget *editor = nullptr;
    switch (field.kind) {
    case PlannerFieldKind::Integer: {
        auto *spin = new QSpinBox(this);
        // Zero is typable so the model can say why it is refused.
        spin->setRange(0, std::numeric_limits<int>::max());
        spin->setValue(model_.text(key).toInt());
        connect(spin, &QSpinBox::valueChanged, this, [this, key](int value) { model_.setText(key, QString::number(value)); });
        editor = spin;
        break;
    }
    case PlannerFieldKind::Flag: {
        auto *check = new QCheckBox(this);
        check->setChecked(model_.text(key) == QLatin1String("true"));
        connect(check, &QCheckBox::toggled, this,
                [this, key](bool on) { model_.setText(key, on ? QStringLiteral("true") : QStringLiteral("false")); });
        editor = check;
        break;
    }
    case PlannerFieldKind::Choices: {
        auto *row = new QWidget(this);
        auto *boxes = new QHBoxLayout(row);
        boxes->setContentsMargins(0, 0, 0, 0);
        const QStringList chosen = chosenNames(model_.text(key));
        for (const PlannerChoice &choice : field.choices) {
            auto *check = new QCheckBox(choice.label(), row);
            check->setObjectName(QStringLiteral("plannerChoice:%1:%2").arg(key, choice.name));
            check->setChecked(chosen.contains(choice.name));
            connect(check, &QCheckBox::toggled, this, [this, key] { model_.setText(key, choicesShown(key)); });
            boxes->addWidget(check);
            choices_[key] << check;
        }
        boxes->addStretch(1);
        editor = row;
        break;
    }
    case PlannerFieldKind::Real:
    case PlannerFieldKind::Seed: {
        auto *line = new QLineEdit(model_.text(key), this);
        connect(line, &QLineEdit::textEdited, this, [this, key](const QString &text) { model_.setText(key, text); });
        editor = line;
        break;
    }
    }
    editor->setObjectName(name);
    return editor;
}

QString PlannerForm::choicesShown(const QString &key) const
{
    QStringList chosen;
    const PlannerField &field = *findPlannerField(key);
    const QList<QCheckBox *> checks = choices_.value(key);
    for (qsizetype k = 0; k < checks.size(); ++k)
        if (checks[k]->isChecked())
            chosen << field.choices[static_cast<std::size_t>(k)].name;
    return choicesText(field, chosen);
}

void PlannerForm::reload()
{
    {
        const QSignalBlocker block(procedure_);
        procedure_->setCurrentIndex(procedure_->findData(static_cast<int>(model_.procedure())));
    }
    for (auto it = includes_.cbegin(); it != includes_.cend(); ++it) {
        const QSignalBlocker block(it.value());
        it.value()->setChecked(model_.isIncluded(static_cast<Procedure>(it.key())));
    }
    for (auto it = choices_.cbegin(); it != choices_.cend(); ++it) {
        const QStringList chosen = chosenNames(model_.text(it.key()));
        const PlannerField &field = *findPlannerField(it.key());
        for (qsizetype k = 0; k < it.value().size(); ++k) {
            const QSignalBlocker block(it.value()[k]);
            it.value()[k]->setChecked(chosen.contains(field.choices[static_cast<std::size_t>(k)].name));
        }
    }
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) {
        const QSignalBlocker block(it.value());
        const QString text = model_.text(it.key());
        if (auto *spin = qobject_cast<QSpinBox *>(it.value()))
            spin->setValue(text.toInt());
        else if (auto *check = qobject_cast<QCheckBox *>(it.value()))
            check->setChecked(text == QLatin1String("true"));
        else if (auto *line = qobject_cast<QLineEdit *>(it.value()))
            line->setText(text);
    }
    showValidation();
}

void PlannerForm::showValidation()
{
    for (QCheckBox *check : includes_)
        check->setEnabled(model_.procedure() == Procedure::Acceptance);
    for (auto it = groups_.cbegin(); it != groups_.cend(); ++it) {
        bool used = it.key().isEmpty();
        for (const PlannerField &field : plannerFields())
            used = used || (groupOf(field) == it.key() && model_.isUsed(field.key));
        it.value()->setEnabled(used);
    }
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) {
        const QString reason = model_.error(it.key());
        it.value()->setStyleSheet(reason.isEmpty() ? QString() : kInvalidStyle);
        reasons_[it.key()]->setText(reason);
        reasons_[it.key()]->setVisible(!reason.isEmpty());
    }
}

} // namespace starbench::ui
