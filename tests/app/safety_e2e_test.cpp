// The safety of a run on a bench served by a starbench-simd the test starts: an emergency
// stop written to the turntable's Modbus coil by an independent client (pymodbus) during
// `starbench run` holds the run (exit 5, the session open) and stays latched; a resume
// without a person's word refuses to clear it; --clear-faults, or "y" at the prompt on a
// terminal, clears it and the run completes into a session that verifies.
#include "../support/starbench_process.h"
#include "simd_bench.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using starbench::testing_support::runStarbench;
using Result = starbench::testing_support::StarbenchOutcome;
using Simd = starbench::testing_support::SimdBench;
using starbench::testing_support::writeSimdBench;

const QString kPython = QStringLiteral("/usr/bin/python3");

// pymodbus, as a person's tool at the bench would: writes the turntable's emergency-stop
// coil (address 2 of unit 1), or reads its status register (faulted: bit 4, e-stop: bit 5).
QString pymodbus(int port, const QString &action)
{
    const QString script = QStringLiteral(
                               "import sys\n"
                               "from pymodbus.client import ModbusTcpClient\n"
                               "c = ModbusTcpClient('127.0.0.1', port=%1)\n"
                               "assert c.connect()\n"
                               "if sys.argv[1] == 'estop':\n"
                               "    r = c.write_coil(2, True, slave=1)\n"
                               "    print('error' if r.isError() else 'written')\n"
                               "else:\n"
                               "    s = c.read_input_registers(4, 1, slave=1).registers[0]\n"
                               "    print('faulted=%d estop=%d' % ((s >> 4) & 1, (s >> 5) & 1))\n"
                               "c.close()\n")
                               .arg(port);
    QProcess p;
    p.start(kPython, {QStringLiteral("-c"), script, action});
    p.waitForFinished(30000);
    return QString::fromUtf8(p.readAllStandardOutput()).trimmed() + QString::fromUtf8(p.readAllStandardError());
}

QStringList runArgs(const QString &bench, const QString &session)
{
    return {QStringLiteral("run"),     QStringLiteral("te-single"), QStringLiteral("--bench"), bench,
            QStringLiteral("--param"), QStringLiteral("te_single.positions=12"),
            QStringLiteral("--param"), QStringLiteral("te_single.captures=5"),
            QStringLiteral("--param"), QStringLiteral("te_single.field_fraction=0.2"),
            QStringLiteral("--out"),   session};
}

} // namespace

