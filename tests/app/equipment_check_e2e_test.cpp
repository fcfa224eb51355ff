// The bench check of the equipment's calibration in `starbench run`: an item past its due
// date refuses the run before anything moves; --allow-expired-equipment runs it and the
// session records that it was allowed.
#include "support/starbench_process.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <sqlite3.h>

using starbench::testing_support::runStarbench;

class EquipmentCheckE2eTest : public QObject {
    Q_OBJECT

    static QStringList runArgs(const QString &out)
    {
        return {QStringLiteral("run"),         QStringLiteral("te-single"),
                QStringLiteral("--param"),     QStringLiteral("te_single.positions=3"),
                QStringLiteral("--param"),     QStringLiteral("te_single.captures=3"),
                QStringLiteral("--equipment"), QStringLiteral("collimator:COL-2:2020-01-01"),
                QStringLiteral("--equipment"), QStringLiteral("turntable:TT-7:2099-12-31"),
                QStringLiteral("--out"),       out};
    }

private slots:
    void anExpiredCalibrationIsRefused()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("a.starbench"));
        const auto run = runStarbench(runArgs(out));
        QCOMPARE(run.exit_code, 3);
        QVERIFY2(run.err.contains(
                     QStringLiteral("refused at the bench check: equipment past its calibration due date: "
                                    "collimator COL-2 (due 2020-01-01)")),
                 qPrintable(run.err));
        QVERIFY2(!run.err.contains(QStringLiteral("TT-7")), qPrintable(run.err));
        QVERIFY(!QFile::exists(out));
    }

    void allowingItRunsAndRecordsThatItWasAllowed()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("b.starbench"));
        const auto run = runStarbench(runArgs(out) << QStringLiteral("--allow-expired-equipment"));
        QVERIFY2(run.exit_code == 0 || run.exit_code == 6, qPrintable(run.err + run.out));
        sqlite3 *db = nullptr;
        QCOMPARE(sqlite3_open_v2(out.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
        sqlite3_stmt *st = nullptr;
        sqlite3_prepare_v2(db, "SELECT level, text FROM events WHERE text LIKE 'expired equipment allowed%'",
                           -1, &st, nullptr);
        QCOMPARE(sqlite3_step(st), SQLITE_ROW);
        QCOMPARE(QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 0))),
                 QStringLiteral("warning"));
        QVERIFY(QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 1)))
                    .contains(QStringLiteral("collimator COL-2 (due 2020-01-01)")));
        sqlite3_finalize(st);
        sqlite3_close(db);
    }
};

QTEST_GUILESS_MAIN(EquipmentCheckE2eTest)
#include "equipment_check_e2e_test.moc"
