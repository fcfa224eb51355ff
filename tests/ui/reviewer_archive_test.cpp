// The reviewer's Archive source: sessions the real starbench recorded and pushed to a
// throw-away PostgreSQL 15 are listed, searched by serial, operator, bench, date and verdict,
// fetched and opened read-only as a file, verified with the file's digest; a figure's trend
// as a control chart and a unit's history; an archive that cannot be reached says so.
#include "reviewer_sessions.h"
#include "support/pg_cluster.h"
#include "core/archive/archive_connection.h"
#include "core/archive/archive_read.h"
#include "ui/plots/trend_plot.h"
#include "ui/reviewer/archive_dialog.h"
#include "ui/reviewer/archive_search.h"
#include "ui/reviewer/archive_source.h"
#include "ui/reviewer/archive_trend_view.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_review.h"

#include <memory>
#include <QComboBox>
#include <QDateTime>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <qwt_date.h>
#include <qwt_plot.h>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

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
        {
            archive::Connection owner(archive::ArchiveTarget{cluster_->conninfo()});
            owner.exec("CREATE ROLE bench_a LOGIN IN ROLE starbench_bench", "adding a bench's login");
        }
        // SN-A twice, across a firmware update; SN-B failing its limit; one pushed by a bench's login.
        struct Recording {
            const char *serial, *firmware, *operator_name, *limit, *user, *seed;
        };
        for (const Recording &r : {Recording{"SN-A", "1.0", "Ann", "te_single.x=5", "bench_a", "1"},
                                   Recording{"SN-B", "1.0", "Bob", "te_single.x=1", "postgres", "2"},
                                   Recording{"SN-A", "1.1", "Bob", "te_single.x=5", "postgres", "3"}}) {
            const QString name = QStringLiteral("%1-%2").arg(QLatin1String(r.serial), QLatin1String(r.firmware));
            const QString file = dir_.filePath(name + QStringLiteral(".starbench"));
            const auto run = runStarbench(
                {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                 QStringLiteral("te_single.positions=6"), QStringLiteral("--param"),
                 QStringLiteral("te_single.captures=5"), QStringLiteral("--uut-serial"), QLatin1String(r.serial),
                 QStringLiteral("--firmware"), QLatin1String(r.firmware), QStringLiteral("--operator"),
                 QLatin1String(r.operator_name), QStringLiteral("--limit"), QLatin1String(r.limit),
                 QStringLiteral("--seed"), QLatin1String(r.seed), QStringLiteral("--out"), file});
            const bool fails = QLatin1String(r.limit) == QLatin1String("te_single.x=1"); // its TE is above 1 arcsec
            QVERIFY2(run.exit_code == (fails ? 4 : 0), qPrintable(run.err));
            const auto push = runStarbench(
                {QStringLiteral("archive"), QStringLiteral("push"), file, QStringLiteral("--service"),
                 QString::fromStdString(cluster_->conninfo("postgres", r.user))});
            QVERIFY2(push.exit_code == 0, qPrintable(push.err));
            const auto verified = runStarbench({QStringLiteral("verify"), file});
            sha_[name] = QRegularExpression(QStringLiteral("SHA-256 ([0-9a-f]{64})")).match(verified.out).captured(1);
        }
    }

    // The search's fields as the archive's filter; a field that is not right is named.
    void searchFieldsBecomeTheArchivesFilter()
    {
        ArchiveSearchFields fields;
        fields.operator_name = QStringLiteral(" Bob ");
        fields.bench_role = QStringLiteral("bench_a");
        fields.from_date = QStringLiteral("2026-03-01");
        fields.to_date = QStringLiteral("2026-03-31");
        fields.passed = false;
        ArchiveSearch search = archiveSearchOf(fields);
        QCOMPARE(search.error, QString());
        QCOMPARE(search.filter.operator_name.value(), std::string("Bob"));
        QCOMPARE(search.filter.bench_role.value(), std::string("bench_a"));
        QCOMPARE(search.filter.since_utc.value(), std::string("2026-03-01"));
        QCOMPARE(search.filter.until_utc.value(), std::string("2026-04-01")); // the 31st included
        QCOMPARE(search.filter.passed.value(), false);
        QVERIFY(!search.filter.serial && !search.filter.model && !search.filter.procedure);

        fields.to_date = QStringLiteral("2026-02-30");
        search = archiveSearchOf(fields);
        QVERIFY2(search.error.contains(QStringLiteral("To \"2026-02-30\" is not a date")), qPrintable(search.error));
        fields.to_date = QStringLiteral("2026-02-01");
        search = archiveSearchOf(fields);
        QVERIFY2(search.error.contains(QStringLiteral("ends (2026-02-01) before it begins (2026-03-01)")),
                 qPrintable(search.error));
        QVERIFY(archiveSearchOf({}).error.isEmpty());
        QVERIFY(!archiveSearchOf({}).filter.since_utc);
    }

    void searchByOperatorBenchDateAndVerdictAgainstTheArchive()
    {
        qputenv("STARBENCH_ARCHIVE_READ_SERVICE", service_.toUtf8());
        ReviewerWindow window(dir_.filePath(QStringLiteral("empty-library")));
        ArchiveDialog *dialog = window.openArchiveDialog();
        qunsetenv("STARBENCH_ARCHIVE_READ_SERVICE");
        auto *table = dialog->findChild<QTableWidget *>(QStringLiteral("archiveTable"));
        auto *status = dialog->findChild<QLabel *>(QStringLiteral("archiveStatus"));
        auto *search = dialog->findChild<QPushButton *>(QStringLiteral("archiveSearch"));
        const auto edit = [dialog](const char *name) { return dialog->findChild<QLineEdit *>(QLatin1String(name)); };
        auto *verdict = dialog->findChild<QComboBox *>(QStringLiteral("archiveVerdict"));
        QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("3 archived sessions"), 20000);
        // Each search: the fields, then the listing it comes back with.
        const auto searchFor = [&](const QString &expected_status) {
            QTest::mouseClick(search, Qt::LeftButton);
            QTRY_COMPARE_WITH_TIMEOUT(status->text(), expected_status, 20000);
        };
        const auto column = [table](int c) {
            QStringList cells;
            for (int row = 0; row < table->rowCount(); ++row)
                cells.push_back(table->item(row, c)->text());
            return cells;
        };

        edit("archiveOperator")->setText(QStringLiteral("Bob"));
        searchFor(QStringLiteral("2 archived sessions"));
        QCOMPARE(column(0), (QStringList{QStringLiteral("SN-B"), QStringLiteral("SN-A")}));
        QCOMPARE(column(4), (QStringList{QStringLiteral("Bob"), QStringLiteral("Bob")}));
        edit("archiveOperator")->clear();

        edit("archiveBench")->setText(QStringLiteral("bench_a"));
        searchFor(QStringLiteral("1 archived sessions"));
        QCOMPARE(column(0), QStringList{QStringLiteral("SN-A")});
        QCOMPARE(column(4), QStringList{QStringLiteral("Ann")});
        QCOMPARE(column(5), QStringList{QStringLiteral("bench_a")});
        edit("archiveBench")->clear();

        verdict->setCurrentIndex(2); // FAIL
        searchFor(QStringLiteral("1 archived sessions"));
        QCOMPARE(column(0), QStringList{QStringLiteral("SN-B")});
        QCOMPARE(column(6), QStringList{QStringLiteral("FAIL")});
        verdict->setCurrentIndex(1); // PASS
        searchFor(QStringLiteral("2 archived sessions"));
        QCOMPARE(column(6), (QStringList{QStringLiteral("PASS"), QStringLiteral("PASS")}));
        verdict->setCurrentIndex(0);

        // The sessions were all created today (UTC).
        const QDate today = QDateTime::currentDateTimeUtc().date();
        edit("archiveFrom")->setText(today.toString(Qt::ISODate));
        edit("archiveTo")->setText(today.toString(Qt::ISODate));
        searchFor(QStringLiteral("3 archived sessions"));
        edit("archiveFrom")->setText(today.addDays(1).toString(Qt::ISODate));
        edit("archiveTo")->clear();
        searchFor(QStringLiteral("0 archived sessions"));
        QCOMPARE(table->rowCount(), 0);
        edit("archiveFrom")->clear();
        edit("archiveTo")->setText(today.addDays(-1).toString(Qt::ISODate));
        searchFor(QStringLiteral("0 archived sessions"));
        edit("archiveTo")->setText(QStringLiteral("yesterday"));
        QTest::mouseClick(search, Qt::LeftButton);
        QCOMPARE(status->text(), QStringLiteral("To \"yesterday\" is not a date: give YYYY-MM-DD"));
    }

    // The trend in the window: core's numbers as the control chart's, by serial and by date;
    // a unit's history across its firmware; one offscreen screenshot to look at.
    void trendViewDrawsCoresTrendAndAUnitsHistory()
    {
        qputenv("STARBENCH_ARCHIVE_READ_SERVICE", service_.toUtf8());
        ReviewerWindow window(dir_.filePath(QStringLiteral("empty-library")));
        ArchiveTrendView *view = window.openArchiveTrends();
        qunsetenv("STARBENCH_ARCHIVE_READ_SERVICE");
        auto *status = view->findChild<QLabel *>(QStringLiteral("trendStatus"));
        view->findChild<QLineEdit *>(QStringLiteral("trendQuantity"))->setText(QStringLiteral("nope.x"));
        QTest::mouseClick(view->findChild<QPushButton *>(QStringLiteral("trendShow")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("No archived session has the figure nope.x"), 20000);
        QVERIFY(!view->chartData());

        view->findChild<QLineEdit *>(QStringLiteral("trendQuantity"))->setText(QStringLiteral("te_single.x"));
        QTest::mouseClick(view->findChild<QPushButton *>(QStringLiteral("trendShow")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(view->chartData().has_value(), 20000);
        archive::Connection connection(archive::ArchiveTarget{service_.toStdString()});
        const archive::Trend expected = archive::trend(connection, "te_single.x");
        const TrendChartData &chart = *view->chartData();
        QCOMPARE(chart.labels, (QStringList{QStringLiteral("SN-A"), QStringLiteral("SN-B"), QStringLiteral("SN-A")}));
        QCOMPARE(chart.x, (QVector<double>{0.0, 1.0, 2.0}));
        QCOMPARE(chart.value_arcsec.size(), 3);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(chart.value_arcsec[i], expected.points[static_cast<std::size_t>(i)].value_arcsec);
        QCOMPARE(chart.limit_arcsec, (QVector<double>{5.0, 1.0, 5.0}));
        QCOMPARE(chart.mean_arcsec, expected.mean_arcsec);
        QCOMPARE(chart.sigma_arcsec, expected.sigma_arcsec);
        QVERIFY(chart.sigma_arcsec > 0.0);
        QCOMPARE(chart.upper_control_arcsec, expected.mean_arcsec + 3.0 * expected.sigma_arcsec);
        QCOMPARE(chart.lower_control_arcsec, expected.mean_arcsec - 3.0 * expected.sigma_arcsec);
        QVERIFY(chart.out_of_control.isEmpty()); // three points cannot lie 3 sigma out
        int with_interval = 0;
        for (const archive::TrendPoint &p : expected.points)
            with_interval += p.lower_arcsec && p.upper_arcsec ? 1 : 0;
        QCOMPARE(chart.with_interval.size(), with_interval);
        QVERIFY2(status->text().startsWith(QStringLiteral("te_single.x in 3 sessions: mean ")), qPrintable(status->text()));
        QVERIFY(status->text().endsWith(QStringLiteral("0 out of control")));
        QCOMPARE(view->plot()->axisScaleDraw(QwtAxis::XBottom)->label(1.0).text(), QStringLiteral("SN-B"));

        view->findChild<QComboBox *>(QStringLiteral("trendAxis"))->setCurrentIndex(1);
        QCOMPARE(view->chartData()->axis, TrendAxis::Date);
        QCOMPARE(view->chartData()->x[1],
                 QwtDate::toDouble(QDateTime::fromString(QString::fromStdString(expected.points[1].created_utc),
                                                         Qt::ISODate)));
        QVERIFY(view->chartData()->x[2] >= view->chartData()->x[1]);

        view->findChild<QLineEdit *>(QStringLiteral("historySerial"))->setText(QStringLiteral("SN-A"));
        QTest::mouseClick(view->findChild<QPushButton *>(QStringLiteral("historyShow")), Qt::LeftButton);
        auto *history_status = view->findChild<QLabel *>(QStringLiteral("historyStatus"));
        QTRY_COMPARE_WITH_TIMEOUT(history_status->text(), QStringLiteral("2 sessions of SN-A, firmware 1.0, 1.1"), 20000);
        auto *history = view->findChild<QTableWidget *>(QStringLiteral("historyTable"));
        QCOMPARE(history->rowCount(), 2);
        QCOMPARE(history->item(0, 2)->text(), QStringLiteral("1.0"));
        QCOMPARE(history->item(1, 2)->text(), QStringLiteral("1.1"));
        QCOMPARE(history->item(0, 4)->text(), QStringLiteral("Ann"));
        QCOMPARE(history->item(1, 6)->text(), QStringLiteral("PASS"));

        view->findChild<QComboBox *>(QStringLiteral("trendAxis"))->setCurrentIndex(0);
        const QString shot = QStringLiteral("/tmp/starbench-archive-trend.png");
        QVERIFY(view->window()->grab().save(shot));
        const QImage image(shot);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 900 && image.height() >= 600);
    }

    void anArchivedSessionOpensAsAFileVerified()
    {
        qputenv("STARBENCH_ARCHIVE_READ_SERVICE", service_.toUtf8());
        ReviewerWindow window(dir_.filePath(QStringLiteral("empty-library")));
        ArchiveDialog *dialog = window.openArchiveDialog();
        qunsetenv("STARBENCH_ARCHIVE_READ_SERVICE");
        auto *table = dialog->findChild<QTableWidget *>(QStringLiteral("archiveTable"));
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 3, 20000);
        QCOMPARE(dialog->findChild<QLabel *>(QStringLiteral("archiveStatus"))->text(),
                 QStringLiteral("3 archived sessions"));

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
                 sha_.value(QStringLiteral("SN-B-1.0")));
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
