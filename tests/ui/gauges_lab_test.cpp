// The lab gauges of the device panel on simulated benches built by the composition root:
// each gauge shows the simulated monitor's reading, a reading outside the lab limits is
// shown in the alarm state, and a stale or failed reading shows no number. The judge's
// rules are checked on their own as well.
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "hal/api/device_fault.h"
#include "ui/mainwindow/device_panel.h"
#include "ui/mainwindow/lab_gauges.h"
#include "ui/mainwindow/lab_gauges_panel.h"

#include <atomic>
#include <QLabel>
#include <QtTest>
#include <qwt_thermo.h>
#include <thread>

using namespace starbench;
using namespace starbench::ui;

namespace {

hal::Bench simBench(const std::vector<std::string> &overrides = {})
{
    app::BenchChoice choice;
    choice.seed = 4;
    choice.clock = app::BenchClock::Virtual; // the lab's drift stands still: readings compare exactly
    choice.overrides = overrides;
    return app::makeBench(choice);
}

// A monitor that answers until told to hang or to fail, as a lab sensor on a serial link does.
class ControlledMonitor : public hal::EnvironmentMonitor {
public:
    explicit ControlledMonitor(std::unique_ptr<hal::EnvironmentMonitor> inner) : inner_(std::move(inner)) {}
    hal::EnvironmentReading read() override
    {
        while (hang_)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (fail_)
            throw hal::DeviceFault("environment monitor: no response");
        return inner_->read();
    }
    std::atomic<bool> hang_{false};
    std::atomic<bool> fail_{false};

private:
    std::unique_ptr<hal::EnvironmentMonitor> inner_;
};

QString text(const QWidget &panel, const QString &name)
{
    auto *label = panel.findChild<QLabel *>(name);
    return label ? label->text() : QStringLiteral("<no label %1>").arg(name);
}

QwtThermo *thermo(const QWidget &panel, const char *key)
{
    return panel.findChild<QwtThermo *>(QStringLiteral("labGauge:") + QLatin1String(key));
}

DeviceRow labRow(std::optional<hal::EnvironmentReading> reading, std::optional<double> age_s)
{
    DeviceRow row;
    row.name = QStringLiteral("Lab");
    row.reading.state = reading ? DeviceState::Connected : DeviceState::Lost;
    row.reading.text = reading ? QStringLiteral("ok") : QStringLiteral("no response");
    row.reading.environment = reading;
    row.age_s = age_s;
    return row;
}

} // namespace

class GaugesLabTest : public QObject {
    Q_OBJECT

private slots:
    void theJudgeAppliesTheRunsLabLimits()
    {
        const LabGaugeJudge judge(LabLimits{}); // 17..23 degC, 40..80 %RH, pressure unjudged
        auto views = judge.judge(labRow(hal::EnvironmentReading{22.9, 39.5, 1200.0, 0.0}, 0.3));
        QCOMPARE(views[0].state, GaugeState::InRange);
        QCOMPARE(*views[0].value, 22.9);
        QCOMPARE(views[1].state, GaugeState::OutOfRange);
        QVERIFY2(views[1].status_text.contains(QStringLiteral("below the minimum 40.0")),
                 qPrintable(views[1].status_text));
        QCOMPARE(views[2].state, GaugeState::InRange); // no limit: a high pressure is only shown
        QCOMPARE(views[2].value_text, QStringLiteral("1200.0 hPa"));

        views = judge.judge(labRow(hal::EnvironmentReading{23.1, 50.0, 1013.0, 0.0}, 0.3));
        QCOMPARE(views[0].state, GaugeState::OutOfRange);
        QVERIFY(views[0].status_text.contains(QStringLiteral("above the maximum 23.0")));

        views = judge.judge(labRow(hal::EnvironmentReading{std::nan(""), 50.0, 1013.0, 0.0}, 0.3));
        QCOMPARE(views[0].state, GaugeState::Failed);
        QVERIFY(!views[0].value);
        // Older than kStaleS: no value at all, whatever the last one was.
        views = judge.judge(
            labRow(hal::EnvironmentReading{20.0, 50.0, 1013.0, 0.0}, LabGaugeJudge::kStaleS + 0.1));
        for (const LabGaugeView &view : views) {
            QCOMPARE(view.state, GaugeState::Stale);
            QVERIFY(!view.value);
            QCOMPARE(view.value_text, QStringLiteral("—"));
        }
        views = judge.judge(labRow(std::nullopt, 0.2));
        QCOMPARE(views[1].state, GaugeState::Failed);
        QVERIFY(views[1].status_text.contains(QStringLiteral("no response")));
        views = judge.judge(labRow(hal::EnvironmentReading{}, std::nullopt));
        QCOMPARE(views[0].state, GaugeState::Waiting);
    }

