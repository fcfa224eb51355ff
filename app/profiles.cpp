#include "app/profiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <stdexcept>

namespace starbench::app {

QStringList shippedProfileNames()
{
    QStringList names;
    for (const QFileInfo &f : QDir(QStringLiteral(":/profiles")).entryInfoList({QStringLiteral("*.json")}, QDir::Files))
        names << f.completeBaseName();
    return names;
}

hal::sim::SimProfile loadProfile(const QString &name_or_path, const QStringList &overrides)
{
    const bool is_path = name_or_path.contains(QLatin1Char('/')) || name_or_path.endsWith(QLatin1String(".json"));
    const QString path = is_path ? name_or_path : QStringLiteral(":/profiles/%1.json").arg(name_or_path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (is_path)
            throw std::invalid_argument("cannot read profile file " + name_or_path.toStdString() + ": "
                                        + file.errorString().toStdString());
        throw std::invalid_argument("unknown profile \"" + name_or_path.toStdString() + "\" (shipped: "
                                    + shippedProfileNames().join(QStringLiteral(", ")).toStdString()
                                    + "; or give the path of a JSON file)");
    }
    const std::string source = is_path ? name_or_path.toStdString() : name_or_path.toStdString();
    hal::sim::SimProfile profile = hal::sim::parseProfile(file.readAll(), source);
    for (const QString &assignment : overrides)
        hal::sim::applyOverride(profile.config, assignment.toStdString());
    return profile;
}

} // namespace starbench::app
