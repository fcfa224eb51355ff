#include "ui/plots/rate_plots.h"

#include "ui/plots/plot_style.h"

#include <QPen>
#include <QVector>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

namespace starbench::ui {
namespace {

const QString kRateTitle = QStringLiteral("table rate (deg/s), log scale");

void addSeries(QwtPlot &plot, const QString &title, const RateSeries &series, const QColor &colour,
               Qt::PenStyle style)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setPen(colour, 1.5, style);
    curve->setSymbol(new QwtSymbol(style == Qt::SolidLine ? QwtSymbol::Ellipse : QwtSymbol::Rect, QBrush(colour),
                                   QPen(colour), QSize(6, 6)));
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    curve->setSamples(QVector<double>(series.rate_deg_s.begin(), series.rate_deg_s.end()),
                      QVector<double>(series.value.begin(), series.value.end()));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->attach(&plot);
}

void useLogRateAxis(QwtPlot &plot) { plot.setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine); }

QString axisTitle(const std::string &axis) { return QString::fromStdString(axis); }

} // namespace

void buildRateErrorPlot(QwtPlot &plot, const RateResult &result)
{
    const std::vector<RateAxisCurves> curves = rateCurves(result);
    const QString lag = std::isfinite(result.lag_ms)
                            ? QStringLiteral("lag %1 ms [%2, %3]")
                                  .arg(result.lag_ms, 0, 'f', 3)
                                  .arg(result.lag_interval_ms.lower, 0, 'f', 3)
                                  .arg(result.lag_interval_ms.upper, 0, 'f', 3)
                            : QStringLiteral("lag not estimated");
    resetPlot(plot, QStringLiteral("Error along the motion against rate (%1)").arg(lag), kRateTitle,
              QStringLiteral("mean error along the motion (arcsec)"));
    useLogRateAxis(plot);
    for (std::size_t i = 0; i < curves.size(); ++i)
        addSeries(plot, axisTitle(curves[i].axis), curves[i].mean_lag_arcsec, seriesColor(static_cast<int>(i)),
                  Qt::SolidLine);
    addLegend(plot);
    finishPlot(plot);
}

void buildRateNoisePlot(QwtPlot &plot, const RateResult &result)
{
    const std::vector<RateAxisCurves> curves = rateCurves(result);
    resetPlot(plot, QStringLiteral("Noise about the fitted motion against rate"), kRateTitle,
              QStringLiteral("noise, 3σ (arcsec)"));
    useLogRateAxis(plot);
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const QColor colour = seriesColor(static_cast<int>(i));
        addSeries(plot, axisTitle(curves[i].axis) + QStringLiteral(" X"), curves[i].noise_x_arcsec, colour,
                  Qt::SolidLine);
        addSeries(plot, axisTitle(curves[i].axis) + QStringLiteral(" Y"), curves[i].noise_y_arcsec, colour,
                  Qt::DashLine);
    }
    addLegend(plot);
    finishPlot(plot);
}

void buildRateTrackingPlot(QwtPlot &plot, const RateResult &result)
{
    const std::vector<RateAxisCurves> curves = rateCurves(result);
    resetPlot(plot, QStringLiteral("Tracking against rate"), kRateTitle, QStringLiteral("share of samples tracked"));
    useLogRateAxis(plot);
    for (std::size_t i = 0; i < curves.size(); ++i)
        addSeries(plot, axisTitle(curves[i].axis), curves[i].valid_share, seriesColor(static_cast<int>(i)),
                  Qt::SolidLine);
    auto *threshold = new QwtPlotMarker(QStringLiteral("tracking threshold"));
    threshold->setLineStyle(QwtPlotMarker::HLine);
    threshold->setLinePen(seriesColor(0), 1.0, Qt::DashLine);
    threshold->setYValue(result.tracking_threshold);
    threshold->setLabel(QwtText(QStringLiteral("threshold %1").arg(result.tracking_threshold, 0, 'g', 3)));
    threshold->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    threshold->attach(&plot);
    if (result.tracking_loss_deg_s) {
        auto *loss = new QwtPlotMarker(QStringLiteral("tracking lost"));
        loss->setLineStyle(QwtPlotMarker::VLine);
        loss->setLinePen(seriesColor(0), 1.5, Qt::SolidLine);
        loss->setXValue(*result.tracking_loss_deg_s);
        loss->setLabel(QwtText(QStringLiteral("lost at %1 deg/s").arg(*result.tracking_loss_deg_s, 0, 'g', 3)));
        loss->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
        loss->setLabelOrientation(Qt::Vertical);
        loss->attach(&plot);
    }
    plot.setAxisScale(QwtAxis::YLeft, 0.0, 1.05);
    addLegend(plot);
    finishPlot(plot);
}

} // namespace starbench::ui
