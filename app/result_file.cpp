#include "app/result_file.h"

#include "hal/files/atomic_write.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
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
    const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
    try {
        files::writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
    } catch (const files::FileWriteError &e) {
        return QString::fromStdString(e.what());
    }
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
