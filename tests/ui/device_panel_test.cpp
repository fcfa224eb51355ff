// The device panel on simulated benches built by the composition root: a turntable put in
// a fault mode shows its fault text, a table that does not answer is lost, readings are
// renewed at every poll, and a slow sensor read neither blocks the UI thread nor the other rows.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/mainwindow/device_panel.h"
#include "telemetry_link_rig.h"

#include <QLabel>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

using namespace starbench;
using namespace starbench::ui;

namespace {
hal::Bench simBench(const std::vector<std::string> &overrides = {})
{
    app::BenchChoice choice;
    choice.seed = 2;
    choice.overrides = overrides;
    return app::makeBench(choice);
}

// A sensor whose temperature read is out until the test lets it answer, as a read over a
// slow network is. A read left waiting answers on its own after kGiveUp, so a panel
// that waited for it fails the test instead of hanging it.
class GatedTemperatureSensor : public hal::StarSensor {
public:
    static constexpr std::chrono::seconds kGiveUp{20};
    explicit GatedTemperatureSensor(std::unique_ptr<hal::StarSensor> inner) : inner_(std::move(inner)) {}
    hal::SensorInfo info() const override { return inner_->info(); }
    void setExposure(double exposure_ms) override { inner_->setExposure(exposure_ms); }
    double exposureMs() const override { return inner_->exposureMs(); }
    void setGain(double gain) override { inner_->setGain(gain); }
    double gainEPerAdu() const override { return inner_->gainEPerAdu(); }
    hal::Frame captureFull() override { return inner_->captureFull(); }
    hal::Frame captureWindow(const hal::PixelWindow &w) override { return inner_->captureWindow(w); }
    double temperatureC() const override
    {
        std::unique_lock lock(mutex_);
        ++reads_;
        changed_.wait_for(lock, kGiveUp, [this] { return allowed_ > 0; });
        if (allowed_ > 0)
            --allowed_;
        ++answered_;
        return inner_->temperatureC();
    }
    void setAttitudeRate(double rate_hz) override { inner_->setAttitudeRate(rate_hz); }
    double attitudeRateHz() const override { return inner_->attitudeRateHz(); }
    hal::AttitudeSample nextAttitude() override { return inner_->nextAttitude(); }

    void answer(int reads = 1)
    {
        std::lock_guard lock(mutex_);
        allowed_ += reads;
        changed_.notify_all();
    }
    int reads() const
    {
        std::lock_guard lock(mutex_);
        return reads_;
    }
    int answered() const
    {
        std::lock_guard lock(mutex_);
        return answered_;
    }

private:
    std::unique_ptr<hal::StarSensor> inner_;
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    mutable int reads_ = 0;
    mutable int answered_ = 0;
    mutable int allowed_ = 0;
};

// The monitor's clock, moved by the test only.
struct VirtualClock {
    std::shared_ptr<std::atomic<double>> now_s = std::make_shared<std::atomic<double>>(100.0);
    void advance(double seconds) { now_s->store(now_s->load() + seconds); }
    DeviceMonitor::Clock clock() const
    {
        return [now = now_s] { return now->load(); };
    }
};

bool everyRowReadAtTheLastPoll(const DeviceMonitor &monitor)
{
    for (const DeviceRow &row : monitor.rows())
        if (!row.age_s || *row.age_s != 0.0)
            return false;
    return true;
}

QString labelText(const DevicePanel &panel, const QString &name)
{
    auto *label = panel.findChild<QLabel *>(name);
    return label ? label->text() : QStringLiteral("<no label %1>").arg(name);
}
} // namespace

