#pragma once

#include <QList>
#include <QMap>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;

namespace starbench::ui {

class PlannerModel;

// The planner's inputs: the procedure and one editor per plan parameter, grouped by part
// (integers in spin boxes, numbers and the seed in line edits that accept "1/3", flags
// in check boxes, a set of choices in a row of check boxes "plannerChoice:<key>:<name>",
// the rate axes). Every edit goes to the model at once; a field the model refuses is
// marked and its reason shown under it; the parts the procedure does not use are greyed.
// Acceptance has a check box per procedure it can include ("plannerInclude:<procedure>"),
// enabled while acceptance is chosen. Editors are named "plannerField:<key>", reasons
// "plannerError:<key>".
class PlannerForm : public QWidget {
    Q_OBJECT
public:
    explicit PlannerForm(PlannerModel &model, QWidget *parent = nullptr);
    // Puts the model's texts back into the editors (after PlannerModel::setParameters).
    void reload();

private:
    QWidget *makeEditor(const QString &key);
    void showValidation();
    // A Choices field's text as its check boxes show it.
    QString choicesShown(const QString &key) const;

    PlannerModel &model_;
    QComboBox *procedure_;
    QMap<int, QCheckBox *> includes_;  // by Procedure
    QMap<QString, QWidget *> editors_;
    QMap<QString, QLabel *> reasons_;
    QMap<QString, QList<QCheckBox *>> choices_;  // a Choices field's boxes, in its choices' order
    QMap<QString, QGroupBox *> groups_;  // by part name; "" for the fields of every part
};

} // namespace starbench::ui
