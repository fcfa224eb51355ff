#pragma once

#include "ui/settings/workstation_settings.h"

#include <QDialog>
#include <QMap>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace starbench::ui {

// Edits the workstation settings. Every edit is validated at once: the problems are listed
// (each naming its setting), OK is disabled while there is any, and accept() refuses to
// close. On accept the values are written to the settings. Editors are named
// "settingsBench", "settingsProfile", "settingsSessions", "settingsReports",
// "settingsLanguage", "settingsLinkLoss", "settingsOperatorRoles", "settingsLimit:<quantity>"; the problem list "settingsProblems".
class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    // `shipped_profiles` offers the shipped simulator profiles and checks a profile name
    // against them (empty: any name is taken).
    SettingsDialog(WorkstationSettings &settings, const QStringList &shipped_profiles = {}, QWidget *parent = nullptr);

    // The values as edited, and whether they may be saved (problems() is empty).
    WorkstationValues editedValues() const;
    QStringList problems() const;

public slots:
    void accept() override;

private:
    QLineEdit *pathEditor(const QString &name, const QString &text, bool folder);
    void revalidate();

    WorkstationSettings &settings_;
    QStringList shipped_profiles_;
    QLineEdit *bench_;
    QComboBox *profile_;
    QLineEdit *sessions_;
    QLineEdit *reports_;
    QComboBox *language_;
    QDoubleSpinBox *link_loss_ = nullptr;
    QLineEdit *roles_;
    QMap<QString, QLineEdit *> limits_;
    QLabel *problems_label_;
    QDialogButtonBox *buttons_;
    QStringList problems_;
};

} // namespace starbench::ui
