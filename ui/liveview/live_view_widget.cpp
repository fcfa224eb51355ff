#include "ui/liveview/live_view_widget.h"

#include "ui/liveview/frame_canvas.h"
#include "ui/liveview/histogram_view.h"
#include "ui/liveview/image_canvas.h"
#include "ui/liveview/profile_plot.h"
#include "ui/liveview/sensor_controls.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QToolButton>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace starbench::ui {
namespace {

constexpr Stretch kStretches[] = {Stretch::Linear, Stretch::Log, Stretch::FalseColour};

} // namespace

LiveViewWidget::LiveViewWidget(QWidget *parent) : QWidget(parent)
{
    stretch_ = new QComboBox(this);
    stretch_->setObjectName(QStringLiteral("liveStretch"));
    for (Stretch s : kStretches)
        stretch_->addItem(stretchName(s), static_cast<int>(s));
    stretch_->setCurrentIndex(1);  // log: the acquisition's default
    connect(stretch_, &QComboBox::currentIndexChanged, this, [this] { emit stretchChanged(stretch()); });

    full_ = new FrameCanvas(this);
    full_->setObjectName(QStringLiteral("liveFullFrame"));
    connect(full_, &FrameCanvas::pixelClicked, this, [this](QPointF detector_px) {
        clicked_->setText(tr("clicked pixel (%1, %2)").arg(detector_px.x(), 0, 'f', 1).arg(detector_px.y(), 0, 'f', 1));
        emit pixelClicked(detector_px);
    });
    histogram_ = new HistogramView(this);
    histogram_->setObjectName(QStringLiteral("liveHistogram"));
    zoom_ = new ImageCanvas(true, this);
    zoom_->setObjectName(QStringLiteral("liveZoom"));
    x_profile_ = new ProfilePlot(tr("X profile (ADU)"), QColor(200, 60, 40), this);
    x_profile_->setObjectName(QStringLiteral("liveProfileX"));
    y_profile_ = new ProfilePlot(tr("Y profile (ADU)"), QColor(40, 90, 200), this);
    y_profile_->setObjectName(QStringLiteral("liveProfileY"));
    star_profile_ = new QLabel(this);
    star_profile_->setObjectName(QStringLiteral("liveStarProfile"));
    star_profile_->setFont(QFont(QStringLiteral("monospace")));

    readout_ = new QLabel(tr("waiting for the first frame"), this);
    readout_->setObjectName(QStringLiteral("liveReadout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setFont(QFont(QStringLiteral("monospace")));
    saturation_ = new QLabel(this);
    saturation_->setObjectName(QStringLiteral("liveSaturation"));
    clicked_ = new QLabel(tr("click the frame to pick a pixel"), this);
    clicked_->setObjectName(QStringLiteral("liveClickedPixel"));
    clicked_->setWordWrap(true);  // two short lines rather than one that widens the view

    auto *left = new QVBoxLayout;
    left->addLayout(makeControlRows());
    left->addWidget(full_, 1);
    left->addWidget(histogram_);

    auto *side = new QVBoxLayout;
    side->addWidget(zoom_, 3);
    side->addWidget(x_profile_, 1);
    side->addWidget(y_profile_, 1);
    side->addWidget(star_profile_);
    side->addWidget(readout_);
    side->addWidget(saturation_);
    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 3);
    layout->addLayout(side, 2);
}

QLayout *LiveViewWidget::makeControlRows()
{
    levels_mode_ = new QComboBox(this);
    levels_mode_->setObjectName(QStringLiteral("liveLevelsMode"));
    levels_mode_->addItem(tr("full range"), static_cast<int>(LevelsMode::Full));
    levels_mode_->addItem(tr("auto-stretch"), static_cast<int>(LevelsMode::Auto));
    levels_mode_->addItem(tr("black / white points"), static_cast<int>(LevelsMode::Manual));
    levels_mode_->setToolTip(tr("auto-stretch: black = median - 2 sigma, white = median + k sigma of the frame, "
                                "sigma = 1.4826 MAD"));
    auto_k_ = new QDoubleSpinBox(this);
    auto_k_->setObjectName(QStringLiteral("liveAutoK"));
    auto_k_->setRange(1.0, 1000.0);
    auto_k_->setDecimals(1);
    auto_k_->setValue(LevelsChoice{}.auto_k);
    auto_k_->setPrefix(tr("k "));
    black_ = new QSpinBox(this);
    black_->setObjectName(QStringLiteral("liveBlackPoint"));
    black_->setRange(0, 65534);
    black_->setPrefix(tr("black "));
    white_ = new QSpinBox(this);
    white_->setObjectName(QStringLiteral("liveWhitePoint"));
    white_->setRange(1, 65535);
    white_->setValue(65535);
    white_->setPrefix(tr("white "));
    for (QWidget *w : {static_cast<QWidget *>(auto_k_), static_cast<QWidget *>(black_), static_cast<QWidget *>(white_)})
        w->setEnabled(false);
    connect(levels_mode_, &QComboBox::currentIndexChanged, this, &LiveViewWidget::levelsEdited);
    connect(auto_k_, &QDoubleSpinBox::valueChanged, this, &LiveViewWidget::levelsEdited);
    connect(black_, &QSpinBox::valueChanged, this, &LiveViewWidget::levelsEdited);
    connect(white_, &QSpinBox::valueChanged, this, &LiveViewWidget::levelsEdited);

    auto *fit = new QToolButton(this);  // tool buttons: narrower than push buttons beside a jog
    fit->setText(tr("Fit"));
    fit->setObjectName(QStringLiteral("liveFit"));
    fit->setToolTip(tr("the whole frame in the view (the wheel zooms about the cursor, a drag pans)"));
    connect(fit, &QToolButton::clicked, full_, &FrameCanvas::fitToWindow);
    auto *one = new QToolButton(this);
    one->setText(tr("1:1"));
    one->setObjectName(QStringLiteral("liveOneToOne"));
    one->setToolTip(tr("one screen pixel per detector pixel, about the star"));
    connect(one, &QToolButton::clicked, full_, &FrameCanvas::oneToOne);
    save_fits_ = new QPushButton(tr("Save frame as FITS…"), this);
    save_fits_->setObjectName(QStringLiteral("liveSaveFits"));
    save_fits_->setEnabled(false);
    connect(save_fits_, &QPushButton::clicked, this, &LiveViewWidget::saveFrameRequested);

    exposure_ = new QDoubleSpinBox(this);
    exposure_->setObjectName(QStringLiteral("liveExposure"));
    exposure_->setRange(0.1, 10000.0);
    exposure_->setDecimals(1);
    exposure_->setSuffix(tr(" ms"));
    exposure_->setKeyboardTracking(false);  // applied when typed in full, not at each digit
    gain_ = new QDoubleSpinBox(this);
    gain_->setObjectName(QStringLiteral("liveGain"));
    gain_->setRange(0.01, 1000.0);
    gain_->setDecimals(2);
    gain_->setSuffix(tr(" e-/ADU"));
    gain_->setKeyboardTracking(false);
    exposure_->setEnabled(false);
    gain_->setEnabled(false);
    sensor_note_ = new QLabel(this);
    sensor_note_->setObjectName(QStringLiteral("liveSensorNote"));
    sensor_note_->setWordWrap(true);

    // Three short rows rather than one long one, and combo boxes that may shrink below
    // their longest item, so the view fits beside a wizard's jog on a 1366 px screen.
    for (QComboBox *box : {stretch_, levels_mode_}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(8);
    }
    auto *display_row = new QHBoxLayout;
    display_row->addWidget(new QLabel(tr("Stretch"), this));
    display_row->addWidget(stretch_);
    display_row->addWidget(new QLabel(tr("Levels"), this));
    display_row->addWidget(levels_mode_);
    display_row->addStretch(1);
    display_row->addWidget(fit);
    display_row->addWidget(one);
    auto *levels_row = new QHBoxLayout;
    levels_row->addWidget(auto_k_);
    levels_row->addWidget(black_);
    levels_row->addWidget(white_);
    levels_row->addStretch(1);
    levels_row->addWidget(clicked_);
    sensor_row_ = new QWidget(this);
    auto *sensor_row = new QHBoxLayout(sensor_row_);
    sensor_row->setContentsMargins(0, 0, 0, 0);
    sensor_row->addWidget(new QLabel(tr("Exposure"), sensor_row_));
    sensor_row->addWidget(exposure_);
    sensor_row->addWidget(new QLabel(tr("Gain"), sensor_row_));
    sensor_row->addWidget(gain_);
    sensor_row->addWidget(sensor_note_, 1);
    sensor_row->addWidget(save_fits_);
    sensor_row_->setVisible(false);  // until the sensor's controls are attached (the main window's)
    auto *rows = new QVBoxLayout;
    rows->addLayout(display_row);
    rows->addLayout(levels_row);
    rows->addWidget(sensor_row_);
    return rows;
}

void LiveViewWidget::setSensorControls(SensorControls *controls)
{
    sensor_controls_ = controls;
    sensor_row_->setVisible(controls != nullptr);
    if (!controls)
        return;
    {
        const QSignalBlocker block_exposure(exposure_);
        const QSignalBlocker block_gain(gain_);
        exposure_->setValue(controls->exposureMs());
        gain_->setValue(controls->gainEPerAdu());
    }
    connect(exposure_, &QDoubleSpinBox::valueChanged, controls, [this](double ms) {
        if (!sensor_controls_->setExposureMs(ms)) {
            const QSignalBlocker block(exposure_);
            exposure_->setValue(sensor_controls_->exposureMs());
        }
    });
    connect(gain_, &QDoubleSpinBox::valueChanged, controls, [this](double gain) {
        if (!sensor_controls_->setGainEPerAdu(gain)) {
            const QSignalBlocker block(gain_);
            gain_->setValue(sensor_controls_->gainEPerAdu());
        }
    });
    connect(controls, &SensorControls::refused, sensor_note_, [this](const QString &reason) {
        sensor_note_->setText(reason);
        sensor_note_->setStyleSheet(QStringLiteral("color: #c62828;"));
    });
    auto accepted = [this] {
        sensor_note_->clear();
        sensor_note_->setStyleSheet({});
    };
    connect(controls, &SensorControls::exposureApplied, sensor_note_, accepted);
    connect(controls, &SensorControls::gainApplied, sensor_note_, accepted);
    connect(controls, &SensorControls::heldChanged, this, &LiveViewWidget::showSensorHeld);
    showSensorHeld(controls->heldBy());
}

void LiveViewWidget::showSensorHeld(const QString &reason)
{
    const bool free = reason.isEmpty();
    exposure_->setEnabled(free);
    gain_->setEnabled(free);
    exposure_->setToolTip(reason);
    gain_->setToolTip(reason);
    sensor_note_->setStyleSheet({});
    sensor_note_->setText(free ? QString() : tr("exposure and gain: %1").arg(reason));
    if (free && sensor_controls_) {
        const QSignalBlocker block_exposure(exposure_);
        const QSignalBlocker block_gain(gain_);
        exposure_->setValue(sensor_controls_->exposureMs());  // a test may have changed them
        gain_->setValue(sensor_controls_->gainEPerAdu());
    }
}

LevelsChoice LiveViewWidget::levelsChoice() const
{
    LevelsChoice choice;
    choice.mode = static_cast<LevelsMode>(levels_mode_->currentData().toInt());
    choice.auto_k = auto_k_->value();
    choice.black_adu = static_cast<std::uint16_t>(black_->value());
    choice.white_adu = static_cast<std::uint16_t>(white_->value());
    return choice;
}

void LiveViewWidget::setLevelsChoice(const LevelsChoice &choice)
{
    {
        const QSignalBlocker b1(levels_mode_), b2(auto_k_), b3(black_), b4(white_);
        levels_mode_->setCurrentIndex(levels_mode_->findData(static_cast<int>(choice.mode)));
        auto_k_->setValue(choice.auto_k);
        black_->setValue(choice.black_adu);
        white_->setValue(choice.white_adu);
    }
    levelsEdited();
}

void LiveViewWidget::levelsEdited()
{
    const LevelsChoice choice = levelsChoice();
    auto_k_->setEnabled(choice.mode == LevelsMode::Auto);
    black_->setEnabled(choice.mode == LevelsMode::Manual);
    white_->setEnabled(choice.mode == LevelsMode::Manual);
    emit levelsChanged(choice);
}

Stretch LiveViewWidget::stretch() const
{
    return static_cast<Stretch>(stretch_->currentData().toInt());
}

void LiveViewWidget::setStretch(Stretch stretch)
{
    stretch_->setCurrentIndex(stretch_->findData(static_cast<int>(stretch)));
}

std::uint64_t LiveViewWidget::framesPainted() const
{
    return full_->imagesPainted();
}

QPointF LiveViewWidget::detectorPixelOf(const LiveFrame &frame, const QPointF &preview_px)
{
    // A preview pixel covers f x f detector pixels; its centre sits at (f - 1) / 2 of its block.
    const double f = frame.preview_factor;
    return {frame.detector.x + preview_px.x() * f + (f - 1) / 2, frame.detector.y + preview_px.y() * f + (f - 1) / 2};
}

QPointF LiveViewWidget::previewPointOf(const LiveFrame &frame, double x_px, double y_px)
{
    const double f = frame.preview_factor;
    return {(x_px - frame.detector.x - (f - 1) / 2) / f, (y_px - frame.detector.y - (f - 1) / 2) / f};
}

void LiveViewWidget::showResting(const QString &why)
{
    readout_->setText(why);
}

QString LiveViewWidget::readoutText() const
{
    return readout_->text();
}

void LiveViewWidget::showFrame(const LiveFrame &frame)
{
    ++frames_shown_;
    shown_.preview = frame.preview;
    shown_.preview_factor = frame.preview_factor;
    shown_.detector = frame.detector;
    shown_.raw = frame.raw;
    shown_.sequence = frame.sequence;
    shown_.timestamp_s = frame.timestamp_s;
    shown_.profile = frame.profile;
    save_fits_->setEnabled(frame.raw != nullptr);

    std::optional<QPointF> in_zoom;
    if (frame.spot)
        in_zoom = QPointF(frame.spot->x_px - frame.zoom_region.x, frame.spot->y_px - frame.zoom_region.y);
    full_->showFrame(frame);
    histogram_->showHistogram(frame.histogram, frame.levels);
    zoom_->setImage(frame.zoom, in_zoom);
    x_profile_->showProfile(frame.zoom_region.x, frame.x_profile_adu,
                            frame.spot ? std::optional<double>(frame.spot->x_px) : std::nullopt);
    y_profile_->showProfile(frame.zoom_region.y, frame.y_profile_adu,
                            frame.spot ? std::optional<double>(frame.spot->y_px) : std::nullopt);
    showReadouts(frame);
}

QString LiveViewWidget::starProfileText() const
{
    return star_profile_->text();
}

void LiveViewWidget::showReadouts(const LiveFrame &frame)
{
    if (frame.profile.valid)
        star_profile_->setText(tr("peak %1 ADU\nFWHM %2 px (x %3, y %4)\nHFD %5 px")
                                   .arg(frame.profile.peak_adu, 0, 'f', 0)
                                   .arg(frame.profile.fwhm_px, 0, 'f', 2)
                                   .arg(frame.profile.fwhm_x_px, 0, 'f', 2)
                                   .arg(frame.profile.fwhm_y_px, 0, 'f', 2)
                                   .arg(frame.profile.hfd_px, 0, 'f', 2));
    else
        star_profile_->setText(tr("no star profile"));
    if (!frame.spot) {
        readout_->setText(tr("frame %1: no star above the threshold").arg(frame.sequence));
        saturation_->clear();
        return;
    }
    const SpotMeasurement &s = *frame.spot;
    readout_->setText(tr("frame   %1\nx       %2 px\ny       %3 px\nenergy  %4 ADU\npeak    %5 ADU\nSNR     %6\nspots   %7")
                          .arg(frame.sequence)
                          .arg(s.x_px, 0, 'f', 3)
                          .arg(s.y_px, 0, 'f', 3)
                          .arg(s.energy_adu, 0, 'f', 0)
                          .arg(s.peak_adu, 0, 'f', 0)
                          .arg(s.snr, 0, 'f', 1)
                          .arg(frame.spots.size()));
    const QString saturation = s.saturated ? tr("SATURATED") : tr("not saturated");
    if (saturation != saturation_->text()) {  // a style change re-polishes the label: only on a change
        saturation_->setText(saturation);
        saturation_->setStyleSheet(s.saturated ? QStringLiteral("color: #c62828; font-weight: bold;") : QString());
    }
}

} // namespace starbench::ui
