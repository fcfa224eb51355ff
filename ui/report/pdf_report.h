#pragma once

#include "ui/report/report_input.h"

#include <QString>

namespace starbench::ui {

// The report as a PDF (A4, page numbers in the footer), with the same content as the
// HTML report; the plots are drawn as vector graphics. Needs a QApplication (the
// offscreen platform will do); throws ReportError without one, or naming the path when
// the file cannot be written, and std::invalid_argument when a plot cannot be built.
void writePdfReport(const QString &path, const ReportInput &input, const ReportOptions &options = {});

} // namespace starbench::ui
