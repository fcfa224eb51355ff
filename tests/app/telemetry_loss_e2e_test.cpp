// A telemetry bench lost in the middle of `starbench run te-static`, and of an acceptance
// campaign in its star steps (the centroids the sensor reports): the starbench-simd whose
// sensor speaks telemetry is killed once steps are committed. Over UDP the frames stop (the
// sensor is silent); over the pty the line hangs up (a pulled cable); its star simulator
// goes with it. Either way the run ends within a bounded time as a held run (exit 5) with
// the session open and the steps committed before the loss as they were.
#include "../support/free_port.h"
#include "../support/session_peek.h"
#include "../support/starbench_process.h"
#include "simd_bench.h"

#include <QElapsedTimer>
#include <QtTest>

#include <memory>

namespace {

using starbench::testing_support::committedSteps;
using starbench::testing_support::recordsOfFirstSteps;
using starbench::testing_support::runStarbench;
using starbench::testing_support::freeUdpPort;
using starbench::testing_support::SimdBench;
using Result = starbench::testing_support::StarbenchOutcome;

// Captures recorded from the centroids the sensor reported (kCaptureReported, 8).
int reportedCaptures(const QString &session)
{
    sqlite3 *db = nullptr;
    int count = -1;
    if (sqlite3_open_v2(session.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_busy_timeout(db, 2000);
        sqlite3_stmt *q = nullptr;
        if (sqlite3_prepare_v2(db, "SELECT count(*) FROM captures WHERE (flags & 8) != 0", -1, &q, nullptr) == SQLITE_OK
            && sqlite3_step(q) == SQLITE_ROW)
            count = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return count;
}

} // namespace

class TelemetryLossE2eTest : public QObject {
    Q_OBJECT

private slots:
    void aLostLinkHoldsTheRunAndKeepsTheCommittedSteps_data()
    {
        QTest::addColumn<bool>("over_udp");
        QTest::addColumn<bool>("campaign");
        QTest::newRow("UDP: simd killed, the frames stop") << true << false;
        QTest::newRow("pty: simd killed, the line hangs up") << false << false;
        QTest::newRow("pty: the cable pulled in the acceptance's star steps") << false << true;
    }

    void aLostLinkHoldsTheRunAndKeepsTheCommittedSteps()
    {
        QFETCH(bool, over_udp);
        QFETCH(bool, campaign);
        const int udp_port = freeUdpPort();
        auto simd = std::make_unique<SimdBench>(
            0, 0,
            QStringList{QStringLiteral("--telemetry-pty"), QStringLiteral("--telemetry-udp"),
                        QStringLiteral("127.0.0.1:%1").arg(udp_port)});
        QVERIFY2(simd->port() > 0, qPrintable(simd->output()));
        const QRegularExpressionMatch pty =
            QRegularExpression(QStringLiteral("serving telemetry simd-attitude on (/dev/pts/[0-9]+)\n")).match(simd->output());
        QVERIFY2(pty.hasMatch(), qPrintable(simd->output()));
        QTemporaryDir dir;
        QFile plain(starbench::testing_support::writeSimdBench(dir, *simd));
        QVERIFY(plain.open(QIODevice::ReadOnly));
        QJsonObject top = QJsonDocument::fromJson(plain.readAll()).object();
        QJsonObject devices = top[QStringLiteral("devices")].toObject();
        const QJsonObject transport =
            over_udp ? QJsonObject{{QStringLiteral("kind"), QStringLiteral("udp")}, {QStringLiteral("bind"), QStringLiteral("127.0.0.1")},
                                   {QStringLiteral("port"), udp_port}}
                     : QJsonObject{{QStringLiteral("kind"), QStringLiteral("serial")}, {QStringLiteral("device"), pty.captured(1)}};
        devices[QStringLiteral("star_sensor")] =
            QJsonObject{{QStringLiteral("backend"), QStringLiteral("telemetry")},
                        {QStringLiteral("description"), QStringLiteral("simd-attitude")},
                        {QStringLiteral("transport"), transport},
                        {QStringLiteral("timeout_ms"), 1500}};
        top[QStringLiteral("devices")] = devices;
        const QString bench = dir.filePath(QStringLiteral("telemetry.json"));
        QFile file(bench);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QJsonDocument(top).toJson());
        file.close();
        const QString session = dir.filePath(QStringLiteral("lost.starbench"));

        QProcess run;
        QStringList args{QStringLiteral("run"), campaign ? QStringLiteral("acceptance") : QStringLiteral("te-static"),
                         QStringLiteral("--bench"), bench, QStringLiteral("--out"), session};
        // The campaign: one te-static step, then te-single's star steps, lost after two of them.
        const QStringList params = campaign ? QStringList{QStringLiteral("te_static.duration_s=2"),
                                                          QStringLiteral("te_static.chunk_s=2"),
                                                          QStringLiteral("te_single.positions=10"),
                                                          QStringLiteral("te_single.captures=5")}
                                            : QStringList{QStringLiteral("te_static.duration_s=20"),
                                                          QStringLiteral("te_static.chunk_s=2")};
        for (const QString &p : params)
            args << QStringLiteral("--param") << p;
        run.start(QStringLiteral(STARBENCH_EXECUTABLE), args);
        QString out;
        QDeadlineTimer started(60000);
        int before = 0;
        const int wanted = campaign ? 3 : 2;
        while (!started.hasExpired() && run.state() != QProcess::NotRunning) {
            run.waitForReadyRead(100);
            out += QString::fromUtf8(run.readAllStandardOutput());
            if (out.contains(QStringLiteral("session: ")) && (before = committedSteps(session)) >= wanted)
                break;
        }
        QVERIFY2(before >= wanted, qPrintable(out + QString::fromUtf8(run.readAllStandardError())));
        if (campaign)  // the te-single steps committed are on the sensor's own centroids
            QVERIFY2(reportedCaptures(session) >= 5 * (before - 1), qPrintable(out));
        const QString kept = recordsOfFirstSteps(session, before);
        QVERIFY2(kept.contains(QStringLiteral("rows %1\n").arg(before)), qPrintable(kept));

        QElapsedTimer held;
        held.start();
        simd->kill();
        QVERIFY(run.waitForFinished(60000));
        const double hold_s = static_cast<double>(held.elapsed()) / 1000.0;
        out += QString::fromUtf8(run.readAllStandardOutput());
        const QString err = QString::fromUtf8(run.readAllStandardError());
        qInfo("%s%s: the run ended %.2f s after the loss, exit %d, %d steps committed before it",
              over_udp ? "udp" : "pty", campaign ? " (acceptance)" : "", hold_s, run.exitCode(), before);
        QCOMPARE(run.exitStatus(), QProcess::NormalExit);
        QVERIFY2(run.exitCode() == 5, qPrintable(out + err));
        QVERIFY2(hold_s < 20.0, qPrintable(QStringLiteral("ended only after %1 s").arg(hold_s)));
        // The whole simd went, so whichever of its devices the run asked first is the one
        // named (the sensor's own faults are pinned in hal_telemetry_link_tests).
        QVERIFY2(err.contains(QStringLiteral("run held for a person")), qPrintable(err));
        QVERIFY2(out.contains(QStringLiteral("sensor link: ")), qPrintable(out));
        const Result open = runStarbench({QStringLiteral("verify"), session});
        QVERIFY2(open.exit_code == 1, qPrintable(open.err + open.out));
        QCOMPARE(recordsOfFirstSteps(session, before), kept);
    }
};

QTEST_GUILESS_MAIN(TelemetryLossE2eTest)
#include "telemetry_loss_e2e_test.moc"
