#include "ui/liveview/live_view_widget.h"

#include "ui/liveview/image_canvas.h"
#include "ui/liveview/profile_plot.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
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

    full_ = new ImageCanvas(false, this);
    full_->setObjectName(QStringLiteral("liveFullFrame"));
    full_->setCursor(Qt::CrossCursor);
    connect(full_, &ImageCanvas::imageClicked, this, [this](QPointF preview_px) {
        if (shown_.preview.isNull())
            return;
        const QPointF detector_px = detectorPixelOf(shown_, preview_px);
        clicked_->setText(tr("clicked pixel (%1, %2)").arg(detector_px.x(), 0, 'f', 1).arg(detector_px.y(), 0, 'f', 1));
        emit pixelClicked(detector_px);
    });
    zoom_ = new ImageCanvas(true, this);
    zoom_->setObjectName(QStringLiteral("liveZoom"));
    x_profile_ = new ProfilePlot(tr("X profile (ADU)"), QColor(200, 60, 40), this);
    x_profile_->setObjectName(QStringLiteral("liveProfileX"));
    y_profile_ = new ProfilePlot(tr("Y profile (ADU)"), QColor(40, 90, 200), this);
    y_profile_->setObjectName(QStringLiteral("liveProfileY"));

    readout_ = new QLabel(tr("waiting for the first frame"), this);
    readout_->setObjectName(QStringLiteral("liveReadout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setFont(QFont(QStringLiteral("monospace")));
    saturation_ = new QLabel(this);
    saturation_->setObjectName(QStringLiteral("liveSaturation"));
    clicked_ = new QLabel(tr("click the frame to pick a pixel"), this);
    clicked_->setObjectName(QStringLiteral("liveClickedPixel"));

    auto *stretch_row = new QHBoxLayout;
    stretch_row->addWidget(new QLabel(tr("Stretch"), this));
    stretch_row->addWidget(stretch_);
    stretch_row->addStretch(1);
    stretch_row->addWidget(clicked_);
    auto *left = new QVBoxLayout;
    left->addLayout(stretch_row);
    left->addWidget(full_, 1);

    auto *side = new QVBoxLayout;
    side->addWidget(zoom_, 3);
    side->addWidget(x_profile_, 1);
    side->addWidget(y_profile_, 1);
    side->addWidget(readout_);
    side->addWidget(saturation_);
    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 3);
    layout->addLayout(side, 2);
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

    QVector<QPointF> rings;
    rings.reserve(static_cast<qsizetype>(frame.spots.size()));
    for (const SpotMeasurement &s : frame.spots)
        rings.push_back(previewPointOf(frame, s.x_px, s.y_px));
    std::optional<QPointF> in_preview;
    std::optional<QPointF> in_zoom;
    if (frame.spot) {
        in_preview = previewPointOf(frame, frame.spot->x_px, frame.spot->y_px);
        in_zoom = QPointF(frame.spot->x_px - frame.zoom_region.x, frame.spot->y_px - frame.zoom_region.y);
    }
    full_->setImage(frame.preview, in_preview, rings);
    zoom_->setImage(frame.zoom, in_zoom);
    x_profile_->showProfile(frame.zoom_region.x, frame.x_profile_adu,
                            frame.spot ? std::optional<double>(frame.spot->x_px) : std::nullopt);
    y_profile_->showProfile(frame.zoom_region.y, frame.y_profile_adu,
                            frame.spot ? std::optional<double>(frame.spot->y_px) : std::nullopt);
    showReadouts(frame);
}

void LiveViewWidget::showReadouts(const LiveFrame &frame)
{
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
