#pragma once

#include "ui/mainwindow/lab_gauges.h"

#include <array>
#include <QGroupBox>

class QLabel;
class QwtThermo;

namespace starbench::ui {

// The lab's temperature, humidity and pressure as QwtThermo gauges, each with its value,
// unit and what the judge says of it, and the reading's age below. Limits: the upper one
// is the thermo's alarm level (the liquid above it in red), a reading below the lower one
// fills the gauge in red; out of range the value and its status turn red, and a stale or
// failed reading empties the gauge (grey) and shows no number. Widgets are named
// "labGauge:<q>", "labValue:<q>", "labStatus:<q>" (q = temperature, humidity, pressure)
// and "labAge". Fed by DevicePanel with the DeviceMonitor's lab row.
class LabGaugesPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit LabGaugesPanel(const LabLimits &limits, QWidget *parent = nullptr);

    void showLab(const DeviceRow &lab_row);
    const std::array<LabGaugeView, kLabQuantities> &views() const { return views_; }

private:
    struct Gauge {
        QwtThermo *thermo = nullptr;
        QLabel *value = nullptr;
        QLabel *status = nullptr;
    };

    LabGaugeJudge judge_;
    std::array<Gauge, kLabQuantities> gauges_;
    std::array<LabGaugeView, kLabQuantities> views_;
    QLabel *age_ = nullptr;
};

// The fill colours of a gauge per state (tests compare against them).
QColor gaugeColour(GaugeState state);

} // namespace starbench::ui
