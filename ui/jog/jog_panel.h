#pragma once

#include "hal/api/turntable.h"

#include <QWidget>

class QLabel;
class QwtCounter;
class QwtWheel;

namespace starbench::ui {

class JogController;

// Turntable jog: per axis a position readout (degrees and arcseconds), -/+ step buttons,
// a wheel (one step per notch) and a go-to counter; step presets; "star on the principal
// point" and "star on the clicked pixel"; limit and fault indicators (red when the table
// reports one); stop and emergency stop always visible. Keyboard: Ctrl+arrow keys jog
// (left/right rotation, up/down tilt); plain arrows never move the table (the wheels take
// no keyboard focus). Every action goes to the JogController.
class JogPanel : public QWidget {
    Q_OBJECT
public:
    explicit JogPanel(JogController &controller, QWidget *parent = nullptr);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct AxisWidgets {
        QLabel *position = nullptr;
        QwtWheel *wheel = nullptr;
        QwtCounter *target = nullptr;
        long long wheel_notches = 0;  // notches already turned into jogs
    };
    QWidget *makeAxisBox(hal::TurntableAxis axis, const QString &title, double min_deg, double max_deg,
                         AxisWidgets &widgets);
    QWidget *makeStarBox();
    QWidget *makeStopBox();
    void showStatus(const hal::TurntableStatus &status);

    JogController &controller_;
    AxisWidgets rotation_;
    AxisWidgets tilt_;
    QLabel *state_ = nullptr;
    QLabel *limit_ = nullptr;
    QLabel *message_ = nullptr;
    QLabel *chosen_ = nullptr;
};

} // namespace starbench::ui
