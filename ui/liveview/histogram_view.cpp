#include "ui/liveview/histogram_view.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace starbench::ui {

HistogramView::HistogramView(QWidget *parent) : QWidget(parent)
{
    setMinimumHeight(56);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void HistogramView::showHistogram(const FrameHistogram &histogram, const DisplayLevels &levels)
{
    histogram_ = histogram;
    levels_ = levels;
    update();
}

double HistogramView::columnOf(double value_adu) const
{
    const double span = std::max(1.0, histogram_.bin_width_adu * FrameHistogram::kBins);
    return (value_adu - histogram_.lo_adu) / span * width();
}

void HistogramView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(28, 28, 34));
    if (histogram_.samples == 0)
        return;
    const auto top = *std::max_element(histogram_.counts.begin(), histogram_.counts.end());
    const double log_top = std::log10(1.0 + top);
    const double bar_w = static_cast<double>(width()) / FrameHistogram::kBins;
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(170, 170, 190));
    for (int i = 0; i < FrameHistogram::kBins; ++i) {
        const auto count = histogram_.counts[static_cast<std::size_t>(i)];
        if (count == 0)
            continue;
        const double h = std::log10(1.0 + count) / log_top * (height() - 14);
        p.drawRect(QRectF(i * bar_w, height() - 12 - h, std::max(1.0, bar_w), h));
    }
    p.setPen(QPen(QColor(80, 160, 255), 1.5));
    const double black = columnOf(levels_.black_adu);
    p.drawLine(QPointF(black, 0), QPointF(black, height() - 12));
    p.setPen(QPen(QColor(255, 220, 80), 1.5));
    const double white = columnOf(levels_.white_adu);
    p.drawLine(QPointF(white, 0), QPointF(white, height() - 12));
    p.setPen(QColor(200, 200, 210));
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    p.setFont(small);
    p.drawText(QRectF(2, height() - 12, width() / 2.0, 12), Qt::AlignLeft | Qt::AlignVCenter,
               QString::number(histogram_.lo_adu));
    p.drawText(QRectF(width() / 2.0, height() - 12, width() / 2.0 - 2, 12), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(histogram_.hi_adu));
}

} // namespace starbench::ui
