// Kills the real starbench with SIGKILL at every file write of a short run (te-single, a
// sensitivity ladder whose faintest rung the sensor cannot see, rate sweeps whose
// fastest loses a faint star in part, a thermal profile up and down again, and acceptance
// including the ladder or the profile) and of
// `analyze --save` (tests/support/kill_at_write.cpp, preloaded, picks the write), and
// checks after each kill that the session is whatever it must be: absent (killed before
// it was created; the name is free), open and resumable to a verified close, or closed and
// verified, with every step the run reported committed still in it.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <sqlite3.h>

namespace {

struct Outcome {
    int exit_code = -1; // -1: killed
    QString out;
    QString err;
};

// Runs starbench; `kill_at` > 0 preloads the write counter to kill it before that write,
// `count_file` makes it write how many writes the process made.
Outcome starbench(const QStringList &args, int kill_at = 0, const QString &count_file = {})
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (kill_at > 0 || !count_file.isEmpty())
        env.insert(QStringLiteral("LD_PRELOAD"), QStringLiteral(STARBENCH_KILL_AT_WRITE_LIBRARY));
    if (kill_at > 0)
        env.insert(QStringLiteral("STARBENCH_KILL_AT_WRITE"), QString::number(kill_at));
    if (!count_file.isEmpty())
        env.insert(QStringLiteral("STARBENCH_WRITE_COUNT_FILE"), count_file);
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(STARBENCH_EXECUTABLE), args);
    if (!p.waitForFinished(60000))
        p.kill();
    p.waitForFinished();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

int writesCounted(const QString &count_file)
{
    QFile f(count_file);
    return f.open(QIODevice::ReadOnly) ? f.readAll().trimmed().toInt() : -1;
}

// The kill points: every write, or an evenly spread `limit` of them (the first and the
// last always among them) when there are more.
QList<int> killPoints(int writes, int limit)
{
    QList<int> points;
    if (writes <= limit) {
        for (int n = 1; n <= writes; ++n)
            points << n;
        return points;
    }
    for (int k = 0; k < limit; ++k)
        points << 1 + static_cast<int>(static_cast<long long>(k) * (writes - 1) / (limit - 1));
    return points;
}

// "N links match their rows (S steps)" in verify's account of the chain.
int chainedSteps(const QString &verify_out)
{
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("links match their rows \\((\\d+) steps\\)")).match(verify_out);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// The last "step D/T" progress line a killed run printed: D steps were committed.
int reportedCommitted(const QString &run_out)
{
    int last = 0;
    auto it = QRegularExpression(QStringLiteral("progress \\d+%: step (\\d+)/")).globalMatch(run_out);
    while (it.hasNext())
        last = it.next().captured(1).toInt();
    return last;
}

// SQLite's rule: a journal is hot (must be rolled back) when its first byte is not zero;
// one killed before its header was synced starts with zeros and holds nothing to undo.
bool isHotJournal(const QString &journal)
{
    QFile f(journal);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray first = f.read(1);
    return !first.isEmpty() && first[0] != '\0';
}

