// Runs the real starbench executable on a bench whose turntable, star simulator and
// environment monitor are served over Modbus TCP by a starbench-simd process the test
// starts on a free port; the star sensor stays simulated locally, or is simd's own over
// the star-sensor protocol.
#include "../support/starbench_process.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

// A starbench-simd on a free port, stopped when destroyed.
class Simd {
public:
    explicit Simd(const QStringList &extra_args = {})
    {
        process_.setProcessChannelMode(QProcess::MergedChannels);
        process_.start(QStringLiteral(STARBENCH_SIMD_EXECUTABLE),
                       QStringList{QStringLiteral("--port"), QStringLiteral("0")} + extra_args);
        const QRegularExpression serving(QStringLiteral("serving modbus-tcp on [0-9.]+:([0-9]+)\n"));
        QDeadlineTimer deadline(5000);
        while (!deadline.hasExpired()) {
            process_.waitForReadyRead(100);
            output_ += QString::fromUtf8(process_.readAll());
            const QRegularExpressionMatch m = serving.match(output_);
            if (m.hasMatch()) {
                port_ = m.captured(1).toInt();
                return;
            }
            if (process_.state() == QProcess::NotRunning)
                break;
        }
    }
    ~Simd() { stop(); }
    Simd(const Simd &) = delete;
    Simd &operator=(const Simd &) = delete;

    int port() const { return port_; } // 0 when it did not start serving
    const QString &output() const { return output_; }
    void stop()
    {
        if (process_.state() == QProcess::NotRunning)
            return;
        process_.terminate();
        if (!process_.waitForFinished(5000)) {
            process_.kill();
            process_.waitForFinished(5000);
        }
    }

private:
    QProcess process_;
    QString output_;
    int port_ = 0;
};

using Result = starbench::testing_support::StarbenchOutcome;
using starbench::testing_support::runStarbench;

QJsonObject modbusEntry(int port, int unit_id, const QString &register_map)
{
    return {{QStringLiteral("backend"), QStringLiteral("modbus-tcp")},
            {QStringLiteral("address"), QStringLiteral("127.0.0.1")},
            {QStringLiteral("port"), port},
            {QStringLiteral("unit_id"), unit_id},
            {QStringLiteral("register_map"), register_map},
            {QStringLiteral("response_timeout_ms"), 500}};
}

// The simd bench on `port`, with the star sensor simulated locally, written to `dir`;
// returns its path. Its sensor does not see the remote table: a device test.
// `turntable_limits`, when given, are the bench's own soft limits for the table.
QString writeBench(const QTemporaryDir &dir, int port,
                   const QString &turntable_map = QStringLiteral("turntable-sim"), bool device_test = true,
                   const QJsonObject &turntable_limits = {})
{
    QJsonObject turntable = modbusEntry(port, 1, turntable_map);
    if (!turntable_limits.isEmpty())
        turntable.insert(QStringLiteral("limits"), turntable_limits);
    const QJsonObject devices{
        {QStringLiteral("turntable"), turntable},
        {QStringLiteral("star_simulator"), modbusEntry(port, 2, QStringLiteral("star-simulator-sim"))},
        {QStringLiteral("star_sensor"), QJsonObject{{QStringLiteral("backend"), QStringLiteral("sim")}}},
        {QStringLiteral("environment"), modbusEntry(port, 3, QStringLiteral("environment-sim"))}};
    QJsonObject bench{{QStringLiteral("schema"), QStringLiteral("starbench.bench")},
                      {QStringLiteral("version"), 1},
                      {QStringLiteral("devices"), devices}};
    if (device_test)
        bench.insert(QStringLiteral("device_test"), true);
    const QString path = dir.filePath(QStringLiteral("modbus-bench.json"));
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(bench).toJson());
    return path;
}

// An instrument on the serial line `device` (Modbus RTU).
QJsonObject serialEntry(const QString &device, int unit_id, const QString &register_map)
{
    return {{QStringLiteral("backend"), QStringLiteral("modbus-rtu")},
            {QStringLiteral("device"), device},
            {QStringLiteral("unit_id"), unit_id},
            {QStringLiteral("register_map"), register_map},
            {QStringLiteral("response_timeout_ms"), 500}};
}

