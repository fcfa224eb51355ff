#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench analyze FILE [--json] [--set option=value]... [--limit q=v]... [--save]`
int runAnalyzeCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);
// `starbench verify FILE`: 0 closed and intact, 1 not (open, or the digest differs), 2 not a session.
int runVerifyCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
