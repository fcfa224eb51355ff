// The device panel on simulated benches built by the composition root: a turntable put in
// a fault mode shows its fault text, a table that does not answer is lost, readings are
// fresh (2 Hz), and a slow sensor read neither blocks the UI thread nor the other rows.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/mainwindow/device_panel.h"
#include "telemetry_link_rig.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QtTest>
#include <atomic>
#include <thread>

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

// A sensor whose temperature takes as long as a read over a slow network.
class SlowTemperatureSensor : public hal::StarSensor {
public:
    SlowTemperatureSensor(std::unique_ptr<hal::StarSensor> inner, std::chrono::milliseconds delay)
        : inner_(std::move(inner)), delay_(delay) {}
    hal::SensorInfo info() const override { return inner_->info(); }
    void setExposure(double exposure_ms) override { inner_->setExposure(exposure_ms); }
    double exposureMs() const override { return inner_->exposureMs(); }
    void setGain(double gain) override { inner_->setGain(gain); }
    double gainEPerAdu() const override { return inner_->gainEPerAdu(); }
    hal::Frame captureFull() override { return inner_->captureFull(); }
    hal::Frame captureWindow(const hal::PixelWindow &w) override { return inner_->captureWindow(w); }
    double temperatureC() const override
    {
        ++reads_;
        std::this_thread::sleep_for(delay_);
        return inner_->temperatureC();
    }
    void setAttitudeRate(double rate_hz) override { inner_->setAttitudeRate(rate_hz); }
    double attitudeRateHz() const override { return inner_->attitudeRateHz(); }
    hal::AttitudeSample nextAttitude() override { return inner_->nextAttitude(); }
    int reads() const { return reads_; }

private:
    std::unique_ptr<hal::StarSensor> inner_;
    std::chrono::milliseconds delay_;
    mutable std::atomic<int> reads_{0};
};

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

    void readingsStayYoungerThanOneSecond()
    {
        hal::Bench bench = simBench();
        DevicePanel panel(bench);
        QTRY_VERIFY_WITH_TIMEOUT(panel.monitor().rows()[3].age_s.has_value(), 5000);
        // Over three refresh periods every reading is renewed before it is a second old.
        QElapsedTimer watch;
        watch.start();
        while (watch.elapsed() < 3 * DeviceMonitor::kRefreshMs) {
            QTest::qWait(DeviceMonitor::kRefreshMs / 2);
            for (const DeviceRow &row : panel.monitor().rows()) {
                QVERIFY2(row.age_s.has_value(), qPrintable(row.name));
                QVERIFY2(*row.age_s < 1.0, qPrintable(QStringLiteral("%1: %2 s").arg(row.name).arg(*row.age_s)));
            }
        }
        QVERIFY(labelText(panel, QStringLiteral("deviceAge:lab")).endsWith(QStringLiteral("s ago")));
    }

    void aSlowSensorReadDoesNotBlockTheUiAndTurnsDegraded()
    {
        hal::Bench bench = simBench();
        auto *slow = new SlowTemperatureSensor(std::move(bench.star_sensor), std::chrono::milliseconds(2800));
        bench.star_sensor.reset(slow);
        QElapsedTimer construct;
        construct.start();
        auto panel = std::make_unique<DevicePanel>(bench);
        QVERIFY2(construct.elapsed() < 1000, "the panel waited for a device read");
        QTRY_VERIFY_WITH_TIMEOUT(slow->reads() == 1, 2000);
        // The table keeps being read while the sensor's read is out.
        QTRY_VERIFY_WITH_TIMEOUT(panel->monitor().rows()[0].age_s.has_value(), 2000);
        QVERIFY(!panel->monitor().rows()[2].age_s.has_value());
        QTRY_COMPARE_WITH_TIMEOUT(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("connected"), 5000);
        QVERIFY(labelText(*panel, QStringLiteral("deviceText:starSensor")).contains(QStringLiteral("°C")));
        // The next read is out for longer than kStaleS: the old reading is shown, degraded, with its age.
        QTRY_COMPARE_WITH_TIMEOUT(labelText(*panel, QStringLiteral("deviceState:starSensor")), QStringLiteral("degraded"), 5000);
        QVERIFY(labelText(*panel, QStringLiteral("deviceText:starSensor")).contains(QStringLiteral("no answer")));
        QVERIFY(*panel->monitor().rows()[2].age_s > DeviceMonitor::kStaleS);
        QVERIFY(*panel->monitor().rows()[0].age_s < 1.0);
        panel.reset();  // waits for a read still out; the bench outlives it
    }
};

QTEST_MAIN(DevicePanelTest)
#include "device_panel_test.moc"
