#include "ui/wizard/unit_folders.h"

#include "core/units/utc_time.h"

#include <QDir>
#include <QFileInfo>
#include <stdexcept>

namespace starbench::ui {
namespace {
constexpr int kMaxNameLength = 64;
const QString kRefusedCharacters = QStringLiteral("/\\<>:\"|?*");
} // namespace

QString UnitFolders::nameProblem(const QString &what, const QString &name)
{
    if (name.isEmpty())
        return tr("The %1 names a folder, so it may not be empty.").arg(what);
    if (name == QLatin1String(".") || name == QLatin1String(".."))
        return tr("The %1 \"%2\" would name the folder above, not one of its own.").arg(what, name);
    if (name.size() > kMaxNameLength)
        return tr("The %1 \"%2\" is longer than %3 characters, too long for a folder name.")
            .arg(what, name)
            .arg(kMaxNameLength);
    for (const QChar c : name) {
        if (kRefusedCharacters.contains(c))
            return tr("The %1 \"%2\" holds \"%3\", which a folder name may not hold (none of / \\ < > : \" | ? *).")
                .arg(what, name, QString(c));
        if (c.category() == QChar::Other_Control)
            return tr("The %1 \"%2\" holds a control character, which a folder name may not hold.").arg(what, name);
    }
    if (name.front().isSpace() || name.back().isSpace() || name.back() == QLatin1Char('.'))
        return tr("The %1 \"%2\" starts or ends with a space, or ends with a dot, which a folder name may not.")
            .arg(what, name);
    return {};
}

QString UnitFolders::unitFolder(const QString &root, const QString &model, const QString &serial)
{
    return QDir(root).filePath(QStringLiteral("%1/%2").arg(model.isEmpty() ? noModelFolder() : model, serial));
}

QString UnitFolders::sessionPath(const QString &root, const QString &model, const QString &serial,
                                 const QString &procedure, std::chrono::system_clock::time_point utc)
{
    for (const auto &[what, name] : {std::pair{tr("model"), model}, std::pair{tr("serial"), serial}}) {
        if (name.isEmpty() && what == tr("model"))
            continue;  // the unit's folder then sits under noModelFolder()
        if (const QString problem = nameProblem(what, name); !problem.isEmpty())
            throw std::invalid_argument(problem.toStdString());
    }
    const QDir folder(unitFolder(root, model, serial));
    const QString stem = QStringLiteral("%1-%2").arg(procedure, QString::fromStdString(utcFileStamp(utc)));
    QString path = folder.filePath(stem + QStringLiteral(".starbench"));
    for (int n = 2; QFileInfo::exists(path); ++n)
        path = folder.filePath(QStringLiteral("%1-%2.starbench").arg(stem).arg(n));
    return path;
}

} // namespace starbench::ui
