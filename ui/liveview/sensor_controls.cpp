#include "ui/liveview/sensor_controls.h"

#include "hal/api/device_fault.h"
#include "hal/api/star_sensor.h"
#include "ui/log/event_log.h"

namespace starbench::ui {

SensorControls::SensorControls(hal::StarSensor &sensor, EventLog &log, QObject *parent)
    : QObject(parent), sensor_(sensor), log_(log)
{
}

double SensorControls::exposureMs() const
{
    try {
        return sensor_.exposureMs();
    } catch (const hal::DeviceFault &) {
        return 0.0;
    }
}

double SensorControls::gainEPerAdu() const
{
    try {
        return sensor_.gainEPerAdu();
    } catch (const hal::DeviceFault &) {
        return 0.0;
    }
}

bool SensorControls::refuse(const QString &what, const QString &why)
{
    const QString reason = tr("%1 refused: %2").arg(what, why);
    log_.warning(reason);
    emit refused(reason);
    return false;
}

bool SensorControls::setExposureMs(double exposure_ms)
{
    const QString what = tr("sensor exposure %1 ms").arg(exposure_ms, 0, 'f', 1);
    if (isHeld())
        return refuse(what, held_by_);
    try {
        sensor_.setExposure(exposure_ms);
    } catch (const hal::DeviceFault &fault) {
        return refuse(what, QString::fromUtf8(fault.what()));
    }
    log_.info(what);
    emit exposureApplied(exposure_ms);
    return true;
}

bool SensorControls::setGainEPerAdu(double gain_e_per_adu)
{
    const QString what = tr("sensor gain %1 e-/ADU").arg(gain_e_per_adu, 0, 'f', 2);
    if (isHeld())
        return refuse(what, held_by_);
    try {
        sensor_.setGain(gain_e_per_adu);
    } catch (const hal::DeviceFault &fault) {
        return refuse(what, QString::fromUtf8(fault.what()));
    }
    log_.info(what);
    emit gainApplied(gain_e_per_adu);
    return true;
}

void SensorControls::setHeldBy(const QString &reason)
{
    if (reason == held_by_)
        return;
    held_by_ = reason;
    emit heldChanged(held_by_);
}

} // namespace starbench::ui
