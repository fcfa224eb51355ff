// The live view as a capture tool, offscreen: exposure and gain reach the simulated
// sensor (a longer exposure, a brighter spot) and are refused while a test holds the
// bench; black and white points and the auto-stretch set the display mapping; the
// centroid crosshair stays on the star's pixel at every zoom, the wheel zooms about the
// cursor and a drag pans; "save frame as FITS" from the window, read back by an
// independent reader (numpy, parsing the blocks by hand) with the bench's state in it; the star profile's FWHM, HFD and peak; the centroid graph's RMS
// in pixels and arcseconds; hold-to-slew and Home on the jog, never while held or faulted.
#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/jog/jog_controller.h"
#include "ui/jog/jog_panel.h"
#include "ui/liveview/frame_canvas.h"
#include "ui/liveview/histogram_view.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/liveview/sensor_controls.h"
#include "ui/log/event_log.h"
#include "ui/mainwindow/main_window.h"
#include "ui/plots/centroid_plot.h"
#include "ui/wizard/wizard_memory.h"

#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>
#include <QtTest>
#include <cmath>
#include <qwt_text.h>

#include "jog_rig.h"
#include "workstation_rig.h"

using namespace starbench;
using namespace starbench::ui;

namespace {

hal::Bench virtualBench(unsigned seed)
{
    app::BenchChoice choice;
    choice.seed = seed;
    choice.clock = app::BenchClock::Virtual;
    return app::makeBench(choice);
}

double peakOf(hal::StarSensor &sensor)
{
    const LiveFrame live = processFrame(sensor.captureFull());
    return live.spot ? live.spot->peak_adu : 0.0;
}

// A 2048 x 2048 frame of 100 ADU with a symmetric 3 x 3 star centred on (x, y).
hal::Frame starFrame(int x, int y)
{
    hal::Frame frame;
    frame.region = {0, 0, 2048, 2048};
    frame.pixels.assign(2048u * 2048u, 100);
    const int signal[3][3] = {{100, 300, 100}, {300, 20000, 300}, {100, 300, 100}};
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            frame.pixels[static_cast<std::size_t>((y + dy) * 2048 + x + dx)] =
                static_cast<std::uint16_t>(100 + signal[dy + 1][dx + 1]);
    return frame;
}

// The centre of the white pixels (255, 255, 255) of a rendering: the star's brightest pixel.
std::optional<QPointF> whiteCentre(const QImage &image)
{
    int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.pixel(x, y) == qRgb(255, 255, 255)) {
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
    if (x1 < 0)
        return std::nullopt;
    return QPointF((x0 + x1 + 1) / 2.0, (y0 + y1 + 1) / 2.0);  // pixel x spans x .. x + 1
}

} // namespace

class CaptureViewTest : public QObject {
    Q_OBJECT

private slots:
    void exposureAndGainReachTheSensorAndAreRefusedWhileHeld()
    {
        hal::Bench bench = virtualBench(5);
        EventLog log;
        SensorControls controls(*bench.star_sensor, log);
        LiveViewWidget view;
        view.setSensorControls(&controls);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        auto *exposure = view.findChild<QDoubleSpinBox *>(QStringLiteral("liveExposure"));
        auto *gain = view.findChild<QDoubleSpinBox *>(QStringLiteral("liveGain"));
        QVERIFY(exposure && gain);
        QVERIFY(exposure->isEnabled());
        QCOMPARE(exposure->value(), bench.star_sensor->exposureMs());

        exposure->setValue(20.0);
        QCOMPARE(bench.star_sensor->exposureMs(), 20.0);
        const double short_peak = peakOf(*bench.star_sensor);
        exposure->setValue(80.0);
        QCOMPARE(bench.star_sensor->exposureMs(), 80.0);
        const double long_peak = peakOf(*bench.star_sensor);
        QVERIFY2(short_peak > 0.0 && long_peak > 3.0 * short_peak,
                 qPrintable(QStringLiteral("peak %1 ADU at 20 ms, %2 ADU at 80 ms").arg(short_peak).arg(long_peak)));

        const double gain_before = bench.star_sensor->gainEPerAdu();
        gain->setValue(gain_before / 2.0);
        QCOMPARE(bench.star_sensor->gainEPerAdu(), gain_before / 2.0);
        const double more_adu = peakOf(*bench.star_sensor);
        QVERIFY2(more_adu > 1.6 * long_peak, qPrintable(QStringLiteral("%1 vs %2 ADU").arg(more_adu).arg(long_peak)));

        controls.setHeldBy(QStringLiteral("the open test (TE) holds the sensor"));
        QVERIFY(!exposure->isEnabled());
        QVERIFY(!gain->isEnabled());
        QVERIFY(view.findChild<QLabel *>(QStringLiteral("liveSensorNote"))->text().contains(QStringLiteral("holds the sensor")));
        QSignalSpy refused(&controls, &SensorControls::refused);
        QVERIFY(!controls.setExposureMs(50.0));
        QCOMPARE(refused.count(), 1);
        QCOMPARE(bench.star_sensor->exposureMs(), 80.0);
        controls.setHeldBy({});
        QVERIFY(exposure->isEnabled());

        // Out of the sensor's range: refused by the sensor, named, the box back to the sensor's value.
        QVERIFY(!controls.setGainEPerAdu(5000.0));
        QVERIFY2(refused.last().at(0).toString().contains(QStringLiteral("gain")), qPrintable(refused.last().at(0).toString()));
    }