    void eachGaugeShowsTheSimulatedMonitorsReading()
    {
        hal::Bench bench =
            simBench({"environment.lab_temperature_c=21.37", "environment.relative_humidity_pct=55.5",
                      "environment.pressure_hpa=1002.5"});
        DevicePanel panel(bench, LabLimits{});
        panel.show();
        QTRY_VERIFY_WITH_TIMEOUT(panel.labGauges().views()[0].value.has_value(), 5000);
        const hal::EnvironmentReading truth = bench.environment->read();
        QCOMPARE(thermo(panel, "temperature")->value(), truth.temperature_c);
        QCOMPARE(thermo(panel, "humidity")->value(), truth.relative_humidity_pct);
        QCOMPARE(thermo(panel, "pressure")->value(), truth.pressure_hpa);
        QCOMPARE(text(panel, QStringLiteral("labValue:temperature")),
                 QStringLiteral("%1 °C").arg(truth.temperature_c, 0, 'f', 2));
        QCOMPARE(text(panel, QStringLiteral("labValue:humidity")),
                 QStringLiteral("%1 %RH").arg(truth.relative_humidity_pct, 0, 'f', 1));
        QVERIFY(text(panel, QStringLiteral("labStatus:temperature")).startsWith(QStringLiteral("in range")));
        QCOMPARE(thermo(panel, "temperature")->fillBrush().color(), gaugeColour(GaugeState::InRange));
        // The upper lab limit is the thermo's alarm level.
        QVERIFY(thermo(panel, "temperature")->alarmEnabled());
        QCOMPARE(thermo(panel, "temperature")->alarmLevel(), LabLimits{}.temperature_max_c);
        QVERIFY(!thermo(panel, "pressure")->alarmEnabled());
        QVERIFY(text(panel, QStringLiteral("labAge")).endsWith(QStringLiteral("s ago")));
    }

    void aReadingOutsideTheLimitsShowsTheAlarmState()
    {
        hal::Bench bench = simBench({"faults.environment_out_of_range=true"}); // 26.5 degC, 85 %RH
        LabLimits limits;
        limits.temperature_max_c = 25.0;
        DevicePanel panel(bench, limits);
        panel.show();
        QTRY_VERIFY_WITH_TIMEOUT(panel.labGauges().views()[0].value.has_value(), 5000);
        // Above the maximum: the liquid past the alarm level is red.
        QCOMPARE(thermo(panel, "temperature")->value(), 26.5);
        QVERIFY(thermo(panel, "temperature")->alarmEnabled());
        QCOMPARE(thermo(panel, "temperature")->alarmLevel(), 25.0);
        QCOMPARE(thermo(panel, "temperature")->alarmBrush().color(), gaugeColour(GaugeState::OutOfRange));
        QCOMPARE(thermo(panel, "humidity")->value(), 85.0);
        QCOMPARE(thermo(panel, "humidity")->alarmLevel(), 80.0);
        QCOMPARE(panel.labGauges().views()[1].state, GaugeState::OutOfRange);
        QVERIFY2(text(panel, QStringLiteral("labStatus:temperature"))
                     .contains(QStringLiteral("above the maximum 25.0")),
                 qPrintable(text(panel, QStringLiteral("labStatus:temperature"))));
        QVERIFY(text(panel, QStringLiteral("labStatus:humidity"))
                    .contains(QStringLiteral("above the maximum 80.0")));
        QVERIFY(panel.findChild<QLabel *>(QStringLiteral("labValue:temperature"))
                    ->styleSheet()
                    .contains(gaugeColour(GaugeState::OutOfRange).name()));
        QCOMPARE(thermo(panel, "pressure")->fillBrush().color(), gaugeColour(GaugeState::InRange));
    }

