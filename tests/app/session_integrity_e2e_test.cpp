// `starbench verify` and `run --resume` on sessions a tool changed behind StarBench's back:
// an edited open session is not resumed (the first step that differs is named), a closed
// one with its guards dropped is not "verified", commits lost from an open one are named,
// and verify says what it checked.
#include "../support/held_session.h"
#include "../support/starbench_process.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sqlite3.h>

namespace {

using starbench::testing_support::runStarbench;
using starbench::testing_support::StarbenchOutcome;

QStringList shortRun(const QString &out)
{
    return {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"), QStringLiteral("5"),
            QStringLiteral("--param"), QStringLiteral("te_single.positions=4"), QStringLiteral("--param"),
            QStringLiteral("te_single.captures=5"), QStringLiteral("--out"), out};
}

int sql(const QString &path, const char *statements)
{
    sqlite3 *db = nullptr;
    sqlite3_open(path.toUtf8().constData(), &db);
    const int rc = sqlite3_exec(db, statements, nullptr, nullptr, nullptr);
    sqlite3_close(db);
    return rc;
}

} // namespace

class SessionIntegrityE2eTest : public QObject {
    Q_OBJECT

private slots:
    void verifySaysWhatItCheckedAndRefusesWhatWasChanged()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("te.starbench"));
        const StarbenchOutcome r = runStarbench(shortRun(session));
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        const StarbenchOutcome v = runStarbench({QStringLiteral("verify"), session});
        QCOMPARE(v.exit_code, 0);
        for (const char *line : {"digest:  ok", "chain:   ok, ", "(4 steps)", "closure: ok", "guards:  ok, 28 of 28 present"})
            QVERIFY2(v.out.contains(QLatin1String(line)), qPrintable(v.out));

        // Every guard dropped, the data untouched: not verified, each guard named.
        const QString unguarded = dir.filePath(QStringLiteral("unguarded.starbench"));
        QVERIFY(QFile::copy(session, unguarded));
        QCOMPARE(sql(unguarded, "DROP TRIGGER captures_append_only_update; DROP TRIGGER steps_closed_insert; "
                                "DROP TRIGGER chain_append_only_delete;"),
                 SQLITE_OK);
        const StarbenchOutcome g = runStarbench({QStringLiteral("verify"), unguarded});
        QCOMPARE(g.exit_code, 1);
        QVERIFY2(!g.out.contains(QStringLiteral(": verified")), qPrintable(g.out));
        QVERIFY2(g.out.contains(QStringLiteral("25 of 28 present; missing: steps_closed_insert, captures_append_only_update, "
                                               "chain_append_only_delete")),
                 qPrintable(g.out));

        // The closure deleted and a centroid edited: resume refuses, naming the step.
        const QString unsealed = dir.filePath(QStringLiteral("unsealed.starbench"));
        QVERIFY(QFile::copy(session, unsealed));
        QCOMPARE(sql(unsealed, "DROP TRIGGER closure_fixed_delete; DELETE FROM closure; "
                               "DROP TRIGGER captures_append_only_update; "
                               "UPDATE captures SET x_px = x_px + 0.25 WHERE step_index = 2 AND capture_index = 1;"),
                 SQLITE_OK);
        const StarbenchOutcome resumed = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), unsealed});
        QCOMPARE(resumed.exit_code, 2);
        QVERIFY2(resumed.err.contains(QStringLiteral("step 2 differs from what was committed")), qPrintable(resumed.err));
        const StarbenchOutcome t = runStarbench({QStringLiteral("verify"), unsealed});
        QCOMPARE(t.exit_code, 1);
        QVERIFY2(t.err.contains(QStringLiteral("INTEGRITY FAILURE")), qPrintable(t.err));
    }

    void verifyNamesCommitsAnOpenSessionLost()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("held.starbench"));
        const QString error = starbench::testing_support::recordHeldSession(session);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const StarbenchOutcome open = runStarbench({QStringLiteral("verify"), session});
        QCOMPARE(open.exit_code, 1);
        QVERIFY2(open.out.contains(QLatin1String("commits: ok, the commit record beside the file matches the last link")),
                 qPrintable(open.out));
        QVERIFY2(!open.err.contains(QLatin1String("INTEGRITY FAILURE")), qPrintable(open.err));

        QVERIFY(starbench::testing_support::advanceCommitRecord(session, 2));
        const StarbenchOutcome lost = runStarbench({QStringLiteral("verify"), session});
        QCOMPARE(lost.exit_code, 1);
        QVERIFY2(lost.err.contains(QLatin1String("INTEGRITY FAILURE")) && lost.err.contains(QLatin1String("2 committed steps lost")),
                 qPrintable(lost.err));
        QVERIFY2(lost.out.contains(QLatin1String("commits: FAILED, the commit record beside the file names commits")),
                 qPrintable(lost.out));
    }
};

QTEST_GUILESS_MAIN(SessionIntegrityE2eTest)
#include "session_integrity_e2e_test.moc"
