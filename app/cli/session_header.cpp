#include "app/cli/session_header.h"

#include "app/profiles.h"
#include "core/units/utc_time.h"

#include <QCoreApplication>
#include <QDate>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <stdexcept>

namespace starbench::app {

SessionIdentity IdentityOptions::identity(const QCommandLineParser &parser) const
{
    SessionIdentity id;
    id.operator_name = parser.value(operator_name).toStdString();
    id.uut_model = parser.value(uut_model).toStdString();
    id.uut_serial = parser.value(uut_serial).toStdString();
    id.uut_firmware = parser.value(firmware).toStdString();
    for (const QString &entry : parser.values(equipment)) {
        const QStringList parts = entry.split(QLatin1Char(':'));
        if (parts.size() != 3 || parts[0].isEmpty())
            throw std::invalid_argument("--equipment \"" + entry.toStdString()
                                        + "\": expected NAME:SERIAL:CALIBRATION-DUE");
        if (!QDate::fromString(parts[2], Qt::ISODate).isValid())
            throw std::invalid_argument("--equipment \"" + entry.toStdString() + "\": calibration due date \""
                                        + parts[2].toStdString() + "\" is not YYYY-MM-DD");
        id.equipment.push_back({parts[0].toStdString(), parts[1].toStdString(), parts[2].toStdString()});
    }
    id.software_version = QCoreApplication::applicationVersion().toStdString();
    id.created_utc = utcNow();
    return id;
}

std::vector<CalibratedEquipment> expiredEquipment(const SessionIdentity &identity, const QDate &today)
{
    std::vector<CalibratedEquipment> expired;
    for (const CalibratedEquipment &item : identity.equipment) {
        const QDate due = QDate::fromString(QString::fromStdString(item.calibration_due), Qt::ISODate);
        if (due.isValid() && due < today)
            expired.push_back(item);
    }
    return expired;
}

std::string benchChoiceToJson(const BenchChoice &choice, const std::string &description,
                              const QJsonObject &effective_profile)
{
    QJsonArray overrides;
    for (const std::string &o : choice.overrides)
        overrides.append(QString::fromStdString(o));
    QJsonObject root{{"schema", "starbench.session-bench"},
                     {"version", 1},
                     {"kind", QString::fromStdString(choice.kind)},
                     {"profile", QString::fromStdString(choice.profile)},
                     {"profile_explicit", choice.profile_explicit},
                     {"configuration", QString::fromStdString(choice.configuration)},
                     {"overrides", overrides},
                     {"description", QString::fromStdString(description)},
                     {"effective_profile", effective_profile}};
    if (choice.seed)
        root.insert("seed", QString::number(*choice.seed));
    return QJsonDocument(root).toJson(QJsonDocument::Compact).toStdString();
}

std::string sessionBenchJson(const BenchChoice &choice, const std::string &description)
{
    QJsonObject effective_profile;
    if (choice.kind == "sim" && choice.configuration.empty()) {
        QStringList overrides;
        for (const std::string &o : choice.overrides)
            overrides << QString::fromStdString(o);
        effective_profile = hal::sim::profileToJson(loadProfile(QString::fromStdString(choice.profile), overrides));
    }
    return benchChoiceToJson(choice, description, effective_profile);
}

BenchChoice benchChoiceFromJson(const std::string &json)
{
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json));
    const QJsonObject root = doc.object();
    if (!doc.isObject() || root.value("schema").toString() != QLatin1String("starbench.session-bench"))
        throw std::invalid_argument("the session's bench description is not one StarBench wrote");
    BenchChoice choice;
    choice.kind = root.value("kind").toString().toStdString();
    choice.profile = root.value("profile").toString().toStdString();
    choice.profile_explicit = root.value("profile_explicit").toBool();
    choice.configuration = root.value("configuration").toString().toStdString();
    for (const QJsonValue &o : root.value("overrides").toArray())
        choice.overrides.push_back(o.toString().toStdString());
    if (root.contains("seed"))
        choice.seed = root.value("seed").toString().toULongLong();
    if (choice.kind.empty() || choice.profile.empty())
        throw std::invalid_argument("the session's bench description lacks its kind or profile");
    return choice;
}

} // namespace starbench::app
