#pragma once

#include "core/archive/archive_read.h"

#include <optional>
#include <QString>
#include <QStringList>
#include <QVector>

class QwtPlot;

namespace starbench::ui {

// What the trend of a figure across archived sessions is drawn against.
enum class TrendAxis { UnitSerial, Date };

// The numbers of a trend plot, taken as they are from core's trend (archive::trend and its
// control limits): one point per session, by creation time.
struct TrendChartData {
    QString quantity;
    QString sessions_name = QStringLiteral("archived sessions");  // the title's "across …"
    TrendAxis axis = TrendAxis::UnitSerial;
    QVector<double> x;            // UnitSerial: 0, 1, ... (labelled by `labels`); Date: ms since the epoch, UTC
    QStringList labels;           // each point's unit serial
    QVector<double> value_arcsec;
    QVector<int> with_interval;   // the points that have an interval, and its ends
    QVector<double> lower_arcsec, upper_arcsec;
    QVector<int> with_limit;      // the points whose analysis checked the quantity, and its limit
    QVector<double> limit_arcsec;
    double mean_arcsec = 0.0, sigma_arcsec = 0.0;
    double lower_control_arcsec = 0.0, upper_control_arcsec = 0.0; // mean -+ 3 sigma
    QVector<int> out_of_control;  // the points outside the control limits
};

// Throws std::invalid_argument for a trend without points or, against dates, a session whose
// creation time is not ISO 8601.
TrendChartData trendChartData(const archive::Trend &trend, TrendAxis axis);

// A control chart: the values (with their intervals as bars) against serial or date, the
// limit line, the mean and the control limits mean +- 3 sigma, the points out of control
// marked with a red cross.
void buildTrendPlot(QwtPlot &plot, const TrendChartData &data);

} // namespace starbench::ui
