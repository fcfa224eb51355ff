#pragma once

#include "app/composition_root.h"
#include "core/session/session_store.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QDate>

#include <string>
#include <vector>

namespace starbench::app {

// Identification options of `starbench run`: operator, unit under test, equipment.
struct IdentityOptions {
    QCommandLineOption operator_name{QStringLiteral("operator"), QStringLiteral("Who runs the test."),
                                     QStringLiteral("NAME")};
    QCommandLineOption uut_model{QStringLiteral("uut-model"), QStringLiteral("Model of the unit under test."),
                                 QStringLiteral("MODEL")};
    QCommandLineOption uut_serial{QStringLiteral("uut-serial"), QStringLiteral("Serial number of the unit under test."),
                                  QStringLiteral("SERIAL")};
    QCommandLineOption firmware{QStringLiteral("firmware"), QStringLiteral("Firmware of the unit under test."),
                                QStringLiteral("VERSION")};
    QCommandLineOption equipment{QStringLiteral("equipment"),
                                 QStringLiteral("Bench equipment as NAME:SERIAL:CALIBRATION-DUE (YYYY-MM-DD), repeatable."),
                                 QStringLiteral("N:S:D")};

    void addTo(QCommandLineParser &parser) const
    {
        parser.addOptions({operator_name, uut_model, uut_serial, firmware, equipment});
    }
    // Throws std::invalid_argument for a malformed --equipment.
    SessionIdentity identity(const QCommandLineParser &parser) const;
};

// The bench a session was recorded on, as stored in its header, and back (for --resume).
std::string benchChoiceToJson(const BenchChoice &choice, const std::string &description,
                              const QJsonObject &effective_profile);
BenchChoice benchChoiceFromJson(const std::string &json);
// The header's bench description of a bench opened from `choice`: benchChoiceToJson with the
// effective simulator profile when the bench is the plain simulated one (a configuration
// file's bench is described by the file it names). Throws std::invalid_argument for a bad profile.
std::string sessionBenchJson(const BenchChoice &choice, const std::string &description);

// The bench check of the equipment's calibration: every item whose calibration_due is
// before `today`, as "NAME SERIAL (due YYYY-MM-DD)". An item without a due date is not checked.
std::vector<CalibratedEquipment> expiredEquipment(const SessionIdentity &identity, const QDate &today);

} // namespace starbench::app
