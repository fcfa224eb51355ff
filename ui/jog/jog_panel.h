#pragma once

#include "hal/api/turntable.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QwtCounter;
class QwtDial;
class QwtKnob;
class QwtWheel;

namespace starbench::ui {

class JogController;

// Turntable jog: per axis a position readout (degrees and arcseconds) and a dial whose
// needle is the live angle, -/+ step buttons, a wheel (one step per notch), and the go-to
// target as a counter (fine) and a knob (coarse) that always show the same value (red
// past a soft limit); step presets; "star on the principal point" and "star on the clicked
// pixel"; the -/+ buttons step on a click and slew while held (stopping on release), and
// Home; limit and fault indicators (red when the table reports one); stop and emergency
// stop always visible. Keyboard: Ctrl+arrow keys jog (left/right rotation, up/down tilt);
// plain arrows never move the table (the wheels, dials and knobs take no keyboard focus).
// Every action goes to the JogController, which refuses a target past the soft limits.
class JogPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kHoldToSlewMs = 350;  // a press held this long slews instead of stepping
    explicit JogPanel(JogController &controller, QWidget *parent = nullptr);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct AxisWidgets {
        QLabel *position = nullptr;
        QwtWheel *wheel = nullptr;
        QwtCounter *target = nullptr;
        QwtDial *dial = nullptr;
        QwtKnob *knob = nullptr;
        long long wheel_notches = 0;  // notches already turned into jogs
        // Typed or turned since the last go-to: until then the target follows the readback,
        // so "Go to targets" never drives an axis nobody touched back to a stale value.
        bool target_edited = false;
    };
    QWidget *makeAxisBox(hal::TurntableAxis axis, const QString &title, double min_deg, double max_deg,
                         AxisWidgets &widgets);
    QWidget *makeStarBox();
    QWidget *makeStopBox();
    void attachHoldToSlew(QPushButton *button, hal::TurntableAxis axis, int direction);
    void showStatus(const hal::TurntableStatus &status);
    void showTarget(hal::TurntableAxis axis, AxisWidgets &widgets, double target_deg);
    void followPosition(hal::TurntableAxis axis, AxisWidgets &widgets, double position_deg);
    // Held by a test: everything but Stop and EMERGENCY STOP greyed, and the reason shown.
    void showHeld(const QString &reason);

    JogController &controller_;
    AxisWidgets rotation_;
    AxisWidgets tilt_;
    QLabel *state_ = nullptr;
    QLabel *limit_ = nullptr;
    QLabel *message_ = nullptr;
    QLabel *chosen_ = nullptr;
    QWidget *stop_box_ = nullptr;
    QWidget *clear_fault_ = nullptr;
    QPushButton *held_from_ = nullptr;  // the button held past kHoldToSlewMs, until its click
};

} // namespace starbench::ui
