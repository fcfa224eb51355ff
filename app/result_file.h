#pragma once

#include <QJsonObject>
#include <QString>

namespace starbench::app {

// Where a headless result goes when --out is not given:
// <data dir>/StarBench/sessions/<procedure>-<local time>.json.
QString defaultResultPath(const QString &procedure);

// Writes the JSON atomically: a crash mid-write leaves the previous file, never half a
// file. Returns an empty string, or what went wrong (naming the path).
QString writeResultFile(const QString &path, const QJsonObject &json);

} // namespace starbench::app
