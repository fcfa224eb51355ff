// The bench configuration file: the shipped one and a full one parse; every malformed
// file is refused naming the field; the composition root builds the simulated bench
// from it (command-line choices winning over the file) and refuses backends this build
// does not have, naming the device.
#include "app/bench_config.h"
#include "app/composition_root.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace starbench;
using namespace starbench::app;

namespace {

std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "(no error)";
}

// A valid file with `devices` (and an optional top-level extra) spliced in.
QByteArray withDevices(const char *devices, const char *extra = "")
{
    return QByteArray(R"({"schema": "starbench.bench", "version": 1, )") + extra + R"("devices": )" + devices + "}";
}

constexpr const char *kAllSim = R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
    "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"}})";

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    f.write(text);
    return path;
}

} // namespace

class BenchConfigTest : public QObject {
    Q_OBJECT

private slots:
    void shippedSimBenchPutsEveryDeviceOnTheSimulator()
    {
        QVERIFY(shippedBenchNames().contains(QStringLiteral("sim")));
        const BenchConfig c = loadBenchConfig(QStringLiteral("sim"));
        for (BenchDevice d : kBenchDevices)
            QCOMPARE(backendName(c.device(d)), std::string_view("sim"));
        QVERIFY(c.anyOnSim());
        QCOMPARE(QString::fromStdString(c.sim.profile), QStringLiteral("default"));
        QVERIFY(!c.sim.seed);
        QVERIFY(!c.description.empty());
    }

