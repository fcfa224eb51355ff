#include "ui/plots/centroid_plot.h"

#include "ui/plots/plot_interaction.h"
#include "ui/plots/trace_gaps.h"

#include <QPen>
#include <cmath>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_text.h>

namespace starbench::ui {
namespace {
constexpr int kMaxSamples = 600;
constexpr int kRedrawIntervalMs = 50;
} // namespace

CentroidPlot::CentroidPlot(QWidget *parent) : QwtPlot(parent)
{
    setTitle(tr("Centroid about its reference"));
    setAxisTitle(QwtAxis::XBottom, tr("bench time (s)"));
    setAxisTitle(QwtAxis::YLeft, tr("offset (px)"));
    insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
    auto *grid = new QwtPlotGrid;
    grid->setPen(QColor(200, 200, 200), 0.0, Qt::DotLine);
    grid->attach(this);
    x_curve_ = new SegmentedCurve(tr("x"));
    x_curve_->setPen(QColor(200, 60, 40), 1.5);
    x_curve_->attach(this);
    y_curve_ = new SegmentedCurve(tr("y"));
    y_curve_->setPen(QColor(40, 90, 200), 1.5);
    y_curve_->attach(this);
    setMinimumHeight(180);
    view_ = new LivePlotView(*this);
    redraw_timer_.setSingleShot(true);
    redraw_timer_.setInterval(kRedrawIntervalMs);
    connect(&redraw_timer_, &QTimer::timeout, this, &CentroidPlot::redraw);
}

void CentroidPlot::addCentroid(double time_s, double x_px, double y_px)
{
    // A move of the star restarts the trace, so the plot shows noise, not slews.
    if (time_s_.isEmpty() || std::hypot(x_px - ref_x_px_, y_px - ref_y_px_) > 1.0) {
        time_s_.clear();
        dx_px_.clear();
        dy_px_.clear();
        ref_x_px_ = x_px;
        ref_y_px_ = y_px;
    }
    time_s_.push_back(time_s);
    dx_px_.push_back(x_px - ref_x_px_);
    dy_px_.push_back(y_px - ref_y_px_);
    if (time_s_.size() > kMaxSamples) {
        time_s_.removeFirst();
        dx_px_.removeFirst();
        dy_px_.removeFirst();
    }
    if (!redraw_timer_.isActive())
        redraw_timer_.start();
}

void CentroidPlot::clear()
{
    time_s_.clear();
    dx_px_.clear();
    dy_px_.clear();
    redraw();
}

void CentroidPlot::redraw()
{
    x_curve_->setSamples(time_s_, dx_px_);
    y_curve_->setSamples(time_s_, dy_px_);
    std::vector<int> starts = traceSegmentStarts(time_s_);
    x_curve_->setSegmentStarts(starts);
    y_curve_->setSegmentStarts(std::move(starts));
    view_->update();
}

int CentroidPlot::shownSegmentCount() const
{
    return static_cast<int>(x_curve_->segmentStarts().size());
}

int CentroidPlot::shownCount() const
{
    return static_cast<int>(x_curve_->dataSize());
}

} // namespace starbench::ui