int analysesIn(const QString &path)
{
    sqlite3 *db = nullptr;
    int count = -1;
    if (sqlite3_open_v2(path.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_stmt *q = nullptr;
        if (sqlite3_prepare_v2(db, "SELECT count(*) FROM analyses", -1, &q, nullptr) == SQLITE_OK && sqlite3_step(q) == SQLITE_ROW)
            count = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return count;
}

constexpr int kPlanSteps = 3;

// Each kill point of a run costs up to four starbench processes (~2 s on this loaded
// 2-core machine): by default an evenly spread 40 of the run's writes and every write of
// `analyze --save`; STARBENCH_KILL_EVERY_WRITE=1 kills at every write of both.
int maxKillPoints()
{
    return qEnvironmentVariableIntValue("STARBENCH_KILL_EVERY_WRITE") == 1 ? 1 << 20 : 40;
}

// An acceptance run of the method's four, each as short as its analysis allows, and the
// sensitivity ladder it includes: 1 + 2 + 6 x 3 + 12 + 3 steps. The one that includes the
// thermal profile instead has its three plateaus in place of the ladder's three rungs.
constexpr int kAcceptanceSteps = 36;
constexpr int kIncludedSteps = 3;

QStringList shortAcceptance(const QString &out, const QStringList &included)
{
    const QString param = QStringLiteral("--param");
    QStringList args{QStringLiteral("run"), QStringLiteral("acceptance"), QStringLiteral("--seed"), QStringLiteral("5"),
                     param, QStringLiteral("te_static.duration_s=4"), param, QStringLiteral("te_static.chunk_s=4"),
                     param, QStringLiteral("te_single.positions=2"), param, QStringLiteral("te_single.captures=5"),
                     param, QStringLiteral("hsfe.steps_per_route=3"), param, QStringLiteral("hsfe.captures_per_step=2"),
                     param, QStringLiteral("hsfe.reference_every=0"),
                     param, QStringLiteral("lsfe.positions=12"), param, QStringLiteral("lsfe.captures=2"),
                     param, QStringLiteral("lsfe.reference_every=0")};
    for (const QString &p : included)
        args << param << p;
    return args << QStringLiteral("--out") << out;
}

QStringList shortRun(const QString &out, const QString &procedure = QStringLiteral("te-single"))
{
    const QString param = QStringLiteral("--param");
    if (procedure == QLatin1String("acceptance"))
        return shortAcceptance(out, {QStringLiteral("acceptance.include=sensitivity"),
                                     QStringLiteral("sensitivity.magnitude_min=10"), QStringLiteral("sensitivity.magnitude_max=12"),
                                     QStringLiteral("sensitivity.magnitude_step=1"), QStringLiteral("sensitivity.positions=1"),
                                     QStringLiteral("sensitivity.captures=5")});
    if (procedure == QLatin1String("acceptance-thermal"))
        // The profile of the thermal run below, after the method's four: the chamber set
        // and settled again on a resume inside it.
        return shortAcceptance(out, {QStringLiteral("acceptance.include=thermal"),
                                     QStringLiteral("thermal.setpoints_c=20,30,20"), QStringLiteral("thermal.settle_hold_s=60"),
                                     QStringLiteral("thermal.positions=1"), QStringLiteral("thermal.captures=5")});
    if (procedure == QLatin1String("sensitivity"))
        // Magnitudes 10, 11, 12 at the centre: the last is lost in the noise, every capture
        // of it a non-detection that a resumed run must record as such.
        return {QStringLiteral("run"), QStringLiteral("sensitivity"), QStringLiteral("--seed"), QStringLiteral("5"),
                QStringLiteral("--param"), QStringLiteral("sensitivity.magnitude_min=10"),
                QStringLiteral("--param"), QStringLiteral("sensitivity.magnitude_max=12"),
                QStringLiteral("--param"), QStringLiteral("sensitivity.magnitude_step=1"),
                QStringLiteral("--param"), QStringLiteral("sensitivity.positions=1"),
                QStringLiteral("--param"), QStringLiteral("sensitivity.captures=5"), QStringLiteral("--out"), out};
    if (procedure == QLatin1String("rate"))
        // Three sweeps about azimuth, the fastest of a faint star that the tracking loses in
        // part: lost captures a resumed run must record as such.
        return {QStringLiteral("run"), QStringLiteral("rate"), QStringLiteral("--seed"), QStringLiteral("5"),
                QStringLiteral("--set"), QStringLiteral("star_magnitude=7"),
                QStringLiteral("--param"), QStringLiteral("rate.rates_deg_s=0.5,2,5"),
                QStringLiteral("--param"), QStringLiteral("rate.axes=azimuth"),
                QStringLiteral("--param"), QStringLiteral("rate.samples=5"), QStringLiteral("--out"), out};
    if (procedure == QLatin1String("thermal"))
        // Plateaus at 20, 30 and 20 C at the centre: a resumed run sets the chamber again and
        // waits on the settle criterion before its next plateau.
        return {QStringLiteral("run"), QStringLiteral("thermal"), QStringLiteral("--seed"), QStringLiteral("5"),
                QStringLiteral("--param"), QStringLiteral("thermal.setpoints_c=20,30,20"),
                QStringLiteral("--param"), QStringLiteral("thermal.settle_hold_s=60"),
                QStringLiteral("--param"), QStringLiteral("thermal.positions=1"),
                QStringLiteral("--param"), QStringLiteral("thermal.captures=5"), QStringLiteral("--out"), out};
    return {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"), QStringLiteral("5"),
            QStringLiteral("--param"), QStringLiteral("te_single.positions=%1").arg(kPlanSteps),
            QStringLiteral("--param"), QStringLiteral("te_single.captures=5"), QStringLiteral("--out"), out};
}

} // namespace

class SessionKillE2eTest : public QObject {
    Q_OBJECT

private slots:
    void killAtEveryWriteOfARunLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("te-single"), maxKillPoints());
    }

    // Fewer points: the same runner and session code, with a magnitude per step and a rung
    // of non-detections.
    void killAtEveryWriteOfASensitivityRunLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("sensitivity"), maxKillPoints() > 40 ? maxKillPoints() : 12);
    }

    // Few points: acceptance with the ladder it includes (acceptance.include) resumes into
    // the included part as into its own.
    void killAtWritesOfAnAcceptanceRunIncludingSensitivityLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("acceptance"), maxKillPoints() > 40 ? maxKillPoints() : 8, kAcceptanceSteps);
    }

    // Few points again, spread over the writes of the run's end, where the included
    // thermal profile is: a resume inside it sets the chamber again and settles.
    void killAtWritesOfAnAcceptanceRunIncludingThermalLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("acceptance-thermal"), maxKillPoints() > 40 ? maxKillPoints() : 8,
                        kAcceptanceSteps, kIncludedSteps);
    }

    // Fewer points again: a sweep at a rate per step, its captures paired at their time tags.
    void killAtEveryWriteOfARateRunLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("rate"), maxKillPoints() > 40 ? maxKillPoints() : 12);
    }

    // As few: a chamber setpoint and a settle wait per plateau, and the down leg.
    void killAtEveryWriteOfAThermalRunLeavesASessionThatResumesOrVerifies()
    {
        killRunAtWrites(QStringLiteral("thermal"), maxKillPoints() > 40 ? maxKillPoints() : 12);
    }

    void killAtEveryWriteOfAnalyzeSaveLeavesAVerifiedSession()
    {
        QTemporaryDir dir;
        QElapsedTimer timer;
        timer.start();
        const QString reference = dir.filePath(QStringLiteral("reference.starbench"));
        const Outcome whole = starbench(shortRun(reference));
        QVERIFY2(whole.exit_code == 0, qPrintable(whole.out + whole.err));
        const int saved_by_run = analysesIn(reference);
        QVERIFY(saved_by_run >= 1);
        const QString counted = dir.filePath(QStringLiteral("counted.starbench"));
        QVERIFY(QFile::copy(reference, counted));
        const QString count_file = dir.filePath(QStringLiteral("writes"));
        const Outcome save = starbench({QStringLiteral("analyze"), counted, QStringLiteral("--save")}, 0, count_file);
        QVERIFY2(save.exit_code == 0, qPrintable(save.err));
        const int writes = writesCounted(count_file);
        QVERIFY2(writes > 1, qPrintable(QString::number(writes)));

        const QList<int> points = killPoints(writes, std::max(maxKillPoints(), 100));
        for (const int n : points) {
            const QString path = dir.filePath(QStringLiteral("a%1.starbench").arg(n));
            const QString at = QStringLiteral("killed at write %1 of %2: ").arg(n).arg(writes);
            QVERIFY(QFile::copy(reference, path));
            const Outcome killed = starbench({QStringLiteral("analyze"), path, QStringLiteral("--save")}, n);
            QVERIFY2(killed.exit_code == -1, qPrintable(at + QStringLiteral("it was not killed")));
            const Outcome v = starbench({QStringLiteral("verify"), path});
            QVERIFY2(v.exit_code == 0 && v.out.contains(QStringLiteral("verified")), qPrintable(at + v.out + v.err));
            const Outcome a = starbench({QStringLiteral("analyze"), path});
            QVERIFY2(a.exit_code == 0, qPrintable(at + a.err));
            QVERIFY2(!isHotJournal(path + QStringLiteral("-journal")),
                     qPrintable(at + QStringLiteral("the journal was not rolled back")));
            const int analyses = analysesIn(path);
            QVERIFY2(analyses == saved_by_run || analyses == saved_by_run + 1, qPrintable(at + QString::number(analyses)));
        }
        qInfo("analyze --save: %d writes, %d kill points, %.1f s", writes, static_cast<int>(points.size()),
              static_cast<double>(timer.elapsed()) / 1000.0);
    }

