#include "ui/jog/jog_controller.h"

#include "core/geometry/camera_model.h"
#include "hal/api/device_fault.h"
#include "ui/log/event_log.h"

#include <QStringList>
#include <cmath>
#include <stdexcept>

namespace starbench::ui {
namespace {

constexpr double kAtLimitDeg = 1e-4;  // 0.36": a readback this close to a soft limit is on it

QString axisName(hal::TurntableAxis axis)
{
    return axis == hal::TurntableAxis::Rotation ? JogController::tr("rotation") : JogController::tr("tilt");
}

} // namespace

QString formatTableAngle(double deg)
{
    return QStringLiteral("%1°  (%2\")").arg(deg, 10, 'f', 5).arg(deg * 3600.0, 10, 'f', 1);
}

JogController::JogController(hal::Turntable &turntable, const hal::SensorInfo &sensor, EventLog &log,
                             QObject *parent)
    : QObject(parent), turntable_(turntable), log_(log), width_px_(sensor.width_px), height_px_(sensor.height_px),
      field_of_view_deg_(sensor.field_of_view_deg)
{
    PlanInstrument instrument;
    instrument.width_px = sensor.width_px;
    instrument.height_px = sensor.height_px;
    instrument.field_of_view_deg = sensor.field_of_view_deg;
    try {
        geometry_.emplace(instrument);
        pixel_angle_arcsec_ = geometry_->pixelAngleArcsec();
    } catch (const std::invalid_argument &e) {
        geometry_error_ = QString::fromUtf8(e.what());
    }
    try {
        limits_ = turntable.limits();
    } catch (const hal::DeviceFault &fault) {
        log_.warning(tr("turntable limits unreadable, using the defaults: %1").arg(QString::fromUtf8(fault.what())));
    }

    // Micro-step: 1/3 of the pixel angle, the method's finest step (about 11.7" for 35.2").
    const double pixel_deg = pixel_angle_arcsec_ / 3600.0;
    if (pixel_deg > 0.0) {
        steps_.push_back({tr("micro-step (%1\")").arg(pixel_angle_arcsec_ / 3.0, 0, 'f', 1), pixel_deg / 3.0});
        steps_.push_back({tr("one pixel (%1\")").arg(pixel_angle_arcsec_, 0, 'f', 1), pixel_deg});
    }
    steps_.push_back({tr("0.1°"), 0.1});
    steps_.push_back({tr("1°"), 1.0});
    step_index_ = static_cast<int>(steps_.size()) - 2;  // 0.1°
    connect(&poll_timer_, &QTimer::timeout, this, &JogController::poll);
    poll_timer_.start(50);
    poll();
}

void JogController::setStepIndex(int index)
{
    if (index >= 0 && index < steps_.size())
        step_index_ = index;
}

bool JogController::refuse(const QString &what, const QString &why, EventLog::Level level)
{
    const QString reason = tr("%1 refused: %2").arg(what, why);
    log_.append({QDateTime::currentDateTime(), level, reason});
    emit commandRefused(reason);
    return false;
}

bool JogController::guarded(const QString &what, const std::function<void()> &command, EventLog::Level level)
{
    try {
        command();
        log_.append({QDateTime::currentDateTime(), level, what});
        emit commandAccepted(what);
        poll();
        return true;
    } catch (const hal::DeviceFault &fault) {
        return refuse(what, QString::fromUtf8(fault.what()),
                      level == EventLog::Level::Error ? EventLog::Level::Error : EventLog::Level::Warning);
    }
}

void JogController::setHeldBy(const QString &reason)
{
    if (reason == held_by_)
        return;
    held_by_ = reason;
    emit heldChanged(held_by_);
}

bool JogController::jog(hal::TurntableAxis axis, int direction)
{
    const double delta_deg = (direction >= 0 ? 1.0 : -1.0) * stepDeg();
    if (isHeld())
        return refuse(tr("jog %1 by %2°").arg(axisName(axis)).arg(delta_deg, 0, 'f', 5), held_by_);
    return guarded(tr("jog %1 by %2°").arg(axisName(axis)).arg(delta_deg, 0, 'f', 5),
                   [&] { turntable_.jog(axis, delta_deg); });
}

bool JogController::moveTo(const hal::TurntablePosition &target)
{
    const QString what = tr("move to rotation %1°, tilt %2°").arg(target.rotation_deg, 0, 'f', 5).arg(target.tilt_deg, 0, 'f', 5);
    if (isHeld())
        return refuse(what, held_by_);
    if (!std::isfinite(target.rotation_deg) || !std::isfinite(target.tilt_deg))
        return refuse(what, tr("the target is not a number"));
    if (!limits_.contains(target))
        return refuse(what, tr("target outside the soft limits (rotation %1..%2°, tilt %3..%4°)")
                                .arg(limits_.rotation_min_deg)
                                .arg(limits_.rotation_max_deg)
                                .arg(limits_.tilt_min_deg)
                                .arg(limits_.tilt_max_deg));
    return guarded(what, [&] { turntable_.moveTo(target); });
}

std::optional<hal::TurntablePosition> JogController::targetForPixel(const QPointF &detector_px, QString *why) const
{
    auto fail = [why](const QString &text) -> std::optional<hal::TurntablePosition> {
        if (why)
            *why = text;
        return std::nullopt;
    };
    if (!geometry_)
        return fail(tr("no camera model for this sensor: %1").arg(geometry_error_));
    const SpotPixel pixel{detector_px.x(), detector_px.y()};
    if (!std::isfinite(pixel.x_px) || !std::isfinite(pixel.y_px) || !geometry_->isOnDetector(pixel))
        return fail(tr("pixel (%1, %2) is not on the %3 x %4 px detector")
                        .arg(detector_px.x(), 0, 'f', 2)
                        .arg(detector_px.y(), 0, 'f', 2)
                        .arg(width_px_)
                        .arg(height_px_));
    return geometry_->targetForPixel(pixel);
}

bool JogController::starOnPixel(const QPointF &detector_px)
{
    const QString what = tr("star on pixel (%1, %2)").arg(detector_px.x(), 0, 'f', 2).arg(detector_px.y(), 0, 'f', 2);
    if (isHeld())
        return refuse(what, held_by_);
    QString why;
    const auto target = targetForPixel(detector_px, &why);
    if (!target)
        return refuse(what, why);
    log_.info(tr("%1: table to rotation %2°, tilt %3°").arg(what).arg(target->rotation_deg, 0, 'f', 5).arg(target->tilt_deg, 0, 'f', 5));
    return moveTo(*target);
}

std::optional<QPointF> JogController::principalPointPx() const
{
    if (width_px_ <= 0 || height_px_ <= 0 || !geometry_)
        return std::nullopt;
    // The planner's nominal camera: the same model PlanGeometry converts with.
    const CameraModel camera = CameraModel::fromFieldOfView(Angle::degrees(field_of_view_deg_), width_px_, height_px_);
    const Eigen::Vector2d c = camera.principalPointPx();
    return QPointF(c.x(), c.y());
}

bool JogController::starOnPrincipalPoint()
{
    const auto principal = principalPointPx();
    if (!principal)
        return refuse(tr("star on the principal point"), tr("no camera model for this sensor: %1").arg(geometry_error_));
    return starOnPixel(*principal);
}

void JogController::setChosenPixel(QPointF detector_px)
{
    chosen_px_ = detector_px;
    emit chosenPixelChanged(detector_px);
}

bool JogController::starOnChosenPixel()
{
    if (!chosen_px_)
        return refuse(tr("star on the chosen pixel"), tr("no pixel chosen: click one in the live view"));
    return starOnPixel(*chosen_px_);
}

bool JogController::startSlew(hal::TurntableAxis axis, int direction)
{
    const bool rotation = axis == hal::TurntableAxis::Rotation;
    const QString what = tr("slew %1 %2").arg(axisName(axis), direction >= 0 ? QStringLiteral("+") : QStringLiteral("−"));
    if (refusedWhileHeldOrFaulted(what))
        return false;
    hal::TurntablePosition target = status_.position;
    const double limit_deg = rotation ? (direction >= 0 ? limits_.rotation_max_deg : limits_.rotation_min_deg)
                                      : (direction >= 0 ? limits_.tilt_max_deg : limits_.tilt_min_deg);
    (rotation ? target.rotation_deg : target.tilt_deg) = limit_deg;
    slewing_ = guarded(what, [&] { turntable_.moveTo(target); });
    return slewing_;
}

bool JogController::refusedWhileHeldOrFaulted(const QString &what)
{
    if (isHeld()) {
        refuse(what, held_by_);
        return true;
    }
    poll();
    if (status_.faulted) {
        refuse(what, tr("the table's fault is latched (%1): a person must clear it first")
                         .arg(QString::fromStdString(status_.fault_text)));
        return true;
    }
    return false;
}

void JogController::stopSlew()
{
    if (!slewing_)
        return;
    slewing_ = false;
    guarded(tr("slew ended"), [&] { turntable_.stop(); });
}

bool JogController::home()
{
    const QString what = tr("home the table to (0°, 0°)");
    if (refusedWhileHeldOrFaulted(what))
        return false;
    return guarded(what, [&] { turntable_.home(); });
}

void JogController::stop()
{
    guarded(tr("stop"), [&] { turntable_.stop(); });
}

void JogController::emergencyStop()
{
    guarded(tr("EMERGENCY STOP: the table is halted and latched until a person clears the fault"),
            [&] { turntable_.emergencyStop(); }, EventLog::Level::Error);
}

void JogController::clearFault()
{
    if (isHeld()) {
        refuse(tr("clear turntable fault"), held_by_);
        return;
    }
    guarded(tr("clear turntable fault"), [&] { turntable_.clearFault(); });
}

QString JogController::limitState() const
{
    if (status_.faulted && QString::fromStdString(status_.fault_text).contains(QStringLiteral("limit"), Qt::CaseInsensitive))
        return QString::fromStdString(status_.fault_text);
    const hal::TurntablePosition &p = status_.position;
    QStringList at;
    if (p.rotation_deg <= limits_.rotation_min_deg + kAtLimitDeg)
        at << tr("rotation min");
    if (p.rotation_deg >= limits_.rotation_max_deg - kAtLimitDeg)
        at << tr("rotation max");
    if (p.tilt_deg <= limits_.tilt_min_deg + kAtLimitDeg)
        at << tr("tilt min");
    if (p.tilt_deg >= limits_.tilt_max_deg - kAtLimitDeg)
        at << tr("tilt max");
    return at.isEmpty() ? QString() : tr("at soft limit: %1").arg(at.join(QStringLiteral(", ")));
}

void JogController::poll()
{
    try {
        status_ = turntable_.status();
    } catch (const hal::DeviceFault &fault) {
        // The table does not answer: show it as faulted, keep the last known position.
        status_.moving = false;
        status_.in_position = false;
        status_.settled = false;
        status_.faulted = true;
        status_.fault_text = fault.what();
    }
    emit statusChanged(status_);
}

} // namespace starbench::ui
