// The reviewer's Archive source: a session the real starbench recorded and pushed to a
// throw-away PostgreSQL 15 is listed, fetched and opened read-only as a file, verified,
// with the file's digest; a filter narrows the list; an archive that cannot be reached says so.
#include "reviewer_sessions.h"
#include "support/pg_cluster.h"
#include "ui/reviewer/archive_dialog.h"
#include "ui/reviewer/archive_source.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_review.h"

#include <memory>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace starbench;
using namespace starbench::ui;
using reviewer_sessions::runStarbench;
using starbench::testing_support::PgCluster;

class ReviewerArchiveTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        const std::string why = PgCluster::unavailable();
        if (!why.empty())
            QSKIP(why.c_str());
        QStandardPaths::setTestModeEnabled(true);
        QDir(QStandardPaths::writableLocation(QStandardPaths::CacheLocation)).removeRecursively();
        cluster_ = std::make_unique<PgCluster>();
        service_ = QString::fromStdString(cluster_->conninfo());
        QVERIFY(runStarbench({QStringLiteral("archive"), QStringLiteral("migrate"),
                              QStringLiteral("--service"), service_})
                    .exit_code == 0);
        for (const char *serial : {"SN-A", "SN-B"}) {
            const QString file = dir_.filePath(QStringLiteral("%1.starbench").arg(QLatin1String(serial)));
            const auto run =
                runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                              QStringLiteral("te_single.positions=6"), QStringLiteral("--param"),
                              QStringLiteral("te_single.captures=5"), QStringLiteral("--uut-serial"),
                              QLatin1String(serial), QStringLiteral("--out"), file});
            QVERIFY2(run.exit_code == 0, qPrintable(run.err));
            const auto push = runStarbench({QStringLiteral("archive"), QStringLiteral("push"), file,
                                            QStringLiteral("--service"), service_});
            QVERIFY2(push.exit_code == 0, qPrintable(push.err));
            const auto verified = runStarbench({QStringLiteral("verify"), file});
            sha_[QLatin1String(serial)] =
                QRegularExpression(QStringLiteral("SHA-256 ([0-9a-f]{64})")).match(verified.out).captured(1);
        }
    }

    void anArchivedSessionOpensAsAFileVerified()
    {
        qputenv("STARBENCH_ARCHIVE_READ_SERVICE", service_.toUtf8());
        ReviewerWindow window(dir_.filePath(QStringLiteral("empty-library")));
        ArchiveDialog *dialog = window.openArchiveDialog();
        qunsetenv("STARBENCH_ARCHIVE_READ_SERVICE");
        auto *table = dialog->findChild<QTableWidget *>(QStringLiteral("archiveTable"));
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 2, 20000);
        QCOMPARE(dialog->findChild<QLabel *>(QStringLiteral("archiveStatus"))->text(),
                 QStringLiteral("2 archived sessions"));

        dialog->findChild<QLineEdit *>(QStringLiteral("archiveSerial"))->setText(QStringLiteral("SN-B"));
        QTest::mouseClick(dialog->findChild<QPushButton *>(QStringLiteral("archiveSearch")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 1, 20000);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("SN-B"));
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("te-single"));

        QSignalSpy opened(&window.controller(), &ReviewerController::sessionOpened);
        table->selectRow(0);
        auto *open = dialog->findChild<QPushButton *>(QStringLiteral("archiveOpen"));
        QVERIFY(open->isEnabled());
        QTest::mouseClick(open, Qt::LeftButton);
        QVERIFY(opened.wait(60000));
        const auto current = window.controller().current();
        QVERIFY(current);
        QVERIFY2(current->path.startsWith(QStandardPaths::writableLocation(QStandardPaths::CacheLocation)),
                 qPrintable(current->path));
        QVERIFY(current->trustworthy());
        QCOMPARE(QString::fromStdString(current->integrity.stored_sha256),
                 sha_.value(QStringLiteral("SN-B")));
        QCOMPARE(QString::fromStdString(current->header.identity.uut_serial), QStringLiteral("SN-B"));
    }

    void anUnreachableArchiveSaysSo()
    {
        ArchiveSource source(
            dir_.filePath(QStringLiteral("cache")),
            archive::ArchiveTarget{"host=" + dir_.path().toStdString() + " port=1 dbname=x"});
        QSignalSpy failed(&source, &ArchiveSource::listFailed);
        source.refresh();
        QVERIFY(failed.wait(20000));
        QVERIFY2(failed.front().front().toString().contains(QStringLiteral("cannot connect")),
                 qPrintable(failed.front().front().toString()));
        QSignalSpy fetch_failed(&source, &ArchiveSource::fetchFailed);
        source.fetch(QStringLiteral("00000000-0000-8000-8000-000000000000"));
        QVERIFY(fetch_failed.wait(20000));
        QVERIFY(!QFile::exists(
            dir_.filePath(QStringLiteral("cache/00000000-0000-8000-8000-000000000000.starbench"))));
    }

private:
    QTemporaryDir dir_;
    std::unique_ptr<PgCluster> cluster_;
    QString service_;
    QMap<QString, QString> sha_;
};

QTEST_MAIN(ReviewerArchiveTest)
#include "reviewer_archive_test.moc"
