#pragma once

#include <QStringList>
#include <QTextStream>
#include <optional>

namespace starbench::app {

// The subcommands of `starbench` (`starbench profile show default`,
// `starbench spots frame.fits`). None of them needs a display.
bool isSubcommand(const char *word);
// True for the subcommands that draw (reports render Qwt plots): they run on a
// QApplication on the offscreen platform, still with no display.
bool needsOffscreenWidgets(const char *word);

// Runs the subcommand named by arguments[1]; nothing when arguments[1] names none.
std::optional<int> runSubcommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
