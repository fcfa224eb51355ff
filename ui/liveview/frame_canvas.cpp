#include "ui/liveview/frame_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

constexpr double kWheelZoomPerNotch = 1.25;
constexpr double kDragStartPx = 4.0;  // a press that moves less is a click

} // namespace

FrameCanvas::FrameCanvas(QWidget *parent) : QWidget(parent)
{
    setMinimumSize(160, 160);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::CrossCursor);
}

QRect FrameCanvas::detectorRect() const
{
    return {detector_.x, detector_.y, detector_.width, detector_.height};
}

void FrameCanvas::showFrame(const LiveFrame &frame)
{
    const bool new_geometry = frame.detector.x != detector_.x || frame.detector.y != detector_.y
                              || frame.detector.width != detector_.width || frame.detector.height != detector_.height;
    preview_ = frame.preview;
    preview_factor_ = std::max(1, frame.preview_factor);
    detector_ = frame.detector;
    raw_ = frame.raw;
    levels_ = frame.levels;
    stretch_ = frame.stretch;
    rings_px_.clear();
    rings_px_.reserve(static_cast<qsizetype>(frame.spots.size()));
    for (const SpotMeasurement &s : frame.spots)
        rings_px_.push_back(QPointF(s.x_px, s.y_px));
    crosshair_px_ = frame.spot ? std::optional<QPointF>(QPointF(frame.spot->x_px, frame.spot->y_px)) : std::nullopt;
    if (new_geometry && fitted_)
        transform_.fit(size(), detectorRect());
    updateDetail();
    painted_ = false;
    update();
}

void FrameCanvas::updateDetail()
{
    detail_ = {};
    if (!raw_ || transform_.scale() < 1.0 || raw_->pixels.empty())
        return;
    const QRect visible = transform_.visiblePixels(size(), detectorRect());
    if (visible.isEmpty())
        return;
    const hal::PixelWindow &r = raw_->region;
    detail_values_.resize(static_cast<std::size_t>(visible.width()) * static_cast<std::size_t>(visible.height()));
    for (int row = 0; row < visible.height(); ++row) {
        const std::uint16_t *src = raw_->pixels.data()
                                   + static_cast<std::size_t>(visible.top() - r.y + row) * static_cast<std::size_t>(r.width)
                                   + static_cast<std::size_t>(visible.left() - r.x);
        std::copy(src, src + visible.width(),
                  detail_values_.begin() + static_cast<std::ptrdiff_t>(row) * visible.width());
    }
    detail_ = detail_stretcher_.stretch(detail_values_.data(), visible.width(), visible.height(), stretch_, levels_);
    detail_rect_ = visible;
}

void FrameCanvas::viewMoved()
{
    fitted_ = false;
    updateDetail();
    update();
    emit viewChanged();
}

void FrameCanvas::fitToWindow()
{
    transform_.fit(size(), detectorRect());
    viewMoved();
    fitted_ = true;
}

void FrameCanvas::oneToOne()
{
    // About the star when there is one, else about the widget's centre.
    const QPointF centre(width() / 2.0, height() / 2.0);
    transform_.setScaleAbout(1.0, centre);
    if (crosshair_px_)
        transform_.panBy(centre - transform_.widgetOf(*crosshair_px_));
    viewMoved();
}

void FrameCanvas::zoomAbout(double factor, QPointF anchor_widget_px)
{
    transform_.zoomAbout(factor, anchor_widget_px);
    viewMoved();
}

void FrameCanvas::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    if (fitted_) {
        transform_.fit(size(), detectorRect());
        updateDetail();
    }
}

void FrameCanvas::wheelEvent(QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0)
        return;
    zoomAbout(std::pow(kWheelZoomPerNotch, notches), event->position());
    event->accept();
}

void FrameCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    press_at_ = event->position();
    last_drag_at_ = event->position();
    dragging_ = false;
}

void FrameCanvas::mouseMoveEvent(QMouseEvent *event)
{
    if (!press_at_)
        return;
    if (!dragging_ && QLineF(*press_at_, event->position()).length() < kDragStartPx)
        return;
    dragging_ = true;
    setCursor(Qt::ClosedHandCursor);
    transform_.panBy(event->position() - last_drag_at_);
    last_drag_at_ = event->position();
    viewMoved();
}

void FrameCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || !press_at_)
        return;
    const bool was_drag = dragging_;
    press_at_.reset();
    dragging_ = false;
    setCursor(Qt::CrossCursor);
    if (was_drag || preview_.isNull())
        return;
    const QPointF detector_px = transform_.detectorOf(event->position());
    if (detectorRect().contains(QPoint(static_cast<int>(std::lround(detector_px.x())),
                                       static_cast<int>(std::lround(detector_px.y())))))
        emit pixelClicked(detector_px);
}

void FrameCanvas::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(20, 20, 24));
    if (preview_.isNull())
        return;
    const double scale = transform_.scale();
    if (!detail_.isNull()) {
        p.drawImage(transform_.widgetRectOfPixels(QRectF(detail_rect_)), detail_);
    } else {
        // Preview pixel p covers detector pixels origin + p f .. origin + (p + 1) f - 1.
        const QRectF covered(detector_.x, detector_.y, preview_.width() * preview_factor_,
                             preview_.height() * preview_factor_);
        p.drawImage(transform_.widgetRectOfPixels(covered), preview_);
    }
    if (!painted_) {
        painted_ = true;
        ++images_painted_;
    }
    if (scale >= 8.0 && !detail_.isNull()) {
        p.setPen(QPen(QColor(90, 90, 110), 0));
        const QRectF grid = transform_.widgetRectOfPixels(QRectF(detail_rect_));
        for (int i = 0; i <= detail_rect_.width(); ++i)
            p.drawLine(QPointF(grid.left() + i * scale, grid.top()), QPointF(grid.left() + i * scale, grid.bottom()));
        for (int j = 0; j <= detail_rect_.height(); ++j)
            p.drawLine(QPointF(grid.left(), grid.top() + j * scale), QPointF(grid.right(), grid.top() + j * scale));
    }
    p.setRenderHint(QPainter::Antialiasing);
    if (!rings_px_.isEmpty()) {
        p.setPen(QPen(QColor(80, 220, 120), 1.2));
        p.setBrush(Qt::NoBrush);
        const double radius = std::max(6.0, 4.0 * scale);
        for (const QPointF &ring : rings_px_)
            p.drawEllipse(transform_.widgetOf(ring), radius, radius);
    }
    if (crosshair_px_) {
        const QPointF c = transform_.widgetOf(*crosshair_px_);
        p.setPen(QPen(QColor(255, 80, 60), 1.0));
        const double arm = std::max(10.0, scale * 3.0);
        const double gap = std::max(3.0, scale * 1.5);  // the star's own pixels stay visible
        p.drawLine(QPointF(c.x() - arm, c.y()), QPointF(c.x() - gap, c.y()));
        p.drawLine(QPointF(c.x() + gap, c.y()), QPointF(c.x() + arm, c.y()));
        p.drawLine(QPointF(c.x(), c.y() - arm), QPointF(c.x(), c.y() - gap));
        p.drawLine(QPointF(c.x(), c.y() + gap), QPointF(c.x(), c.y() + arm));
    }
}

} // namespace starbench::ui
