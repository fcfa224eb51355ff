#include "ui/liveview/image_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

namespace starbench::ui {

ImageCanvas::ImageCanvas(bool pixel_grid, QWidget *parent) : QWidget(parent), pixel_grid_(pixel_grid)
{
    setMinimumSize(160, 160);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageCanvas::setImage(const QImage &image, std::optional<QPointF> crosshair_px, QVector<QPointF> rings_px)
{
    image_ = image;
    crosshair_px_ = crosshair_px;
    rings_px_ = std::move(rings_px);
    painted_ = false;
    update();
}

QRectF ImageCanvas::targetRect() const
{
    if (image_.isNull())
        return {};
    const double scale = std::min(width() / double(image_.width()), height() / double(image_.height()));
    const QSizeF size(image_.width() * scale, image_.height() * scale);
    return {QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size};
}

QPointF ImageCanvas::widgetPointOf(const QPointF &image_px) const
{
    const QRectF target = targetRect();
    if (target.isEmpty())
        return {};
    const double scale = target.width() / image_.width();
    return {target.left() + (image_px.x() + 0.5) * scale, target.top() + (image_px.y() + 0.5) * scale};
}

std::optional<QPointF> ImageCanvas::imagePointAt(const QPointF &widget_pos) const
{
    const QRectF target = targetRect();
    if (target.isEmpty() || !target.contains(widget_pos))
        return std::nullopt;
    const double scale = target.width() / image_.width();
    return QPointF((widget_pos.x() - target.left()) / scale - 0.5, (widget_pos.y() - target.top()) / scale - 0.5);
}

void ImageCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    if (const auto point = imagePointAt(event->position()))
        emit imageClicked(*point);
}

void ImageCanvas::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(20, 20, 24));
    if (image_.isNull())
        return;
    const QRectF target = targetRect();
    const double scale = target.width() / image_.width();
    p.drawImage(target, image_);
    if (!painted_) {
        painted_ = true;
        ++images_painted_;
    }
    if (pixel_grid_ && scale >= 6.0) {
        p.setPen(QPen(QColor(90, 90, 110), 0));
        for (int i = 0; i <= image_.width(); ++i)
            p.drawLine(QPointF(target.left() + i * scale, target.top()), QPointF(target.left() + i * scale, target.bottom()));
        for (int j = 0; j <= image_.height(); ++j)
            p.drawLine(QPointF(target.left(), target.top() + j * scale), QPointF(target.right(), target.top() + j * scale));
    }
    p.setRenderHint(QPainter::Antialiasing);
    if (!rings_px_.isEmpty()) {
        p.setPen(QPen(QColor(80, 220, 120), 1.2));
        p.setBrush(Qt::NoBrush);
        const double radius = std::max(6.0, 2.0 * scale);
        for (const QPointF &ring : rings_px_)
            p.drawEllipse(widgetPointOf(ring), radius, radius);
    }
    if (crosshair_px_) {
        const QPointF c = widgetPointOf(*crosshair_px_);
        p.setPen(QPen(QColor(255, 80, 60), 1.5));
        const double arm = std::max(8.0, scale * 1.5);
        p.drawLine(QPointF(c.x() - arm, c.y()), QPointF(c.x() + arm, c.y()));
        p.drawLine(QPointF(c.x(), c.y() - arm), QPointF(c.x(), c.y() + arm));
    }
}

} // namespace starbench::ui
