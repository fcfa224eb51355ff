// LiveAcquisition with a scripted star sensor: frames reach the UI thread processed, at
// most one capture is ever in flight, a busy UI thread does not stop the captures, the stretch applies from the next capture, and a
// failing sensor is reported once per new message, not at every attempt.
#include "hal/api/device_fault.h"
#include "hal/api/star_sensor.h"
#include "ui/liveview/live_acquisition.h"

#include <QSignalSpy>
#include <QtTest>
#include <atomic>
#include <thread>

using namespace starbench;

namespace {

// A 64 x 64 sensor with one star; each capture takes 5 ms and counts how many overlap.
class ScriptedSensor : public hal::StarSensor {
public:
    std::atomic<int> in_flight{0};
    std::atomic<int> most_in_flight{0};
    std::atomic<int> captures{0};
    std::atomic<int> attempts{0};  // every call, failed ones included
    std::atomic<bool> failing{false};

    hal::SensorInfo info() const override
    {
        hal::SensorInfo i;
        i.width_px = 64;
        i.height_px = 64;
        i.field_of_view_deg = 1.0;
        i.saturation_adu = 4095;
        return i;
    }
    void setExposure(double) override {}
    double exposureMs() const override { return 5.0; }
    void setGain(double) override {}
    double gainEPerAdu() const override { return 1.0; }
    hal::Frame captureFull() override
    {
        ++attempts;
        const int now = ++in_flight;
        int most = most_in_flight.load();
        while (now > most && !most_in_flight.compare_exchange_weak(most, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        --in_flight;
        if (failing)
            throw hal::DeviceFault("star sensor: frame dropped");
        hal::Frame frame;
        frame.region = {0, 0, 64, 64};
        frame.pixels.assign(64 * 64, 100);
        frame.pixels[20 * 64 + 30] = 4095;  // saturated centre
        frame.pixels[20 * 64 + 31] = 1100;
        frame.pixels[20 * 64 + 29] = 1100;
        frame.pixels[19 * 64 + 30] = 1100;
        frame.pixels[21 * 64 + 30] = 1100;
        frame.sequence = static_cast<std::uint64_t>(++captures);
        return frame;
    }
    hal::Frame captureWindow(const hal::PixelWindow &) override { return captureFull(); }
    double temperatureC() const override { return 20.0; }
    void setAttitudeRate(double) override {}
    double attitudeRateHz() const override { return 5.0; }
    hal::AttitudeSample nextAttitude() override { return {}; }
};

} // namespace

class LiveAcquisitionTest : public QObject {
    Q_OBJECT

private slots:
    void framesArriveProcessedOneCaptureAtATime()
    {
        ScriptedSensor sensor;
        ui::LiveAcquisition acquisition(sensor);
        QCOMPARE(acquisition.options().saturation_adu, std::uint16_t(4095));
        QSignalSpy ready(&acquisition, &ui::LiveAcquisition::frameReady);
        acquisition.start();
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDelivered() >= 10, 10000);
        acquisition.stop();
        QCOMPARE(sensor.most_in_flight.load(), 1);
        const ui::LiveFrame &last = acquisition.lastFrame();
        QVERIFY(last.error.isEmpty());
        QVERIFY(last.spot.has_value());
        QVERIFY(std::abs(last.spot->x_px - 30.0) < 1e-9);
        QVERIFY(last.spot->saturated);  // the centre reads the sensor's saturation_adu
        QVERIFY(last.capture_ms >= 4.0);
        QVERIFY(ready.count() >= 10);
        // Stopped: no capture starts any more.
        QTest::qWait(50);
        const int captures = sensor.captures.load();
        QTest::qWait(100);
        QCOMPARE(sensor.captures.load(), captures);
    }

    void aBusyUiThreadDoesNotHoldUpTheCaptures()
    {
        ScriptedSensor sensor;
        ui::LiveAcquisition acquisition(sensor);
        acquisition.start();
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDelivered() >= 1, 5000);
        // The UI thread busy for 300 ms (a long paint, a plot rebuilt): the loop keeps
        // capturing meanwhile; the frames the UI thread could not take are replaced.
        const int before = sensor.captures.load();
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        const int during = sensor.captures.load() - before;
        QVERIFY2(during >= 5, qPrintable(QStringLiteral("%1 captures while the UI thread was busy").arg(during)));
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDropped() >= std::uint64_t(during - 3), 5000);
        acquisition.stop();
        QCOMPARE(sensor.most_in_flight.load(), 1);
    }

    void theStretchAppliesFromTheNextCapture()
    {
        ScriptedSensor sensor;
        ui::LiveAcquisition acquisition(sensor);
        acquisition.setStretch(ui::Stretch::Linear);
        acquisition.start();
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDelivered() >= 1, 5000);
        const QImage grey = acquisition.lastFrame().zoom;
        // Grey: every pixel has r == g == b.
        QCOMPARE(qRed(grey.pixel(0, 0)), qGreen(grey.pixel(0, 0)));
        acquisition.setStretch(ui::Stretch::FalseColour);
        const std::uint64_t seen = acquisition.framesDelivered();
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDelivered() >= seen + 2, 5000);
        acquisition.stop();
        const ui::LiveFrame &last = acquisition.lastFrame();
        // The zoom's brightest pixel is white in both; a star pixel at 1100 of 100..4095 is
        // log level 255 ln 1001 / ln 3996 = 212: (255, 255, 126) in the hot map.
        const QRgb wing = last.zoom.pixel(last.zoom_region.width / 2 + 1, last.zoom_region.height / 2);
        QCOMPARE(wing, ui::falseColour(ui::stretchLevel(ui::Stretch::Log, 1100, 100, 4095)));
        QCOMPARE(wing, qRgb(255, 255, 126));
    }

    void aFailingSensorIsReportedOncePerMessage()
    {
        ScriptedSensor sensor;
        sensor.failing = true;
        ui::LiveAcquisition acquisition(sensor);
        QSignalSpy failed(&acquisition, &ui::LiveAcquisition::captureFailed);
        acquisition.start();
        QTRY_VERIFY_WITH_TIMEOUT(sensor.captures.load() == 0 && failed.count() == 1, 5000);
        // Retried (every 200 ms) twice more, still one report.
        const int attempts = sensor.attempts.load();
        QTRY_VERIFY_WITH_TIMEOUT(sensor.attempts.load() >= attempts + 2, 5000);
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("frame dropped")));
        QCOMPARE(acquisition.framesDelivered(), std::uint64_t(0));
        sensor.failing = false;
        QTRY_VERIFY_WITH_TIMEOUT(acquisition.framesDelivered() >= 1, 5000);
        acquisition.stop();
    }
};

QTEST_MAIN(LiveAcquisitionTest)
#include "live_acquisition_test.moc"
