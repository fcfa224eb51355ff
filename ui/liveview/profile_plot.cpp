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
    curve_->setStyle(QwtPlotCurve::Steps);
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
    // Steps start at a pixel's left edge, so each step is centred on its pixel.
    QVector<double> x;
    QVector<double> y;
    x.reserve(static_cast<qsizetype>(values_adu.size()) + 1);
    y.reserve(static_cast<qsizetype>(values_adu.size()) + 1);
    for (std::size_t i = 0; i < values_adu.size(); ++i) {
        x.push_back(first_px + static_cast<double>(i) - 0.5);
        y.push_back(values_adu[i]);
    }
    if (!values_adu.empty()) {
        x.push_back(first_px + static_cast<double>(values_adu.size()) - 0.5);
        y.push_back(values_adu.back());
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
