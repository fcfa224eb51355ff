// A bench configuration with the star sensor on the camera backend: its fields are read,
// every bad one is named, and the composition root opens the camera (an image sequence
// next to the bench file) beside the simulated devices.
#include "app/bench_config.h"
#include "app/composition_root.h"
#include "camera_fixture.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <functional>

using namespace starbench;
using namespace starbench::app;

namespace {

std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::exception &e) {
        return e.what();
    }
    return "(no error)";
}

QByteArray benchWithSensor(const QByteArray &star_sensor)
{
    return R"({"schema": "starbench.bench", "version": 1, "devices": {"turntable": {"backend": "sim"},
        "star_simulator": {"backend": "sim"}, "environment": {"backend": "sim"}, "star_sensor": )"
           + star_sensor + "}}";
}

} // namespace

class CameraBenchConfigTest : public QObject {
    Q_OBJECT

private slots:
    void theCameraEntryIsRead()
    {
        const BenchConfig c = parseBenchConfig(
            benchWithSensor(R"({"backend": "camera", "source": "/dev/video2", "api": "v4l2", "field_of_view_deg": 18.5,
                "exposure_ms": 40, "gain_e_per_adu": 2, "width_px": 1280, "height_px": 1024,
                "exposure_units_per_ms": 10, "adc_bits": 12, "temperature_c": 22.5})"),
            "bench.json");
        QCOMPARE(backendName(c.star_sensor), std::string_view("camera"));
        const hal::CameraConfig &camera = std::get<CameraBackend>(c.star_sensor).camera;
        QCOMPARE(camera.source, std::string("/dev/video2"));
        QVERIFY(!camera.device_index);
        QCOMPARE(camera.api, hal::CameraApi::V4l2);
        QCOMPARE(camera.field_of_view_deg, 18.5);
        QCOMPARE(*camera.exposure_ms, 40.0);
        QCOMPARE(*camera.gain_e_per_adu, 2.0);
        QCOMPARE(*camera.width_px, 1280);
        QCOMPARE(*camera.height_px, 1024);
        QCOMPARE(*camera.exposure_units_per_ms, 10.0);
        QCOMPARE(*camera.adc_bits, 12);
        QCOMPARE(camera.temperature_c, 22.5);

