// The bench configuration file: the shipped one and a full one parse; every malformed
// file is refused naming the field; the composition root builds the simulated bench
// from it (command-line choices winning over the file) and refuses backends this build
// does not have, naming the device.
#include "app/backend_names.h"
#include "app/bench_config.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "core/json/json_error.h"
#include "core/plan/plan.h"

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
        QVERIFY2(bad_timeout.contains(QStringLiteral("bench.json: devices.star_sensor.timeout_ms: expected a whole number in 1 .. 600000 ms, got 0")),
                 qPrintable(bad_timeout));
    }

    void malformedFilesNameTheField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("named");
        QTest::newRow("bad JSON") << QByteArray("{ \"schema\": ") << "bench.json: expected JSON, got malformed JSON at offset";
        QTest::newRow("not an object") << QByteArray("[1]") << "bench.json: expected a JSON object at the top level, got an array";
        QTest::newRow("no schema") << QByteArray(R"({"version": 1, "devices": {}})") << R"(bench.json: schema: expected "starbench.bench" (a bench configuration starts with it), got nothing)";
        QTest::newRow("wrong schema")
            << QByteArray(R"({"schema": "starbench.profile", "version": 1, "devices": {}})")
            << R"(bench.json: schema: expected "starbench.bench", got a string "starbench.profile")";
        QTest::newRow("schema not a string") << QByteArray(R"({"schema": 1, "version": 1, "devices": {}})")
                                             << R"(bench.json: schema: expected "starbench.bench", got a number 1)";
        QTest::newRow("no version") << QByteArray(R"({"schema": "starbench.bench", "devices": {}})")
                                    << "bench.json: version: expected a whole number in 0 .. 1000000, got nothing";
        QTest::newRow("future version") << QByteArray(R"({"schema": "starbench.bench", "version": 2, "devices": {}})")
                                        << "bench.json: version: expected 1 (the version this build reads), got 2";
        QTest::newRow("version as text") << QByteArray(R"({"schema": "starbench.bench", "version": "1"})")
                                         << R"(bench.json: version: expected a whole number in 0 .. 1000000, got a string "1")";
        QTest::newRow("no devices") << QByteArray(R"({"schema": "starbench.bench", "version": 1})")
                                    << "bench.json: devices: expected an object (it names the backend of each device), got nothing";
        QTest::newRow("devices not an object") << withDevices("[]") << "bench.json: devices: expected an object (it names the backend of each device), got an array";
        QTest::newRow("device missing")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim"}})")
            << "bench.json: devices.environment: expected an object (every device needs a backend), got nothing";
        QTest::newRow("unknown device")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"},
                              "camera": {"backend": "sim"}})")
            << "bench.json: devices.camera: expected one of turntable, star_simulator, star_sensor, environment, got an unknown key";
        QTest::newRow("device not an object")
            << withDevices(R"({"turntable": "sim"})") << R"(bench.json: devices.turntable: expected an object (every device needs a backend), got a string "sim")";
        QTest::newRow("no backend") << withDevices(R"({"turntable": {}})") << "bench.json: devices.turntable.backend: expected a string, got nothing";
        QTest::newRow("unknown backend") << withDevices(R"({"turntable": {"backend": "foo"}})")
                                         << R"(bench.json: devices.turntable.backend: expected one of sim, modbus-tcp, modbus-rtu, simd, replay, camera, telemetry, genicam, got "foo")";
        QTest::newRow("backend not a string") << withDevices(R"({"turntable": {"backend": 7}})")
                                              << "bench.json: devices.turntable.backend: expected a string, got a number 7";
        QTest::newRow("settings on one sim device")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m"},
                              "star_simulator": {"backend": "sim"},
                              "star_sensor": {"backend": "sim", "profile": "ideal"},
                              "environment": {"backend": "sim"}})")
            << R"(bench.json: devices.star_sensor.profile: expected only "backend" (sim devices share one world: set it in the top-level "sim" section), got an unknown key)";
        QTest::newRow("replay on the turntable") << withDevices(R"({"turntable": {"backend": "replay", "path": "x"}})")
                                                 << R"(bench.json: devices.turntable.backend: expected a backend of the turntable ("replay" serves only the star sensor), got "replay")";
        QTest::newRow("modbus without address")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "register_map": "m"}})")
            << "bench.json: devices.turntable.address: expected a non-empty string, got nothing";
        QTest::newRow("modbus port as text")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "port": "502"}})")
            << R"(bench.json: devices.turntable.port: expected a whole number in 1 .. 65535, got a string "502")";
        QTest::newRow("modbus port out of range")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "port": 70000}})")
            << "bench.json: devices.turntable.port: expected a whole number in 1 .. 65535, got 70000";
        QTest::newRow("fractional unit id")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "unit_id": 1.5}})")
            << "bench.json: devices.turntable.unit_id: expected a whole number in 0 .. 255, got 1.5";
        QTest::newRow("modbus typo")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                              "unitid": 2}})")
            << "bench.json: devices.turntable.unitid: expected one of address, port, unit_id, register_map, the link's tuning keys and, for the turntable, limits (docs/MODBUS.md), got an unknown key";
        QTest::newRow("rtu device as a number")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": 1, "register_map": "m"}})")
            << "bench.json: devices.turntable.device: expected a non-empty string, got a number 1";
        QTest::newRow("rtu given a port")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": "/dev/ttyS0", "register_map": "m",
                              "port": 502}})")
            << "bench.json: devices.turntable.port: expected one of device, baud, parity, data_bits, stop_bits, unit_id, register_map,";
        QTest::newRow("rtu parity")
            << withDevices(R"({"turntable": {"backend": "modbus-rtu", "device": "/dev/ttyS0", "register_map": "m",
                              "parity": "X"}})")
            << R"(bench.json: devices.turntable.parity: expected one of N, E, O, got "X")";
        QTest::newRow("tuning key as text")
            << withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                              "retries": "3"}})")
            << R"(bench.json: devices.turntable.retries: expected a whole number in 0 .. 1000000000, got a string "3")";
        // A Modbus turntable's bench limits, read as a register map's limits are.
        auto tableWithLimits = [](const char *limits) {
            const QByteArray devices = QByteArray(R"({"turntable": {"backend": "modbus-tcp", "address": "h",
                              "register_map": "m", "limits": )") + limits + "}}";
            return withDevices(devices.constData());
        };
        QTest::newRow("bench limits inside out")
            << tableWithLimits(R"({"rotation_min_deg": 10, "rotation_max_deg": -10, "tilt_min_deg": -5, "tilt_max_deg": 5})")
            << "bench.json: devices.turntable.limits.rotation_max_deg: expected a number above rotation_min_deg (10 deg), got -10";
        QTest::newRow("bench limit missing")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max_deg": 10, "tilt_min_deg": -5})")
            << "bench.json: devices.turntable.limits.tilt_max_deg: expected a number in deg, got nothing";
        QTest::newRow("bench limit as text")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max_deg": 10, "tilt_min_deg": "-5", "tilt_max_deg": 5})")
            << R"(bench.json: devices.turntable.limits.tilt_min_deg: expected a number in deg, got a string "-5")";
        QTest::newRow("bench limit typo")
            << tableWithLimits(R"({"rotation_min_deg": -10, "rotation_max": 10, "tilt_min_deg": -5, "tilt_max_deg": 5})")
            << "bench.json: devices.turntable.limits.rotation_max: expected one of rotation_min_deg, rotation_max_deg, tilt_min_deg, tilt_max_deg, description, got an unknown key";
        QTest::newRow("bench limits not an object")
            << tableWithLimits("[-10, 10]") << "bench.json: devices.turntable.limits: expected an object, got an array";
        QTest::newRow("bench limits on the star simulator")
            << withDevices(R"({"turntable": {"backend": "sim"},
                              "star_simulator": {"backend": "modbus-tcp", "address": "h", "register_map": "m",
                                                 "limits": {}}})")
            << "bench.json: devices.star_simulator.limits: expected no limits (only the turntable has soft limits), got limits";
        QTest::newRow("bench limits on a simulated turntable")
            << withDevices(R"({"turntable": {"backend": "sim", "limits": {}}})")
            << "bench.json: devices.turntable.limits: expected no limits here (a simulated turntable's soft limits are its profile's";
        QTest::newRow("sim not an object") << withDevices(kAllSim, R"("sim": "default", )")
                                           << R"(bench.json: sim: expected an object, got a string "default")";
        QTest::newRow("sim profile a number") << withDevices(kAllSim, R"("sim": {"profile": 3}, )")
                                              << "bench.json: sim.profile: expected a non-empty string, got a number 3";
        QTest::newRow("negative seed") << withDevices(kAllSim, R"("sim": {"seed": -1}, )")
                                       << "bench.json: sim.seed: expected a whole number in 0 .. 9007199254740992, got -1";
        QTest::newRow("set not an array") << withDevices(kAllSim, R"("sim": {"set": "exposure_ms=5"}, )")
                                          << R"(bench.json: sim.set: expected an array, got a string "exposure_ms=5")";
        QTest::newRow("set without =") << withDevices(kAllSim, R"("sim": {"set": ["exposure_ms"]}, )")
                                       << R"(bench.json: sim.set[0]: expected a "key=value" string, got "exposure_ms")";
        QTest::newRow("set unknown key")
            << withDevices(kAllSim, R"("sim": {"set": ["exposure_ms=5", "detector.foo=1"]}, )")
            << "bench.json: sim.set[1]: expected a parameter of the profile (`starbench profile show default` lists them all), got an unknown parameter detector.foo";
        QTest::newRow("unknown sim field") << withDevices(kAllSim, R"("sim": {"profiles": "x"}, )")
                                           << "bench.json: sim.profiles: expected one of profile, seed, set, got an unknown key";
        QTest::newRow("unknown top field") << withDevices(kAllSim, R"("devcies": {}, )")
                                           << "bench.json: devcies: expected one of schema, version, description, device_test, star_magnitude_range, sim, devices, got an unknown key";
        QTest::newRow("description a number") << withDevices(kAllSim, R"("description": 5, )")
                                              << "bench.json: description: expected a string, got a number 5";
        QTest::newRow("a key twice")
            << withDevices(R"({"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
    "star_sensor": {"backend": "replay", "backend": "sim"}, "environment": {"backend": "sim"}})")
            << R"(bench.json: devices.star_sensor.backend: expected each key once, got a second "backend" (line 2))";
    }
    void malformedFilesNameTheField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, named);
        const QString error = QString::fromStdString(errorOf([&] { parseBenchConfig(json, "bench.json"); }));
        QVERIFY2(error.contains(named), qPrintable(error));
    }

    // The one error shape, taken apart: the file, the key path, what was expected, what was there.
    void anErrorNamesTheFileKeyPathExpectedAndGot()
    {
        try {
            parseBenchConfig(withDevices(R"({"turntable": {"backend": "modbus-tcp", "address": "h", "port": true}})"),
                             "lab-bench.json");
            QFAIL("a port of true was accepted");
        } catch (const json::JsonFieldError &e) {
            QCOMPARE(QString::fromStdString(e.source()), QStringLiteral("lab-bench.json"));
            QCOMPARE(QString::fromStdString(e.path()), QStringLiteral("devices.turntable.port"));
            QCOMPARE(QString::fromStdString(e.expected()), QStringLiteral("a whole number in 1 .. 65535"));
            QCOMPARE(QString::fromStdString(e.got()), QStringLiteral("true"));
        }
    }

    // Every backend's name reads back as that backend; the variant and the table agree.
    void everyBackendNameRoundTrips()
    {
        for (BackendKind kind : kBackendNames.values()) {
            const std::string name(kBackendNames.name(kind));
            QCOMPARE(kBackendNames.find(name), std::optional<BackendKind>(kind));
        }
        QCOMPARE(backendName(DeviceBackend{SimBackend{}}), std::string_view("sim"));
        QCOMPARE(backendName(DeviceBackend{GenicamBackend{}}), std::string_view("genicam"));
        QCOMPARE(backendName(DeviceBackend{TelemetryBackend{}}), std::string_view("telemetry"));
        QVERIFY(!kBackendNames.find("modbus").has_value());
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

    // The bench file's star_magnitude_range is the plan's range over the simulator's own,
    // and the plan says which it used.
    void theBenchFilesMagnitudeRangeOverridesTheStarSimulators()
    {
        QTemporaryDir dir;
        BenchChoice choice;
        choice.configuration = writeFile(dir, QStringLiteral("plain.json"), withDevices(kAllSim)).toStdString();
        hal::Bench plain = makeBench(choice);
        PlanInstrument own = planInstrumentOf(plain);
        QCOMPARE(own.star_magnitude_min, std::optional<double>(-2.0));
        QCOMPARE(own.star_magnitude_max, std::optional<double>(12.0));
        QCOMPARE(own.star_magnitude_range_source, std::string("the star simulator"));

        choice.configuration =
            writeFile(dir, QStringLiteral("stated.json"),
                      withDevices(kAllSim, R"("star_magnitude_range": {"brightest": 1, "faintest": 9}, )"))
                .toStdString();
        hal::Bench stated = makeBench(choice);
        const PlanInstrument file = planInstrumentOf(stated);
        QCOMPARE(file.star_magnitude_min, std::optional<double>(1.0));
        QCOMPARE(file.star_magnitude_max, std::optional<double>(9.0));
        QCOMPARE(file.star_magnitude_range_source, std::string("the bench file"));
        PlanParameters ladder;
        ladder.procedure = Procedure::Sensitivity;
        const DryRunReport report = dryRun(buildPlan(ladder, file));  // 2 .. 8: inside
        QVERIFY(report.ok);
        ladder.sensitivity.magnitude_max = 9.5;
        const DryRunReport beyond = dryRun(buildPlan(ladder, file));
        QVERIFY(!beyond.ok);
        QVERIFY2(QString::fromStdString(beyond.problems.front().message)
                     .endsWith(QStringLiteral("is fainter than the star simulator's faintest, 9 (stated by the bench file)")),
                 beyond.problems.front().message.c_str());

        const QString error = QString::fromStdString(errorOf([&] {
            parseBenchConfig(withDevices(kAllSim, R"("star_magnitude_range": {"brightest": 9, "faintest": 1}, )"),
                             "bench.json");
        }));
        QCOMPARE(error, QStringLiteral("bench.json: star_magnitude_range.faintest: expected a magnitude above "
                                       "brightest 9 (fainter is larger), got 1"));
    }

    void badOverrideInTheFileIsNamedByItsIndex()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("b.json"),
                                       withDevices(kAllSim, R"("sim": {"set": ["seed=3", "exposure_ms=0"]}, )"));
        BenchChoice choice;
        choice.configuration = path.toStdString();
        const QString error = QString::fromStdString(errorOf([&] { makeBench(choice); }));
        QVERIFY2(error.contains(path + QStringLiteral(": sim.set[1]: expected exposure_ms to be a number in 0.001 .. 10000, got 0")), qPrintable(error));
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