// The whole bench on the simd: its three Modbus instruments (over TCP on `port`, or over
// RTU on the serial lines simd linked in `serial_dir`) and its star sensor, served on
// `sensor_port` over the star-sensor protocol; written to `dir`, returns its path.
QString writeWholeSimdBench(const QTemporaryDir &dir, int port, int sensor_port, const QString &serial_dir = {})
{
    auto instrument = [&](const QString &line, int unit_id, const QString &map) {
        return serial_dir.isEmpty() ? modbusEntry(port, unit_id, map)
                                    : serialEntry(serial_dir + QLatin1Char('/') + line, unit_id, map);
    };
    const QJsonObject devices{
        {QStringLiteral("turntable"), instrument(QStringLiteral("turntable"), 1, QStringLiteral("turntable-sim"))},
        {QStringLiteral("star_simulator"),
         instrument(QStringLiteral("star-simulator"), 2, QStringLiteral("star-simulator-sim"))},
        {QStringLiteral("star_sensor"), QJsonObject{{QStringLiteral("backend"), QStringLiteral("simd")},
                                                    {QStringLiteral("host"), QStringLiteral("127.0.0.1")},
                                                    {QStringLiteral("port"), sensor_port},
                                                    {QStringLiteral("timeout_ms"), 5000}}},
        {QStringLiteral("environment"), instrument(QStringLiteral("environment"), 3, QStringLiteral("environment-sim"))}};
    const QJsonObject bench{{QStringLiteral("schema"), QStringLiteral("starbench.bench")},
                            {QStringLiteral("version"), 1},
                            {QStringLiteral("devices"), devices}};
    const QString path = dir.filePath(QStringLiteral("simd-bench.json"));
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(bench).toJson());
    return path;
}

QStringList planArgs(const QString &bench_path)
{
    return {QStringLiteral("plan"),      QStringLiteral("te-single"), QStringLiteral("--bench"), bench_path,
            QStringLiteral("--dry-run"), QStringLiteral("--json")};
}

} // namespace

