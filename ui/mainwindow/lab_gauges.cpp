#include "ui/mainwindow/lab_gauges.h"

#include <algorithm>
#include <cmath>

namespace starbench::ui {
namespace {

int decimalsOf(LabQuantity quantity)
{
    return quantity == LabQuantity::Temperature ? 2 : 1;
}

double valueOf(const hal::EnvironmentReading &reading, LabQuantity quantity)
{
    switch (quantity) {
    case LabQuantity::Temperature:
        return reading.temperature_c;
    case LabQuantity::Humidity:
        return reading.relative_humidity_pct;
    case LabQuantity::Pressure:
        break;
    }
    return reading.pressure_hpa;
}

LabGaugeView noValue(GaugeState state, const QString &status)
{
    return {state, std::nullopt, QStringLiteral("—"), status};
}

} // namespace

QString LabGaugeJudge::nameOf(LabQuantity quantity)
{
    switch (quantity) {
    case LabQuantity::Temperature:
        return tr("Temperature");
    case LabQuantity::Humidity:
        return tr("Humidity");
    case LabQuantity::Pressure:
        break;
    }
    return tr("Pressure");
}

QString LabGaugeJudge::unitOf(LabQuantity quantity)
{
    switch (quantity) {
    case LabQuantity::Temperature:
        return QStringLiteral("°C");
    case LabQuantity::Humidity:
        return QStringLiteral("%RH");
    case LabQuantity::Pressure:
        break;
    }
    return QStringLiteral("hPa");
}

GaugeLimits LabGaugeJudge::limitsOf(LabQuantity quantity) const
{
    switch (quantity) {
    case LabQuantity::Temperature:
        return {limits_.temperature_min_c, limits_.temperature_max_c};
    case LabQuantity::Humidity:
        return {limits_.humidity_min_pct, limits_.humidity_max_pct};
    case LabQuantity::Pressure:
        break;
    }
    return {}; // the runner records the pressure but does not judge it
}

std::pair<double, double> LabGaugeJudge::scaleOf(LabQuantity quantity) const
{
    switch (quantity) {
    case LabQuantity::Temperature: {
        // The limits in the middle, so that a reading a few degrees out still shows.
        const double margin_c = std::max(5.0, 0.5 * (limits_.temperature_max_c - limits_.temperature_min_c));
        return {std::floor(limits_.temperature_min_c - margin_c),
                std::ceil(limits_.temperature_max_c + margin_c)};
    }
    case LabQuantity::Humidity:
        return {0.0, 100.0};
    case LabQuantity::Pressure:
        break;
    }
    return {950.0, 1050.0}; // sea level to about 500 m, the labs' range
}

LabGaugeView LabGaugeJudge::judgeValue(LabQuantity quantity, double value) const
{
    if (!std::isfinite(value))
        return noValue(GaugeState::Failed, tr("unreadable (%1)").arg(value));
    const QString unit = unitOf(quantity);
    const int decimals = decimalsOf(quantity);
    LabGaugeView view{
        GaugeState::InRange, value, QStringLiteral("%1 %2").arg(value, 0, 'f', decimals).arg(unit), {}};
    const GaugeLimits limits = limitsOf(quantity);
    if (limits.min && value < *limits.min) {
        view.state = GaugeState::OutOfRange;
        view.status_text = tr("below the minimum %1 %2").arg(*limits.min, 0, 'f', 1).arg(unit);
    } else if (limits.max && value > *limits.max) {
        view.state = GaugeState::OutOfRange;
        view.status_text = tr("above the maximum %1 %2").arg(*limits.max, 0, 'f', 1).arg(unit);
    } else if (limits.min && limits.max) {
        view.status_text =
            tr("in range %1–%2 %3").arg(*limits.min, 0, 'f', 1).arg(*limits.max, 0, 'f', 1).arg(unit);
    } else {
        view.status_text = tr("no lab limit");
    }
    return view;
}

std::array<LabGaugeView, kLabQuantities> LabGaugeJudge::judge(const DeviceRow &lab_row) const
{
    std::array<LabGaugeView, kLabQuantities> views;
    const DeviceReading &reading = lab_row.reading;
    for (int i = 0; i < kLabQuantities; ++i) {
        const auto quantity = static_cast<LabQuantity>(i);
        if (!lab_row.age_s)
            views[i] = noValue(GaugeState::Waiting, tr("waiting for the first reading"));
        else if (reading.state == DeviceState::Lost || !reading.environment)
            views[i] = noValue(GaugeState::Failed, tr("read failed: %1").arg(reading.text));
        else if (*lab_row.age_s > kStaleS)
            views[i] =
                noValue(GaugeState::Stale, tr("stale: no answer for %1 s").arg(*lab_row.age_s, 0, 'f', 1));
        else
            views[i] = judgeValue(quantity, valueOf(*reading.environment, quantity));
    }
    return views;
}

QString LabGaugeJudge::ageText(const DeviceRow &lab_row)
{
    return lab_row.age_s ? tr("read %1 s ago").arg(*lab_row.age_s, 0, 'f', 1) : tr("no reading yet");
}

} // namespace starbench::ui
