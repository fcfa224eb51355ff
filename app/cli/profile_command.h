#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench profile show NAME|FILE [--set key=value]...`: prints the effective profile
// (every parameter, with its unit in its name) as JSON. `starbench profile list` names
// the shipped profiles. Returns 0, or 2 for bad arguments or a bad profile.
int runProfileCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
