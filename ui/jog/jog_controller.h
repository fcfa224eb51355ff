#pragma once

#include "core/plan/plan_geometry.h"
#include "hal/api/star_sensor.h"
#include "hal/api/turntable.h"
#include "ui/log/event_log.h"

#include <QObject>
#include <QPointF>
#include <QTimer>
#include <QVector>
#include <functional>
#include <optional>

namespace starbench::ui {

// A jog step the operator can pick.
struct JogStep {
    QString name;
    double step_deg;
};

// The turntable jog workflow without widgets: step presets (micro-step = 1/3 of the
// pixel angle, one pixel angle, 0.1°, 1°), relative and absolute moves, "put the star on
// the principal point / on this pixel", stop and emergency stop, and a 20 Hz status
// poll. Star placement uses the planner's conversion (PlanGeometry::targetForPixel: the
// nominal camera of the sensor and the ideal turntable), so the GUI and the plans agree.
// Every target is checked against the table's soft limits before it is sent; refused
// commands (limits, faults, a pixel off the detector) are reported through the log and
// commandRefused, never thrown at the widget. Lives on the UI thread.
class JogController : public QObject {
    Q_OBJECT
public:
    JogController(hal::Turntable &turntable, const hal::SensorInfo &sensor, EventLog &log,
                  QObject *parent = nullptr);

    const QVector<JogStep> &steps() const { return steps_; }
    void setStepIndex(int index);
    int stepIndex() const { return step_index_; }
    double stepDeg() const { return steps_[step_index_].step_deg; }
    double pixelAngleArcsec() const { return pixel_angle_arcsec_; }

    bool jog(hal::TurntableAxis axis, int direction);  // direction +1 or -1
    bool moveTo(const hal::TurntablePosition &target);
    // The table angles that put the star on `detector_px`; nothing (and `why` set) for a
    // pixel that is not on the detector or a sensor without a usable camera model.
    std::optional<hal::TurntablePosition> targetForPixel(const QPointF &detector_px, QString *why = nullptr) const;
    bool starOnPixel(const QPointF &detector_px);
    bool starOnPrincipalPoint();
    std::optional<QPointF> principalPointPx() const;

    // The pixel picked in the live view, for starOnChosenPixel.
    void setChosenPixel(QPointF detector_px);
    std::optional<QPointF> chosenPixel() const { return chosen_px_; }
    bool starOnChosenPixel();

    // Hold-to-slew: a move of one axis towards its soft limit at the table's speed, ended
    // by stopSlew (the button released), which stops the table where the motion ends.
    // Refused while held by a test or while a fault is latched (only a person clears it).
    bool startSlew(hal::TurntableAxis axis, int direction);
    void stopSlew();
    bool isSlewing() const { return slewing_; }
    // Both axes to the reference position (0, 0); refused as startSlew.
    bool home();

    void stop();
    void emergencyStop();
    void clearFault();

    // While a test holds the bench, the table has one controller, the test: every motion
    // command and the fault clear are refused here with `reason`; Stop and EMERGENCY STOP
    // always go through. An empty reason releases it.
    void setHeldBy(const QString &reason);
    bool isHeld() const { return !held_by_.isEmpty(); }

    const hal::TurntableStatus &status() const { return status_; }
    hal::TurntableLimits limits() const { return limits_; }
    // What the limit indicator says: empty when no limit is reached; otherwise which
    // soft limit the readback sits on (within 0.36"), or the table's limit fault.
    QString limitState() const;

signals:
    void statusChanged(const hal::TurntableStatus &status);
    void commandRefused(const QString &reason);
    // A command the table took: an earlier refusal no longer stands.
    void commandAccepted(const QString &what);
    void heldChanged(const QString &reason);
    void chosenPixelChanged(QPointF detector_px);

private:
    void poll();
    // Sends `command`, logging it at `level` (an emergency stop is an error, not news).
    bool guarded(const QString &what, const std::function<void()> &command,
                 EventLog::Level level = EventLog::Level::Info);
    bool refuse(const QString &what, const QString &why, EventLog::Level level = EventLog::Level::Warning);
    // Refuses `what` (and returns true) while a test holds the table or its fault is latched.
    bool refusedWhileHeldOrFaulted(const QString &what);

    hal::Turntable &turntable_;
    EventLog &log_;
    QString held_by_;
    std::optional<PlanGeometry> geometry_;
    QString geometry_error_;
    int width_px_ = 0;
    int height_px_ = 0;
    double field_of_view_deg_ = 0.0;
    double pixel_angle_arcsec_ = 0.0;
    hal::TurntableLimits limits_;
    QVector<JogStep> steps_;
    int step_index_ = 0;
    std::optional<QPointF> chosen_px_;
    bool slewing_ = false;
    hal::TurntableStatus status_;
    QTimer poll_timer_;
};

// "1.23456°  (4444.4")": the readouts' angle format.
QString formatTableAngle(double deg);

} // namespace starbench::ui