class DevicePanelTest : public QObject {
    Q_OBJECT

private slots:
    // A sensor on telemetry: the link row shows its state and counters, and they follow the
    // frames (good, bad, missing) as they arrive; a pulled cable makes the sensor lost.
    void showsTheTelemetryLinkAsFramesArrive()
    {
        hal::Bench bench = simBench();
        testing_support::TelemetryLinkRig rig;
        bench.star_sensor = rig.openSensor();
        DevicePanel panel(bench);
        const QString link = QStringLiteral("deviceLink:starSensor");
        QTRY_VERIFY_WITH_TIMEOUT(labelText(panel, link).contains(QStringLiteral("up, no frame yet")), 5000);
        QVERIFY(labelText(panel, link).contains(QStringLiteral("serial /dev/pts/")));
        QVERIFY(labelText(panel, link).contains(QStringLiteral("; 0 good frames; 0 bad")));

        for (int k = 0; k < 3; ++k)
            rig.send(k);
        QTRY_VERIFY_WITH_TIMEOUT(labelText(panel, link).contains(QStringLiteral("; 3 good frames; 0 bad (check 0")), 5000);
        QVERIFY2(labelText(panel, link).contains(QStringLiteral("; 0 dropped")), qPrintable(labelText(panel, link)));
        QCOMPARE(labelText(panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"));

        rig.send(3, true);  // its check fails
        rig.send(4, true);
        rig.send(7);        // 3 to 6 never came whole: 4 dropped
        QTRY_VERIFY_WITH_TIMEOUT(labelText(panel, link).contains(QStringLiteral("; 4 good frames; 2 bad (check 2")), 5000);
        QVERIFY2(labelText(panel, link).contains(QStringLiteral("; 4 dropped")), qPrintable(labelText(panel, link)));
        QVERIFY(panel.findChild<QLabel *>(link)->isVisibleTo(&panel));

        rig.close();  // the cable pulled
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("lost"), 5000);
        QVERIFY2(labelText(panel, link).contains(QStringLiteral("lost (")), qPrintable(labelText(panel, link)));
    }

    void aSensorWithoutALinkShowsNoLinkRow()
    {
        hal::Bench bench = simBench();
        DevicePanel panel(bench);
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"), 5000);
        QVERIFY(labelText(panel, QStringLiteral("deviceLink:starSensor")).isEmpty());
        QVERIFY(!panel.findChild<QLabel *>(QStringLiteral("deviceLink:starSensor"))->isVisibleTo(&panel));
    }

    void showsTheFaultTextOfAStalledTurntable()
    {
        hal::Bench bench = simBench({"faults.turntable_stall=true"});
        bench.turntable->moveTo({2.0, 0.0});
        bench.turntable->waitUntilStopped(std::chrono::seconds(10));
        DevicePanel panel(bench);
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:turntable")), QStringLiteral("faulted"), 5000);
        QVERIFY2(labelText(panel, QStringLiteral("deviceText:turntable")).contains(QStringLiteral("stall")),
                 qPrintable(labelText(panel, QStringLiteral("deviceText:turntable"))));
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"), 5000);

        bench.turntable->clearFault();
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:turntable")), QStringLiteral("connected"), 5000);
    }

    void aTurntableThatDoesNotAnswerIsLost()
    {
        hal::Bench bench = simBench({"faults.turntable_no_response=true"});
        DevicePanel panel(bench);
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:turntable")), QStringLiteral("lost"), 5000);
        QVERIFY(labelText(panel, QStringLiteral("deviceText:turntable")).contains(QStringLiteral("no response")));
        QTRY_COMPARE_WITH_TIMEOUT(labelText(panel, QStringLiteral("deviceState:lab")), QStringLiteral("connected"), 5000);
    }

    // Each poll renews every reading: on the monitor's clock, a poll's readings are all back
    // before the next one is due, so no row's reading is older than a refresh period.
    void everyPollRenewsEveryReading()
    {
        hal::Bench bench = simBench();
        VirtualClock time;
        DevicePanel panel(bench, LabLimits{}, nullptr, time.clock());
        QTRY_VERIFY_WITH_TIMEOUT(everyRowReadAtTheLastPoll(panel.monitor()), 5000);
        for (int poll = 0; poll < 3; ++poll) {
            time.advance(DeviceMonitor::kRefreshMs * 1e-3);
            panel.monitor().poll();
            for (const DeviceRow &row : panel.monitor().rows())
                QCOMPARE(*row.age_s, DeviceMonitor::kRefreshMs * 1e-3);  // the reading of the poll before
            QTRY_VERIFY_WITH_TIMEOUT(everyRowReadAtTheLastPoll(panel.monitor()), 5000);
        }
        QVERIFY(labelText(panel, QStringLiteral("deviceAge:lab")).endsWith(QStringLiteral("s ago")));
    }

    void aSlowSensorReadDoesNotBlockTheUiAndTurnsDegraded()
    {
        hal::Bench bench = simBench();
        auto *slow = new GatedTemperatureSensor(std::move(bench.star_sensor));
        bench.star_sensor.reset(slow);
        VirtualClock time;
        auto panel = std::make_unique<DevicePanel>(bench, LabLimits{}, nullptr, time.clock());
        QCOMPARE(slow->answered(), 0);  // the panel is up while the sensor's first read is out
        QTRY_COMPARE_WITH_TIMEOUT(slow->reads(), 1, 5000);
        // The table keeps being read while the sensor's read is out.
        QTRY_VERIFY_WITH_TIMEOUT(panel->monitor().rows()[0].age_s.has_value(), 5000);
        QVERIFY(!panel->monitor().rows()[2].age_s.has_value());
        slow->answer();
        QTRY_COMPARE_WITH_TIMEOUT(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"), 5000);
        QVERIFY(labelText(*panel, QStringLiteral("deviceText:starSensor")).contains(QStringLiteral("°C")));

        // The next read stays out for longer than kStaleS: the old reading is shown, degraded, with its age.
        time.advance(DeviceMonitor::kRefreshMs * 1e-3);
        panel->monitor().poll();
        QTRY_COMPARE_WITH_TIMEOUT(slow->reads(), 2, 5000);
        QCOMPARE(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"));
        time.advance(DeviceMonitor::kStaleS + 0.5);
        panel->monitor().poll();
        QCOMPARE(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("degraded"));
        QVERIFY(labelText(*panel, QStringLiteral("deviceText:starSensor")).contains(QStringLiteral("no answer for ")));
        QVERIFY(*panel->monitor().rows()[2].age_s > DeviceMonitor::kStaleS);
        // The other devices were read again at that poll.
        QTRY_COMPARE_WITH_TIMEOUT(*panel->monitor().rows()[0].age_s, 0.0, 5000);
        QCOMPARE(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("degraded"));
        slow->answer();
        panel.reset();  // waits for a read still out; the bench outlives it
    }
};

QTEST_MAIN(DevicePanelTest)
#include "device_panel_test.moc"
