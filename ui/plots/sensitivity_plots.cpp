#include "ui/plots/sensitivity_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <qwt_interval_symbol.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

namespace starbench::ui {
namespace {

const QString kMagnitudeTitle = QStringLiteral("star magnitude");

QwtPlotCurve *addSeries(QwtPlot &plot, const QString &title, const MagnitudeSeries &series, const QColor &colour,
                        bool measured)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setPen(colour, measured ? 1.5 : 1.2, measured ? Qt::SolidLine : Qt::DashLine);
    if (measured)
        curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(6, 6)));
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, measured);
    curve->setSamples(QVector<double>(series.magnitude.begin(), series.magnitude.end()),
                      QVector<double>(series.value.begin(), series.value.end()));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->attach(&plot);
    return curve;
}

bool allPositive(const SensitivityNeaCurves &curves)
{
    bool any = false;
    for (const MagnitudeSeries *series : {&curves.nea_x, &curves.nea_y, &curves.bound_x, &curves.bound_y})
        for (double v : series->value) {
            if (!(v > 0.0))
                return false;
            any = true;
        }
    return any;
}

} // namespace

void buildSensitivityDetectionPlot(QwtPlot &plot, const SensitivityResult &result)
{
    const SensitivityDetectionCurve curve = sensitivityDetectionCurve(result);
    resetPlot(plot, QStringLiteral("Detection probability against magnitude"), kMagnitudeTitle,
              QStringLiteral("detection probability"));
    QVector<QwtIntervalSample> bars;
    for (std::size_t i = 0; i < curve.magnitude.size(); ++i)
        bars.push_back(QwtIntervalSample(curve.magnitude[i], curve.lower[i], curve.upper[i]));
    auto *interval = new QwtPlotIntervalCurve(
        QStringLiteral("Wilson interval (%1 %)").arg(100.0 * curve.interval_level, 0, 'f', 0));
    interval->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto *bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
    bar->setWidth(8);
    bar->setPen(QPen(seriesColor(1), 1.2));
    interval->setSymbol(bar);
    interval->setSamples(bars);
    interval->attach(&plot);
    addSeries(plot, QStringLiteral("detected / captures"), {curve.magnitude, curve.probability}, seriesColor(1), true);

    auto *level = new QwtPlotMarker(QStringLiteral("detection probability %1").arg(curve.detection_probability));
    level->setLineStyle(QwtPlotMarker::HLine);
    level->setLinePen(seriesColor(0), 1.0, Qt::DashLine);
    level->setYValue(curve.detection_probability);
    level->setLabel(QwtText(QStringLiteral("P = %1").arg(curve.detection_probability, 0, 'g', 3)));
    level->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    level->attach(&plot);
    if (curve.limiting_magnitude) {
        auto *limit = new QwtPlotMarker(QStringLiteral("limiting magnitude"));
        limit->setLineStyle(QwtPlotMarker::VLine);
        limit->setLinePen(seriesColor(0), 1.5, Qt::SolidLine);
        limit->setXValue(*curve.limiting_magnitude);
        limit->setLabel(QwtText(QStringLiteral("limiting magnitude %1").arg(*curve.limiting_magnitude, 0, 'f', 2)));
        limit->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
        limit->setLabelOrientation(Qt::Vertical);
        limit->attach(&plot);
    }
    plot.setAxisScale(QwtAxis::YLeft, 0.0, 1.05);
    addLegend(plot);
    finishPlot(plot);
}

void buildSensitivityNeaPlot(QwtPlot &plot, const SensitivityResult &result, NeaUnit unit)
{
    const SensitivityNeaCurves curves = sensitivityNeaCurves(result, unit);
    const QString unit_name = unit == NeaUnit::Arcsec ? QStringLiteral("arcsec") : QStringLiteral("px");
    const bool logarithmic = allPositive(curves);
    resetPlot(plot, QStringLiteral("NEA against magnitude, with the Cramér-Rao bound"), kMagnitudeTitle,
              QStringLiteral("NEA, 1σ (%1)%2").arg(unit_name, logarithmic ? QStringLiteral(", log scale") : QString()));
    if (logarithmic)
        plot.setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine);
    else
        plot.setAxisScaleEngine(QwtAxis::YLeft, new QwtLinearScaleEngine);
    addSeries(plot, QStringLiteral("NEA X"), curves.nea_x, seriesColor(0), true);
    addSeries(plot, QStringLiteral("NEA Y"), curves.nea_y, seriesColor(1), true);
    addSeries(plot, QStringLiteral("bound X"), curves.bound_x, seriesColor(0), false);
    addSeries(plot, QStringLiteral("bound Y"), curves.bound_y, seriesColor(1), false);
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
