#pragma once

#include "core/run/runner.h"
#include "ui/mainwindow/device_panel.h"

#include <array>
#include <optional>
#include <QCoreApplication>
#include <QString>

namespace starbench::ui {

// The lab quantities the environment monitor reports, in the order the gauges show them.
enum class LabQuantity { Temperature, Humidity, Pressure };
inline constexpr int kLabQuantities = 3;

// What a gauge shows for its quantity: a fresh reading within or outside the run's lab
// limits, or no number at all while there is none to trust (before the first reading,
// when the latest is older than kStaleS, when the read failed or gave NaN).
enum class GaugeState { Waiting, InRange, OutOfRange, Stale, Failed };

struct GaugeLimits {
    std::optional<double> min;
    std::optional<double> max;
};

struct LabGaugeView {
    GaugeState state = GaugeState::Waiting;
    std::optional<double> value; // only when the reading is fresh and a number
    QString value_text;          // "21.34 °C", or "—" when there is no value
    QString status_text; // "in range 17.0–23.0 °C", "above the maximum 23.0 °C", "stale: no answer for 3.1
                         // s", ...
};

// Judges the lab row of the DeviceMonitor (read off the UI thread) against the lab limits
// the runner and the wizards use (RunOptions::lab): temperature and humidity have limits,
// pressure is recorded and has none. Plain logic, no widgets.
class LabGaugeJudge {
    Q_DECLARE_TR_FUNCTIONS(LabGaugeJudge)
public:
    // A reading older than this is stale: the monitor reads twice a second.
    static constexpr double kStaleS = DeviceMonitor::kStaleS;

    explicit LabGaugeJudge(const LabLimits &limits) : limits_(limits) {}

    GaugeLimits limitsOf(LabQuantity quantity) const;
    static QString nameOf(LabQuantity quantity);
    static QString unitOf(LabQuantity quantity);
    // The gauges' range: the limits with a margin, or a fixed span around normal values.
    std::pair<double, double> scaleOf(LabQuantity quantity) const;

    std::array<LabGaugeView, kLabQuantities> judge(const DeviceRow &lab_row) const;
    // Age of the reading for the readout ("0.4 s ago", "no reading yet").
    static QString ageText(const DeviceRow &lab_row);

private:
    LabGaugeView judgeValue(LabQuantity quantity, double value) const;

    LabLimits limits_;
};

} // namespace starbench::ui
