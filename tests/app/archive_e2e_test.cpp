// The archive from the command line: `starbench run` queues what it closes, `archive sync`
// uploads it, `archive pull` writes it back out and `starbench verify` accepts the copy.
// Against a throw-away PostgreSQL 15 cluster of the test's own.
#include "support/pg_cluster.h"
#include "support/starbench_process.h"

#include <memory>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <sqlite3.h>

using starbench::testing_support::PgCluster;
using starbench::testing_support::runStarbench;

class ArchiveE2eTest : public QObject {
    Q_OBJECT

    // The session file's event texts, read as any SQLite reader would.
    static QStringList eventTexts(const QString &path)
    {
        QStringList texts;
        sqlite3 *db = nullptr;
        if (sqlite3_open_v2(path.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
            sqlite3_stmt *st = nullptr;
            sqlite3_prepare_v2(db, "SELECT text FROM events ORDER BY id", -1, &st, nullptr);
            while (sqlite3_step(st) == SQLITE_ROW)
                texts << QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 0)));
            sqlite3_finalize(st);
        }
        sqlite3_close(db);
        return texts;
    }

private slots:
    void initTestCase()
    {
        const std::string why = PgCluster::unavailable();
        if (!why.empty())
            QSKIP(why.c_str());
        cluster_ = std::make_unique<PgCluster>();
        service_ = QString::fromStdString(cluster_->conninfo());
        const auto migrated = runStarbench(
            {QStringLiteral("archive"), QStringLiteral("migrate"), QStringLiteral("--service"), service_});
        QVERIFY2(migrated.exit_code == 0, qPrintable(migrated.err + migrated.out));
        QVERIFY2(
            migrated.out.contains(QStringLiteral("archive schema at version 2 (2 migrations applied now)")),
            qPrintable(migrated.out));
    }

    void aClosedRunIsQueuedSyncedPulledAndVerified()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("run.starbench"));
        const QString queue = dir.filePath(QStringLiteral("queue"));
        qputenv("STARBENCH_ARCHIVE_QUEUE", queue.toUtf8());
        const auto run =
            runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                          QStringLiteral("te_single.positions=10"), QStringLiteral("--param"),
                          QStringLiteral("te_single.captures=5"), QStringLiteral("--out"), session});
        qunsetenv("STARBENCH_ARCHIVE_QUEUE");
        QVERIFY2(run.exit_code == 0, qPrintable(run.err + run.out));
        QVERIFY2(run.out.contains(QStringLiteral("queued for the archive")), qPrintable(run.out));
        QCOMPARE(QDir(queue).entryList({QStringLiteral("*.queued")}).size(), 1);

        const QStringList conn{QStringLiteral("--service"), service_};
        const auto sync = runStarbench(
            QStringList{QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--queue"), queue} +
            conn);
        QVERIFY2(sync.exit_code == 0, qPrintable(sync.err + sync.out));
        QVERIFY2(sync.out.contains(QStringLiteral("1 uploaded, 0 still queued")), qPrintable(sync.out));
        QCOMPARE(QDir(queue).entryList({QStringLiteral("*.queued")}).size(), 0);
        const QRegularExpressionMatch uuid =
            QRegularExpression(QStringLiteral("session ([0-9a-f-]{36})")).match(sync.out);
        QVERIFY(uuid.hasMatch());

        const auto again =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("push"), session} + conn);
        QVERIFY2(again.exit_code == 0, qPrintable(again.err));
        QVERIFY2(again.out.contains(QStringLiteral("already archived, nothing to do")),
                 qPrintable(again.out));

        const auto list =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("list"),
                                     QStringLiteral("--procedure"), QStringLiteral("te-single")} +
                         conn);
        QVERIFY2(list.out.contains(uuid.captured(1)) && list.out.contains(QStringLiteral("1 sessions")),
                 qPrintable(list.out));
        const auto trend = runStarbench(
            QStringList{QStringLiteral("archive"), QStringLiteral("trend"), QStringLiteral("te_single.x")} +
            conn);
        QVERIFY2(trend.exit_code == 0 && trend.out.contains(QStringLiteral("te_single.x over 1 sessions")),
                 qPrintable(trend.err + trend.out));

        const auto verified = runStarbench(
            QStringList{QStringLiteral("archive"), QStringLiteral("verify"), uuid.captured(1)} + conn);
        QVERIFY2(verified.exit_code == 0, qPrintable(verified.err + verified.out));
        const QString pulled = dir.filePath(QStringLiteral("pulled.starbench"));
        const auto pull = runStarbench(
            QStringList{QStringLiteral("archive"), QStringLiteral("pull"), uuid.captured(1), pulled} + conn);
        QVERIFY2(pull.exit_code == 0, qPrintable(pull.err + pull.out));
        const auto original = runStarbench({QStringLiteral("verify"), session});
        const auto copy = runStarbench({QStringLiteral("verify"), pulled});
        QVERIFY2(copy.exit_code == 0, qPrintable(copy.err + copy.out));
        const QRegularExpression sha(QStringLiteral("verified, SHA-256 ([0-9a-f]{64})"));
        QVERIFY(sha.match(original.out).hasMatch());
        QCOMPARE(sha.match(copy.out).captured(1), sha.match(original.out).captured(1));
        QVERIFY2(verified.out.contains(sha.match(original.out).captured(1)), qPrintable(verified.out));
    }

    void aSyncWithTheServerDownKeepsTheQueue()
    {
        QTemporaryDir dir;
        const QString queue = dir.filePath(QStringLiteral("queue"));
        const QString session = dir.filePath(QStringLiteral("x.starbench"));
        const auto run =
            runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                          QStringLiteral("te_single.positions=3"), QStringLiteral("--param"),
                          QStringLiteral("te_single.captures=3"), QStringLiteral("--out"), session});
        QVERIFY2(run.exit_code == 0 || run.exit_code == 6, qPrintable(run.err + run.out));
        const auto queued = runStarbench(
            {QStringLiteral("archive"), QStringLiteral("queue"), QStringLiteral("--queue"), queue, session});
        QCOMPARE(queued.exit_code, 0);
        // No server at this address.
        const auto sync = runStarbench({QStringLiteral("archive"), QStringLiteral("sync"),
                                        QStringLiteral("--queue"), queue, QStringLiteral("--service"),
                                        QStringLiteral("host=%1 port=1 dbname=none").arg(dir.path())});
        QCOMPARE(sync.exit_code, 1);
        QVERIFY2(sync.out.contains(QStringLiteral("FAILED, stays queued (attempt 1, next in 30 s)")),
                 qPrintable(sync.out));
        const auto listed = runStarbench(
            {QStringLiteral("archive"), QStringLiteral("queue"), QStringLiteral("--queue"), queue});
        QVERIFY2(listed.out.contains(QStringLiteral("attempts 1")), qPrintable(listed.out));
        // Not due: a second sync waits rather than hammering the server.
        const auto waiting =
            runStarbench({QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--queue"), queue,
                          QStringLiteral("--service"), service_});
        QVERIFY2(waiting.out.contains(QStringLiteral("waiting (1 failed attempts")), qPrintable(waiting.out));
        const auto now =
            runStarbench({QStringLiteral("archive"), QStringLiteral("sync"), QStringLiteral("--now"),
                          QStringLiteral("--queue"), queue, QStringLiteral("--service"), service_});
        QVERIFY2(now.exit_code == 0 && now.out.contains(QStringLiteral("1 uploaded, 0 still queued")),
                 qPrintable(now.err + now.out));
    }

    void registeredEquipmentIsCheckedAgainstTheRegistryAndSignedOff()
    {
        QTemporaryDir dir;
        const QStringList conn{QStringLiteral("--service"), service_};
        const auto old_item =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("register-equipment"),
                                     QStringLiteral("collimator"), QStringLiteral("COL-2"),
                                     QStringLiteral("CERT-7"), QStringLiteral("2020-01-01")} +
                         conn);
        QVERIFY2(old_item.exit_code == 0, qPrintable(old_item.err));
        qputenv("STARBENCH_ARCHIVE_SERVICE", service_.toUtf8());
        const QStringList run{QStringLiteral("run"),
                              QStringLiteral("te-single"),
                              QStringLiteral("--param"),
                              QStringLiteral("te_single.positions=3"),
                              QStringLiteral("--param"),
                              QStringLiteral("te_single.captures=3"),
                              QStringLiteral("--registered-equipment"),
                              QStringLiteral("collimator:COL-2")};
        const auto refused = runStarbench(
            run + QStringList{QStringLiteral("--out"), dir.filePath(QStringLiteral("a.starbench"))});
        const auto unknown = runStarbench(
            QStringList{QStringLiteral("run"), QStringLiteral("te-single"),
                        QStringLiteral("--registered-equipment"), QStringLiteral("collimator:COL-9"),
                        QStringLiteral("--out"), dir.filePath(QStringLiteral("u.starbench"))});
        QCOMPARE(refused.exit_code, 3);
        QVERIFY2(refused.err.contains(QStringLiteral("collimator COL-2 (due 2020-01-01)")),
                 qPrintable(refused.err));
        QCOMPARE(unknown.exit_code, 2);
        QVERIFY2(unknown.err.contains(QStringLiteral("not in the archive's equipment registry")),
                 qPrintable(unknown.err));
        // Allowed although expired: the report lists the item with its certificate and says so.
        const QString allowed = dir.filePath(QStringLiteral("allowed.starbench"));
        const auto ran_expired = runStarbench(run + QStringList{QStringLiteral("--allow-expired-equipment"),
                                                                QStringLiteral("--out"), allowed});
        QVERIFY2(ran_expired.exit_code == 0, qPrintable(ran_expired.err + ran_expired.out));
        const QString allowed_report = dir.filePath(QStringLiteral("allowed.html"));
        const auto reported = runStarbench({QStringLiteral("report"), allowed, QStringLiteral("--out"), allowed_report});
        QVERIFY2(reported.exit_code == 0, qPrintable(reported.err));
        QFile html_file(allowed_report);
        QVERIFY(html_file.open(QIODevice::ReadOnly));
        const QString html = QString::fromUtf8(html_file.readAll());
        const qsizetype row = html.indexOf(QStringLiteral("<tr><td>collimator</td>"));
        QVERIFY2(row >= 0, qPrintable(html.left(3000)));
        const QString collimator_row = html.mid(row, html.indexOf(QStringLiteral("</tr>"), row) - row);
        QVERIFY2(collimator_row.contains(QStringLiteral("<td>CERT-7</td>")) &&
                     collimator_row.contains(QStringLiteral("<td>2020-01-01</td>")) &&
                     collimator_row.contains(QStringLiteral("EXPIRED at the run, allowed (--allow-expired-equipment)")),
                 qPrintable(collimator_row));

        // Recalibrated: the registry's new date lets the run through, and the session names the certificate.
        QCOMPARE(runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("register-equipment"),
                                          QStringLiteral("collimator"), QStringLiteral("COL-2"),
                                          QStringLiteral("CERT-8"), QStringLiteral("2099-12-31")} +
                              conn)
                     .exit_code,
                 0);
        const QString session = dir.filePath(QStringLiteral("b.starbench"));
        const auto ran = runStarbench(run + QStringList{QStringLiteral("--out"), session});
        QVERIFY2(ran.exit_code == 0, qPrintable(ran.err + ran.out));
        const auto push =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("push"), session});
        qunsetenv("STARBENCH_ARCHIVE_SERVICE");
        QVERIFY2(push.exit_code == 0, qPrintable(push.err));
        const QString uuid =
            QRegularExpression(QStringLiteral("session ([0-9a-f-]{36})")).match(push.out).captured(1);
        const auto show =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("show"), uuid} + conn);
        QVERIFY2(show.out.contains(
                     QStringLiteral("equipment collimator COL-2, due 2099-12-31, certificate CERT-8")),
                 qPrintable(show.out));
        QVERIFY2(eventTexts(session).contains(
                     QStringLiteral("equipment from the archive's registry: collimator COL-2 "
                                    "(certificate CERT-8, calibration due 2099-12-31)")),
                 qPrintable(eventTexts(session).join(QLatin1Char('\n'))));
        const auto signed_off =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("sign-off"), uuid,
                                     QStringLiteral("--verdict"), QStringLiteral("accepted"),
                                     QStringLiteral("--note"), QStringLiteral("CERT-8 checked")} +
                         conn);
        QVERIFY2(signed_off.exit_code == 0 &&
                     signed_off.out.contains(QStringLiteral("verified and signed off accepted")),
                 qPrintable(signed_off.err + signed_off.out));
        const auto shown =
            runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("show"), uuid} + conn);
        QVERIFY2(shown.out.contains(QStringLiteral("signed off accepted by postgres")) &&
                     shown.out.contains(QStringLiteral("CERT-8 checked")),
                 qPrintable(shown.out));
    }

private:
    std::unique_ptr<PgCluster> cluster_;
    QString service_;
};

QTEST_GUILESS_MAIN(ArchiveE2eTest)
#include "archive_e2e_test.moc"
