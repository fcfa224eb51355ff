#include "ui/liveview/live_view_widget.h"

#include <QHBoxLayout>
#include <QPainter>
#include <QVBoxLayout>

namespace starbench::ui {

ImageCanvas::ImageCanvas(bool pixel_grid, QWidget *parent) : QWidget(parent), pixel_grid_(pixel_grid)
{
    setMinimumSize(160, 160);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImageCanvas::setImage(const QImage &image, std::optional<QPointF> marker_px)
{
    image_ = image;
    marker_px_ = marker_px;
    update();
}

void ImageCanvas::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(20, 20, 24));
    if (image_.isNull())
        return;
    const double scale = std::min(width() / double(image_.width()), height() / double(image_.height()));
    const QSizeF size(image_.width() * scale, image_.height() * scale);
    const QRectF target(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
    p.drawImage(target, image_);
    if (pixel_grid_ && scale >= 6.0) {
        p.setPen(QPen(QColor(90, 90, 110), 0));
        for (int i = 0; i <= image_.width(); ++i)
            p.drawLine(QPointF(target.left() + i * scale, target.top()), QPointF(target.left() + i * scale, target.bottom()));
        for (int j = 0; j <= image_.height(); ++j)
            p.drawLine(QPointF(target.left(), target.top() + j * scale), QPointF(target.right(), target.top() + j * scale));
    }
    if (marker_px_) {
        // Pixel centres are at integer coordinates, so the pixel (0, 0) spans -0.5..0.5.
        const QPointF c(target.left() + (marker_px_->x() + 0.5) * scale, target.top() + (marker_px_->y() + 0.5) * scale);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QPen(QColor(255, 80, 60), 1.5));
        const double arm = std::max(8.0, scale * 1.5);
        p.drawLine(QPointF(c.x() - arm, c.y()), QPointF(c.x() + arm, c.y()));
        p.drawLine(QPointF(c.x(), c.y() - arm), QPointF(c.x(), c.y() + arm));
    }
}

LiveViewWidget::LiveViewWidget(QWidget *parent) : QWidget(parent)
{
    full_ = new ImageCanvas(false, this);
    full_->setObjectName(QStringLiteral("liveFullFrame"));
    zoom_ = new ImageCanvas(true, this);
    zoom_->setObjectName(QStringLiteral("liveZoom"));
    readout_ = new QLabel(tr("waiting for the first frame"), this);
    readout_->setObjectName(QStringLiteral("liveReadout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setFont(QFont(QStringLiteral("monospace")));

    auto *side = new QVBoxLayout;
    side->addWidget(zoom_, 1);
    side->addWidget(readout_);
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(full_, 3);
    layout->addLayout(side, 2);
}

void LiveViewWidget::showFrame(const LiveFrame &frame)
{
    ++frames_shown_;
    std::optional<QPointF> in_preview;
    std::optional<QPointF> in_zoom;
    if (frame.spot) {
        const double f = frame.preview_factor;
        // A preview pixel covers f detector pixels; its centre sits at (f - 1) / 2.
        in_preview = QPointF((frame.spot->x_px - (f - 1) / 2) / f, (frame.spot->y_px - (f - 1) / 2) / f);
        in_zoom = QPointF(frame.spot->x_px - frame.zoom_region.x, frame.spot->y_px - frame.zoom_region.y);
    }
    full_->setImage(frame.preview, in_preview);
    zoom_->setImage(frame.zoom, in_zoom);
    if (!frame.spot) {
        readout_->setText(tr("frame %1: no star above the threshold").arg(frame.sequence));
        return;
    }
    const auto &s = *frame.spot;
    readout_->setText(tr("frame   %1\nx       %2 px\ny       %3 px\nenergy  %4 ADU\npeak    %5 ADU\nSNR     %6\n%7")
                          .arg(frame.sequence)
                          .arg(s.x_px, 0, 'f', 3)
                          .arg(s.y_px, 0, 'f', 3)
                          .arg(s.energy_adu, 0, 'f', 0)
                          .arg(s.peak_adu, 0, 'f', 0)
                          .arg(s.snr, 0, 'f', 1)
                          .arg(s.saturated ? tr("SATURATED") : tr("not saturated")));
}

} // namespace starbench::ui
