// The whole acceptance campaign end to end with the star sensor heard only through its
// telemetry: a starbench-simd sends its sensor's attitude and star centroids as
// simd-attitude frames over UDP and over a pseudo-terminal; `starbench run acceptance`
// runs te-static on the attitudes and te-single, HSFE and LSFE on the centroids the sensor
// reports. Every figure of every part agrees with the plain simd bench (the same world
// over the star-sensor protocol, centroided from pixels, the same plan seed) within the
// statistical intervals both results report.
#include "../support/free_port.h"
#include "../support/starbench_process.h"
#include "simd_bench.h"

#include <QJsonArray>
#include <QTest>

#include <map>

namespace {

using starbench::testing_support::freeUdpPort;
using starbench::testing_support::SimdBench;

struct Figure {
    double value = 0.0;
    bool has_interval = false;
    double lower = 0.0;
    double upper = 0.0;
};

struct Campaign {
    int exit_code = -1;
    QString output;
    std::map<QString, Figure> figures;  // by quantity
};

// A short acceptance: every part, a few hundred captures.
Campaign runAcceptance(const QString &bench, const QTemporaryDir &dir, const QString &name)
{
    Campaign c;
    const QString session = dir.filePath(name + QStringLiteral(".starbench"));
    QStringList args{QStringLiteral("run"), QStringLiteral("acceptance"), QStringLiteral("--seed"), QStringLiteral("4"),
                     QStringLiteral("--bench"), bench, QStringLiteral("--out"), session};
    // te-static at 2 Hz: an output late by up to about 0.35 s (a loaded machine's simd) still
    // comes on the stream's schedule, so the series stays uniform on either bench.
    for (const char *param : {"te_static.duration_s=12", "te_static.chunk_s=12", "te_static.rate_hz=2",
                              "te_single.positions=4",
                              "te_single.captures=10", "hsfe.steps_per_route=4", "hsfe.captures_per_step=3",
                              "lsfe.positions=30", "lsfe.captures=3"})
        args << QStringLiteral("--param") << QString::fromLatin1(param);
    const auto run = starbench::testing_support::runStarbench(args, 400000);
    c.exit_code = run.exit_code;
    c.output = run.out + run.err;
    const auto analysis =
        starbench::testing_support::runStarbench({QStringLiteral("analyze"), session, QStringLiteral("--json")});
    const QJsonObject result = QJsonDocument::fromJson(analysis.out.toUtf8()).object();
    for (const QJsonValue &v : result[QStringLiteral("figures")].toArray()) {
        const QJsonObject f = v.toObject();
        Figure figure;
        figure.value = f[QStringLiteral("value_arcsec")].toDouble();
        const QJsonObject interval = f[QStringLiteral("interval_arcsec")].toObject();
        figure.lower = interval[QStringLiteral("lower")].toDouble();
        figure.upper = interval[QStringLiteral("upper")].toDouble();
        // An interval the analysis could not give (too few samples for its dof) is null or
        // empty ([0, 0]).
        figure.has_interval = interval[QStringLiteral("lower")].isDouble() && interval[QStringLiteral("upper")].isDouble()
                              && figure.upper > figure.lower;
        c.figures[f[QStringLiteral("quantity")].toString()] = figure;
    }
    if (c.figures.empty())
        c.output += analysis.out + analysis.err;
    return c;
}

QString writeBench(const QTemporaryDir &dir, const QString &plain_path, const QString &name, const QJsonObject &transport)
{
    QFile plain(plain_path);
    plain.open(QIODevice::ReadOnly);
    QJsonObject top = QJsonDocument::fromJson(plain.readAll()).object();
    QJsonObject devices = top[QStringLiteral("devices")].toObject();
    devices[QStringLiteral("star_sensor")] = QJsonObject{{QStringLiteral("backend"), QStringLiteral("telemetry")},
                                                         {QStringLiteral("description"), QStringLiteral("simd-attitude")},
                                                         {QStringLiteral("transport"), transport}};
    top[QStringLiteral("devices")] = devices;
    const QString path = dir.filePath(name + QStringLiteral(".json"));
    QFile file(path);
    file.open(QIODevice::WriteOnly);
    file.write(QJsonDocument(top).toJson());
    return path;
}

// The figure's interval widened x1.5 about its value: the reported 95 % interval taken to
// about 99.7 %, so that the dozen figures of two independent runs agree by chance alone.
std::pair<double, double> widened(const Figure &f)
{
    return {f.value - 1.5 * (f.value - f.lower), f.value + 1.5 * (f.upper - f.value)};
}

} // namespace