    void blackAndWhitePointsSetTheLiveMapping()
    {
        LiveViewWidget view;
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QSignalSpy changed(&view, &LiveViewWidget::levelsChanged);
        auto *mode = view.findChild<QComboBox *>(QStringLiteral("liveLevelsMode"));
        auto *black = view.findChild<QSpinBox *>(QStringLiteral("liveBlackPoint"));
        auto *white = view.findChild<QSpinBox *>(QStringLiteral("liveWhitePoint"));
        auto *k = view.findChild<QDoubleSpinBox *>(QStringLiteral("liveAutoK"));
        QVERIFY(!black->isEnabled() && !k->isEnabled());
        mode->setCurrentIndex(mode->findData(static_cast<int>(LevelsMode::Manual)));
        QVERIFY(black->isEnabled() && white->isEnabled() && !k->isEnabled());
        black->setValue(150);
        white->setValue(5000);
        QVERIFY(changed.count() >= 3);
        const LevelsChoice choice = changed.last().at(0).value<LevelsChoice>();
        QCOMPARE(choice.mode, LevelsMode::Manual);
        QCOMPARE(choice.black_adu, std::uint16_t(150));
        QCOMPARE(choice.white_adu, std::uint16_t(5000));

        LiveOptions options;
        options.stretch = Stretch::Linear;
        options.levels = view.levelsChoice();
        const LiveFrame live = processFrame(starFrame(1000, 1000), options);
        view.showFrame(live);
        // The background (100 ADU) is below black: level 0; the star's 20100 ADU above white.
        QCOMPARE(live.preview.pixel(10, 10), qRgb(0, 0, 0));
        QCOMPARE(live.preview.pixel(250, 250), qRgb(255, 255, 255));
        auto *histogram = view.findChild<HistogramView *>(QStringLiteral("liveHistogram"));
        QCOMPARE(histogram->levels().black_adu, std::uint16_t(150));
        QCOMPARE(histogram->levels().white_adu, std::uint16_t(5000));
        QVERIFY(histogram->columnOf(150) < histogram->columnOf(5000));

        mode->setCurrentIndex(mode->findData(static_cast<int>(LevelsMode::Auto)));
        QVERIFY(k->isEnabled() && !black->isEnabled());
        QCOMPARE(view.levelsChoice().mode, LevelsMode::Auto);
    }

