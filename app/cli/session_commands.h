#pragma once

#include <QStringList>
#include <QTextStream>
#include <optional>

class QCommandLineParser;

namespace starbench::app {

// The common "starbench COMMAND [options] FILE" shape: adds --help and the file argument
// to `parser` (whose own options are already added), parses; returns the one session file,
// or nothing with `exit_code` set (--help printed: 0; a parse error or not one file: 2).
std::optional<QString> parseFileCommand(QCommandLineParser &parser, const QStringList &arguments, const char *command,
                                        QTextStream &out, QTextStream &err, int &exit_code);

// `starbench analyze FILE [--json] [--set option=value]... [--limit q=v]... [--save]`
int runAnalyzeCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);
// `starbench verify FILE`: 0 closed and intact, 1 not (open, or the digest differs), 2 not a session.
int runVerifyCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
