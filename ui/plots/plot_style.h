#pragma once

#include <QColor>
#include <QString>
#include <qwt_axis_id.h>
#include <qwt_interval.h>

class QwtPlot;
class QwtColorMap;

namespace starbench::ui {

// Shared look of the analysis plots, so a plot looks the same live and in a report.

// Removes every item of the plot (a builder may be called again on the same plot),
// sets the title and the bottom/left axis titles, adds a grid, and turns off a right
// axis and a legend left by an earlier build.
void resetPlot(QwtPlot &plot, const QString &title, const QString &x_title, const QString &y_title);

// Ends a build: computes the axes from the items (autoscale) and the explicit scales,
// so the plot renders right even if it is never shown, and repaints it if it is.
void finishPlot(QwtPlot &plot);

// A bottom legend, for plots with several series.
void addLegend(QwtPlot &plot);

// The colour of the n-th series (cycles through a palette that prints well).
QColor seriesColor(int index);

// The colour map of every coloured scatter and surface (blue - cyan - yellow - red).
QwtColorMap *makeValueColorMap();

// Shows the colour bar for `range` on the right axis with the given title.
void showColorBar(QwtPlot &plot, const QwtInterval &range, const QString &title);

// The [min, max] of values, widened to a non-empty interval when they are all equal.
QwtInterval valueRange(const double *values, int count);

} // namespace starbench::ui
