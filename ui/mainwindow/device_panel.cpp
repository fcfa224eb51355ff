#include "ui/mainwindow/device_panel.h"

#include "hal/api/bench.h"
#include "hal/api/device_fault.h"
#include "ui/i18n/bench_description.h"
#include "ui/mainwindow/lab_gauges_panel.h"

#include <QGridLayout>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <chrono>
#include <exception>
#include <utility>

namespace starbench::ui {
namespace {

const std::array<const char *, DeviceMonitor::kDevices> kObjectNames{"turntable", "starSimulator", "starSensor", "lab"};

QString errorText(const std::exception &e)
{
    return QString::fromUtf8(e.what());
}

// Runs `read`; a device that throws is lost, with its text.
DeviceReading guarded(const std::function<DeviceReading()> &read)
{
    try {
        return read();
    } catch (const std::exception &e) {
        return {DeviceState::Lost, errorText(e)};
    }
}

DeviceReading readTurntable(const hal::Turntable &turntable)
{
    const hal::TurntableStatus s = turntable.status();
    if (s.faulted)
        return {DeviceState::Faulted, QString::fromStdString(s.fault_text)};
    const QString motion = s.moving ? DevicePanel::tr("moving") : s.settled ? DevicePanel::tr("settled") : DevicePanel::tr("in position");
    return {DeviceState::Connected, DevicePanel::tr("%1, rotation %2°, tilt %3°%4")
                                        .arg(motion)
                                        .arg(s.position.rotation_deg, 0, 'f', 4)
                                        .arg(s.position.tilt_deg, 0, 'f', 4)
                                        .arg(s.homed ? QString() : DevicePanel::tr(", not homed"))};
}

DeviceReading readStarSimulator(const hal::StarSimulator &simulator)
{
    const bool single = simulator.mode() == hal::StarSimulatorMode::SingleStar;
    const QString mode = single ? DevicePanel::tr("single star") : DevicePanel::tr("static pattern");
    if (!simulator.isStarOn())
        return {DeviceState::Connected, DevicePanel::tr("%1, star off").arg(mode)};
    return {DeviceState::Connected, DevicePanel::tr("%1, star on, magnitude %2").arg(mode).arg(simulator.magnitude(), 0, 'f', 2)};
}

// The sensor's description may answer while its temperature (a separate, possibly
// remote read) does not: then it is degraded, not lost.
DeviceReading readStarSensor(const hal::StarSensor &sensor)
{
    const hal::SensorInfo info = sensor.info();
    const QString text = DevicePanel::tr("%1 × %2 px, FOV %3°, exposure %4 ms")
                             .arg(info.width_px)
                             .arg(info.height_px)
                             .arg(info.field_of_view_deg, 0, 'f', 2)
                             .arg(sensor.exposureMs(), 0, 'f', 1);
    const hal::SensorLinkStatus link = sensor.linkStatus();
    DeviceReading reading;
    try {
        reading = {DeviceState::Connected, text + DevicePanel::tr(", %1 °C").arg(sensor.temperatureC(), 0, 'f', 2)};
    } catch (const std::exception &e) {
        reading = {DeviceState::Degraded, text + DevicePanel::tr(", temperature unavailable: %1").arg(errorText(e))};
    }
    if (link.has_link && !link.connected)
        reading.state = DeviceState::Lost;
    reading.link = linkStatusText(link);
    return reading;
}

DeviceReading readLab(hal::EnvironmentMonitor &environment)
{
    const hal::EnvironmentReading e = environment.read();
    return {DeviceState::Connected,
            DevicePanel::tr("%1 °C, %2 %RH, %3 hPa")
                .arg(e.temperature_c, 0, 'f', 2)
                .arg(e.relative_humidity_pct, 0, 'f', 1)
                .arg(e.pressure_hpa, 0, 'f', 1),
            e};
}

QString stateColour(DeviceState state)
{
    switch (state) {
    case DeviceState::Connected:
        return QStringLiteral("#1b7f2a");
    case DeviceState::Degraded:
        return QStringLiteral("#b36b00");
    case DeviceState::Lost:
    case DeviceState::Faulted:
        break;
    }
    return QStringLiteral("#b00020");
}

} // namespace

QString linkStatusText(const hal::SensorLinkStatus &s)
{
    if (!s.has_link)
        return {};
    const QString state = s.connected ? (s.frames_good + s.frames_bad == 0 ? DevicePanel::tr("up, no frame yet") : DevicePanel::tr("up"))
                                      : DevicePanel::tr("lost (%1)").arg(QString::fromStdString(s.fault));
    return DevicePanel::tr("%1: %2; %3 Hz; %4 good frames; %5 bad (check %6, length %7, cut short %8, layout %9, value %10); "
                           "%11 dropped; latency p99 %12 ms")
        .arg(QString::fromStdString(s.link), state)
        .arg(s.frame_rate_hz, 0, 'f', 2)
        .arg(s.frames_good)
        .arg(s.frames_bad)
        .arg(s.bad_check)
        .arg(s.bad_length)
        .arg(s.bad_truncated)
        .arg(s.bad_layout)
        .arg(s.bad_value)
        .arg(s.frames_dropped)
        .arg(s.latency_ms, 0, 'f', 2);
}

QString deviceStateName(DeviceState state)
{
    switch (state) {
    case DeviceState::Connected:
        return DevicePanel::tr("connected");
    case DeviceState::Degraded:
        return DevicePanel::tr("degraded");
    case DeviceState::Lost:
        return DevicePanel::tr("lost");
    case DeviceState::Faulted:
        break;
    }
    return DevicePanel::tr("faulted");
}

DeviceMonitor::DeviceMonitor(hal::Bench &bench, QObject *parent, Clock clock) : QObject(parent), clock_(std::move(clock))
{
    if (!clock_)
        clock_ = [] {
            return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        };
    pool_.setMaxThreadCount(kDevices);
    hal::Turntable *turntable = bench.turntable.get();
    hal::StarSimulator *simulator = bench.star_simulator.get();
    hal::StarSensor *sensor = bench.star_sensor.get();
    hal::EnvironmentMonitor *environment = bench.environment.get();
    channels_[0].read = [turntable] { return readTurntable(*turntable); };
    channels_[1].read = [simulator] { return readStarSimulator(*simulator); };
    channels_[2].read = [sensor] { return readStarSensor(*sensor); };
    channels_[kLabRow].read = [environment] { return readLab(*environment); };
    const std::array<QString, kDevices> names{tr("Turntable"), tr("Star simulator"), tr("Star sensor"), tr("Lab")};
    for (int i = 0; i < kDevices; ++i) {
        rows_[i].name = names[i];
        rows_[i].reading = {DeviceState::Degraded, tr("waiting for the first reading")};
        Channel &channel = channels_[i];
        channel.watcher = new QFutureWatcher<DeviceReading>(this);
        connect(channel.watcher, &QFutureWatcher<DeviceReading>::finished, this, [this, i] {
            Channel &c = channels_[i];
            c.last = c.watcher->result();
            c.last_at_s = clock_();
            c.out_since_s.reset();
            refreshRows();
        });
    }
    connect(&timer_, &QTimer::timeout, this, &DeviceMonitor::poll);
    timer_.start(kRefreshMs);
    poll();
}

DeviceMonitor::~DeviceMonitor()
{
    timer_.stop();
    for (Channel &channel : channels_)
        channel.watcher->disconnect(this);
    pool_.waitForDone();
}

void DeviceMonitor::poll()
{
    for (Channel &channel : channels_) {
        if (channel.out_since_s)
            continue;  // its result has not been handled yet
        channel.out_since_s = clock_();
        channel.watcher->setFuture(QtConcurrent::run(&pool_, [read = channel.read] { return guarded(read); }));
    }
    refreshRows();
}

void DeviceMonitor::refreshRows()
{
    const double now_s = clock_();
    for (int i = 0; i < kDevices; ++i) {
        const Channel &channel = channels_[i];
        DeviceRow &row = rows_[i];
        if (channel.last) {
            row.reading = *channel.last;
            row.age_s = now_s - *channel.last_at_s;
        }
        const double out_s = channel.out_since_s ? now_s - *channel.out_since_s : 0.0;
        if (out_s > kStaleS && row.reading.state == DeviceState::Connected) {
            row.reading.state = DeviceState::Degraded;
            row.reading.text += tr(" (no answer for %1 s)").arg(out_s, 0, 'f', 1);
        }
    }
    emit updated();
}

DevicePanel::DevicePanel(hal::Bench &bench, QWidget *parent) : DevicePanel(bench, LabLimits{}, parent) {}

DevicePanel::DevicePanel(hal::Bench &bench, const LabLimits &lab_limits, QWidget *parent, DeviceMonitor::Clock clock)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    auto *grid = new QGridLayout;
    layout->addLayout(grid);
    grid->addWidget(new QLabel(tr("Bench"), this), 0, 0);
    auto *description = new QLabel(translatedBenchDescription(bench.description), this);
    description->setWordWrap(true);
    grid->addWidget(description, 0, 1, 1, 3);
    monitor_ = new DeviceMonitor(bench, this, std::move(clock));
    for (int i = 0; i < DeviceMonitor::kDevices; ++i) {
        const QString name = QString::fromLatin1(kObjectNames[i]);
        state_[i] = new QLabel(this);
        state_[i]->setObjectName(QStringLiteral("deviceState:") + name);
        text_[i] = new QLabel(this);
        text_[i]->setObjectName(QStringLiteral("deviceText:") + name);
        text_[i]->setWordWrap(true);
        age_[i] = new QLabel(this);
        age_[i]->setObjectName(QStringLiteral("deviceAge:") + name);
        grid->addWidget(new QLabel(monitor_->rows()[i].name, this), i + 1, 0);
        grid->addWidget(state_[i], i + 1, 1);
        grid->addWidget(text_[i], i + 1, 2);
        grid->addWidget(age_[i], i + 1, 3);
    }
    link_title_ = new QLabel(tr("Sensor link"), this);
    link_ = new QLabel(this);
    link_->setObjectName(QStringLiteral("deviceLink:starSensor"));
    link_->setWordWrap(true);
    grid->addWidget(link_title_, DeviceMonitor::kDevices + 1, 0);
    grid->addWidget(link_, DeviceMonitor::kDevices + 1, 1, 1, 3);
    grid->setColumnStretch(2, 1);
    // The gauges take the lab's row of the same monitor: no read of their own.
    lab_gauges_ = new LabGaugesPanel(lab_limits, this);
    lab_gauges_->setObjectName(QStringLiteral("labGauges"));
    layout->addWidget(lab_gauges_);
    layout->addStretch(1);
    connect(monitor_, &DeviceMonitor::updated, this, &DevicePanel::refresh);
    refresh();
}

void DevicePanel::refresh()
{
    for (int i = 0; i < DeviceMonitor::kDevices; ++i) {
        const DeviceRow &row = monitor_->rows()[i];
        state_[i]->setText(deviceStateName(row.reading.state));
        state_[i]->setStyleSheet(QStringLiteral("color: %1; font-weight: bold;").arg(stateColour(row.reading.state)));
        text_[i]->setText(row.reading.text);
        age_[i]->setText(row.age_s ? tr("%1 s ago").arg(*row.age_s, 0, 'f', 1) : tr("—"));
    }
    const QString link = monitor_->rows()[2].reading.link;
    link_->setText(link);
    link_->setVisible(!link.isEmpty());
    link_title_->setVisible(!link.isEmpty());
    lab_gauges_->showLab(monitor_->rows()[DeviceMonitor::kLabRow]);
}

} // namespace starbench::ui
