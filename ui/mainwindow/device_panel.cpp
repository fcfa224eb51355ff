#include "ui/mainwindow/device_panel.h"

#include "hal/api/bench.h"

#include <QFormLayout>
#include <exception>

namespace starbench::ui {

DevicePanel::DevicePanel(hal::Bench &bench, QWidget *parent) : QWidget(parent), bench_(bench)
{
    auto *form = new QFormLayout(this);
    turntable_ = new QLabel(this);
    star_simulator_ = new QLabel(this);
    sensor_ = new QLabel(this);
    sensor_->setObjectName(QStringLiteral("deviceSensor"));
    environment_ = new QLabel(this);
    environment_->setObjectName(QStringLiteral("deviceEnvironment"));
    form->addRow(tr("Bench"), new QLabel(QString::fromStdString(bench.description), this));
    form->addRow(tr("Turntable"), turntable_);
    form->addRow(tr("Star simulator"), star_simulator_);
    form->addRow(tr("Star sensor"), sensor_);
    form->addRow(tr("Lab"), environment_);
    connect(&timer_, &QTimer::timeout, this, &DevicePanel::refresh);
    timer_.start(1000);
    refresh();
}

void DevicePanel::refresh()
{
    // Each device is read on its own, so one failing device does not blank the others.
    auto show = [](QLabel *label, auto read) {
        try {
            label->setText(read());
        } catch (const std::exception &e) {
            label->setText(tr("error: %1").arg(QString::fromUtf8(e.what())));
        }
    };
    show(turntable_, [&] {
        const auto s = bench_.turntable->status();
        if (s.faulted)
            return tr("fault: %1").arg(QString::fromStdString(s.fault_text));
        return s.moving ? tr("connected, moving") : tr("connected, in position");
    });
    show(star_simulator_, [&] {
        return bench_.star_simulator->isStarOn()
                   ? tr("star on, magnitude %1").arg(bench_.star_simulator->magnitude(), 0, 'f', 2)
                   : tr("star off");
    });
    show(sensor_, [&] {
        const auto info = bench_.star_sensor->info();
        return tr("%1 × %2 px, FOV %3°, exposure %4 ms, %5 °C")
            .arg(info.width_px)
            .arg(info.height_px)
            .arg(info.field_of_view_deg, 0, 'f', 2)
            .arg(bench_.star_sensor->exposureMs(), 0, 'f', 1)
            .arg(bench_.star_sensor->temperatureC(), 0, 'f', 2);
    });
    show(environment_, [&] {
        const auto e = bench_.environment->read();
        return tr("%1 °C, %2 %RH, %3 hPa")
            .arg(e.temperature_c, 0, 'f', 2)
            .arg(e.relative_humidity_pct, 0, 'f', 1)
            .arg(e.pressure_hpa, 0, 'f', 1);
    });
}

} // namespace starbench::ui
