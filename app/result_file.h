#pragma once

#include <QJsonObject>
#include <QString>
#include <QTextStream>

namespace starbench::app {

// Where a headless result goes when --out is not given:
// <data dir>/StarBench/sessions/<procedure>-<local time>.json.
QString defaultResultPath(const QString &procedure);

// Writes the JSON atomically: a crash mid-write leaves the previous file, never half a
// file. Returns an empty string, or what went wrong (naming the path).
QString writeResultFile(const QString &path, const QJsonObject &json);

// Writes a command's result to `out_path` (or the default path of `procedure`) and says
// where, or why not. Returns the exit code: 0 written, 1 not.
int saveResult(const QString &out_path, const QString &procedure, const QJsonObject &json, QTextStream &out,
               QTextStream &err);

} // namespace starbench::app