class SafetyE2eTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QProcess probe;
        probe.start(kPython, {QStringLiteral("-c"), QStringLiteral("import pymodbus")});
        probe.waitForFinished(30000);
        if (probe.exitCode() != 0)
            QSKIP("Debian's python3-pymodbus is not installed (installer/setup-deps.sh installs it)");
    }

    void anEmergencyStopHoldsTheRunUntilAPersonClearsIt()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0 && simd.sensorPort() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const QString bench = writeSimdBench(dir, simd);
        const QString session = dir.filePath(QStringLiteral("estop.starbench"));

        QProcess run;
        run.start(QStringLiteral(STARBENCH_EXECUTABLE), runArgs(bench, session));
        QString out;
        // The e-stop lands once two steps are committed: the progress line names them (off a
        // terminal one line per tenth of the plan, so 2 of 12 steps has its own).
        const QString two_committed = QStringLiteral(": step 2/12 ");
        QDeadlineTimer started(60000);
        while (!started.hasExpired() && !out.contains(two_committed) && run.state() != QProcess::NotRunning)
            if (run.waitForReadyRead(200))
                out += QString::fromUtf8(run.readAllStandardOutput());
        QVERIFY2(out.contains(two_committed), qPrintable(out));
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("estop")), QStringLiteral("written"));
        QVERIFY(run.waitForFinished(60000));
        out += QString::fromUtf8(run.readAllStandardOutput());
        const QString err = QString::fromUtf8(run.readAllStandardError());
        QCOMPARE(run.exitCode(), 5);
        QVERIFY2(err.contains(QStringLiteral("run held for a person")), qPrintable(err));
        QVERIFY2(err.contains(QStringLiteral("emergency stop")), qPrintable(err));
        QVERIFY2(!out.contains(QStringLiteral("fault cleared")) && !err.contains(QStringLiteral("fault cleared")),
                 qPrintable(out + err));
        // Still latched at the controller, and the session open for a resume.
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("status")), QStringLiteral("faulted=1 estop=1"));
        const Result open = runStarbench({QStringLiteral("verify"), session});
        QCOMPARE(open.exit_code, 1);

        // No person's word, no terminal to ask at: the resume refuses and moves nothing.
        const Result refused = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), session});
        QCOMPARE(refused.exit_code, 5);
        QVERIFY2(refused.err.contains(QStringLiteral("only a person may clear")), qPrintable(refused.err));
        QVERIFY2(refused.err.contains(QStringLiteral("--clear-faults")), qPrintable(refused.err));
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("status")), QStringLiteral("faulted=1 estop=1"));

        // The person's word: the fault is cleared, the run completes and the session verifies.
        const Result resumed =
            runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), session, QStringLiteral("--clear-faults")});
        QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.err + resumed.out));
        QVERIFY2(resumed.out.contains(QStringLiteral("cleared by the operator (--clear-faults)")), qPrintable(resumed.out));
        QCOMPARE(runStarbench({QStringLiteral("verify"), session}).exit_code, 0);
        QFile stored(session);
        QVERIFY(stored.open(QIODevice::ReadOnly));
        QVERIFY(stored.readAll().contains("cleared by the operator (--clear-faults)"));
    }

    void atATerminalTheResumeAsksAndClearsOnlyOnYes()
    {
        Simd simd;
        QVERIFY2(simd.port() > 0 && simd.sensorPort() > 0, qPrintable(simd.output()));
        QTemporaryDir dir;
        const QString bench = writeSimdBench(dir, simd);
        const QString session = dir.filePath(QStringLiteral("prompt.starbench"));
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("estop")), QStringLiteral("written"));
        // A new run on an e-stopped table does not start: nothing is created.
        const Result fresh = runStarbench(runArgs(bench, session));
        QCOMPARE(fresh.exit_code, 5);
        QVERIFY2(fresh.err.contains(QStringLiteral("emergency stop")), qPrintable(fresh.err));
        QVERIFY(!QFile::exists(session));

        const QString prompt = QStringLiteral(STARBENCH_TESTS_DIR "/app/answer_prompt.py");
        QProcess no;
        no.start(kPython, QStringList{prompt, QStringLiteral("n"), QStringLiteral(STARBENCH_EXECUTABLE)} + runArgs(bench, session));
        QVERIFY(no.waitForFinished(120000));
        const QString no_out = QString::fromUtf8(no.readAllStandardOutput());
        QVERIFY2(no_out.contains(QStringLiteral("[answered]")), qPrintable(no_out));
        QCOMPARE(no.exitCode(), 5);
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("status")), QStringLiteral("faulted=1 estop=1"));

        QProcess yes;
        yes.start(kPython, QStringList{prompt, QStringLiteral("y"), QStringLiteral(STARBENCH_EXECUTABLE)} + runArgs(bench, session));
        QVERIFY(yes.waitForFinished(120000));
        const QString yes_out = QString::fromUtf8(yes.readAllStandardOutput());
        QVERIFY2(yes_out.contains(QStringLiteral("[answered]")), qPrintable(yes_out));
        QVERIFY2(yes.exitCode() == 0, qPrintable(yes_out));
        QVERIFY2(yes_out.contains(QStringLiteral("cleared by the operator (the prompt)")), qPrintable(yes_out));
        QCOMPARE(pymodbus(simd.port(), QStringLiteral("status")), QStringLiteral("faulted=0 estop=0"));
    }
};

QTEST_GUILESS_MAIN(SafetyE2eTest)
#include "safety_e2e_test.moc"
