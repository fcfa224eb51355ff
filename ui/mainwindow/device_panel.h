#pragma once

#include "core/run/runner.h"
#include "hal/api/environment_monitor.h"
#include "hal/api/star_sensor.h"

#include <QFutureWatcher>
#include <QLabel>
#include <QThreadPool>
#include <QTimer>
#include <QWidget>
#include <array>
#include <functional>
#include <optional>

namespace starbench::hal {
struct Bench;
}

namespace starbench::ui {

class LabGaugesPanel;

// A device's state as its hal interface reports it: it answers (connected), it answers
// in part or its last answer is old (degraded), it does not answer (lost: a read threw
// DeviceFault), or it answers with a latched fault (faulted).
enum class DeviceState { Connected, Degraded, Lost, Faulted };
QString deviceStateName(DeviceState state);

// What one read of a device gave.
struct DeviceReading {
    DeviceState state = DeviceState::Connected;
    QString text;  // the reading, or the fault / error text
    // The lab's values, when the environment monitor answered.
    std::optional<hal::EnvironmentReading> environment = std::nullopt;
    // The star sensor's link, for a sensor heard through one (telemetry): its state, frame
    // rate, good, bad and dropped frames; empty for the others.
    QString link = QString();
};

// The panel's line for a sensor's link (empty when it has none).
QString linkStatusText(const hal::SensorLinkStatus &status);

// One row of the panel: the device's latest reading and how old it is.
struct DeviceRow {
    QString name;
    DeviceReading reading;
    std::optional<double> age_s;  // since the last read came back; none before the first
};

// Reads every device of the bench twice a second without blocking the UI thread: each
// device is read on a worker of its own pool (a remote sensor's temperature goes over the
// network), one read in flight per device; a read that is still out after kStaleS makes
// the row degraded, with the age of the reading it still shows. Results come back to the
// UI thread (queued), where rows() and updated() live. The bench must outlive the monitor;
// the destructor waits for reads in flight. Ages are measured on `clock` (monotonic seconds;
// the steady clock unless a test gives a virtual one).
class DeviceMonitor : public QObject {
    Q_OBJECT
public:
    using Clock = std::function<double()>;
    static constexpr int kDevices = 4;
    static constexpr int kLabRow = 3;  // rows(): turntable, star simulator, star sensor, lab
    static constexpr int kRefreshMs = 500;
    static constexpr double kStaleS = 2.0;

    explicit DeviceMonitor(hal::Bench &bench, QObject *parent = nullptr, Clock clock = {});
    ~DeviceMonitor() override;

    // Starts a read of every device that has none in flight and refreshes the ages.
    void poll();
    // Turntable, star simulator, star sensor, lab; the ages as of the last poll or result.
    const std::array<DeviceRow, kDevices> &rows() const { return rows_; }

signals:
    void updated();

private:
    struct Channel {
        std::function<DeviceReading()> read;
        QFutureWatcher<DeviceReading> *watcher = nullptr;
        std::optional<DeviceReading> last;
        std::optional<double> last_at_s;   // when the last read came back
        std::optional<double> out_since_s; // when the read in flight went out; none once its result is handled
    };
    void refreshRows();

    Clock clock_;
    QThreadPool pool_;
    std::array<Channel, kDevices> channels_;
    std::array<DeviceRow, kDevices> rows_;
    QTimer timer_;
};

// Every device of the bench with its state, its latest reading and the reading's age,
// and the lab's gauges judged against `lab_limits` (the run's limits, RunOptions::lab).
// Labels are named "deviceState:<n>", "deviceText:<n>", "deviceAge:<n>" for n = turntable,
// starSimulator, starSensor, lab; a sensor heard through a link of its own adds the row
// "deviceLink:starSensor" (hidden for the others).
class DevicePanel : public QWidget {
    Q_OBJECT
public:
    explicit DevicePanel(hal::Bench &bench, QWidget *parent = nullptr);
    DevicePanel(hal::Bench &bench, const LabLimits &lab_limits, QWidget *parent = nullptr,
                DeviceMonitor::Clock clock = {});
    DeviceMonitor &monitor() { return *monitor_; }
    LabGaugesPanel &labGauges() { return *lab_gauges_; }
    void refresh();

private:
    DeviceMonitor *monitor_;
    LabGaugesPanel *lab_gauges_;
    std::array<QLabel *, DeviceMonitor::kDevices> state_{};
    std::array<QLabel *, DeviceMonitor::kDevices> text_{};
    std::array<QLabel *, DeviceMonitor::kDevices> age_{};
    QLabel *link_title_ = nullptr;
    QLabel *link_ = nullptr;
};

} // namespace starbench::ui
