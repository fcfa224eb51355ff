#include "ui/plots/live_plot_zoom.h"

#include "ui/plots/plot_interaction.h"

#include <qwt_plot.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>

namespace starbench::ui {

LivePlotZoom::LivePlotZoom(QwtPlot &plot) : QObject(&plot), plot_(plot), zoomer_(addPlotInteraction(plot))
{
    connect(zoomer_, &QwtPlotZoomer::zoomed, this, &LivePlotZoom::zoomedTo);
    if (auto *panner = plot.canvas()->findChild<QwtPlotPanner *>(QStringLiteral("plotPanner")))
        connect(panner, &QwtPlotPanner::panned, this, &LivePlotZoom::holdPannedView);
}

bool LivePlotZoom::isZoomed() const
{
    return zoomer_->zoomRectIndex() > 0;
}

void LivePlotZoom::rebuilt()
{
    if (!isZoomed()) {
        plot_.updateAxes();
        zoomer_->setZoomBase(false);
        return;
    }
    // The builder reset the axes to the data: the operator's zoom goes back on.
    const QRectF rect = zoomer_->zoomRect();
    plot_.setAxisScale(zoomer_->xAxis(), rect.left(), rect.right());
    plot_.setAxisScale(zoomer_->yAxis(), rect.top(), rect.bottom());
    plot_.replot();
}

void LivePlotZoom::holdPannedView()
{
    // The panner has set the axes: that view goes on the zoom stack, so rebuilt() keeps it.
    const QwtScaleDiv &x = plot_.axisScaleDiv(zoomer_->xAxis());
    const QwtScaleDiv &y = plot_.axisScaleDiv(zoomer_->yAxis());
    zoomer_->zoom(QRectF(QPointF(x.lowerBound(), y.lowerBound()), QPointF(x.upperBound(), y.upperBound())).normalized());
}

void LivePlotZoom::zoomedTo()
{
    if (isZoomed())
        return;
    plot_.setAxisAutoScale(zoomer_->xAxis(), true);
    plot_.setAxisAutoScale(zoomer_->yAxis(), true);
    plot_.replot();
    zoomer_->setZoomBase(false);
}

} // namespace starbench::ui
