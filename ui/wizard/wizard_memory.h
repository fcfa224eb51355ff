#pragma once

#include "core/plan/plan.h"
#include "ui/wizard/lab_identity.h"

#include <QMap>
#include <QString>

class QSettings;

namespace starbench::ui {

// What a test wizard remembers from one test to the next, in the workstation's settings:
// the operator, the unit's model and the bench's equipment entries (the serial changes with
// every unit; allowing expired equipment is asked each time) and, for each
// procedure, the parameters of the last run started, as they were typed. Keys:
// wizard/operator, wizard/uut_model, wizard/registered_equipment, wizard/<procedure>/<parameter key>
// and, for the unit on the bench now, wizard/last_uut_serial
// ("wizard/hsfe/hsfe.steps_per_route").
class WizardMemory {
public:
    explicit WizardMemory(QSettings &settings) : settings_(settings) {}

    // The operator, the model and the equipment entries remembered; the other fields empty.
    UnitIdentity identity() const;
    // The parameter texts of the procedure's last run, by key; empty before one.
    QMap<QString, QString> parameterTexts(Procedure procedure) const;
    // The unit of the last run started (its model and serial; the other fields empty): the
    // one on the bench until the next, which a saved live frame names (INSTRUME, SERIALNO).
    UnitIdentity lastUnit() const;

    // A run started: keeps its operator, model, equipment entries and parameter texts (the procedure's
    // earlier ones replaced whole, so a parameter since left out is forgotten).
    void rememberRun(Procedure procedure, const UnitIdentity &identity,
                     const QMap<QString, QString> &parameter_texts);

private:
    QSettings &settings_;
};

} // namespace starbench::ui
