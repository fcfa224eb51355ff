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
    hal::sim::SimProfile profile;
    if (is_path) {
        profile = hal::sim::readProfileFile(name_or_path.toStdString());  // bounded, regular files only
    } else {
        QFile file(QStringLiteral(":/profiles/%1.json").arg(name_or_path));
        if (!file.open(QIODevice::ReadOnly))
            throw std::invalid_argument("unknown profile \"" + name_or_path.toStdString() + "\" (shipped: "
                                        + shippedProfileNames().join(QStringLiteral(", ")).toStdString()
                                        + "; or give the path of a JSON file)");
        profile = hal::sim::parseProfile(file.readAll(), name_or_path.toStdString());
    }
    for (const QString &assignment : overrides)
        hal::sim::applyOverride(profile.config, assignment.toStdString());
    return profile;
}

} // namespace starbench::app
