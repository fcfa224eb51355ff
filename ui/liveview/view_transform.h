#pragma once

#include <QPointF>
#include <QRect>
#include <QRectF>
#include <QSizeF>

namespace starbench::ui {

// Where detector pixels land in the full view's widget: a scale (widget pixels per
// detector pixel) and an offset, with the pixel-centre convention of the rest of the live
// view (the detector pixel k spans k - 0.5 .. k + 0.5, its centre at k):
//   widget = offset + (detector + 0.5) * scale
// so the left edge of pixel 0 sits at the offset. Zooming about a widget point keeps the
// detector point under it where it was; panning moves the offset. No widgets.
class ViewTransform {
public:
    static constexpr double kMinScale = 1.0 / 64.0;
    static constexpr double kMaxScale = 64.0;

    double scale() const { return scale_; }
    QPointF offset() const { return offset_; }
    QPointF widgetOf(const QPointF &detector_px) const;
    QPointF detectorOf(const QPointF &widget_px) const;
    // The widget rectangle covered by the detector pixels of `pixels` (x, y, width, height in pixels).
    QRectF widgetRectOfPixels(const QRectF &pixels) const;
    // The detector pixels visible in a widget of `size`, as whole pixels clipped to `detector`.
    QRect visiblePixels(const QSizeF &size, const QRect &detector) const;

    // The whole of `detector` (whole pixels) in the widget, centred, keeping the aspect ratio.
    void fit(const QSizeF &widget_size, const QRect &detector);
    // `scale` with the detector point under `anchor_widget_px` kept there.
    void setScaleAbout(double scale, const QPointF &anchor_widget_px);
    void zoomAbout(double factor, const QPointF &anchor_widget_px) { setScaleAbout(scale_ * factor, anchor_widget_px); }
    void panBy(const QPointF &widget_delta) { offset_ += widget_delta; }

private:
    double scale_ = 1.0;
    QPointF offset_;
};

} // namespace starbench::ui
