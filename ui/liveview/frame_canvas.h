#pragma once

#include "ui/liveview/display_stretch.h"
#include "ui/liveview/frame_preview.h"
#include "ui/liveview/view_transform.h"

#include <QImage>
#include <QWidget>
#include <optional>

namespace starbench::ui {

// The full frame with zoom and pan, in detector coordinates (ViewTransform): the wheel
// zooms about the cursor, a drag pans, a click reports the detector pixel under it; "fit"
// shows the whole detector, "1:1" one widget pixel per detector pixel. Below 1:1 the
// reduced preview is drawn; from 1:1 on, the visible part of the captured frame at full
// resolution, stretched with the frame's levels (at most the widget's own pixel count).
// The detected spots are ringed and the star's centroid crossed at their sub-pixel
// positions at every zoom.
class FrameCanvas : public QWidget {
    Q_OBJECT
public:
    explicit FrameCanvas(QWidget *parent = nullptr);
    void showFrame(const LiveFrame &frame);
    QSize sizeHint() const override { return {560, 560}; }

    const ViewTransform &transform() const { return transform_; }
    QPointF widgetPointOf(const QPointF &detector_px) const { return transform_.widgetOf(detector_px); }
    QPointF detectorPointAt(const QPointF &widget_px) const { return transform_.detectorOf(widget_px); }
    bool isFitted() const { return fitted_; }
    // Whether the last paint drew the full-resolution part (1:1 and closer).
    bool showsFullResolution() const { return !detail_.isNull(); }
    std::uint64_t imagesPainted() const { return images_painted_; }

public slots:
    void fitToWindow();
    void oneToOne();
    void zoomAbout(double factor, QPointF anchor_widget_px);

signals:
    void pixelClicked(QPointF detector_px);
    void viewChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    QRect detectorRect() const;
    void viewMoved();
    void updateDetail();

    QImage preview_;
    int preview_factor_ = 1;
    hal::PixelWindow detector_;
    std::shared_ptr<const hal::Frame> raw_;
    Stretch stretch_ = Stretch::Log;
    DisplayLevels levels_;
    QImage detail_;       // the visible pixels at full resolution, when zoomed to 1:1 or closer
    QRect detail_rect_;   // the detector pixels detail_ shows
    std::vector<std::uint16_t> detail_values_;
    DisplayStretcher detail_stretcher_;
    QVector<QPointF> rings_px_;
    std::optional<QPointF> crosshair_px_;
    ViewTransform transform_;
    bool fitted_ = true;  // follows the widget's size until zoomed or panned
    std::optional<QPointF> press_at_;
    QPointF last_drag_at_;
    bool dragging_ = false;
    bool painted_ = true;
    std::uint64_t images_painted_ = 0;
};

} // namespace starbench::ui