    void everyBackendsSettingsAreRead()
    {
        const BenchConfig c = parseBenchConfig(
            withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "10.0.0.7", "unit_id": 3,
                                          "register_map": "table.json", "poll_rate_hz": 50, "retries": 4,
                                          "limits": {"rotation_min_deg": -90, "rotation_max_deg": 90,
                                                     "tilt_min_deg": -12.5, "tilt_max_deg": 12.5}},
                           "star_simulator": {"backend": "sim"},
                           "star_sensor": {"backend": "replay", "path": "/data/run1"},
                           "environment": {"backend": "modbus-rtu", "device": "/dev/ttyUSB0", "baud": 9600,
                                           "parity": "N", "unit_id": 12, "register_map": "env.json"}})",
                        R"("description": "mixed", "sim": {"profile": "ideal", "seed": 42,
                            "set": ["detector.read_noise_e=4", "exposure_ms=50"]}, )"),
            "bench.json");
        QCOMPARE(QString::fromStdString(c.description), QStringLiteral("mixed"));
        const auto &table = std::get<ModbusTcpBackend>(c.turntable);
        QCOMPARE(QString::fromStdString(table.address), QStringLiteral("10.0.0.7"));
        QCOMPARE(table.port, 502);  // the Modbus TCP default
        QCOMPARE(table.unit_id, 3);
        QCOMPARE(QString::fromStdString(table.register_map), QStringLiteral("table.json"));
        // The entry as written goes to the Modbus backend, tuning keys and all.
        QCOMPARE(table.entry.value(QStringLiteral("poll_rate_hz")).toDouble(), 50.0);
        QCOMPARE(table.entry.value(QStringLiteral("retries")).toInt(), 4);
        QCOMPARE(table.entry.value(QStringLiteral("limits")).toObject().value(QStringLiteral("tilt_max_deg")).toDouble(),
                 12.5);
        QVERIFY(std::holds_alternative<SimBackend>(c.star_simulator));
        QCOMPARE(QString::fromStdString(std::get<ReplayBackend>(c.star_sensor).path), QStringLiteral("/data/run1"));
        const auto &env = std::get<ModbusRtuBackend>(c.environment);
        QCOMPARE(QString::fromStdString(env.device), QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(env.baud, 9600);
        QCOMPARE(env.entry.value(QStringLiteral("parity")).toString(), QStringLiteral("N"));
        QCOMPARE(env.unit_id, 12);
        QCOMPARE(QString::fromStdString(c.sim.profile), QStringLiteral("ideal"));
        QCOMPARE(c.sim.seed.value_or(0), std::uint64_t(42));
        QCOMPARE(c.sim.overrides.size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(c.sim.overrides[1]), QStringLiteral("exposure_ms=50"));

        const BenchConfig simd = parseBenchConfig(
            withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                           "star_sensor": {"backend": "simd", "address": "localhost", "port": 7001},
                           "environment": {"backend": "sim"}})"),
            "bench.json");
        QCOMPARE(std::get<SimdBackend>(simd.star_sensor).port, 7001);
        QCOMPARE(std::get<SimdBackend>(simd.star_sensor).timeout_ms, 2000);
        const BenchConfig tuned = parseBenchConfig(
            withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                           "star_sensor": {"backend": "simd", "host": "10.0.0.5", "port": 7002, "timeout_ms": 300},
                           "environment": {"backend": "sim"}})"),
            "bench.json");
        QCOMPARE(QString::fromStdString(std::get<SimdBackend>(tuned.star_sensor).address), QStringLiteral("10.0.0.5"));
        QCOMPARE(std::get<SimdBackend>(tuned.star_sensor).timeout_ms, 300);
        const QString bad_timeout = QString::fromStdString(errorOf([] {
            parseBenchConfig(withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                                            "star_sensor": {"backend": "simd", "host": "h", "port": 1, "timeout_ms": 0},
                                            "environment": {"backend": "sim"}})"),
                             "bench.json");
        }));
        QVERIFY2(bad_timeout.contains(QStringLiteral("bench.json: devices.star_sensor.timeout_ms: 0 is outside 1 .. 600000")),
                 qPrintable(bad_timeout));
    }

    void malformedFilesNameTheField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("named");
        QTest::newRow("bad JSON") << QByteArray("{ \"schema\": ") << "bench.json: not valid JSON at offset";
        QTest::newRow("not an object") << QByteArray("[1]") << "bench.json: the top level must be a JSON object";
        QTest::newRow("no schema") << QByteArray(R"({"version": 1, "devices": {}})") << "bench.json: schema: missing";
        QTest::newRow("wrong schema")
            << QByteArray(R"({"schema": "starbench.profile", "version": 1, "devices": {}})")
            << R"(bench.json: schema: must be "starbench.bench", got "starbench.profile")";
        QTest::newRow("schema not a string") << QByteArray(R"({"schema": 1, "version": 1, "devices": {}})")
                                             << R"(schema: must be "starbench.bench", got a number)";
        QTest::newRow("no version") << QByteArray(R"({"schema": "starbench.bench", "devices": {}})")
                                    << "bench.json: version: missing";
        QTest::newRow("future version") << QByteArray(R"({"schema": "starbench.bench", "version": 2, "devices": {}})")
                                        << "bench.json: version: 2 is not supported (this build reads version 1)";
        QTest::newRow("version as text") << QByteArray(R"({"schema": "starbench.bench", "version": "1"})")
                                         << "version: must be a whole number, got a string";
        QTest::newRow("no devices") << QByteArray(R"({"schema": "starbench.bench", "version": 1})")
                                    << "bench.json: devices: missing";
        QTest::newRow("devices not an object") << withDevices("[]") << "devices: must be an object, got an array";
        QTest::newRow("device missing")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim"}})")
            << "bench.json: devices.environment: missing (every device needs a backend)";
        QTest::newRow("unknown device")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"},
                              "camera": {"backend": "sim"}})")
            << "bench.json: devices.camera: unknown field (known devices:";
        QTest::newRow("device not an object")
            << withDevices(R"({"turntable": "sim"})") << "devices.turntable: must be an object, got a string";
        QTest::newRow("no backend") << withDevices(R"({"turntable": {}})") << "devices.turntable.backend: missing";
        QTest::newRow("unknown backend") << withDevices(R"({"turntable": {"backend": "foo"}})")
                                         << R"(bench.json: devices.turntable.backend: unknown backend "foo")";
        QTest::newRow("backend not a string") << withDevices(R"({"turntable": {"backend": 7}})")
                                              << "devices.turntable.backend: must be a string, got a number";
        QTest::newRow("settings on one sim device")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m"},
                              "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim", "profile": "ideal"},
                              "environment": {"backend": "sim"}})")
            << "devices.star_sensor.profile: unknown field (sim devices share one world";
        QTest::newRow("replay on the turntable") << withDevices(R"({"turntable": {"backend": "replay", "path": "x"}})")
                                                 << R"(devices.turntable.backend: "replay" serves only the star sensor)";
        QTest::newRow("modbus without address")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "register_map": "m"}})")
            << "devices.turntable.address: missing";
        QTest::newRow("modbus port as text")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "port": "502"}})")
            << "devices.turntable.port: must be a whole number, got a string";
        QTest::newRow("modbus port out of range")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "port": 70000}})")
            << "devices.turntable.port: 70000 is outside 1 .. 65535";
        QTest::newRow("fractional unit id")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "unit_id": 1.5}})")
            << "devices.turntable.unit_id: must be a whole number, got 1.5";
        QTest::newRow("modbus typo")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                              "unitid": 2}})")
            << "devices.turntable.unitid: unknown field (modbus-tcp takes";
        QTest::newRow("rtu device as a number")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": 1, "register_map": "m"}})")
            << "devices.turntable.device: must be a string, got a number";
        QTest::newRow("rtu given a port")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": "/dev/ttyS0", "register_map": "m",
                              "port": 502}})")
            << "devices.turntable.port: unknown field (modbus-rtu takes device,";
        QTest::newRow("rtu parity")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": "/dev/ttyS0", "register_map": "m",
                              "parity": "X"}})")
            << R"(devices.turntable.parity: must be N, E or O, got "X")";
        QTest::newRow("tuning key as text")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                              "retries": "3"}})")
            << "devices.turntable.retries: must be a whole number, got a string";
        // A Modbus turntable's bench limits, read as a register map's limits are.
        auto tableWithLimits = [](const char *limits) {
            const QByteArray devices = QByteArray(R"({"turntable": {"backend": "modbus-tcp", "address": "h",
                              "register_map": "m", "limits": )") + limits + "}}";
            return withDevices(devices.constData());
        };
        QTest::newRow("bench limits inside out")
            << tableWithLimits(R"({"rotation_min_deg": 10, "rotation_max_deg": -10, "tilt_min_deg": -5, "tilt_max_deg": 5})")
            << "bench.json: devices.turntable.limits.rotation_max_deg: must be above rotation_min_deg";
        QTest::newRow("bench limit missing")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max_deg": 10, "tilt_min_deg": -5})")
            << "bench.json: devices.turntable.limits.tilt_max_deg: missing";
        QTest::newRow("bench limit as text")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max_deg": 10, "tilt_min_deg": "-5", "tilt_max_deg": 5})")
            << "bench.json: devices.turntable.limits.tilt_min_deg: must be a finite number";
        QTest::newRow("bench limit typo")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max": 10, "tilt_min_deg": -5, "tilt_max_deg": 5})")
            << "bench.json: devices.turntable.limits.rotation_max: unknown key";
        QTest::newRow("bench limits not an object")
            << tableWithLimits("[-10, 10]") << "bench.json: devices.turntable.limits: must be a JSON object";
        QTest::newRow("bench limits on the star simulator")
            << withDevices(R"({"turntable": {"backend": "sim"},
                              "star_simulator": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                                                 "limits": {}}})")
            << "bench.json: devices.star_simulator.limits: only the turntable has soft limits";
        QTest::newRow("bench limits on a simulated turntable")
            << withDevices(R"({"turntable": {"backend": "sim", "limits": {}}})")
            << "bench.json: devices.turntable.limits: a simulated turntable's soft limits are its profile's";
        QTest::newRow("sim not an object") << withDevices(kAllSim, R"("sim": "default", )")
                                           << "bench.json: sim: must be an object, got a string";
        QTest::newRow("sim profile a number") << withDevices(kAllSim, R"("sim": {"profile": 3}, )")
                                              << "sim.profile: must be a string, got a number";
        QTest::newRow("negative seed") << withDevices(kAllSim, R"("sim": {"seed": -1}, )")
                                       << "sim.seed: -1 is outside";
        QTest::newRow("set not an array") << withDevices(kAllSim, R"("sim": {"set": "exposure_ms=5"}, )")
                                          << "sim.set: must be an array";
        QTest::newRow("set without =") << withDevices(kAllSim, R"("sim": {"set": ["exposure_ms"]}, )")
                                       << "sim.set[0]: expects key=value";
        QTest::newRow("set unknown key")
            << withDevices(kAllSim, R"("sim": {"set": ["exposure_ms=5", "detector.foo=1"]}, )")
            << "bench.json: sim.set[1]: unknown parameter detector.foo";
        QTest::newRow("unknown sim field") << withDevices(kAllSim, R"("sim": {"profiles": "x"}, )")
                                           << "sim.profiles: unknown field";
        QTest::newRow("unknown top field") << withDevices(kAllSim, R"("devcies": {}, )")
                                           << "bench.json: devcies: unknown field";
        QTest::newRow("description a number") << withDevices(kAllSim, R"("description": 5, )")
                                              << "description: must be a string, got a number";
        QTest::newRow("a key twice")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
    "star_sensor": {"backend": "replay", "backend": "sim"}, "environment": {"backend": "sim"}})")
            << R"(bench.json: duplicate key "backend" in "devices.star_sensor" (line 2))";
    }
    void malformedFilesNameTheField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, named);
        const QString error = QString::fromStdString(errorOf([&] { parseBenchConfig(json, "bench.json"); }));
        QVERIFY2(error.contains(named), qPrintable(error));
    }

    void shippedConfigurationBuildsTheSimulatedBench()
    {
        BenchChoice choice;
        choice.configuration = "sim";
        hal::Bench bench = makeBench(choice);
        QVERIFY(bench.turntable && bench.star_simulator && bench.star_sensor && bench.environment && bench.clock);
        QVERIFY2(bench.description.find("profile default (seed 1, virtual clock), configured by bench sim")
                     != std::string::npos,
                 bench.description.c_str());
        // One world: the sensor sees the star the simulator lights.
        bench.star_simulator->setStarOn(false);
        const hal::Frame dark = bench.star_sensor->captureWindow({1012, 1012, 24, 24});
        bench.star_simulator->setStarOn(true);
        const hal::Frame lit = bench.star_sensor->captureWindow({1012, 1012, 24, 24});
        QVERIFY(*std::max_element(lit.pixels.begin(), lit.pixels.end())
                > *std::max_element(dark.pixels.begin(), dark.pixels.end()) + 500);
    }

    void fileSetsTheWorldAndTheCommandLineWins()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        writeFile(dir, QStringLiteral("quiet.json"), R"({"profile": "quiet", "exposure_ms": 80})");
        const QString bench_file = writeFile(
            dir, QStringLiteral("bench.json"),
            withDevices(kAllSim, R"("sim": {"profile": "quiet.json", "seed": 5, "set": ["detector.read_noise_e=2"]}, )"));
        BenchChoice choice;
        choice.configuration = bench_file.toStdString();
        hal::Bench from_file = makeBench(choice);
        // The profile path is relative to the bench file.
        QVERIFY2(from_file.description.find("profile quiet (seed 5") != std::string::npos,
                 from_file.description.c_str());
        QCOMPARE(from_file.star_sensor->exposureMs(), 80.0);

        choice.seed = 9;
        choice.overrides = {"exposure_ms=20"};
        hal::Bench overridden = makeBench(choice);
        QVERIFY2(overridden.description.find("profile quiet (seed 9") != std::string::npos,
                 overridden.description.c_str());
        QCOMPARE(overridden.star_sensor->exposureMs(), 20.0);

        choice.profile = "ideal";
        choice.profile_explicit = true;
        choice.overrides.clear();
        hal::Bench other_profile = makeBench(choice);
        QVERIFY2(other_profile.description.find("profile ideal (seed 9") != std::string::npos,
                 other_profile.description.c_str());
        QCOMPARE(other_profile.star_sensor->exposureMs(), 100.0);
    }

    void badOverrideInTheFileIsNamedByItsIndex()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("b.json"),
                                       withDevices(kAllSim, R"("sim": {"set": ["seed=3", "exposure_ms=0"]}, )"));
        BenchChoice choice;
        choice.configuration = path.toStdString();
        const QString error = QString::fromStdString(errorOf([&] { makeBench(choice); }));
        QVERIFY2(error.contains(path + QStringLiteral(": sim.set[1]: exposure_ms = 0 is outside")), qPrintable(error));
    }

    void backendsNotInThisBuildAreRefusedNamingTheDevice()
    {
        QTemporaryDir dir;
        const QString path = writeFile(
            dir, QStringLiteral("lab.json"),
            withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                           "star_sensor": {"backend": "simd", "address": "127.0.0.1", "port": 1600},
                           "environment": {"backend": "sim"}})"));
        BenchChoice choice;
        choice.configuration = path.toStdString();
        QString error;
        try {
            makeBench(choice);
        } catch (const std::runtime_error &e) {  // unreachable: a runtime_error, as for a Modbus device
            error = QString::fromUtf8(e.what());
        }
        // A simd star sensor that is not there is named with the device and its address.
        QVERIFY2(error.contains(path + QStringLiteral(": devices.star_sensor: star sensor at 127.0.0.1:1600: cannot connect")),
                 qPrintable(error));
        // A replay directory that is not there is named with the device.
        const QString replay = writeFile(
            dir, QStringLiteral("replay.json"),
            withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                           "star_sensor": {"backend": "replay", "path": "no-such-frames"},
                           "environment": {"backend": "sim"}})"));
        choice.configuration = replay.toStdString();
        const QString replay_error = QString::fromStdString(errorOf([&] { makeBench(choice); }));
        QVERIFY2(replay_error.contains(replay + QStringLiteral(": devices.star_sensor: ")), qPrintable(replay_error));
        QVERIFY2(replay_error.contains(QStringLiteral("no-such-frames")), qPrintable(replay_error));
    }

    void unknownOrUnreadableConfigurationsAreNamed()
    {
        QVERIFY(QString::fromStdString(errorOf([] { loadBenchConfig(QStringLiteral("nope")); }))
                    .contains(QStringLiteral("unknown bench configuration \"nope\" (shipped: genicam-fake, sim")));
        QVERIFY(QString::fromStdString(errorOf([] { loadBenchConfig(QStringLiteral("/no/such/bench.json")); }))
                    .contains(QStringLiteral("cannot read bench configuration /no/such/bench.json: No such file")));
        QVERIFY(QString::fromStdString(errorOf([] { loadBenchConfig(QStringLiteral("/dev/zero")); }))
                    .contains(QStringLiteral("cannot read bench configuration /dev/zero: it is a character device")));
    }

    void withoutAConfigurationTheSimKindUsesTheProfileOverridesAndSeed()
    {
        BenchChoice choice;
        choice.profile = "ideal";
        choice.seed = 4;
        hal::Bench bench = makeBench(choice);
        QCOMPARE(QString::fromStdString(bench.description),
                 QStringLiteral("simulated bench, profile ideal (seed 4, virtual clock)"));
        choice.kind = "hardware";
        const QString error = QString::fromStdString(errorOf([&] { makeBench(choice); }));
        QVERIFY2(error.contains(QStringLiteral("unknown bench \"hardware\" (available: sim, or a bench configuration: "
                                               "shipped genicam-fake, sim, simd-telemetry, simd or the path of a JSON file)")),
                 qPrintable(error));
    }

    void kindNamingAConfigurationFileOpensIt()
    {
        QTemporaryDir dir;
        const QString path =
            writeFile(dir, QStringLiteral("b.json"), withDevices(kAllSim, R"("sim": {"profile": "ideal", "seed": 8}, )"));
        BenchChoice choice;
        choice.kind = path.toStdString();
        const hal::Bench bench = makeBench(choice);
        QVERIFY2(bench.description.find("profile ideal (seed 8, virtual clock), configured by " + path.toStdString())
                     != std::string::npos,
                 bench.description.c_str());
    }
};

QTEST_GUILESS_MAIN(BenchConfigTest)
#include "bench_config_test.moc"
