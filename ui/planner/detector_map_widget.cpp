#include "ui/planner/detector_map_widget.h"

#include "core/geometry/turntable_kinematics.h"
#include "ui/planner/plan_overlay.h"

#include <QPainter>

namespace starbench::ui {
namespace {
constexpr int kTrailLength = 400;
constexpr double kTrailSpacingPx = 2.0;
} // namespace

DetectorMapWidget::DetectorMapWidget(const CameraModel &camera, QWidget *parent) : QWidget(parent), camera_(camera)
{
    setMinimumSize(200, 200);
}

void DetectorMapWidget::showTablePosition(const hal::TurntablePosition &position)
{
    const auto direction = starDirectionInSensor({Angle::degrees(position.rotation_deg), Angle::degrees(position.tilt_deg)});
    const auto pixel = camera_.project(direction);
    if (!pixel || !camera_.isOnDetector(*pixel)) {
        star_px_.reset();
        update();
        return;
    }
    const QPointF p(pixel->x(), pixel->y());
    if (trail_px_.isEmpty() || QLineF(trail_px_.back(), p).length() >= kTrailSpacingPx) {
        trail_px_.push_back(p);
        if (trail_px_.size() > kTrailLength)
            trail_px_.remove(0);
    }
    star_px_ = p;
    update();
}

void DetectorMapWidget::showPlan(std::shared_ptr<const Plan> plan)
{
    plan_ = std::move(plan);
    update();
}

void DetectorMapWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    const double margin = 24.0;
    const double scale = std::min((width() - 2 * margin) / camera_.widthPx(), (height() - 2 * margin) / camera_.heightPx());
    const QRectF detector(margin, margin, camera_.widthPx() * scale, camera_.heightPx() * scale);
    auto toScreen = [&](QPointF px) { return QPointF(detector.left() + (px.x() + 0.5) * scale, detector.top() + (px.y() + 0.5) * scale); };

    p.setPen(QPen(palette().text().color(), 1.5));
    p.setBrush(QColor(30, 30, 40));
    p.drawRect(detector);
    p.drawText(QRectF(detector.left(), 2, detector.width(), margin - 4), Qt::AlignLeft | Qt::AlignVCenter,
               tr("detector %1 × %2 px").arg(camera_.widthPx()).arg(camera_.heightPx()));

    const auto pp = camera_.principalPointPx();
    const QPointF principal = toScreen({pp.x(), pp.y()});
    p.setPen(QPen(QColor(120, 200, 255), 1));
    p.drawLine(principal - QPointF(8, 0), principal + QPointF(8, 0));
    p.drawLine(principal - QPointF(0, 8), principal + QPointF(0, 8));

    if (plan_)
        paintPlanOverlay(p, *plan_, toScreen);

    p.setPen(QPen(QColor(255, 200, 80, 160), 1));
    for (int i = 1; i < trail_px_.size(); ++i)
        p.drawLine(toScreen(trail_px_[i - 1]), toScreen(trail_px_[i]));
    if (star_px_) {
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 220, 90));
        p.drawEllipse(toScreen(*star_px_), 4, 4);
        p.setPen(palette().text().color());
        p.drawText(QRectF(detector.left(), detector.bottom() + 2, detector.width(), margin - 4), Qt::AlignLeft | Qt::AlignVCenter,
                   tr("star (%1, %2)").arg(star_px_->x(), 0, 'f', 1).arg(star_px_->y(), 0, 'f', 1));
    }
}

} // namespace starbench::ui
