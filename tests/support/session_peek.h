#pragma once

// Reading a session file beside the process that records it, for the tests of a bench lost
// mid-run: how many steps are committed, and the committed records that must not change.
#include <QString>
#include <sqlite3.h>

namespace starbench::testing_support {

// The session's committed steps, read beside the recorder (the session is in WAL mode, so
// a reader neither blocks it nor sees a half-written step); -1 when it cannot be read.
inline int committedSteps(const QString &session)
{
    sqlite3 *db = nullptr;
    int count = -1;
    if (sqlite3_open_v2(session.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_busy_timeout(db, 2000);
        sqlite3_stmt *q = nullptr;
        if (sqlite3_prepare_v2(db, "SELECT count(*) FROM steps", -1, &q, nullptr) == SQLITE_OK && sqlite3_step(q) == SQLITE_ROW)
            count = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
    }
    sqlite3_close(db);
    return count;
}

// Every stored value of the steps below `first_steps` and of their captures, as text: what
// must not change once a step is committed.
inline QString recordsOfFirstSteps(const QString &session, int first_steps)
{
    sqlite3 *db = nullptr;
    QString text;
    if (sqlite3_open_v2(session.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
        sqlite3_busy_timeout(db, 2000);
        for (const char *sql : {"SELECT * FROM steps WHERE step_index IN (SELECT step_index FROM steps ORDER BY "
                                "step_index LIMIT ?1) ORDER BY step_index",
                                "SELECT * FROM captures WHERE step_index IN (SELECT step_index FROM steps ORDER BY "
                                "step_index LIMIT ?1) ORDER BY step_index, capture_index"}) {
            sqlite3_stmt *q = nullptr;
            if (sqlite3_prepare_v2(db, sql, -1, &q, nullptr) != SQLITE_OK) {
                text += QStringLiteral("(cannot query: %1)").arg(QString::fromUtf8(sqlite3_errmsg(db)));
                continue;
            }
            sqlite3_bind_int(q, 1, first_steps);
            int rows = 0;
            while (sqlite3_step(q) == SQLITE_ROW) {
                ++rows;
                for (int c = 0; c < sqlite3_column_count(q); ++c) {
                    const auto *value = reinterpret_cast<const char *>(sqlite3_column_text(q, c));
                    text += QString::fromUtf8(value ? value : "NULL") + QLatin1Char('|');
                }
                text += QLatin1Char('\n');
            }
            text += QStringLiteral("rows %1\n").arg(rows);
            sqlite3_finalize(q);
        }
    }
    sqlite3_close(db);
    return text;
}

} // namespace starbench::testing_support
