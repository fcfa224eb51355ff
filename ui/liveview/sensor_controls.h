#pragma once

#include <QObject>
#include <QString>

namespace starbench::hal {
class StarSensor;
}

namespace starbench::ui {

class EventLog;

// The live view's exposure and gain, applied to the bench's star sensor through its hal
// interface (StarSensor::setExposure, setGain); the sensor checks the range and its
// refusal (DeviceFault) is reported, never thrown at the widget. While a test holds the
// bench the sensor has one controller, the test: every change is refused with the
// reason (MainWindow::holdBenchFor). Applies from the next capture. Lives on the UI thread.
class SensorControls : public QObject {
    Q_OBJECT
public:
    SensorControls(hal::StarSensor &sensor, EventLog &log, QObject *parent = nullptr);

    // What the sensor says now (0 when it does not answer).
    double exposureMs() const;
    double gainEPerAdu() const;
    bool setExposureMs(double exposure_ms);
    bool setGainEPerAdu(double gain_e_per_adu);

    void setHeldBy(const QString &reason);
    bool isHeld() const { return !held_by_.isEmpty(); }
    QString heldBy() const { return held_by_; }

signals:
    void exposureApplied(double exposure_ms);
    void gainApplied(double gain_e_per_adu);
    void refused(const QString &reason);
    void heldChanged(const QString &reason);

private:
    bool refuse(const QString &what, const QString &why);

    hal::StarSensor &sensor_;
    EventLog &log_;
    QString held_by_;
};

} // namespace starbench::ui
