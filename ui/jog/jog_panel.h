#pragma once

#include "hal/api/turntable.h"

#include <QWidget>

class QLabel;
class QComboBox;
class QwtCounter;
class QwtWheel;

namespace starbench::ui {

class JogController;

// Turntable jog: per axis a position readout (degrees and arcseconds), -/+ step buttons,
// a wheel and a go-to counter; step presets; stop and emergency stop always visible.
// Keyboard: Ctrl+arrow keys jog (left/right rotation, up/down tilt).
class JogPanel : public QWidget {
    Q_OBJECT
public:
    explicit JogPanel(JogController &controller, QWidget *parent = nullptr);

private:
    struct AxisWidgets {
        QLabel *position = nullptr;
        QwtWheel *wheel = nullptr;
        QwtCounter *target = nullptr;
    };
    QWidget *makeAxisBox(hal::TurntableAxis axis, const QString &title, double min_deg, double max_deg,
                         AxisWidgets &widgets);
    void showStatus(const hal::TurntableStatus &status);

    JogController &controller_;
    AxisWidgets rotation_;
    AxisWidgets tilt_;
    QLabel *state_ = nullptr;
    QLabel *message_ = nullptr;
};

} // namespace starbench::ui
