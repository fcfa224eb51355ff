// The static TE end to end with the star sensor on telemetry: a starbench-simd sends its
// sensor's attitude and centroids as simd-attitude frames over UDP and over a
// pseudo-terminal, starbench runs te-static on the bench that reads them, and the figures
// agree with those of the plain simd bench (the same world over the star-sensor protocol).
// A description without a star block gives no centroids: a star procedure is refused.
#include "../support/free_port.h"
#include "simd_bench.h"

#include <QJsonArray>
#include <QTest>

namespace {

using starbench::testing_support::freeUdpPort;
using starbench::testing_support::SimdBench;

constexpr double kDurationS = 8.0;

struct Figures {
    int samples = -1;  // valid attitudes the static TE used
    double te[3] = {};
    double lower[3] = {};
    double upper[3] = {};
    QString output;
};

// `starbench run te-static` on the bench, then its analysis: the attitudes the static TE
// used and each axis's 3-sigma figure with its interval.
Figures runStatic(const QString &bench, const QTemporaryDir &dir, const QString &name)
{
    Figures f;
    const QString session = dir.filePath(name + QStringLiteral(".starbench"));
    const auto starbench = [](const QStringList &args, QString &output) {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(STARBENCH_EXECUTABLE), args);
        p.waitForFinished(120000);
        output += QString::fromUtf8(p.readAll());
        return p.exitCode();
    };
    const QString duration = QString::number(kDurationS);
    if (starbench({QStringLiteral("run"), QStringLiteral("te-static"), QStringLiteral("--param"),
                   QStringLiteral("te_static.duration_s=") + duration, QStringLiteral("--param"),
                   QStringLiteral("te_static.chunk_s=") + duration, QStringLiteral("--bench"), bench,
                   QStringLiteral("--out"), session},
                  f.output)
        != 0)
        return f;
    QString json;
    if (starbench({QStringLiteral("analyze"), session, QStringLiteral("--json")}, json) != 0) {
        f.output += json;
        return f;
    }
    const QJsonObject result = QJsonDocument::fromJson(json.toUtf8()).object();
    f.samples = result[QStringLiteral("details")].toObject()[QStringLiteral("te_static")].toObject()[QStringLiteral("samples")].toInt();
    const char *axes[] = {"te_static.x", "te_static.y", "te_static.z"};
    for (const QJsonValue &v : result[QStringLiteral("figures")].toArray()) {
        const QJsonObject figure = v.toObject();
        for (int i = 0; i < 3; ++i)
            if (figure[QStringLiteral("quantity")].toString() == QLatin1String(axes[i])) {
                f.te[i] = figure[QStringLiteral("value_arcsec")].toDouble();
                f.lower[i] = figure[QStringLiteral("interval_arcsec")].toObject()[QStringLiteral("lower")].toDouble();
                f.upper[i] = figure[QStringLiteral("interval_arcsec")].toObject()[QStringLiteral("upper")].toDouble();
            }
    }
    return f;
}

QString writeBench(const QTemporaryDir &dir, const QString &plain_path, const QString &name, const QJsonObject &sensor)
{
    QFile plain(plain_path);
    plain.open(QIODevice::ReadOnly);
    QJsonObject top = QJsonDocument::fromJson(plain.readAll()).object();
    QJsonObject devices = top[QStringLiteral("devices")].toObject();
    devices[QStringLiteral("star_sensor")] = sensor;
    top[QStringLiteral("devices")] = devices;
    const QString path = dir.filePath(name + QStringLiteral(".json"));
    QFile file(path);
    file.open(QIODevice::WriteOnly);
    file.write(QJsonDocument(top).toJson());
    return path;
}

} // namespace

