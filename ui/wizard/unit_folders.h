#pragma once

#include <QCoreApplication>
#include <QString>
#include <chrono>

namespace starbench::ui {

// Where a unit's sessions and reports go: {lab folder}/{model}/{serial}/{procedure}-{utc},
// the UTC stamp in a file-name-safe form (utcFileStamp: "20260301-080000"), the report
// beside its session. Every name that becomes a folder or a file is checked first: one
// that would leave its folder, hide a file or not be portable is refused, naming it.
class UnitFolders {
    Q_DECLARE_TR_FUNCTIONS(UnitFolders)
public:
    // The folder of a unit whose model is empty.
    static QString noModelFolder() { return QStringLiteral("no-model"); }

    // Empty when `name` may be one folder or file name of a path, else why not, naming
    // `what` ("serial", "model"): empty, "." or "..", a separator (/ \), a character
    // Windows refuses (< > : " | ? *), a control character, a leading or trailing space or
    // dot, or longer than 64 characters.
    static QString nameProblem(const QString &what, const QString &name);

    // {root}/{model}/{serial}: the unit's folder (not created).
    static QString unitFolder(const QString &root, const QString &model, const QString &serial);

    // {root}/{model}/{serial}/{procedure}-{utc}.starbench; "-2", "-3"... before the
    // extension when such a file exists. Throws std::invalid_argument with nameProblem's
    // text for a model or serial refused.
    static QString sessionPath(const QString &root, const QString &model, const QString &serial,
                               const QString &procedure, std::chrono::system_clock::time_point utc);
};

} // namespace starbench::ui