class BenchModbusE2eTest : public QObject {
    Q_OBJECT

private slots:
    void planDryRunPassesOnTheModbusBench()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const Result r = runStarbench(planArgs(writeBench(dir, simd.port())));
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out));
        const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(report.value(QStringLiteral("schema")).toString(), QStringLiteral("starbench.dry-run"));
        QVERIFY(report.value(QStringLiteral("ok")).toBool());
        QCOMPARE(report.value(QStringLiteral("problems")).toArray().size(), 0);
        QVERIFY(report.value(QStringLiteral("captures")).toInt() > 0);
    }

    // A locally simulated sensor does not see the remote table: unless the bench says it is
    // a device test, the dry run refuses the plan, naming why, and nothing runs.
    void aSensorThatDoesNotSeeTheRemoteTableIsRefusedAtTheDryRun()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const QString bench = writeBench(dir, simd.port(), QStringLiteral("turntable-sim"), false);
        const Result plan = runStarbench(planArgs(bench));
        QCOMPARE(plan.exit_code, 3);
        QVERIFY2(plan.out.contains(QStringLiteral("does not see the remote turntable")), qPrintable(plan.out));
        QVERIFY2(plan.out.contains(QStringLiteral("device_test")), qPrintable(plan.out));
        const QString session = dir.filePath(QStringLiteral("never.starbench"));
        const Result run = runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--bench"), bench,
                                         QStringLiteral("--param"), QStringLiteral("te_single.positions=2"),
                                         QStringLiteral("--out"), session});
        QCOMPARE(run.exit_code, 3);
        QVERIFY2(run.err.contains(QStringLiteral("does not see the remote turntable")), qPrintable(run.err));
        QVERIFY(!QFile::exists(session));
    }

    // The limits come from the remote turntable: a simd with a narrow rotation range
    // rejects the plan that the default profile's +-30 deg accepts.
    void planLimitsAreReadFromTheModbusTurntable()
    {
        Simd simd({QStringLiteral("--set"), QStringLiteral("turntable.limits.rotation_min_deg=-5"),
                   QStringLiteral("--set"), QStringLiteral("turntable.limits.rotation_max_deg=5")});
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const Result r = runStarbench(planArgs(writeBench(dir, simd.port())));
        QVERIFY2(r.exit_code == 3, qPrintable(r.err + r.out));
        const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(!report.value(QStringLiteral("ok")).toBool());
        const QJsonArray problems = report.value(QStringLiteral("problems")).toArray();
        QVERIFY(!problems.isEmpty());
        const QString first = problems.first().toObject().value(QStringLiteral("message")).toString();
        QVERIFY2(first.contains(QStringLiteral("limit -5 deg")) ||
                     first.contains(QStringLiteral("limit 5 deg")),
                 qPrintable(first));
    }

    // The bench file's own limits (the travel its cabling allows), inside simd's +-30 deg:
    // the dry run rejects the plan the device alone accepts, and nothing runs; a bench
    // limit beyond the device's is refused when the bench is opened, naming the field.
    void benchFileLimitsNarrowTheTurntablesAndMayNotWidenThem()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        QJsonObject limits{{QStringLiteral("rotation_min_deg"), -5}, {QStringLiteral("rotation_max_deg"), 5},
                           {QStringLiteral("tilt_min_deg"), -5}, {QStringLiteral("tilt_max_deg"), 5}};
        const QString narrow = writeBench(dir, simd.port(), QStringLiteral("turntable-sim"), true, limits);
        const Result plan = runStarbench(planArgs(narrow));
        QVERIFY2(plan.exit_code == 3, qPrintable(plan.err + plan.out));
        const QJsonArray problems = QJsonDocument::fromJson(plan.out.toUtf8()).object().value(QStringLiteral("problems")).toArray();
        QVERIFY(!problems.isEmpty());
        const QString first = problems.first().toObject().value(QStringLiteral("message")).toString();
        QVERIFY2(first.contains(QStringLiteral("limit -5 deg")) || first.contains(QStringLiteral("limit 5 deg")),
                 qPrintable(first));
        const QString session = dir.filePath(QStringLiteral("never.starbench"));
        const Result run = runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--bench"), narrow,
                                         QStringLiteral("--param"), QStringLiteral("te_single.positions=2"),
                                         QStringLiteral("--out"), session});
        QVERIFY2(run.exit_code == 3, qPrintable(run.err + run.out));
        QVERIFY(!QFile::exists(session));

        limits.insert(QStringLiteral("rotation_max_deg"), 200);
        const Result wide = runStarbench(planArgs(writeBench(dir, simd.port(), QStringLiteral("turntable-sim"), true, limits)));
        QCOMPARE(wide.exit_code, 2);
        QVERIFY2(wide.err.contains(QStringLiteral("modbus-bench.json: devices.turntable.limits.rotation_max_deg: expected a "
                                                  "number at most 30 deg, the device's soft limit")) && wide.err.contains(QStringLiteral("got 200 deg")),
                 qPrintable(wide.err));
    }

    void aBenchWhoseSimdIsNotRunningIsRefusedNamingTheDevice()
    {
        int port = 0;
        {
            Simd simd; // a port that was free a moment ago, closed again
            QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
            port = simd.port();
        }
        QTemporaryDir dir;
        const Result r = runStarbench(planArgs(writeBench(dir, port)));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("devices.turntable")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("connect")) || r.err.contains(QStringLiteral("refused")),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("127.0.0.1:%1").arg(port)), qPrintable(r.err));
    }

    // With the star sensor on the same simd the run measures the remote table: a small
    // te-single runs on the wall clock, closes its session and the session verifies.
    void aTeSingleRunOnTheWholeSimdBenchFinishesAndVerifies_data()
    {
        QTest::addColumn<bool>("serial");
        QTest::newRow("modbus-tcp") << false;
        QTest::newRow("modbus-rtu") << true;  // each instrument on its own serial line
    }

    void aTeSingleRunOnTheWholeSimdBenchFinishesAndVerifies()
    {
        QFETCH(bool, serial);
        QTemporaryDir dir;
        const QString serial_dir = serial ? dir.filePath(QStringLiteral("lines")) : QString();
        if (serial)
            QVERIFY(QDir().mkpath(serial_dir));
        Simd simd(serial ? QStringList{QStringLiteral("--sensor-port"), QStringLiteral("0"), QStringLiteral("--rtu-links"),
                                       serial_dir}
                         : QStringList{QStringLiteral("--sensor-port"), QStringLiteral("0")});
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("serving star-sensor on [0-9.]+:([0-9]+)\n")).match(simd.output());
        QVERIFY2(m.hasMatch(), qPrintable(simd.output()));
        const QString session = dir.filePath(QStringLiteral("remote.starbench"));
        const Result r = runStarbench(
            {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--bench"),
             writeWholeSimdBench(dir, simd.port(), m.captured(1).toInt(), serial_dir), QStringLiteral("--param"),
             QStringLiteral("te_single.positions=3"), QStringLiteral("--param"), QStringLiteral("te_single.captures=3"),
             QStringLiteral("--param"), QStringLiteral("te_single.field_fraction=0.2"), QStringLiteral("--out"), session});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("TE single star")), qPrintable(r.out));
        const Result v = runStarbench({QStringLiteral("verify"), session});
        QVERIFY2(v.exit_code == 0, qPrintable(v.err + v.out));
        // The session's equipment names the transport the instruments were reached over
        // (SQLite keeps text as it is, so the file's bytes show it).
        QFile stored(session);
        QVERIFY(stored.open(QIODevice::ReadOnly));
        const QByteArray bytes = stored.readAll();
        QVERIFY(bytes.contains(serial ? "modbus-rtu " : "modbus-tcp 127.0.0.1:"));
        QVERIFY(!bytes.contains(serial ? "modbus-tcp 127.0.0.1:" : "modbus-rtu "));
    }

    void anUnknownRegisterMapIsRefusedNamingTheField()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const Result r = runStarbench(planArgs(writeBench(dir, simd.port(), QStringLiteral("no-such-map"))));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("devices.turntable.register_map")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("no-such-map")), qPrintable(r.err));
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    }
};

QTEST_GUILESS_MAIN(BenchModbusE2eTest)
#include "bench_modbus_e2e_test.moc"