class TelemetryE2eTest : public QObject {
    Q_OBJECT
private slots:
    void staticTeOnTelemetryAgreesWithThePlainSimdBench()
    {
        const int udp_port = freeUdpPort();
        SimdBench simd(0, 0, {QStringLiteral("--telemetry-pty"), QStringLiteral("--telemetry-udp"),
                              QStringLiteral("127.0.0.1:%1").arg(udp_port)});
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        const QRegularExpression pty(QStringLiteral("serving telemetry simd-attitude on (/dev/pts/[0-9]+)\n"));
        const auto m = pty.match(simd.output());
        QVERIFY2(m.hasMatch(), qPrintable(simd.output()));
        QVERIFY(simd.output().contains(QStringLiteral("serving telemetry simd-attitude to udp 127.0.0.1:%1").arg(udp_port)));
        QTemporaryDir dir;
        const QString plain = starbench::testing_support::writeSimdBench(dir, simd);
        const QString over_udp = writeBench(
            dir, plain, QStringLiteral("udp"),
            QJsonObject{{QStringLiteral("backend"), QStringLiteral("telemetry")},
                        {QStringLiteral("description"), QStringLiteral("simd-attitude")},
                        {QStringLiteral("transport"), QJsonObject{{QStringLiteral("kind"), QStringLiteral("udp")},
                                                                  {QStringLiteral("bind"), QStringLiteral("127.0.0.1")},
                                                                  {QStringLiteral("port"), udp_port}}}});
        const QString over_pty = writeBench(
            dir, plain, QStringLiteral("pty"),
            QJsonObject{{QStringLiteral("backend"), QStringLiteral("telemetry")},
                        {QStringLiteral("description"), QStringLiteral("simd-attitude")},
                        {QStringLiteral("transport"), QJsonObject{{QStringLiteral("kind"), QStringLiteral("serial")},
                                                                  {QStringLiteral("device"), m.captured(1)},
                                                                  {QStringLiteral("baud"), 921600}}}});
        const Figures reference = runStatic(plain, dir, QStringLiteral("plain"));
        const Figures udp = runStatic(over_udp, dir, QStringLiteral("over-udp"));
        const Figures serial = runStatic(over_pty, dir, QStringLiteral("over-pty"));
        const int expected = static_cast<int>(kDurationS * 5);
        for (const Figures *f : {&reference, &udp, &serial}) {
            QVERIFY2(f->samples == expected, qPrintable(f->output));  // none invalid, none lost
        }
        QVERIFY(udp.output.contains(QStringLiteral("star_sensor telemetry simd-attitude on udp 127.0.0.1")));
        QVERIFY(serial.output.contains(QStringLiteral("star_sensor telemetry simd-attitude on serial /dev/pts/")));
        // Agreement: each run's 95 % interval widened to about 99.7 % (x1.5 about its
        // estimate) overlaps the plain run's, on every axis. A decoding that lost precision
        // or mixed axes would move X and Y (about 0.5") by far more.
        for (const Figures *f : {&udp, &serial})
            for (int i = 0; i < 3; ++i) {
                const double lo = f->te[i] - 1.5 * (f->te[i] - f->lower[i]);
                const double hi = f->te[i] + 1.5 * (f->upper[i] - f->te[i]);
                const double ref_lo = reference.te[i] - 1.5 * (reference.te[i] - reference.lower[i]);
                const double ref_hi = reference.te[i] + 1.5 * (reference.upper[i] - reference.te[i]);
                QVERIFY2(lo <= ref_hi && ref_lo <= hi,
                         qPrintable(QStringLiteral("axis %1: telemetry %2 [%3, %4], plain %5 [%6, %7]")
                                        .arg(i)
                                        .arg(f->te[i])
                                        .arg(f->lower[i])
                                        .arg(f->upper[i])
                                        .arg(reference.te[i])
                                        .arg(reference.lower[i])
                                        .arg(reference.upper[i])));
            }
        qInfo("te-static %g s, TE 3s X/Y/Z (\"): plain %.4f %.4f %.4f, udp %.4f %.4f %.4f, pty %.4f %.4f %.4f", kDurationS,
              reference.te[0], reference.te[1], reference.te[2], udp.te[0], udp.te[1], udp.te[2], serial.te[0], serial.te[1],
              serial.te[2]);
    }

    void aStarProcedureIsRefusedByTheDryRunForASensorWithoutPixelsOrCentroids()
    {
        const int udp_port = freeUdpPort();
        SimdBench simd(0, 0, {QStringLiteral("--telemetry-udp"), QStringLiteral("127.0.0.1:%1").arg(udp_port)});
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        // simd-attitude read without its star block: attitudes only.
        QFile shipped(QStringLiteral(STARBENCH_TELEMETRY_DESCRIPTIONS_DIR "/simd-attitude.json"));
        QVERIFY(shipped.open(QIODevice::ReadOnly));
        QJsonObject description = QJsonDocument::fromJson(shipped.readAll()).object();
        QVERIFY(description.contains(QStringLiteral("stars")));
        description.remove(QStringLiteral("stars"));
        const QString description_path = dir.filePath(QStringLiteral("attitude-only.json"));
        QFile written(description_path);
        QVERIFY(written.open(QIODevice::WriteOnly));
        written.write(QJsonDocument(description).toJson());
        written.close();
        const QString plain = starbench::testing_support::writeSimdBench(dir, simd);
        const QString bench = writeBench(
            dir, plain, QStringLiteral("udp"),
            QJsonObject{{QStringLiteral("backend"), QStringLiteral("telemetry")},
                        {QStringLiteral("description"), description_path},
                        {QStringLiteral("transport"), QJsonObject{{QStringLiteral("kind"), QStringLiteral("udp")},
                                                                  {QStringLiteral("bind"), QStringLiteral("127.0.0.1")},
                                                                  {QStringLiteral("port"), udp_port}}}});
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        p.start(QStringLiteral(STARBENCH_EXECUTABLE),
                {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                 QStringLiteral("te_single.positions=1"), QStringLiteral("--param"), QStringLiteral("te_single.captures=2"),
                 QStringLiteral("--bench"), bench, QStringLiteral("--out"), dir.filePath(QStringLiteral("s.starbench"))});
        QVERIFY(p.waitForFinished(60000));
        const QString text = QString::fromUtf8(p.readAll());
        QCOMPARE(p.exitCode(), 3);  // rejected by the dry run: nothing moved
        QVERIFY2(text.contains(QStringLiteral("a star step needs centroids, and the star sensor sends no pixels and "
                                              "reports no star centroids")),
                 qPrintable(text));
    }
};

QTEST_GUILESS_MAIN(TelemetryE2eTest)
#include "telemetry_e2e_test.moc"
