#include "ui/settings/settings_dialog.h"

#include "core/campaign/campaign_checks.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace starbench::ui {

SettingsDialog::SettingsDialog(WorkstationSettings &settings, const QStringList &shipped_profiles, QWidget *parent)
    : QDialog(parent), settings_(settings), shipped_profiles_(shipped_profiles)
{
    setWindowTitle(tr("Settings"));
    const WorkstationValues values = settings_.values();
    auto *layout = new QVBoxLayout(this);

    auto *bench = new QGroupBox(tr("Bench"), this);
    auto *bench_form = new QFormLayout(bench);
    bench_ = pathEditor(QStringLiteral("settingsBench"), values.bench_configuration, false);
    bench_->setPlaceholderText(tr("none: the simulated bench"));
    bench_form->addRow(tr("Bench configuration file"), bench_->parentWidget());
    profile_ = new QComboBox(this);
    profile_->setObjectName(QStringLiteral("settingsProfile"));
    profile_->setEditable(true);
    profile_->addItems(shipped_profiles_);
    profile_->setCurrentText(values.simulator_profile);
    bench_form->addRow(tr("Simulator profile (name or JSON file)"), profile_);
    link_loss_ = new QDoubleSpinBox(this);
    link_loss_->setObjectName(QStringLiteral("settingsLinkLoss"));
    link_loss_->setRange(0.0, 100.0);
    link_loss_->setDecimals(2);
    link_loss_->setSingleStep(0.5);
    link_loss_->setSuffix(QStringLiteral(" %"));
    link_loss_->setValue(values.max_link_loss_pct);
    bench_form->addRow(tr("Largest share of bad or dropped frames of the sensor's link"), link_loss_);
    layout->addWidget(bench);

    auto *folders = new QGroupBox(tr("Folders"), this);
    auto *folders_form = new QFormLayout(folders);
    sessions_ = pathEditor(QStringLiteral("settingsSessions"), values.sessions_folder, true);
    reports_ = pathEditor(QStringLiteral("settingsReports"), values.reports_folder, true);
    folders_form->addRow(tr("Sessions"), sessions_->parentWidget());
    folders_form->addRow(tr("Reports"), reports_->parentWidget());
    language_ = new QComboBox(this);
    language_->setObjectName(QStringLiteral("settingsLanguage"));
    language_->addItem(tr("English"), QStringLiteral("en"));
    language_->addItem(tr("Chinese (simplified)"), QStringLiteral("zh_CN"));
    language_->setCurrentIndex(std::max(0, static_cast<int>(language_->findData(values.language))));
    folders_form->addRow(tr("Language"), language_);
    roles_ = new QLineEdit(values.operator_roles.join(QStringLiteral(", ")), this);
    roles_->setObjectName(QStringLiteral("settingsOperatorRoles"));
    roles_->setToolTip(tr("The roles an operator signs in with, separated by commas"));
    folders_form->addRow(tr("Operator roles"), roles_);
    layout->addWidget(folders);

    auto *limits = new QGroupBox(tr("Specification limits (3σ, arcsec; empty: none)"), this);
    auto *limits_form = new QFormLayout(limits);
    for (const std::string &q : knownQuantities()) {
        const QString quantity = QString::fromStdString(q);
        auto *edit = new QLineEdit(this);
        edit->setObjectName(QStringLiteral("settingsLimit:") + quantity);
        if (values.limits_arcsec.contains(quantity))
            edit->setText(QString::number(values.limits_arcsec.value(quantity), 'g', 12));
        connect(edit, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
        limits_form->addRow(quantity, edit);
        limits_[quantity] = edit;
    }
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(limits);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll, 1);

    problems_label_ = new QLabel(this);
    problems_label_->setObjectName(QStringLiteral("settingsProblems"));
    problems_label_->setWordWrap(true);
    problems_label_->setStyleSheet(QStringLiteral("color: #b00020;"));
    layout->addWidget(problems_label_);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons_, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
    layout->addWidget(buttons_);

    connect(profile_, &QComboBox::currentTextChanged, this, &SettingsDialog::revalidate);
    connect(language_, &QComboBox::currentIndexChanged, this, &SettingsDialog::revalidate);
    connect(roles_, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
    revalidate();
}

QLineEdit *SettingsDialog::pathEditor(const QString &name, const QString &text, bool folder)
{
    auto *row = new QWidget(this);
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *edit = new QLineEdit(text, row);
    edit->setObjectName(name);
    auto *browse = new QToolButton(row);
    browse->setText(tr("…"));
    layout->addWidget(edit, 1);
    layout->addWidget(browse);
    connect(edit, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
    connect(browse, &QToolButton::clicked, this, [this, edit, folder] {
        const QString chosen = folder ? QFileDialog::getExistingDirectory(this, tr("Choose a folder"), edit->text())
                                      : QFileDialog::getOpenFileName(this, tr("Choose a bench configuration"), edit->text(),
                                                                     tr("Bench configuration (*.json)"));
        if (!chosen.isEmpty())
            edit->setText(chosen);
    });
    return edit;
}

WorkstationValues SettingsDialog::editedValues() const
{
    WorkstationValues v;
    v.bench_configuration = bench_->text().trimmed();
    v.simulator_profile = profile_->currentText().trimmed();
    v.sessions_folder = sessions_->text().trimmed();
    v.reports_folder = reports_->text().trimmed();
    v.language = language_->currentData().toString();
    v.max_link_loss_pct = link_loss_->value();
    v.operator_roles.clear();
    for (const QString &role : roles_->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
        if (!role.trimmed().isEmpty())
            v.operator_roles << role.trimmed();
    for (auto it = limits_.cbegin(); it != limits_.cend(); ++it) {
        std::optional<double> limit;
        if (parseLimitText(it.key(), it.value()->text(), limit).isEmpty() && limit)
            v.limits_arcsec[it.key()] = *limit;
    }
    return v;
}

QStringList SettingsDialog::problems() const
{
    return problems_;
}

void SettingsDialog::revalidate()
{
    problems_.clear();
    for (auto it = limits_.cbegin(); it != limits_.cend(); ++it) {
        std::optional<double> limit;
        const QString reason = parseLimitText(it.key(), it.value()->text(), limit);
        it.value()->setStyleSheet(reason.isEmpty() ? QString() : QStringLiteral("background-color: #ffd6d6;"));
        if (!reason.isEmpty())
            problems_ << reason;
    }
    problems_ << validateWorkstationValues(editedValues(), shipped_profiles_);
    problems_label_->setText(problems_.join(QLatin1Char('\n')));
    problems_label_->setVisible(!problems_.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(problems_.isEmpty());
}

void SettingsDialog::accept()
{
    revalidate();
    if (!problems_.isEmpty())
        return;
    settings_.setValues(editedValues(), shipped_profiles_);
    settings_.sync();
    QDialog::accept();
}

} // namespace starbench::ui
