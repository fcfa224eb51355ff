#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench report FILE --out report.pdf|report.html [--set option=value]... [--limit q=v]...`
// Needs a QApplication (the plots are Qwt widgets), on the offscreen platform.
int runReportCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
