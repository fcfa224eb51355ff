#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench --headless [PROCEDURE] [run options]`: `starbench run` under another name, for
// a machine without a display. With no procedure it runs a short acceptance test (every
// part and their combination, in a few minutes of bench time) on the bench; with no --out it records
// the session into the workstation's sessions folder. It prints the run's table, then
// writes the HTML report beside the session and prints both paths. `arguments` are the
// program's, with --headless among them. Returns `starbench run`'s exit code, or the
// report's when the run succeeded and the report could not be written.
int runHeadless(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