private:
    // Kills a short run of `procedure` at `kill_points` of its writes and checks each
    // session it leaves (one test function per procedure: each gets QtTest's own time limit).
    // With `last_steps`, the points are spread over the run's last writes, twice those
    // steps' share of the plan (a margin for steps that write more than others), and at
    // least one must leave an open session with some of those steps still to run.
    void killRunAtWrites(const QString &procedure, int kill_points, int plan_steps = kPlanSteps, int last_steps = 0)
    {
        const auto shortRun = [&procedure](const QString &out) { return ::shortRun(out, procedure); };
        QTemporaryDir dir;
        QElapsedTimer timer;
        timer.start();
        const QString count_file = dir.filePath(QStringLiteral("writes"));
        const QString reference = dir.filePath(QStringLiteral("reference.starbench"));
        const Outcome whole = starbench(shortRun(reference), 0, count_file);
        QVERIFY2(whole.exit_code == 0, qPrintable(whole.out + whole.err));
        const int writes = writesCounted(count_file);
        QVERIFY2(writes > 10, qPrintable(QString::number(writes)));
        QList<int> points = killPoints(writes, kill_points);
        if (last_steps > 0) {
            const int first = writes - writes * 2 * last_steps / plan_steps;
            points = killPoints(writes - first + 1, kill_points);
            for (int &n : points)
                n += first - 1;
        }

        int absent = 0, open = 0, closed = 0, resumed_inside_last = 0;
        for (const int n : points) {
            const QString path = dir.filePath(QStringLiteral("k%1.starbench").arg(n));
            const QString at = QStringLiteral("killed at write %1 of %2: ").arg(n).arg(writes);
            const Outcome killed = starbench(shortRun(path), n);
            QVERIFY2(killed.exit_code == -1, qPrintable(at + QStringLiteral("it was not killed\n") + killed.out + killed.err));
            const int reported = reportedCommitted(killed.out);
            if (!QFile::exists(path)) {
                // Killed while the session was created: nothing is named the session.
                QVERIFY2(reported == 0, qPrintable(at + killed.out));
                const Outcome v = starbench({QStringLiteral("verify"), path});
                QVERIFY2(v.exit_code == 2 && v.err.contains(QStringLiteral("does not exist")), qPrintable(at + v.err));
                if (absent++ == 0) { // the name is free for a new run
                    const Outcome again = starbench(shortRun(path));
                    QVERIFY2(again.exit_code == 0, qPrintable(at + again.out + again.err));
                }
                continue;
            }
            const Outcome v = starbench({QStringLiteral("verify"), path});
            QVERIFY2(v.exit_code == 0 || v.exit_code == 1, qPrintable(at + v.out + v.err));
            QVERIFY2(!v.err.contains(QStringLiteral("INTEGRITY FAILURE")), qPrintable(at + v.out + v.err));
            const int steps = chainedSteps(v.out);
            QVERIFY2(steps >= reported, qPrintable(at + QStringLiteral("the run reported %1 steps committed, the file holds %2\n")
                                                            .arg(reported).arg(steps) + v.out));
            if (v.exit_code == 0) {
                ++closed;
                QCOMPARE(steps, plan_steps);
                const Outcome a = starbench({QStringLiteral("analyze"), path});
                QVERIFY2(a.exit_code == 0, qPrintable(at + a.err));
                continue;
            }
            ++open;
            if (last_steps > 0 && steps >= plan_steps - last_steps && steps < plan_steps)
                ++resumed_inside_last;
            QVERIFY2(v.err.contains(QStringLiteral("still open")), qPrintable(at + v.err));
            const Outcome resumed = starbench({QStringLiteral("run"), QStringLiteral("--resume"), path});
            QVERIFY2(resumed.exit_code == 0, qPrintable(at + resumed.out + resumed.err));
            const Outcome sealed = starbench({QStringLiteral("verify"), path});
            QVERIFY2(sealed.exit_code == 0, qPrintable(at + sealed.out + sealed.err));
            QCOMPARE(chainedSteps(sealed.out), plan_steps);
        }
        qInfo("run %s: %d writes, %d kill points (%d before the session existed, %d open, %d of them inside the last "
              "%d steps, %d closed), %.1f s",
              qPrintable(procedure), writes, static_cast<int>(points.size()), absent, open, resumed_inside_last,
              last_steps, closed, static_cast<double>(timer.elapsed()) / 1000.0);
        QVERIFY(open > 0 && closed > 0);
        if (last_steps > 0)
            QVERIFY2(resumed_inside_last > 0, "no kill point fell inside the last steps");
    }
};

QTEST_GUILESS_MAIN(SessionKillE2eTest)
#include "session_kill_e2e_test.moc"
