#pragma once

#include "app/composition_root.h"

#include <QString>
#include <QStringList>
#include <optional>

namespace starbench::app {

enum class Procedure {
    SingleStarTemporalError,  // te-single: N positions x K centroids (method 1.2)
    StaticTemporalError,      // te-static: the 13-star pattern's attitude series (method 1.1)
};

// The parsed command line of `starbench`.
struct Options {
    bool headless = false;
    Procedure procedure = Procedure::SingleStarTemporalError;
    double duration_s = 1800.0;  // headless static TE
    BenchChoice bench;
    int positions = 10;          // headless single-star TE: N
    int captures = 50;           // headless single-star TE: K
    QString out_path;            // where the headless result is written; empty: the default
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
