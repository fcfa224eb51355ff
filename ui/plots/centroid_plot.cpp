#include "ui/plots/centroid_plot.h"

#include "ui/plots/plot_interaction.h"
#include "ui/plots/trace_gaps.h"

#include <QPen>
#include <QResizeEvent>
#include <QToolButton>
#include <algorithm>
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

    unit_toggle_ = new QToolButton(this);
    unit_toggle_->setObjectName(QStringLiteral("centroidUnitArcsec"));
    unit_toggle_->setText(tr("arcsec"));
    unit_toggle_->setToolTip(tr("show the offsets and their RMS in arcseconds instead of pixels"));
    unit_toggle_->setCheckable(true);
    unit_toggle_->setEnabled(false);
    connect(unit_toggle_, &QToolButton::toggled, this, &CentroidPlot::setShowArcsec);
    setFooter(rmsText());
}

void CentroidPlot::resizeEvent(QResizeEvent *event)
{
    QwtPlot::resizeEvent(event);
    unit_toggle_->adjustSize();
    unit_toggle_->move(width() - unit_toggle_->width() - 4, 4);
}

void CentroidPlot::setPixelScaleArcsec(double arcsec_per_px)
{
    arcsec_per_px_ = arcsec_per_px > 0.0 && std::isfinite(arcsec_per_px) ? arcsec_per_px : 0.0;
    unit_toggle_->setEnabled(arcsec_per_px_ > 0.0);
    if (arcsec_per_px_ <= 0.0)
        setShowArcsec(false);
}

void CentroidPlot::setShowArcsec(bool arcsec)
{
    arcsec = arcsec && arcsec_per_px_ > 0.0;
    if (unit_toggle_->isChecked() != arcsec)
        unit_toggle_->setChecked(arcsec);  // comes back here through toggled
    if (arcsec == show_arcsec_)
        return;
    show_arcsec_ = arcsec;
    setAxisTitle(QwtAxis::YLeft, arcsec ? tr("offset (arcsec)") : tr("offset (px)"));
    redraw();
}

CentroidRms CentroidPlot::rms() const
{
    CentroidRms r = centroidRms(dx_px_, dy_px_);
    const double k = unitPerPx();
    r.x *= k;
    r.y *= k;
    r.total *= k;
    return r;
}

QString CentroidPlot::rmsText() const
{
    const CentroidRms r = rms();
    const QString unit = show_arcsec_ ? tr("arcsec") : tr("px");
    const int decimals = show_arcsec_ ? 2 : 3;
    return tr("RMS x %1  y %2  total %3 %4 (%5 points)")
        .arg(r.x, 0, 'f', decimals)
        .arg(r.y, 0, 'f', decimals)
        .arg(r.total, 0, 'f', decimals)
        .arg(unit)
        .arg(r.points);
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
    const double k = unitPerPx();
    if (k == 1.0) {
        x_curve_->setSamples(time_s_, dx_px_);
        y_curve_->setSamples(time_s_, dy_px_);
    } else {
        QVector<double> x(dx_px_.size());
        QVector<double> y(dy_px_.size());
        std::transform(dx_px_.begin(), dx_px_.end(), x.begin(), [k](double v) { return v * k; });
        std::transform(dy_px_.begin(), dy_px_.end(), y.begin(), [k](double v) { return v * k; });
        x_curve_->setSamples(time_s_, x);
        y_curve_->setSamples(time_s_, y);
    }
    setFooter(rmsText());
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
