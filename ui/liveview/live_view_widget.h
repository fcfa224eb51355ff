#pragma once

#include "ui/liveview/frame_preview.h"

#include <QPointF>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace starbench::ui {

class FrameCanvas;
class HistogramView;
class ImageCanvas;
class ProfilePlot;
class SensorControls;

// The live star-spot view: the whole frame with zoom and pan (FrameCanvas: wheel, drag,
// fit, 1:1), the detected spots ringed and a click reporting the detector pixel under the
// mouse; the stretch and the levels (full range, auto-stretch median + k sigma, or black
// and white points) over the frame's histogram; the sensor's exposure and gain (through
// SensorControls, greyed while a test holds the bench); "save frame as FITS"; the zoomed
// window around the star with its pixel grid, the centroid crosshair and the X/Y profiles
// through it, with the star's FWHM, HFD and peak; and the readouts of the spot
// (saturation in red). Shows LiveFrames; the capture and processing happen in LiveAcquisition.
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
    QString starProfileText() const;
    Stretch stretch() const;
    void setStretch(Stretch stretch);
    LevelsChoice levelsChoice() const;
    void setLevelsChoice(const LevelsChoice &choice);
    // Attaches the exposure and gain controls to the sensor and shows them with "save frame
    // as FITS" (the main window's; hidden where the view only watches, as in a wizard).
    void setSensorControls(SensorControls *controls);
    FrameCanvas &fullView() { return *full_; }
    const LiveFrame &shownFrame() const { return shown_; }

    // The detector pixel under a point of the full view's image (pixel centres at integers).
    static QPointF detectorPixelOf(const LiveFrame &frame, const QPointF &preview_px);
    static QPointF previewPointOf(const LiveFrame &frame, double x_px, double y_px);

signals:
    void pixelClicked(QPointF detector_px);
    void stretchChanged(starbench::ui::Stretch stretch);
    void levelsChanged(const starbench::ui::LevelsChoice &choice);
    void saveFrameRequested();

private:
    void showReadouts(const LiveFrame &frame);
    QLayout *makeControlRows();
    void levelsEdited();
    void showSensorHeld(const QString &reason);

    QComboBox *stretch_;
    QComboBox *levels_mode_;
    QDoubleSpinBox *auto_k_;
    QSpinBox *black_;
    QSpinBox *white_;
    QDoubleSpinBox *exposure_;
    QDoubleSpinBox *gain_;
    QLabel *sensor_note_;
    QWidget *sensor_row_;
    QPushButton *save_fits_;
    SensorControls *sensor_controls_ = nullptr;
    HistogramView *histogram_;
    QLabel *star_profile_;
    FrameCanvas *full_;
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
