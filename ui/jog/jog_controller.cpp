#include "ui/jog/jog_controller.h"

#include "hal/api/device_fault.h"
#include "ui/log/event_log.h"

namespace starbench::ui {

JogController::JogController(hal::Turntable &turntable, double pixel_angle_arcsec, EventLog &log,
                             QObject *parent)
    : QObject(parent), turntable_(turntable), log_(log)
{
    // Micro-step: 1/3.5 of the pixel angle, the HSFE step (about 10" for 35.2").
    steps_ = {{tr("micro-step (%1\")").arg(pixel_angle_arcsec / 3.5, 0, 'f', 1), pixel_angle_arcsec / 3.5 / 3600.0},
              {tr("one pixel (%1\")").arg(pixel_angle_arcsec, 0, 'f', 1), pixel_angle_arcsec / 3600.0},
              {tr("0.1°"), 0.1},
              {tr("1°"), 1.0}};
    step_index_ = 2;
    connect(&poll_timer_, &QTimer::timeout, this, &JogController::poll);
    poll_timer_.start(50);
    poll();
}

void JogController::setStepIndex(int index)
{
    if (index >= 0 && index < steps_.size())
        step_index_ = index;
}

bool JogController::guarded(const QString &what, const std::function<void()> &command)
{
    try {
        command();
        log_.info(what);
        poll();
        return true;
    } catch (const hal::DeviceFault &fault) {
        const QString reason = tr("%1 refused: %2").arg(what, QString::fromUtf8(fault.what()));
        log_.warning(reason);
        emit commandRefused(reason);
        return false;
    }
}

bool JogController::jog(hal::TurntableAxis axis, int direction)
{
    const double delta_deg = (direction >= 0 ? 1.0 : -1.0) * stepDeg();
    const QString axis_name = axis == hal::TurntableAxis::Rotation ? tr("rotation") : tr("tilt");
    return guarded(tr("jog %1 by %2°").arg(axis_name).arg(delta_deg, 0, 'f', 5),
                   [&] { turntable_.jog(axis, delta_deg); });
}

bool JogController::moveTo(const hal::TurntablePosition &target)
{
    return guarded(tr("move to rotation %1°, tilt %2°").arg(target.rotation_deg, 0, 'f', 5).arg(target.tilt_deg, 0, 'f', 5),
                   [&] { turntable_.moveTo(target); });
}

void JogController::stop()
{
    guarded(tr("stop"), [&] { turntable_.stop(); });
}

void JogController::emergencyStop()
{
    guarded(tr("EMERGENCY STOP"), [&] { turntable_.emergencyStop(); });
}

void JogController::clearFault()
{
    guarded(tr("clear turntable fault"), [&] { turntable_.clearFault(); });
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
