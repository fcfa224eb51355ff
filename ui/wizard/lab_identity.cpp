#include "ui/wizard/lab_identity.h"

#include "core/run/lab_conditions.h"

#include <QRegularExpression>
#include <exception>

namespace starbench::ui {

LabStatus judgeLab(hal::EnvironmentMonitor &monitor, const LabLimits &limits)
{
    LabStatus status;
    try {
        status.reading = monitor.read();
    } catch (const std::exception &e) {
        status.problem = QString::fromUtf8(e.what());
        return status;
    }
    status.read_ok = true;
    // The sensor temperature is recorded, not judged: 0 stands in for it here.
    const EnvironmentRecord record = environmentRecordOf(status.reading, 0.0, limits);
    status.in_range = record.in_range;
    status.problem = QString::fromStdString(outOfRangeText(record, limits));
    return status;
}

const QString &IdentityRules::serialPattern()
{
    static const QString pattern = QStringLiteral("[A-Za-z0-9][A-Za-z0-9._/#-]{0,63}");
    return pattern;
}

QString IdentityRules::serialProblem(const QString &serial)
{
    if (serial.isEmpty())
        return tr("The unit's serial number is required.");
    static const QRegularExpression rule(QRegularExpression::anchoredPattern(serialPattern()));
    if (!rule.match(serial).hasMatch())
        return tr("Serial \"%1\" does not match %2 (1-64 letters, digits and . _ / - #, starting with a letter or "
                  "a digit).")
            .arg(serial, serialPattern());
    return {};
}

SessionIdentity IdentityRules::sessionIdentity(const UnitIdentity &identity, const std::string &software_version,
                                               const std::string &created_utc)
{
    SessionIdentity id;
    id.operator_name = identity.operator_name.toStdString();
    id.uut_model = identity.model.toStdString();
    id.uut_serial = identity.serial.toStdString();
    id.uut_firmware = identity.firmware.toStdString();
    id.software_version = software_version;
    id.created_utc = created_utc;
    return id;
}

} // namespace starbench::ui
