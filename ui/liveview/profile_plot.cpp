#include "ui/liveview/profile_plot.h"

#include <QPen>
#include <QVector>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

namespace starbench::ui {

ProfilePlot::ProfilePlot(const QString &title, const QColor &colour, QWidget *parent) : QwtPlot(parent)
{
    QwtText text(title);
    QFont font = text.font();
    if (font.pointSizeF() > 0)
        font.setPointSizeF(font.pointSizeF() * 0.85);
    text.setFont(font);
    setTitle(text);
    setAxisFont(QwtAxis::XBottom, font);
    setAxisFont(QwtAxis::YLeft, font);
    setCanvasBackground(QColor(250, 250, 250));
    curve_ = new QwtPlotCurve(title);
    curve_->setPen(colour, 1.5);
    // The steps are drawn as explicit corners (Lines): Qwt's Steps style puts each value
    // over the interval before its x on a default (vertical) curve, a pixel off.
    curve_->setStyle(QwtPlotCurve::Lines);
    curve_->attach(this);
    centroid_ = new QwtPlotMarker;
    centroid_->setLineStyle(QwtPlotMarker::VLine);
    centroid_->setLinePen(QColor(255, 80, 60), 1.0, Qt::DashLine);
    centroid_->attach(this);
    centroid_->hide();
    setMinimumHeight(110);
}

void ProfilePlot::showProfile(int first_px, const std::vector<double> &values_adu, std::optional<double> centroid_px)
{
    // Pixel centres at integers: pixel first_px + i is the flat top from its left edge
    // (- 0.5) to its right edge (+ 0.5), joined to its neighbours by vertical edges.
    QVector<double> x;
    QVector<double> y;
    x.reserve(2 * static_cast<qsizetype>(values_adu.size()));
    y.reserve(2 * static_cast<qsizetype>(values_adu.size()));
    for (std::size_t i = 0; i < values_adu.size(); ++i) {
        const double centre_px = first_px + static_cast<double>(i);
        x << centre_px - 0.5 << centre_px + 0.5;
        y << values_adu[i] << values_adu[i];
    }
    curve_->setSamples(x, y);
    if (centroid_px) {
        centroid_->setXValue(*centroid_px);
        centroid_->show();
    } else {
        centroid_->hide();
    }
    replot();
}

int ProfilePlot::pointCount() const
{
    return static_cast<int>(curve_->dataSize());
}

} // namespace starbench::ui
