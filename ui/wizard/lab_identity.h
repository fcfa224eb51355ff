#pragma once

#include "core/run/runner.h"
#include "core/session/session_records.h"
#include "hal/api/environment_monitor.h"

#include <QCoreApplication>
#include <QString>
#include <string>

namespace starbench::ui {

// The lab now, judged against the limits the runner will use.
struct LabStatus {
    bool read_ok = false;
    hal::EnvironmentReading reading;
    bool in_range = false;
    QString problem;  // the device's error, or what is out of range (the runner's wording)
};

LabStatus judgeLab(hal::EnvironmentMonitor &monitor, const LabLimits &limits);

// Who and what is tested: the fields `starbench run` stores (--operator, --uut-model,
// --uut-serial, --firmware), the operator's notes, and the bench's equipment by archive
// registry entry (--registered-equipment, entries "NAME:SERIAL" separated by spaces or
// commas) with whether an item past its due date is allowed (--allow-expired-equipment).
struct UnitIdentity {
    QString serial;
    QString model;
    QString operator_name;
    QString firmware;
    QString notes;
    QString registered_equipment;
    bool allow_expired_equipment = false;
};

class IdentityRules {
    Q_DECLARE_TR_FUNCTIONS(IdentityRules)
public:
    // A serial: 1-64 letters, digits and . _ / - #, starting with a letter or a digit.
    static const QString &serialPattern();
    // Empty when the serial is acceptable, else why, with the pattern.
    static QString serialProblem(const QString &serial);
    // The session's identity as the command line builds it.
    static SessionIdentity sessionIdentity(const UnitIdentity &identity, const std::string &software_version,
                                           const std::string &created_utc);
};

} // namespace starbench::ui
