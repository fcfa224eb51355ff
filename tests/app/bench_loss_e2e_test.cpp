// A bench lost in the middle of `starbench run`: the starbench-simd serving the whole bench
// is frozen (SIGSTOP) or killed (SIGKILL) once steps are committed. The run must hold — exit
// 5, not 0 or 1, within a bounded time — with the session open and the committed steps'
// records as they were; once the bench is back (SIGCONT, or a new simd on the same ports)
// `starbench run --resume` completes it (exit 0) and `starbench verify` accepts it.
#include "../support/session_peek.h"
#include "../support/starbench_process.h"
#include "simd_bench.h"

#include <QElapsedTimer>
#include <QRegularExpression>
#include <QtTest>

#include <memory>

namespace {

using starbench::testing_support::committedSteps;
using starbench::testing_support::recordsOfFirstSteps;
using starbench::testing_support::runStarbench;
using starbench::testing_support::SimdBench;
using starbench::testing_support::writeSimdBench;
using Result = starbench::testing_support::StarbenchOutcome;

QStringList runArgs(const QString &bench, const QString &session)
{
    return {QStringLiteral("run"),     QStringLiteral("te-single"), QStringLiteral("--bench"), bench,
            QStringLiteral("--param"), QStringLiteral("te_single.positions=10"),
            QStringLiteral("--param"), QStringLiteral("te_single.captures=5"),
            QStringLiteral("--param"), QStringLiteral("te_single.field_fraction=0.2"),
            QStringLiteral("--out"),   session};
}

enum class Loss { Frozen, Killed };

} // namespace

Q_DECLARE_METATYPE(Loss)

class BenchLossE2eTest : public QObject {
    Q_OBJECT

private slots:
    void aLostBenchHoldsTheRunAndTheResumeCompletesIt_data()
    {
        QTest::addColumn<Loss>("loss");
        QTest::newRow("SIGSTOP, then SIGCONT") << Loss::Frozen;
        QTest::newRow("SIGKILL, then a new simd on the same ports") << Loss::Killed;
    }

    void aLostBenchHoldsTheRunAndTheResumeCompletesIt()
    {
        QFETCH(Loss, loss);
        auto simd = std::make_unique<SimdBench>();
        QVERIFY2(simd->port() > 0 && simd->sensorPort() > 0, qPrintable(simd->output()));
        const int port = simd->port();
        const int sensor_port = simd->sensorPort();
        QTemporaryDir dir;
        const QString bench = writeSimdBench(dir, *simd);
        const QString session = dir.filePath(QStringLiteral("lost.starbench"));

        QProcess run;
        run.start(QStringLiteral(STARBENCH_EXECUTABLE), runArgs(bench, session));
        QString out;
        // The bench goes once two steps are committed.
        QDeadlineTimer started(120000);
        int before = 0;
        while (!started.hasExpired() && run.state() != QProcess::NotRunning) {
            run.waitForReadyRead(100);
            out += QString::fromUtf8(run.readAllStandardOutput());
            if (out.contains(QStringLiteral("session: ")) && (before = committedSteps(session)) >= 2)
                break;
        }
        QVERIFY2(before >= 2, qPrintable(out + QString::fromUtf8(run.readAllStandardError())));
        const QRegularExpressionMatch planned =
            QRegularExpression(QStringLiteral("plan: te-single, ([0-9]+) steps")).match(out);
        QVERIFY2(planned.hasMatch(), qPrintable(out));
        const int total = planned.captured(1).toInt();
        QVERIFY2(before < total, "the run finished before the bench could be lost");
        const QString kept = recordsOfFirstSteps(session, before);
        QVERIFY2(kept.contains(QStringLiteral("rows %1\n").arg(before)), qPrintable(kept));

        QElapsedTimer held;
        held.start();
        if (loss == Loss::Frozen)
            simd->signal(SIGSTOP);
        else
            simd->kill();
        QVERIFY(run.waitForFinished(120000));
        const double hold_s = static_cast<double>(held.elapsed()) / 1000.0;
        out += QString::fromUtf8(run.readAllStandardOutput());
        const QString err = QString::fromUtf8(run.readAllStandardError());
        qInfo("bench %s: the run held %.1f s after the loss, exit %d, %d of %d steps committed before it",
              loss == Loss::Frozen ? "frozen" : "killed", hold_s, run.exitCode(), before, total);
        QCOMPARE(run.exitStatus(), QProcess::NormalExit);
        QVERIFY2(run.exitCode() == 5, qPrintable(out + err));
        QVERIFY2(hold_s < 60.0, qPrintable(QStringLiteral("held only after %1 s").arg(hold_s)));
        QVERIFY2(err.contains(QStringLiteral("run held for a person")), qPrintable(err));
        QVERIFY2(err.contains(QStringLiteral("not answering")), qPrintable(err));
        QVERIFY2(err.contains(QStringLiteral("starbench run --resume ") + session), qPrintable(err));
        // Open (verify: 1), and what was committed before the loss is as it was.
        const Result open = runStarbench({QStringLiteral("verify"), session});
        QVERIFY2(open.exit_code == 1, qPrintable(open.err + open.out));
        QCOMPARE(recordsOfFirstSteps(session, before), kept);
        const int at_hold = committedSteps(session);
        QVERIFY(at_hold >= before && at_hold < total);

        // The bench comes back: the same process thawed, or a new one on the same ports.
        if (loss == Loss::Frozen) {
            simd->signal(SIGCONT);
        } else {
            simd.reset();
            simd = std::make_unique<SimdBench>(port, sensor_port);
            QVERIFY2(simd->port() == port && simd->sensorPort() == sensor_port, qPrintable(simd->output()));
        }
        const Result resumed = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), session});
        QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.err + resumed.out));
        QVERIFY2(resumed.out.contains(QStringLiteral("resuming %1: %2 of %3").arg(session).arg(at_hold).arg(total)),
                 qPrintable(resumed.out));
        QVERIFY2(resumed.out.contains(QStringLiteral("TE single star")), qPrintable(resumed.out));
        const Result verified = runStarbench({QStringLiteral("verify"), session});
        QVERIFY2(verified.exit_code == 0, qPrintable(verified.err + verified.out));
        QCOMPARE(committedSteps(session), total);
        QCOMPARE(recordsOfFirstSteps(session, before), kept);
    }
};

QTEST_GUILESS_MAIN(BenchLossE2eTest)
#include "bench_loss_e2e_test.moc"
