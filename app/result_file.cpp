#include "app/result_file.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <QStandardPaths>

namespace starbench::app {

QString defaultResultPath(const QString &procedure)
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation)
                        + QStringLiteral("/StarBench/sessions");
    return dir + QStringLiteral("/%1-%2.json")
                     .arg(procedure, QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
}

QString writeResultFile(const QString &path, const QJsonObject &json)
{
    const QFileInfo info(path);
    if (!QDir().mkpath(info.absolutePath()))
        return QStringLiteral("cannot create the folder %1").arg(info.absolutePath());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    file.write(QJsonDocument(json).toJson(QJsonDocument::Indented));
    if (!file.commit())
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

int saveResult(const QString &out_path, const QString &procedure, const QJsonObject &json, QTextStream &out,
               QTextStream &err)
{
    const QString path = out_path.isEmpty() ? defaultResultPath(procedure) : out_path;
    if (const QString failure = writeResultFile(path, json); !failure.isEmpty()) {
        err << "starbench: " << failure << "\n";
        return 1;
    }
    out << "result written to " << QFileInfo(path).absoluteFilePath() << "\n";
    return 0;
}

} // namespace starbench::app
