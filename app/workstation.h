#pragma once

#include "app/cli/options.h"

#include <QTextStream>

namespace starbench::app {

// Opens the workstation window: the language and the bench from the user's settings
// (the command line's --bench/--profile win), the test wizards' context, then the event
// loop. Returns the exit code (2 when the bench cannot be opened).
int runWorkstation(const Options &options, QTextStream &err);

} // namespace starbench::app
