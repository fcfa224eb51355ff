#pragma once

#include "app/composition_root.h"

#include <QString>
#include <QStringList>
#include <optional>

namespace starbench::app {

// The parsed command line of `starbench` that opens the window (`--headless` is handed to
// runHeadless before this parser sees it).
struct Options {
    BenchChoice bench;
};

struct ParseResult {
    std::optional<Options> options;  // empty when the program should exit
    int exit_code = 0;
    QString output;                  // text for stdout (help, version) or stderr (errors)
};

// Parses arguments (argv[0] first). --help and --version yield their text and exit code
// 0; a bad argument yields a message that names it and exit code 2.
ParseResult parseOptions(const QStringList &arguments);

// True when the arguments ask for something that needs no display.
bool needsNoDisplay(int argc, char **argv);

} // namespace starbench::app
