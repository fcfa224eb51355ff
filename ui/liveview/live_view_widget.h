#pragma once

#include "ui/liveview/frame_preview.h"

#include <QLabel>
#include <QWidget>

namespace starbench::ui {

// Paints an image scaled to fit, keeping its aspect ratio, with a crosshair at a point
// given in image coordinates (pixel centres at integers) and an optional pixel grid.
class ImageCanvas : public QWidget {
    Q_OBJECT
public:
    explicit ImageCanvas(bool pixel_grid, QWidget *parent = nullptr);
    void setImage(const QImage &image, std::optional<QPointF> marker_px);
    QSize sizeHint() const override { return {420, 420}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    QImage image_;
    std::optional<QPointF> marker_px_;
    bool pixel_grid_;
};

// The live star-spot view: the whole frame, the zoomed window around the star with its
// centroid, and the readouts of the spot.
class LiveViewWidget : public QWidget {
    Q_OBJECT
public:
    explicit LiveViewWidget(QWidget *parent = nullptr);
    void showFrame(const LiveFrame &frame);
    std::uint64_t framesShown() const { return frames_shown_; }

private:
    ImageCanvas *full_;
    ImageCanvas *zoom_;
    QLabel *readout_;
    std::uint64_t frames_shown_ = 0;
};

} // namespace starbench::ui
