#include "ui/liveview/view_transform.h"

#include <QRect>
#include <algorithm>
#include <cmath>

namespace starbench::ui {

QPointF ViewTransform::widgetOf(const QPointF &detector_px) const
{
    return offset_ + (detector_px + QPointF(0.5, 0.5)) * scale_;
}

QPointF ViewTransform::detectorOf(const QPointF &widget_px) const
{
    return (widget_px - offset_) / scale_ - QPointF(0.5, 0.5);
}

QRectF ViewTransform::widgetRectOfPixels(const QRectF &pixels) const
{
    const QPointF top_left = offset_ + pixels.topLeft() * scale_;
    return {top_left, pixels.size() * scale_};
}

QRect ViewTransform::visiblePixels(const QSizeF &size, const QRect &detector) const
{
    // Pixel k covers widget offset + k * scale .. offset + (k + 1) * scale.
    const QPointF first = (QPointF(0, 0) - offset_) / scale_;
    const QPointF last = (QPointF(size.width(), size.height()) - offset_) / scale_;
    const int x0 = std::max(detector.left(), static_cast<int>(std::floor(first.x())));
    const int y0 = std::max(detector.top(), static_cast<int>(std::floor(first.y())));
    const int x1 = std::min(detector.left() + detector.width(), static_cast<int>(std::ceil(last.x())));
    const int y1 = std::min(detector.top() + detector.height(), static_cast<int>(std::ceil(last.y())));
    if (x1 <= x0 || y1 <= y0)
        return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

void ViewTransform::fit(const QSizeF &widget_size, const QRect &detector)
{
    if (detector.width() <= 0 || detector.height() <= 0 || widget_size.isEmpty())
        return;
    scale_ = std::clamp(std::min(widget_size.width() / detector.width(), widget_size.height() / detector.height()),
                        kMinScale, kMaxScale);
    const QSizeF shown(detector.width() * scale_, detector.height() * scale_);
    const QPointF top_left((widget_size.width() - shown.width()) / 2, (widget_size.height() - shown.height()) / 2);
    offset_ = top_left - QPointF(detector.left(), detector.top()) * scale_;
}

void ViewTransform::setScaleAbout(double scale, const QPointF &anchor_widget_px)
{
    if (!std::isfinite(scale) || scale <= 0.0)
        return;
    const QPointF anchored = detectorOf(anchor_widget_px);
    scale_ = std::clamp(scale, kMinScale, kMaxScale);
    offset_ = anchor_widget_px - (anchored + QPointF(0.5, 0.5)) * scale_;
}

} // namespace starbench::ui
