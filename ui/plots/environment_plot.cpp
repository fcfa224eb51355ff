#include "ui/plots/environment_plot.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <algorithm>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>
#include <stdexcept>

namespace starbench::ui {
namespace {

QwtPlotCurve *addCurve(QwtPlot &plot, const QString &title, const QColor &colour, const QVector<double> &time_s,
                       const QVector<double> &values, QwtAxisId y_axis)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setPen(colour, 1.5);
    curve->setYAxis(y_axis);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setSamples(time_s, values);
    curve->attach(&plot);
    return curve;
}

// Temperature limits are labelled on the left, humidity limits on the right, so labels of
// limits that land at the same height do not overlap.
void addLimit(QwtPlot &plot, double value, const QString &label, const QColor &colour, QwtAxisId y_axis)
{
    auto *marker = new QwtPlotMarker(label);
    marker->setLineStyle(QwtPlotMarker::HLine);
    marker->setLinePen(colour, 1.0, Qt::DashLine);
    marker->setYValue(value);
    marker->setYAxis(y_axis);
    QwtText text(label);
    text.setColor(colour);
    marker->setLabel(text);
    marker->setLabelAlignment((y_axis == QwtAxis::YRight ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
    marker->attach(&plot);
}

// An axis range covering the readings and the limits, with a margin.
void scaleToCover(QwtPlot &plot, QwtAxisId axis, const QVector<double> &values, std::initializer_list<double> extra)
{
    double lo = *std::min_element(values.begin(), values.end());
    double hi = *std::max_element(values.begin(), values.end());
    for (double e : extra) {
        lo = std::min(lo, e);
        hi = std::max(hi, e);
    }
    const double margin = hi > lo ? 0.08 * (hi - lo) : 1.0;
    plot.setAxisScale(axis, lo - margin, hi + margin);
}

} // namespace

void buildEnvironmentPlot(QwtPlot &plot, std::span<const EnvironmentRecord> readings,
                          const std::optional<LabLimits> &limits)
{
    if (readings.empty())
        throw std::invalid_argument("environment plot: no readings");
    resetPlot(plot, QStringLiteral("Lab conditions"), QStringLiteral("bench time (s)"),
              QStringLiteral("T (°C)"));
    QVector<double> time_s, lab_c, sensor_c, humidity_pct;
    for (const EnvironmentRecord &r : readings) {
        time_s.push_back(r.timestamp_s);
        lab_c.push_back(r.temperature_c);
        sensor_c.push_back(r.sensor_temperature_c);
        humidity_pct.push_back(r.relative_humidity_pct);
    }
    const QColor lab_colour = seriesColor(0), sensor_colour = seriesColor(4), humidity_colour = seriesColor(1);
    addCurve(plot, QStringLiteral("lab temperature"), lab_colour, time_s, lab_c, QwtAxis::YLeft);
    addCurve(plot, QStringLiteral("sensor temperature"), sensor_colour, time_s, sensor_c, QwtAxis::YLeft);
    addCurve(plot, QStringLiteral("relative humidity"), humidity_colour, time_s, humidity_pct, QwtAxis::YRight);
    plot.setAxisVisible(QwtAxis::YRight, true);
    plot.setAxisTitle(QwtAxis::YRight, QStringLiteral("RH (%)"));

    QVector<double> temperatures = lab_c;
    temperatures += sensor_c;
    if (limits) {
        addLimit(plot, limits->temperature_min_c, QStringLiteral("min %1 °C").arg(limits->temperature_min_c), lab_colour,
                 QwtAxis::YLeft);
        addLimit(plot, limits->temperature_max_c, QStringLiteral("max %1 °C").arg(limits->temperature_max_c), lab_colour,
                 QwtAxis::YLeft);
        addLimit(plot, limits->humidity_min_pct, QStringLiteral("min %1 %RH").arg(limits->humidity_min_pct),
                 humidity_colour, QwtAxis::YRight);
        addLimit(plot, limits->humidity_max_pct, QStringLiteral("max %1 %RH").arg(limits->humidity_max_pct),
                 humidity_colour, QwtAxis::YRight);
        scaleToCover(plot, QwtAxis::YLeft, temperatures, {limits->temperature_min_c, limits->temperature_max_c});
        scaleToCover(plot, QwtAxis::YRight, humidity_pct, {limits->humidity_min_pct, limits->humidity_max_pct});
    } else {
        scaleToCover(plot, QwtAxis::YLeft, temperatures, {});
        scaleToCover(plot, QwtAxis::YRight, humidity_pct, {});
    }
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