    void centroidStaysOnTheStarAtEveryZoom()
    {
        FrameCanvas canvas;
        canvas.resize(600, 600);
        canvas.show();
        QVERIFY(QTest::qWaitForWindowExposed(&canvas));
        LiveOptions options;
        options.stretch = Stretch::Linear;
        const hal::Frame frame = starFrame(1500, 600);
        LiveFrame live = processFrame(frame, options);
        live.raw = std::make_shared<const hal::Frame>(frame);
        QVERIFY(live.spot);
        QCOMPARE(live.spot->x_px, 1500.0);
        QCOMPARE(live.spot->y_px, 600.0);
        canvas.showFrame(live);
        QVERIFY(canvas.isFitted());
        QVERIFY(!canvas.showsFullResolution());

        auto check = [&](const char *what, double tolerance_px) {
            const QPointF star = canvas.widgetPointOf(QPointF(1500, 600));
            const auto white = whiteCentre(canvas.grab().toImage());
            QVERIFY2(white, what);
            QVERIFY2(QLineF(*white, star).length() <= tolerance_px,
                     qPrintable(QStringLiteral("%1: white pixel at (%2, %3), centroid drawn at (%4, %5), scale %6")
                                    .arg(QLatin1String(what)).arg(white->x()).arg(white->y()).arg(star.x()).arg(star.y())
                                    .arg(canvas.transform().scale())));
        };
        check("fit", 1.5);
        canvas.oneToOne();
        QCOMPARE(canvas.transform().scale(), 1.0);
        QVERIFY(canvas.showsFullResolution());
        QCOMPARE(canvas.widgetPointOf(QPointF(1500, 600)), QPointF(300, 300));  // 1:1 centres the star
        check("1:1", 1.0);
        for (double zoom : {4.0, 16.0, 40.0}) {
            canvas.zoomAbout(zoom / canvas.transform().scale(), canvas.widgetPointOf(QPointF(1503, 597)));
            check(qPrintable(QStringLiteral("zoom %1").arg(zoom)), 1.0);
        }

        // The wheel zooms about the cursor: the detector point under it stays.
        const QPointF cursor(250, 320);
        const QPointF under = canvas.detectorPointAt(cursor);
        const double scale = canvas.transform().scale();
        QWheelEvent wheel(cursor, canvas.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(&canvas, &wheel);
        QCOMPARE(canvas.transform().scale(), scale * 1.25);
        QVERIFY(QLineF(canvas.detectorPointAt(cursor), under).length() < 1e-9);

        // A drag pans and picks no pixel; a click picks the pixel under it.
        QSignalSpy clicked(&canvas, &FrameCanvas::pixelClicked);
        const QPointF star_before = canvas.widgetPointOf(QPointF(1500, 600));
        QTest::mousePress(&canvas, Qt::LeftButton, Qt::NoModifier, QPoint(300, 300));
        QTest::mouseMove(&canvas, QPoint(320, 310));
        QTest::mouseMove(&canvas, QPoint(340, 330));
        QTest::mouseRelease(&canvas, Qt::LeftButton, Qt::NoModifier, QPoint(340, 330));
        QCOMPARE(clicked.count(), 0);
        QVERIFY(QLineF(canvas.widgetPointOf(QPointF(1500, 600)), star_before + QPointF(40, 30)).length() < 1e-9);
        check("after the pan", 1.0);
        const QPoint on_star = canvas.widgetPointOf(QPointF(1500, 600)).toPoint();
        QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, on_star);
        QCOMPARE(clicked.count(), 1);
        const QPointF picked = clicked.at(0).at(0).toPointF();
        QVERIFY2(QLineF(picked, QPointF(1500, 600)).length() < 0.05,
                 qPrintable(QStringLiteral("(%1, %2)").arg(picked.x()).arg(picked.y())));

        canvas.fitToWindow();
        QVERIFY(canvas.isFitted());
        QVERIFY(!canvas.showsFullResolution());
        check("fit again", 1.5);
    }

    void starProfileShowsFwhmHfdAndPeak()
    {
        hal::Bench bench = virtualBench(7);
        const LiveFrame live = processFrame(bench.star_sensor->captureFull());
        QVERIFY(live.spot);
        QVERIFY(live.profile.valid);
        // The simulated PSF: sigma 0.8 px, pixel-integrated: FWHM about 2 px.
        QVERIFY2(live.profile.fwhm_px > 1.2 && live.profile.fwhm_px < 3.5, qPrintable(QString::number(live.profile.fwhm_px)));
        QVERIFY2(live.profile.hfd_px > 1.0 && live.profile.hfd_px < 4.0, qPrintable(QString::number(live.profile.hfd_px)));
        QCOMPARE(live.profile.peak_adu, live.spot->peak_adu);
        LiveViewWidget view;
        view.showFrame(live);
        const QString text = view.starProfileText();
        QVERIFY2(text.contains(QStringLiteral("FWHM %1 px").arg(live.profile.fwhm_px, 0, 'f', 2)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("HFD %1 px").arg(live.profile.hfd_px, 0, 'f', 2)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("peak %1 ADU").arg(live.profile.peak_adu, 0, 'f', 0)), qPrintable(text));
    }

