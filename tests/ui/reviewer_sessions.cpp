#include "reviewer_sessions.h"

#include <QDir>
#include <QFile>
#include <QProcess>

#include <sqlite3.h>

namespace reviewer_sessions {

int queryCount(const QString &path, const char *sql)
{
    sqlite3 *db = nullptr;
    if (sqlite3_open_v2(path.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        return -1;
    }
    sqlite3_stmt *statement = nullptr;
    int count = -1;
    if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) == SQLITE_OK && sqlite3_step(statement) == SQLITE_ROW)
        count = sqlite3_column_int(statement, 0);
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return count;
}

QString recordReviewerSessions(const QString &folder)
{
    const QDir dir(folder);
    const auto record = [&dir](const char *name, QStringList args, int expected_exit) -> QString {
        args << QStringLiteral("--out") << dir.filePath(QString::fromLatin1(name));
        const Outcome r = runStarbench(args);
        if (r.exit_code != expected_exit)
            return QStringLiteral("%1: exit %2, expected %3\n%4%5").arg(QLatin1String(name)).arg(r.exit_code).arg(expected_exit).arg(r.out, r.err);
        return {};
    };
    const QStringList te_single{QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                                QStringLiteral("te_single.positions=4"), QStringLiteral("--param"),
                                QStringLiteral("te_single.captures=25"), QStringLiteral("--uut-model"), QStringLiteral("ST-16"),
                                QStringLiteral("--operator"), QStringLiteral("Ada"), QStringLiteral("--uut-serial"),
                                QStringLiteral("SN-A"), QStringLiteral("--limit"), QStringLiteral("te_single.x=50")};
    QString error = record("a.starbench", te_single + QStringList{QStringLiteral("--seed"), QStringLiteral("5")}, 0);
    // The same unit again (another seed): "after calibration".
    error += record("c.starbench", te_single + QStringList{QStringLiteral("--seed"), QStringLiteral("6")}, 0);
    // Another unit, the static pattern, against a limit it cannot meet: exit 4, stored as FAIL.
    error += record("b.starbench",
                    {QStringLiteral("run"), QStringLiteral("te-static"), QStringLiteral("--param"),
                     QStringLiteral("te_static.duration_s=120"), QStringLiteral("--uut-serial"), QStringLiteral("SN-B"),
                     QStringLiteral("--limit"), QStringLiteral("te_static.x=0.000001")},
                    4);
    // A small LSFE grid, for its plots.
    error += record("d.starbench",
                    {QStringLiteral("run"), QStringLiteral("lsfe"), QStringLiteral("--param"), QStringLiteral("lsfe.positions=60"),
                     QStringLiteral("--param"), QStringLiteral("lsfe.captures=4"), QStringLiteral("--uut-serial"),
                     QStringLiteral("SN-D")},
                    0);
    if (!error.isEmpty())
        return error;

    QFile garbage(dir.filePath(QStringLiteral("garbage.starbench")));
    if (!garbage.open(QIODevice::WriteOnly) || garbage.write(QByteArray(4096, '\x5a')) != 4096)
        return QStringLiteral("cannot write garbage.starbench");
    garbage.close();

    // A tool edits one capture of a closed copy behind StarBench's back.
    const QString tampered = dir.filePath(QStringLiteral("tampered.starbench"));
    if (!QFile::copy(dir.filePath(QStringLiteral("a.starbench")), tampered))
        return QStringLiteral("cannot copy a.starbench");
    sqlite3 *db = nullptr;
    int rc = sqlite3_open(tampered.toUtf8().constData(), &db);
    if (rc == SQLITE_OK)
        rc = sqlite3_exec(db,
                          "DROP TRIGGER captures_append_only_update; "
                          "UPDATE captures SET x_px = x_px + 0.5 WHERE step_index = 1 AND capture_index = 3",
                          nullptr, nullptr, nullptr);
    sqlite3_close(db);
    return rc == SQLITE_OK ? QString() : QStringLiteral("cannot tamper with the copy: SQLite error %1").arg(rc);
}

} // namespace reviewer_sessions
