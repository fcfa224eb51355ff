#pragma once

#include "ui/report/report_input.h"

#include <QString>

namespace starbench::ui {

// The report as one self-contained HTML file: inline CSS, every plot embedded (inline
// SVG or a base64 PNG, see ReportOptions), no external resource. Needs a QApplication
// (the offscreen platform will do); throws ReportError without one.
QString renderHtmlReport(const ReportInput &input, const ReportOptions &options = {});

// Writes renderHtmlReport to `path` (atomically, UTF-8). Throws ReportError naming the
// path when it cannot be written, and std::invalid_argument when a plot cannot be built
// from the result.
void writeHtmlReport(const QString &path, const ReportInput &input, const ReportOptions &options = {});

} // namespace starbench::ui
