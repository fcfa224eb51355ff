#pragma once

#include "core/plan/plan.h"
#include "ui/planner/planner_fields.h"

#include <QMap>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace starbench::ui {

// The planner's parameters as the operator types them, validated as typed. Each field
// keeps its text; a text that does not parse, or that core/plan's validation refuses,
// marks that field with the reason (the field named, as buildPlan would name it) and
// the field's last valid value stands in for it while the other fields are checked.
// Fields of every part are checked; only those of the chosen procedure's parts (and the
// seed and visit order) decide whether a plan may be built. Lives on the UI thread.
class PlannerModel : public QObject {
    Q_OBJECT
public:
    // Throws std::invalid_argument when `instrument` is unusable (validatePlanInstrument).
    explicit PlannerModel(const PlanInstrument &instrument, QObject *parent = nullptr);

    const PlanInstrument &instrument() const { return instrument_; }
    void setInstrument(const PlanInstrument &instrument);

    Procedure procedure() const { return procedure_; }
    void setProcedure(Procedure procedure);

    // Whether acceptance runs `procedure` after the method's four (acceptance.include,
    // in kAcceptanceIncludable's order). Kept while another procedure is chosen, used only
    // by acceptance. setIncluded throws std::invalid_argument for a procedure that cannot
    // be included.
    bool isIncluded(Procedure procedure) const;
    void setIncluded(Procedure procedure, bool included);

    // Sets a field's text and revalidates; returns whether that field is now valid.
    // Throws std::invalid_argument for a key that names no field.
    bool setText(const QString &key, const QString &text);
    QString text(const QString &key) const;
    // Empty when the field is valid, else the field's parse error ("not a whole number") or
    // core/plan's refusal ("plan: parameters.te_single.positions: expected a whole number
    // in 1 .. 1000000, got 0").
    QString error(const QString &key) const;
    // Whether the chosen procedure uses the field (the others are shown but do not count).
    bool isUsed(const QString &key) const;
    // Every error of the fields the procedure uses, "key: reason", in field order.
    QStringList errors() const;

    // The parameters a plan may be built from, or nothing while a used field is invalid.
    std::optional<PlanParameters> validParameters() const;
    bool isValid() const { return validParameters().has_value(); }
    // Loads every field from `parameters` (texts, procedure) and revalidates.
    void setParameters(const PlanParameters &parameters);

signals:
    // After any change of text, procedure or instrument.
    void changed();

private:
    void revalidate();

    PlanInstrument instrument_;
    Procedure procedure_ = Procedure::TeSingle;
    std::vector<Procedure> included_;  // acceptance.include
    QMap<QString, QString> texts_;
    QMap<QString, QString> errors_;
    QString plan_error_;         // a refusal no field is named in
    PlanParameters good_;        // every field at its last valid value
};

} // namespace starbench::ui