    void centroidGraphShowsRmsInPixelsAndArcseconds()
    {
        CentroidPlot plot;
        plot.resize(700, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        auto *toggle = plot.findChild<QToolButton *>(QStringLiteral("centroidUnitArcsec"));
        QVERIFY(toggle);
        QVERIFY(!toggle->isEnabled());  // no pixel scale yet
        plot.setPixelScaleArcsec(35.15625);
        QVERIFY(toggle->isEnabled());
        for (int i = 0; i < 100; ++i)
            plot.addCentroid(i * 0.1, 500.0 + (i % 2 ? 0.1 : -0.1), 600.0 + (i % 2 ? 0.2 : -0.2));
        QTRY_VERIFY(plot.footer().text().contains(QStringLiteral("100 points")));
        QVERIFY2(plot.footer().text().contains(QStringLiteral("RMS x 0.100  y 0.200  total 0.224 px")),
                 qPrintable(plot.footer().text()));
        toggle->click();
        QVERIFY(plot.showsArcsec());
        QVERIFY(std::abs(plot.rms().x - 3.515625) < 1e-9);
        QVERIFY2(plot.footer().text().contains(QStringLiteral("RMS x 3.52  y 7.03  total 7.86 arcsec")),
                 qPrintable(plot.footer().text()));
        QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("arcsec")));
        toggle->click();
        QVERIFY(!plot.showsArcsec());
        QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("px")));
    }

    void savedFitsCarriesTheFrameAndTheBenchState()
    {
        WorkstationRig rig(9);
        MainWindow window(rig.bench, *rig.wizards, *rig.settings);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.jogController().moveTo({1.25, -0.5}));
        QVERIFY(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(30)));
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(window.jogController().status().position.rotation_deg - 1.25) < 1e-3, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(window.liveView().shownFrame().raw != nullptr, 10000);
        const std::shared_ptr<const hal::Frame> frame = window.liveView().shownFrame().raw;
        // The unit of the last test started at the workstation: the frame names it.
        ui::UnitIdentity unit;
        unit.model = QStringLiteral("VHP-ST 20");
        unit.serial = QStringLiteral("SN-2026-0042");
        ui::WizardMemory(rig.settings->store()).rememberRun(Procedure::TeSingle, unit, {});
        const QString path = rig.folder.filePath(QStringLiteral("frame.fits"));
        QVERIFY(window.saveLiveFrameAs(path));
        QVERIFY(!QFile::exists(path + QStringLiteral(".part")));

        // numpy reads the 2880-byte blocks by hand: the header cards, then big-endian int16 + BZERO.
        const QString script = QStringLiteral(R"(
import json, sys, numpy as np
raw = open(sys.argv[1], 'rb').read()
assert len(raw) % 2880 == 0, 'not whole blocks'
cards, offset = {}, 0
while True:
    card = raw[offset:offset + 80].decode('ascii'); offset += 80
    key = card[:8].strip()
    if key == 'END': break
    if card[8:10] == '= ':
        value = card[10:].split(' /')[0].strip()
        cards[key] = value.strip("'").strip() if value.startswith("'") else value
data_at = (offset + 2879) // 2880 * 2880
w, h = int(cards['NAXIS1']), int(cards['NAXIS2'])
pixels = np.frombuffer(raw[data_at:data_at + 2 * w * h], dtype='>i2').astype(np.int64) + int(cards['BZERO'])
print(json.dumps({'cards': cards, 'sum': int(pixels.sum()), 'max': int(pixels.max()), 'argmax': int(pixels.argmax()),
                  'first': int(pixels[0])}))
)");
        QProcess python;
        python.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), script, path});
        QVERIFY(python.waitForFinished(60000));
        QVERIFY2(python.exitCode() == 0, python.readAllStandardError().constData());
        const QJsonObject read = QJsonDocument::fromJson(python.readAllStandardOutput()).object();
        const QJsonObject cards = read.value(QStringLiteral("cards")).toObject();
        QCOMPARE(cards.value(QStringLiteral("BITPIX")).toString(), QStringLiteral("16"));
        QCOMPARE(cards.value(QStringLiteral("NAXIS1")).toString().toInt(), frame->region.width);
        QCOMPARE(cards.value(QStringLiteral("NAXIS2")).toString().toInt(), frame->region.height);
        QCOMPARE(cards.value(QStringLiteral("FRAMENO")).toString().toULongLong(), frame->sequence);
        QCOMPARE(cards.value(QStringLiteral("INSTRUME")).toString(), QStringLiteral("VHP-ST 20"));
        QCOMPARE(cards.value(QStringLiteral("SERIALNO")).toString(), QStringLiteral("SN-2026-0042"));
        QCOMPARE(cards.value(QStringLiteral("EXPTIME")).toString().toDouble(), rig.bench.star_sensor->exposureMs() / 1000.0);
        QCOMPARE(cards.value(QStringLiteral("GAIN")).toString().toDouble(), rig.bench.star_sensor->gainEPerAdu());
        QVERIFY(std::abs(cards.value(QStringLiteral("TBLROT")).toString().toDouble() - 1.25) < 1e-3);
        QVERIFY(std::abs(cards.value(QStringLiteral("TBLTILT")).toString().toDouble() + 0.5) < 1e-3);
        QVERIFY(cards.value(QStringLiteral("DATE-OBS")).toString().startsWith(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd"))));
        std::uint64_t sum = 0;
        for (std::uint16_t v : frame->pixels)
            sum += v;
        QCOMPARE(static_cast<std::uint64_t>(read.value(QStringLiteral("sum")).toDouble()), sum);
        QCOMPARE(read.value(QStringLiteral("first")).toInt(), int(frame->pixels.front()));
        const auto max_it = std::max_element(frame->pixels.begin(), frame->pixels.end());
        QCOMPARE(read.value(QStringLiteral("max")).toInt(), int(*max_it));
        QCOMPARE(read.value(QStringLiteral("argmax")).toInt(), int(max_it - frame->pixels.begin()));

        // A folder that does not exist: refused, logged, nothing written.
        QVERIFY(!window.saveLiveFrameAs(rig.folder.filePath(QStringLiteral("missing/frame.fits"))));
        QVERIFY(window.eventLog().entries().last().text.contains(QStringLiteral("not saved")));
    }

    void holdToSlewMovesUntilReleasedAndHomeReturns()
    {
        JogRig rig(11);
        auto *plus = rig.panel->findChild<QPushButton *>(QStringLiteral("jogPlusRotation"));
        QVERIFY(plus);
        const double start_deg = rig.bench.turntable->status().position.rotation_deg;
        QTest::mousePress(plus, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rig.jog->isSlewing(), 3000);
        rig.bench.clock->sleepFor(1.0);  // the table slews on the bench clock meanwhile
        QTest::mouseRelease(plus, Qt::LeftButton);
        QVERIFY(!rig.jog->isSlewing());
        QVERIFY(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(30)));
        const double slewed_deg = rig.bench.turntable->status().position.rotation_deg - start_deg;
        // Far more than a step, far less than the way to the limit (30°).
        QVERIFY2(slewed_deg > 10.0 * rig.jog->stepDeg() && slewed_deg < 20.0, qPrintable(QString::number(slewed_deg)));

        // A plain click still steps once.
        const double before_click = rig.bench.turntable->status().position.rotation_deg;
        QTest::mouseClick(plus, Qt::LeftButton);
        QVERIFY(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(30)));
        QVERIFY(std::abs(rig.bench.turntable->status().position.rotation_deg - before_click - rig.jog->stepDeg()) < 1e-4);

        // With a fault latched nothing slews and nothing homes.
        rig.jog->emergencyStop();
        const double latched_deg = rig.bench.turntable->status().position.rotation_deg;
        QSignalSpy refused(rig.jog.get(), &JogController::commandRefused);
        QTest::mousePress(plus, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(refused.count() >= 1, 3000);
        QVERIFY2(refused.last().at(0).toString().contains(QStringLiteral("latched")), qPrintable(refused.last().at(0).toString()));
        QTest::mouseRelease(plus, Qt::LeftButton);
        QVERIFY(!rig.jog->isSlewing());
        QVERIFY(!rig.jog->home());
        rig.bench.clock->sleepFor(1.0);
        // Still where it halted (the table's wander is a few thousandths of a degree; a slew, degrees).
        QVERIFY(std::abs(rig.bench.turntable->status().position.rotation_deg - latched_deg) < 0.01);

        // Cleared by a person, Home brings both axes to (0, 0).
        rig.jog->clearFault();
        QVERIFY(rig.jog->home());
        QVERIFY(rig.bench.turntable->waitUntilStopped(std::chrono::seconds(60)));
        const hal::TurntablePosition homed = rig.bench.turntable->status().position;
        QVERIFY2(std::abs(homed.rotation_deg) < 0.01 && std::abs(homed.tilt_deg) < 0.01,
                 qPrintable(QStringLiteral("(%1, %2)").arg(homed.rotation_deg).arg(homed.tilt_deg)));

        // Held by a test: the buttons are greyed and the controller refuses both.
        rig.jog->setHeldBy(QStringLiteral("the bench is held by the open test (TE)"));
        QVERIFY(!plus->isEnabled());
        QVERIFY(!rig.panel->findChild<QPushButton *>(QStringLiteral("jogHome"))->isEnabled());
        QVERIFY(!rig.jog->startSlew(hal::TurntableAxis::Tilt, +1));
        QVERIFY(!rig.jog->home());
        rig.bench.clock->sleepFor(1.0);
        QVERIFY(std::abs(rig.bench.turntable->status().position.tilt_deg - homed.tilt_deg) < 0.01);
    }
};

QTEST_MAIN(CaptureViewTest)
#include "capture_view_test.moc"