class TelemetryCampaignE2eTest : public QObject {
    Q_OBJECT
private slots:
    void acceptanceOnTelemetryAgreesWithThePlainSimdBench()
    {
        const int udp_port = freeUdpPort();
        // The paper bench's radial distortion: the default profile has none, so a 30-position
        // LSFE would be noise alone, its field figure corrected to zero and given no interval.
        SimdBench simd(0, 0, {QStringLiteral("--telemetry-pty"), QStringLiteral("--telemetry-udp"),
                              QStringLiteral("127.0.0.1:%1").arg(udp_port), QStringLiteral("--set"),
                              QStringLiteral("optics.distortion_k1=0.0121")});
        QVERIFY2(simd.port() > 0, qPrintable(simd.output()));
        const auto pty =
            QRegularExpression(QStringLiteral("serving telemetry simd-attitude on (/dev/pts/[0-9]+)\n")).match(simd.output());
        QVERIFY2(pty.hasMatch(), qPrintable(simd.output()));
        QTemporaryDir dir;
        const QString plain = starbench::testing_support::writeSimdBench(dir, simd);
        const QString over_udp = writeBench(dir, plain, QStringLiteral("udp"),
                                            QJsonObject{{QStringLiteral("kind"), QStringLiteral("udp")},
                                                        {QStringLiteral("bind"), QStringLiteral("127.0.0.1")},
                                                        {QStringLiteral("port"), udp_port}});
        const QString over_pty = writeBench(dir, plain, QStringLiteral("pty"),
                                            QJsonObject{{QStringLiteral("kind"), QStringLiteral("serial")},
                                                        {QStringLiteral("device"), pty.captured(1)},
                                                        {QStringLiteral("baud"), 921600}});

        const Campaign reference = runAcceptance(plain, dir, QStringLiteral("plain"));
        const Campaign udp = runAcceptance(over_udp, dir, QStringLiteral("over-udp"));
        const Campaign serial = runAcceptance(over_pty, dir, QStringLiteral("over-pty"));
        for (const Campaign *c : {&reference, &udp, &serial}) {
            // 0: within the specification, 4: a figure beyond it; both ran every part.
            if (!(c->exit_code == 0 || c->exit_code == 4) || c->figures.empty())
                qWarning("%s", qPrintable(c->output.right(4000)));  // QtTest cuts long messages short
            QVERIFY2(c->exit_code == 0 || c->exit_code == 4, qPrintable(QStringLiteral("exit %1").arg(c->exit_code)));
            QVERIFY(!c->figures.empty());
        }
        // The dry run says where each part's figures come from.
        QVERIFY2(reference.output.contains(QStringLiteral("te-single: centroids from the sensor's pixels")),
                 qPrintable(reference.output));
        for (const Campaign *c : {&udp, &serial})
            QVERIFY2(c->output.contains(QStringLiteral("measured from: te-static: attitude stream; te-single: centroids "
                                                       "the sensor reports; hsfe: centroids the sensor reports; lsfe: "
                                                       "centroids the sensor reports")),
                     qPrintable(c->output));

        std::map<QString, int> checked;  // per part
        for (const auto &[quantity, ref] : reference.figures) {
            qInfo("%-24s plain %9.4f [%9.4f, %9.4f]  udp %9.4f [%9.4f, %9.4f]  pty %9.4f [%9.4f, %9.4f]",
                  qPrintable(quantity), ref.value, ref.lower, ref.upper, udp.figures.count(quantity) ? udp.figures.at(quantity).value : 0.0,
                  udp.figures.count(quantity) ? udp.figures.at(quantity).lower : 0.0,
                  udp.figures.count(quantity) ? udp.figures.at(quantity).upper : 0.0,
                  serial.figures.count(quantity) ? serial.figures.at(quantity).value : 0.0,
                  serial.figures.count(quantity) ? serial.figures.at(quantity).lower : 0.0,
                  serial.figures.count(quantity) ? serial.figures.at(quantity).upper : 0.0);
            for (const Campaign *c : {&udp, &serial}) {
                QVERIFY2(c->figures.count(quantity), qPrintable(quantity + QStringLiteral(" missing: ") + c->output));
                const Figure &f = c->figures.at(quantity);
                if (!ref.has_interval || !f.has_interval)
                    continue;  // a mean (bias), a model figure, or an interval one small run could not give
                const auto [lo, hi] = widened(f);
                const auto [ref_lo, ref_hi] = widened(ref);
                QVERIFY2(lo <= ref_hi && ref_lo <= hi,
                         qPrintable(QStringLiteral("%1: telemetry %2 [%3, %4], plain %5 [%6, %7]")
                                        .arg(quantity)
                                        .arg(f.value)
                                        .arg(f.lower)
                                        .arg(f.upper)
                                        .arg(ref.value)
                                        .arg(ref.lower)
                                        .arg(ref.upper)));
                ++checked[quantity.section(QLatin1Char('.'), 0, 0).section(QLatin1Char('_'), 0, 0) == QLatin1String("lsfe")
                              ? QStringLiteral("lsfe")
                              : quantity.section(QLatin1Char('.'), 0, 0)];
            }
        }
        for (const char *part : {"te_static", "te_single", "hsfe", "lsfe"})
            QVERIFY2(checked[QString::fromLatin1(part)] >= 1,
                     qPrintable(QStringLiteral("%1: no figure with an interval compared").arg(QLatin1String(part))));
    }
};

QTEST_GUILESS_MAIN(TelemetryCampaignE2eTest)
#include "telemetry_campaign_e2e_test.moc"
