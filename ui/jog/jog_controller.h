#pragma once

#include "hal/api/turntable.h"

#include <QObject>
#include <QTimer>
#include <QVector>
#include <functional>

namespace starbench::ui {

class EventLog;

// A jog step the operator can pick.
struct JogStep {
    QString name;
    double step_deg;
};

// The turntable jog workflow without widgets: step presets, relative and absolute moves,
// stop and emergency stop, and a 20 Hz status poll. Refused commands (limits, faults)
// are reported through the log and commandRefused, never thrown at the widget.
// Lives on the UI thread.
class JogController : public QObject {
    Q_OBJECT
public:
    JogController(hal::Turntable &turntable, double pixel_angle_arcsec, EventLog &log,
                  QObject *parent = nullptr);

    const QVector<JogStep> &steps() const { return steps_; }
    void setStepIndex(int index);
    int stepIndex() const { return step_index_; }
    double stepDeg() const { return steps_[step_index_].step_deg; }

    bool jog(hal::TurntableAxis axis, int direction);  // direction +1 or -1
    bool moveTo(const hal::TurntablePosition &target);
    void stop();
    void emergencyStop();
    void clearFault();

    const hal::TurntableStatus &status() const { return status_; }
    hal::TurntableLimits limits() const { return turntable_.limits(); }

signals:
    void statusChanged(const hal::TurntableStatus &status);
    void commandRefused(const QString &reason);

private:
    void poll();
    bool guarded(const QString &what, const std::function<void()> &command);

    hal::Turntable &turntable_;
    EventLog &log_;
    QVector<JogStep> steps_;
    int step_index_ = 0;
    hal::TurntableStatus status_;
    QTimer poll_timer_;
};

} // namespace starbench::ui
