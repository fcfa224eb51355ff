#pragma once

#include "ui/liveview/frame_preview.h"

#include <QPointF>
#include <QWidget>

class QComboBox;
class QLabel;

namespace starbench::ui {

class ImageCanvas;
class ProfilePlot;

// The live star-spot view: the whole frame (stretch chosen here) with the detected spots
// ringed and a click reporting the detector pixel under the mouse; the zoomed window
// around the star with its pixel grid, the centroid crosshair and the X/Y profiles
// through it; and the readouts of the spot (saturation in red). Shows LiveFrames; the
// capture and processing happen in LiveAcquisition.
class LiveViewWidget : public QWidget {
    Q_OBJECT
public:
    explicit LiveViewWidget(QWidget *parent = nullptr);
    void showFrame(const LiveFrame &frame);
    std::uint64_t framesShown() const { return frames_shown_; }
    // Distinct frames whose preview has been painted (a frame replaced before it was
    // painted does not count).
    std::uint64_t framesPainted() const;
    // Says why no frames come (a test has the sensor); the next frame replaces it.
    void showResting(const QString &why);
    QString readoutText() const;
    Stretch stretch() const;
    void setStretch(Stretch stretch);

    // The detector pixel under a point of the full view's image (pixel centres at integers).
    static QPointF detectorPixelOf(const LiveFrame &frame, const QPointF &preview_px);
    static QPointF previewPointOf(const LiveFrame &frame, double x_px, double y_px);

signals:
    void pixelClicked(QPointF detector_px);
    void stretchChanged(starbench::ui::Stretch stretch);

private:
    void showReadouts(const LiveFrame &frame);

    QComboBox *stretch_;
    ImageCanvas *full_;
    ImageCanvas *zoom_;
    ProfilePlot *x_profile_;
    ProfilePlot *y_profile_;
    QLabel *readout_;
    QLabel *saturation_;
    QLabel *clicked_;
    LiveFrame shown_;  // the frame on screen: its geometry maps clicks to detector pixels
    std::uint64_t frames_shown_ = 0;
};

} // namespace starbench::ui
