#pragma once

#include "ui/report/report_model.h"

#include <QByteArray>
#include <QString>
#include <functional>

namespace starbench::ui {

// The markup of the i-th plot of a report (an inline SVG, an <img>).
using PlotMarkup = std::function<QString(int plot_index, const ReportPlot &plot)>;

// The body of a report as HTML that both a browser and QTextDocument render: headings,
// paragraphs, tables with tone classes (good, bad, caution, banner) and the plots. All
// text is HTML-escaped.
QString reportBodyHtml(const ReportModel &model, const PlotMarkup &plot_markup);

// Writes `bytes` to `path` atomically. Throws ReportError naming the path and the reason.
void writeReportFile(const QString &path, const QByteArray &bytes);

// Throws ReportError unless a QApplication exists: the plots are QwtPlot widgets.
void requireWidgetApplication(const char *writer);

} // namespace starbench::ui