        const BenchConfig index = parseBenchConfig(
            benchWithSensor(R"({"backend": "camera", "source": 0, "field_of_view_deg": 20})"), "bench.json");
        const hal::CameraConfig &by_index = std::get<CameraBackend>(index.star_sensor).camera;
        QCOMPARE(*by_index.device_index, 0);
        QCOMPARE(by_index.api, hal::CameraApi::Any);
    }

    void badCameraFieldsAreNamed_data()
    {
        QTest::addColumn<QByteArray>("entry");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no source") << QByteArray(R"({"backend": "camera", "field_of_view_deg": 20})")
                                   << "bench.json: devices.star_sensor.source: expected a device index, /dev/videoN, a pipeline or a file, got nothing";
        QTest::newRow("source object") << QByteArray(R"({"backend": "camera", "source": {}, "field_of_view_deg": 20})")
                                       << "bench.json: devices.star_sensor.source: expected a device index or a non-empty string, got an object";
        QTest::newRow("fractional index")
            << QByteArray(R"({"backend": "camera", "source": 1.5, "field_of_view_deg": 20})")
            << "bench.json: devices.star_sensor.source: expected a whole number in 0 .. 1023, got 1.5";
        QTest::newRow("bad api")
            << QByteArray(R"({"backend": "camera", "source": "/dev/video0", "api": "dshow", "field_of_view_deg": 20})")
            << "bench.json: devices.star_sensor.api: expected one of any, v4l2, gstreamer, ffmpeg, images, got \"dshow\"";
        QTest::newRow("no field of view") << QByteArray(R"({"backend": "camera", "source": 0})")
                                          << "bench.json: devices.star_sensor.field_of_view_deg: expected a number, got nothing";
        QTest::newRow("field of view zero")
            << QByteArray(R"({"backend": "camera", "source": 0, "field_of_view_deg": 0})")
            << "bench.json: devices.star_sensor.field_of_view_deg: expected a number in 0 .. 180 deg (0 and 180 excluded) (camera device 0 (any)), got 0";
        QTest::newRow("negative exposure")
            << QByteArray(R"({"backend": "camera", "source": 0, "field_of_view_deg": 20, "exposure_ms": -1})")
            << "bench.json: devices.star_sensor.exposure_ms: expected a number in 0 .. 10000 ms (0 excluded) (camera device 0 (any)), got -1";
        QTest::newRow("adc bits") << QByteArray(R"({"backend": "camera", "source": 0, "field_of_view_deg": 20, "adc_bits": 20})")
                                  << "bench.json: devices.star_sensor.adc_bits: expected a whole number in 8 .. 16, got 20";
        QTest::newRow("unknown field")
            << QByteArray(R"({"backend": "camera", "source": 0, "field_of_view_deg": 20, "fps": 30})")
            << "bench.json: devices.star_sensor.fps: expected one of source, api, field_of_view_deg";
    }

    void badCameraFieldsAreNamed()
    {
        QFETCH(QByteArray, entry);
        QFETCH(QString, expected);
        const QString error =
            QString::fromStdString(errorOf([&] { parseBenchConfig(benchWithSensor(entry), "bench.json"); }));
        QVERIFY2(error.contains(expected), qPrintable(error));
    }

    void aCameraServesOnlyTheStarSensor()
    {
        const QByteArray json = R"({"schema": "starbench.bench", "version": 1, "devices": {
            "turntable": {"backend": "camera", "source": 0, "field_of_view_deg": 20},
            "star_simulator": {"backend": "sim"}, "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"}}})";
        const QString error = QString::fromStdString(errorOf([&] { parseBenchConfig(json, "bench.json"); }));
        QVERIFY2(error.contains("bench.json: devices.turntable.backend: expected a backend of the turntable (\"camera\" "
                                "serves only the star sensor), got \"camera\""),
                 qPrintable(error));
    }

    void theCompositionRootOpensTheCameraNextToTheBenchFile()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        test::CameraFrames frames;
        frames.write16("frame", 2);
        // The sequence, copied into a folder beside the bench file and named relative to it.
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("frames")));
        for (const char *name : {"frame_000.png", "frame_001.png"})
            QVERIFY(QFile::copy(QString::fromStdString((frames.path() / name).string()),
                                dir.filePath(QStringLiteral("frames/") + QLatin1String(name))));
        const QString bench_file = dir.filePath(QStringLiteral("bench.json"));
        QFile f(bench_file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(benchWithSensor(R"({"backend": "camera", "source": "frames/frame_%03d.png", "api": "images",
            "field_of_view_deg": 20, "exposure_ms": 50})"));
        f.close();

        BenchChoice choice;
        choice.configuration = bench_file.toStdString();
        const hal::Bench bench = makeBench(choice);
        QVERIFY(bench.star_sensor && bench.turntable && bench.star_simulator && bench.environment);
        QVERIFY(!bench.deterministic);
        const hal::SensorInfo info = bench.star_sensor->info();
        QCOMPARE(info.width_px, test::kFrameWidthPx);
        QCOMPARE(info.height_px, test::kFrameHeightPx);
        QCOMPARE(info.field_of_view_deg, 20.0);
        QCOMPARE(bench.star_sensor->exposureMs(), 50.0);
        QVERIFY2(QString::fromStdString(bench.description).contains("star_sensor camera"),
                 bench.description.c_str());
        QCOMPARE(bench.star_sensor->captureFull().sequence, std::uint64_t{1});

        choice.configuration.clear();
        QFile g(bench_file);
        QVERIFY(g.open(QIODevice::WriteOnly | QIODevice::Truncate));
        g.write(benchWithSensor(R"({"backend": "camera", "source": "missing/frame_%03d.png", "api": "images",
            "field_of_view_deg": 20})"));
        g.close();
        choice.configuration = bench_file.toStdString();
        const QString error = QString::fromStdString(errorOf([&] { makeBench(choice); }));
        QVERIFY2(error.contains("bench.json: devices.star_sensor: camera ") && error.contains("missing/frame_%03d.png")
                     && error.contains("cannot be opened"),
                 qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(CameraBenchConfigTest)
#include "camera_bench_config_test.moc"
