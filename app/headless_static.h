#pragma once

#include "app/cli/options.h"

#include <QTextStream>

namespace starbench::app {

// `starbench --headless --procedure te-static`: the static 13-star simulator's attitude
// series on the chosen bench (virtual clock), its TE per axis X, Y, Z with intervals,
// printed and written as JSON. Exit code as runHeadless.
int runHeadlessStatic(const Options &options, QTextStream &out, QTextStream &err);

} // namespace starbench::app
