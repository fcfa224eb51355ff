#include "ui/plots/plot_style.h"

#include <QPen>
#include <algorithm>
#include <array>
#include <cmath>
#include <qwt_color_map.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>

namespace starbench::ui {

void resetPlot(QwtPlot &plot, const QString &title, const QString &x_title, const QString &y_title)
{
    plot.detachItems(QwtPlotItem::Rtti_PlotItem, true);
    plot.insertLegend(nullptr);
    plot.setAxisVisible(QwtAxis::YRight, false);
    plot.axisWidget(QwtAxis::YRight)->setColorBarEnabled(false);
    for (const QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight}) {
        plot.setAxisAutoScale(axis, true);
        plot.axisScaleEngine(axis)->setAttribute(QwtScaleEngine::Inverted, false);
    }
    plot.setCanvasBackground(Qt::white);
    plot.setTitle(title);
    plot.setAxisTitle(QwtAxis::XBottom, x_title);
    plot.setAxisTitle(QwtAxis::YLeft, y_title);
    auto *grid = new QwtPlotGrid;
    grid->setPen(QColor(200, 200, 200), 0.0, Qt::DotLine);
    grid->attach(&plot);
}

void finishPlot(QwtPlot &plot) { plot.replot(); }

void addLegend(QwtPlot &plot) { plot.insertLegend(new QwtLegend(), QwtPlot::BottomLegend); }

QColor seriesColor(int index)
{
    static const std::array<QColor, 8> palette{QColor(200, 60, 40),  QColor(40, 90, 200),  QColor(30, 140, 60),
                                               QColor(150, 60, 170), QColor(220, 140, 20), QColor(20, 150, 160),
                                               QColor(120, 80, 40),  QColor(90, 90, 90)};
    return palette[static_cast<std::size_t>(std::max(index, 0)) % palette.size()];
}

QwtColorMap *makeValueColorMap()
{
    auto *map = new QwtLinearColorMap(QColor(40, 40, 170), QColor(190, 20, 20));
    map->addColorStop(0.33, QColor(40, 190, 220));
    map->addColorStop(0.66, QColor(240, 220, 40));
    return map;
}

void showColorBar(QwtPlot &plot, const QwtInterval &range, const QString &title)
{
    QwtScaleWidget *bar = plot.axisWidget(QwtAxis::YRight);
    bar->setColorBarEnabled(true);
    bar->setColorBarWidth(14);
    bar->setColorMap(range, makeValueColorMap());
    plot.setAxisTitle(QwtAxis::YRight, title);
    plot.setAxisScale(QwtAxis::YRight, range.minValue(), range.maxValue());
    plot.setAxisVisible(QwtAxis::YRight, true);
}

QwtInterval valueRange(const double *values, int count)
{
    if (count <= 0)
        return QwtInterval(0.0, 1.0);
    const auto [lo, hi] = std::minmax_element(values, values + count);
    double low = *lo, high = *hi;
    if (!(high > low)) {
        const double pad = low == 0.0 ? 1.0 : 0.01 * std::abs(low);
        low -= pad;
        high += pad;
    }
    return QwtInterval(low, high);
}

} // namespace starbench::ui
