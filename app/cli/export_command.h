#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench export FILE [--samples F.csv] [--attitudes F.csv] [--environment F.csv]
// [--results F.json] [--force]`: exit 0 written, 1 a write failed or the session is not
// verified (closed and intact) and --force was not given, 2 bad input (an option, or not a
// readable session). With --force an unverified session's outputs are each marked.
int runSessionExportCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
