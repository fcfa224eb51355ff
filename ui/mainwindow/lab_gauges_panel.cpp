#include "ui/mainwindow/lab_gauges_panel.h"

#include <QGridLayout>
#include <QLabel>
#include <qwt_thermo.h>

namespace starbench::ui {
namespace {

const std::array<const char *, kLabQuantities> kKeys{"temperature", "humidity", "pressure"};

// Above the maximum the alarm brush paints the liquid past the alarm level, so the fill
// stays green below it; below the minimum the whole liquid is red.
QColor fillColour(const LabGaugeView &view, const GaugeLimits &limits)
{
    const bool above_max = view.value && limits.max && *view.value > *limits.max;
    return gaugeColour(view.state == GaugeState::OutOfRange && above_max ? GaugeState::InRange : view.state);
}

} // namespace

QColor gaugeColour(GaugeState state)
{
    switch (state) {
    case GaugeState::InRange:
        return QColor(0x1b, 0x7f, 0x2a);
    case GaugeState::OutOfRange:
        return QColor(0xc6, 0x28, 0x28);
    case GaugeState::Waiting:
    case GaugeState::Stale:
    case GaugeState::Failed:
        break;
    }
    return QColor(0x9e, 0x9e, 0x9e);
}

LabGaugesPanel::LabGaugesPanel(const LabLimits &limits, QWidget *parent)
    : QGroupBox(tr("Lab conditions"), parent), judge_(limits)
{
    // One row per quantity: name, gauge, value, what the judge says.
    auto *grid = new QGridLayout(this);
    grid->setVerticalSpacing(2);
    for (int i = 0; i < kLabQuantities; ++i) {
        const auto quantity = static_cast<LabQuantity>(i);
        const QString key = QString::fromLatin1(kKeys[i]);
        Gauge &gauge = gauges_[i];
        auto *name = new QLabel(LabGaugeJudge::nameOf(quantity), this);

        gauge.thermo = new QwtThermo(this);
        gauge.thermo->setObjectName(QStringLiteral("labGauge:") + key);
        gauge.thermo->setOrientation(Qt::Horizontal);
        gauge.thermo->setScalePosition(QwtThermo::LeadingScale);
        gauge.thermo->setPipeWidth(10);
        gauge.thermo->setScaleMaxMajor(6);
        const auto [lo, hi] = judge_.scaleOf(quantity);
        gauge.thermo->setScale(lo, hi);
        gauge.thermo->setValue(lo);
        gauge.thermo->setAlarmBrush(gaugeColour(GaugeState::OutOfRange));
        const GaugeLimits gauge_limits = judge_.limitsOf(quantity);
        gauge.thermo->setAlarmEnabled(gauge_limits.max.has_value());
        if (gauge_limits.max)
            gauge.thermo->setAlarmLevel(*gauge_limits.max);
        gauge.thermo->setMinimumWidth(150);

        gauge.value = new QLabel(this);
        gauge.value->setObjectName(QStringLiteral("labValue:") + key);
        gauge.value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        gauge.value->setMinimumWidth(
            gauge.value->fontMetrics().horizontalAdvance(QStringLiteral("0000.00 %RH")));
        gauge.status = new QLabel(this);
        gauge.status->setObjectName(QStringLiteral("labStatus:") + key);
        gauge.status->setWordWrap(true);
        grid->addWidget(name, i, 0);
        grid->addWidget(gauge.thermo, i, 1);
        grid->addWidget(gauge.value, i, 2);
        grid->addWidget(gauge.status, i, 3);
    }
    grid->setColumnStretch(1, 2);
    grid->setColumnStretch(3, 1);
    age_ = new QLabel(this);
    age_->setObjectName(QStringLiteral("labAge"));
    grid->addWidget(age_, kLabQuantities, 0, 1, 4);
    showLab(DeviceRow{});
}

void LabGaugesPanel::showLab(const DeviceRow &lab_row)
{
    views_ = judge_.judge(lab_row);
    for (int i = 0; i < kLabQuantities; ++i) {
        const LabGaugeView &view = views_[i];
        Gauge &gauge = gauges_[i];
        // No trusted number: an empty gauge, not the last one it showed.
        gauge.thermo->setValue(view.value.value_or(gauge.thermo->lowerBound()));
        gauge.thermo->setFillBrush(fillColour(view, judge_.limitsOf(static_cast<LabQuantity>(i))));
        const QString colour = view.state == GaugeState::InRange ? QString() : gaugeColour(view.state).name();
        gauge.value->setText(view.value_text);
        gauge.value->setStyleSheet(colour.isEmpty()
                                       ? QStringLiteral("font-weight: bold;")
                                       : QStringLiteral("font-weight: bold; color: %1;").arg(colour));
        gauge.status->setText(view.status_text);
        gauge.status->setStyleSheet(colour.isEmpty() ? QString() : QStringLiteral("color: %1;").arg(colour));
    }
    age_->setText(LabGaugeJudge::ageText(lab_row));
}

} // namespace starbench::ui