    void aReadingBelowTheMinimumFillsTheGaugeRed()
    {
        LabGaugesPanel gauges(LabLimits{});
        gauges.showLab(labRow(hal::EnvironmentReading{15.5, 35.0, 1013.0, 0.0}, 0.2));
        QCOMPARE(thermo(gauges, "temperature")->value(), 15.5);
        QCOMPARE(thermo(gauges, "temperature")->fillBrush().color(), gaugeColour(GaugeState::OutOfRange));
        QCOMPARE(thermo(gauges, "humidity")->fillBrush().color(), gaugeColour(GaugeState::OutOfRange));
        QVERIFY(text(gauges, QStringLiteral("labStatus:temperature"))
                    .contains(QStringLiteral("below the minimum 17.0")));
        gauges.showLab(labRow(hal::EnvironmentReading{20.0, 50.0, 1013.0, 0.0}, 0.2));
        QCOMPARE(thermo(gauges, "temperature")->fillBrush().color(), gaugeColour(GaugeState::InRange));
        QVERIFY(text(gauges, QStringLiteral("labStatus:temperature")).startsWith(QStringLiteral("in range")));
    }

    void aStaleThenFailedReadingShowsNoNumber()
    {
        hal::Bench bench = simBench();
        auto *monitor = new ControlledMonitor(std::move(bench.environment));
        bench.environment.reset(monitor);
        auto panel = std::make_unique<DevicePanel>(bench, LabLimits{});
        // Whatever happens below, the read held up is let go before the panel waits for it.
        struct Release {
            ControlledMonitor *monitor;
            ~Release() { monitor->hang_ = false; }
        } release{monitor};
        panel->show();
        QTRY_VERIFY_WITH_TIMEOUT(panel->labGauges().views()[0].value.has_value(), 5000);
        QVERIFY(text(*panel, QStringLiteral("labValue:temperature")).endsWith(QStringLiteral("°C")));

        monitor->hang_ = true; // the next read stays out: the reading ages past kStaleS
        QTRY_COMPARE_WITH_TIMEOUT(panel->labGauges().views()[0].state, GaugeState::Stale, 5000);
        QCOMPARE(text(*panel, QStringLiteral("labValue:temperature")), QStringLiteral("—"));
        QVERIFY(text(*panel, QStringLiteral("labStatus:humidity")).contains(QStringLiteral("no answer")));
        QCOMPARE(thermo(*panel, "temperature")->value(), thermo(*panel, "temperature")->lowerBound());
        QCOMPARE(thermo(*panel, "temperature")->fillBrush().color(), gaugeColour(GaugeState::Stale));

        monitor->fail_ = true;
        monitor->hang_ = false; // the read comes back with an error
        QTRY_COMPARE_WITH_TIMEOUT(panel->labGauges().views()[2].state, GaugeState::Failed, 5000);
        QVERIFY2(text(*panel, QStringLiteral("labStatus:pressure")).contains(QStringLiteral("no response")),
                 qPrintable(text(*panel, QStringLiteral("labStatus:pressure"))));
        QCOMPARE(text(*panel, QStringLiteral("labValue:pressure")), QStringLiteral("—"));
        QCOMPARE(thermo(*panel, "pressure")->value(), thermo(*panel, "pressure")->lowerBound());

        monitor->fail_ = false; // answers again: numbers come back
        QTRY_COMPARE_WITH_TIMEOUT(panel->labGauges().views()[0].state, GaugeState::InRange, 5000);
        QCOMPARE(thermo(*panel, "temperature")->value(), bench.environment->read().temperature_c);
        panel.reset();
    }
};

QTEST_MAIN(GaugesLabTest)
#include "gauges_lab_test.moc"
