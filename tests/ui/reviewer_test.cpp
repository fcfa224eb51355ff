// The session reviewer on sessions recorded by the real starbench executable: the
// library, its filters, opening a session (figures equal `starbench analyze --json`'s),
// re-analysis and saving it, a tampered and a garbage file, two sessions side by side
// and the report export.
#include "../support/held_session.h"
#include "reviewer_sessions.h"
#include "core/campaign/campaign_json.h"
#include "ui/report/report_format.h"
#include "ui/reviewer/camera_estimate_view.h"
#include "ui/reviewer/comparison_view.h"
#include "ui/reviewer/library_panel.h"
#include "ui/reviewer/library_trend_view.h"
#include "ui/reviewer/reanalysis_panel.h"
#include "ui/reviewer/review_plots_panel.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "core/session/session_store.h"
#include "ui/reviewer/session_overview.h"
#include "ui/reviewer/session_review.h"
#include "ui/reviewer/session_summary.h"
#include "ui/reviewer/session_view.h"

#include <QFile>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cmath>

using namespace starbench;
using namespace starbench::ui;
using namespace reviewer_sessions;

class ReviewerTest : public QObject {
    Q_OBJECT

private:
    QString path(const char *name) const { return dir_.filePath(QString::fromLatin1(name)); }

    const SessionSummary *listed(ReviewerWindow &w, const char *name) const
    {
        const int row = w.controller().library().rowOfPath(path(name));
        return row < 0 ? nullptr : &w.controller().library().summaryAt(row);
    }

    // Opens a session in the window and waits until it is read and analysed.
    static bool openAndWait(ReviewerWindow &w, const QString &file)
    {
        QSignalSpy opened(&w.controller(), &ReviewerController::sessionOpened);
        w.openSessionFile(file);
        return opened.wait(60000) && w.controller().current() && w.controller().current()->path == file;
    }

    QTemporaryDir dir_;

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const QString error = recordReviewerSessions(dir_.path());
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }

    void libraryListsEverySessionWithItsFacts()
    {
        ReviewerWindow w(dir_.path());
        QSignalSpy done(&w.controller().scanner(), &SessionLibraryScanner::finished);
        QSignalSpy progress(&w.controller().scanner(), &SessionLibraryScanner::progress);
        QVERIFY(done.wait(60000));
        QCOMPARE(w.controller().library().rowCount(), 6);
        QVERIFY(!w.controller().scanner().wasCancelled());
        QVERIFY(!progress.isEmpty());
        QCOMPARE(progress.back().at(0).toInt(), 6);  // done of total
        QCOMPARE(progress.back().at(1).toInt(), 6);

        const SessionSummary *a = listed(w, "a.starbench");
        QVERIFY(a);
        QCOMPARE(a->uut_serial, QStringLiteral("SN-A"));
        QCOMPARE(a->uut_model, QStringLiteral("ST-16"));
        QCOMPARE(a->operator_name, QStringLiteral("Ada"));
        QCOMPARE(a->procedure, QStringLiteral("te-single"));
        QCOMPARE(a->verdict, SessionVerdict::Pass);
        QCOMPARE(a->integrity, SessionIntegrityState::Verified);
        QVERIFY(a->created.isValid());

        const SessionSummary *b = listed(w, "b.starbench");
        QVERIFY(b);
        QCOMPARE(b->uut_serial, QStringLiteral("SN-B"));
        QCOMPARE(b->procedure, QStringLiteral("te-static"));
        QCOMPARE(b->verdict, SessionVerdict::Fail);
        QVERIFY(b->failed_checks >= 1);
        const SessionSummary *d = listed(w, "d.starbench");
        QVERIFY(d);
        QCOMPARE(d->verdict, SessionVerdict::NoLimits);

        const SessionSummary *garbage = listed(w, "garbage.starbench");
        QVERIFY(garbage);
        QCOMPARE(garbage->integrity, SessionIntegrityState::Damaged);
        QVERIFY2(garbage->problem.contains(QStringLiteral("not a StarBench session")), qPrintable(garbage->problem));

        const SessionSummary *tampered = listed(w, "tampered.starbench");
        QVERIFY(tampered);
        QCOMPARE(tampered->integrity, SessionIntegrityState::Tampered);
        QVERIFY2(tampered->problem.contains(QStringLiteral("digest mismatch")), qPrintable(tampered->problem));

        // The table shows it as such.
        const QModelIndex integrity = w.controller().library().index(w.controller().library().rowOfPath(path("garbage.starbench")),
                                                                     SessionLibraryModel::Integrity);
        QCOMPARE(integrity.data().toString(), QStringLiteral("DAMAGED"));
    }

    // An open session is "OPEN" only while every commit is intact: one that lost commits
    // is listed, bannered and reported as not verified.
    void anOpenSessionThatLostCommitsIsNotVerified()
    {
        QTemporaryDir held_dir;
        const QString held = held_dir.filePath(QStringLiteral("held.starbench"));
        const QString error = starbench::testing_support::recordHeldSession(held);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const SessionSummary intact = summariseSessionFile(held);
        QCOMPARE(intact.integrity, SessionIntegrityState::Open);
        QVERIFY2(intact.problem.isEmpty(), qPrintable(intact.problem));

        QVERIFY(starbench::testing_support::advanceCommitRecord(held, 2));
        const SessionSummary lost = summariseSessionFile(held);
        QCOMPARE(lost.integrity, SessionIntegrityState::Tampered);
        QVERIFY2(lost.problem.contains(QStringLiteral("2 committed steps lost")), qPrintable(lost.problem));
        QCOMPARE(integrityStateName(lost.integrity), QStringLiteral("NOT VERIFIED"));

        const SessionIntegrity integrity =
            makeSqliteSessionStorage()->open(held.toStdString(), SessionOpenMode::ReadOnly)->integrity();
        const QString banner = integrityBannerText(integrity);
        QVERIFY2(banner.contains(QStringLiteral("OPEN and NOT VERIFIED")) && banner.contains(QStringLiteral("committed steps lost")),
                 qPrintable(banner));
    }

    void filtersNarrowTheLibrary()
    {
        ReviewerWindow w(dir_.path());
        QSignalSpy done(&w.controller().scanner(), &SessionLibraryScanner::finished);
        QVERIFY(done.wait(60000));
        SessionLibraryFilter &filter = w.controller().filter();
        const auto shown = [&](const LibraryFilterCriteria &c) {
            filter.setCriteria(c);
            return filter.rowCount();
        };
        QCOMPARE(shown({}), 6);
        LibraryFilterCriteria serial;
        serial.uut_serial = QStringLiteral("sn-b");
        QCOMPARE(shown(serial), 1);
        LibraryFilterCriteria procedure;
        procedure.procedure = QStringLiteral("te-single");
        QCOMPARE(shown(procedure), 3);  // a, c and the tampered copy of a
        LibraryFilterCriteria failing;
        failing.outcome = LibraryFilterCriteria::Outcome::Fail;
        QCOMPARE(shown(failing), 1);
        QCOMPARE(filter.index(0, SessionLibraryModel::Serial).data().toString(), QStringLiteral("SN-B"));
        LibraryFilterCriteria passing;
        passing.outcome = LibraryFilterCriteria::Outcome::Pass;
        passing.procedure = QStringLiteral("te-single");
        QCOMPARE(shown(passing), 3);
        const QDate today = QDateTime::currentDateTimeUtc().date();
        LibraryFilterCriteria recent;
        recent.from = today.addDays(-1);
        recent.to = today.addDays(1);
        QCOMPARE(shown(recent), 5);  // every readable session; the garbage file has no date
        LibraryFilterCriteria future;
        future.from = today.addDays(2);
        QCOMPARE(shown(future), 0);
        LibraryFilterCriteria search;
        search.search = QStringLiteral("garbage");
        QCOMPARE(shown(search), 1);
        search.search = QStringLiteral("ada");  // the operator, case-insensitively
        QCOMPARE(shown(search), 3);  // a, c and the copy of a

        // Through the panel's search box, as typed.
        w.library().searchBox().setText(QStringLiteral("te-static"));
        QCOMPARE(filter.rowCount(), 1);
    }

    void openingShowsTheFiguresOfAnalyzeJson()
    {
        const Outcome analysed = runStarbench({QStringLiteral("analyze"), path("a.starbench"), QStringLiteral("--json")});
        QVERIFY2(analysed.exit_code == 0, qPrintable(analysed.err));
        const QJsonArray figures = QJsonDocument::fromJson(analysed.out.toUtf8()).object().value(QStringLiteral("figures")).toArray();
        QVERIFY(figures.size() >= 4);

        ReviewerWindow w(dir_.path());
        QVERIFY(openAndWait(w, path("a.starbench")));
        SessionView &view = w.sessionView();
        QVERIFY2(view.integrityText().contains(QStringLiteral("Raw data VERIFIED")), qPrintable(view.integrityText()));
        QCOMPARE(view.overview().fieldText(QStringLiteral("Unit serial")), QStringLiteral("SN-A"));
        QCOMPARE(view.overview().fieldText(QStringLiteral("Procedure")), QStringLiteral("te-single"));

        ResultsTableModel &results = view.results();
        QCOMPARE(results.rowCount(), static_cast<int>(figures.size()));
        for (const QJsonValue &f : figures) {
            const QJsonObject figure = f.toObject();
            const std::string quantity = figure.value(QStringLiteral("quantity")).toString().toStdString();
            const int row = results.rowOf(quantity);
            QVERIFY2(row >= 0, quantity.c_str());
            const double expected = figure.value(QStringLiteral("value_arcsec")).toDouble();
            const double shown = results.index(row, ResultsTableModel::Value).data(ResultsTableModel::kValueRole).toDouble();
            QVERIFY2(std::abs(shown - expected) <= 1e-12 * std::max(1.0, std::abs(expected)),
                     qPrintable(QStringLiteral("%1: %2 shown, %3 from analyze").arg(QString::fromStdString(quantity)).arg(shown).arg(expected)));
            QCOMPARE(results.index(row, ResultsTableModel::Value).data().toString(), formatArcsec(expected));
            QCOMPARE(results.index(row, ResultsTableModel::Term).data().toString(), figure.value(QStringLiteral("ecss_term")).toString());
            // The level beside the value, as the JSON states it.
            QCOMPARE(results.index(row, ResultsTableModel::Level).data().toString(),
                     sigmaLevelText(sigmaLevelFromName(figure.value(QStringLiteral("sigma_level")).toString().toStdString())));
        }
        QCOMPARE(results.index(results.rowOf("te_single.x"), ResultsTableModel::Verdict).data().toString(), QStringLiteral("PASS"));
        QCOMPARE(view.storedAnalyses().rowCount(), 1);
        QCOMPARE(view.storedAnalyses().item(0, 3)->text(), QStringLiteral("all 1 PASS"));
        QCOMPARE(results.index(results.rowOf("te_single.y"), ResultsTableModel::Verdict).data().toString(), QStringLiteral("no limit"));

        const QStringList plots = view.plots().plotTitles();
        for (const char *title : {"TE sigma map", "TE sigma per position", "TE centroid scatter", "Lab conditions"})
            QVERIFY2(plots.contains(QString::fromLatin1(title)), qPrintable(plots.join(QStringLiteral(", "))));
        QVERIFY2(view.plots().failedPlots().isEmpty(), qPrintable(view.plots().failedPlots().join(QStringLiteral("; "))));
        QCOMPARE(view.events().rowCount(), queryCount(path("a.starbench"), "SELECT count(*) FROM events"));
        QCOMPARE(view.environment().rowCount(), queryCount(path("a.starbench"), "SELECT count(*) FROM environment"));
        QVERIFY(view.environment().rowCount() > 0);

        // The static-pattern session has its own plot, and its failed check.
        QVERIFY(openAndWait(w, path("b.starbench")));
        QVERIFY2(view.plots().plotTitles().contains(QStringLiteral("Attitude error series")),
                 qPrintable(view.plots().plotTitles().join(QStringLiteral(", "))));
        QVERIFY(!view.plots().plotTitles().contains(QStringLiteral("TE sigma map")));
        QCOMPARE(view.results().index(view.results().rowOf("te_static.x"), ResultsTableModel::Verdict).data().toString(),
                 QStringLiteral("FAIL"));

        // And the LSFE session its surfaces, residual map and vectors.
        QVERIFY(openAndWait(w, path("d.starbench")));
        for (const char *title : {"LSFE error surface, total", "LSFE error surface, X", "LSFE residual map", "LSFE error vectors"})
            QVERIFY2(view.plots().plotTitles().contains(QString::fromLatin1(title)),
                     qPrintable(view.plots().plotTitles().join(QStringLiteral(", "))));
        QVERIFY2(view.plots().failedPlots().isEmpty(), qPrintable(view.plots().failedPlots().join(QStringLiteral("; "))));
        // Its camera estimate: every estimate with its standard error, the held principal
        // point and why, the largest correlations and the condition number.
        const QJsonObject camera = QJsonDocument::fromJson(runStarbench({QStringLiteral("analyze"), path("d.starbench"),
                                                                         QStringLiteral("--json")})
                                                               .out.toUtf8())
                                       .object()["details"].toObject()["lsfe"].toObject()["camera"].toObject();
        const QJsonArray parameters = camera["parameters"].toArray();
        QVERIFY(!parameters.isEmpty());
        CameraEstimateView &shown = view.camera();
        QCOMPARE(shown.parameters().rowCount(), static_cast<int>(parameters.size()));
        for (int row = 0; row < shown.parameters().rowCount(); ++row) {
            const QJsonObject p = parameters[row].toObject();
            QCOMPARE(shown.parameters().item(row, 0)->text(), calibrationParameterName(p["name"].toString().toStdString()));
            QCOMPARE(shown.parameters().item(row, 1)->text(), formatNumber(p["value"].toDouble(), 4));
            QCOMPARE(shown.parameters().item(row, 2)->text(), formatNumber(p["std_error"].toDouble(), 4));
        }
        QCOMPARE(shown.correlations().rowCount(), static_cast<int>(camera["largest_correlations"].toArray().size()));
        QVERIFY2(shown.summaryText().contains(formatNumber(camera["condition_number"].toDouble(), 1)),
                 qPrintable(shown.summaryText()));
        QVERIFY2(shown.summaryText().contains(camera["principal_point_estimated"].toBool() ? QStringLiteral("was estimated")
                                                                                           : QStringLiteral("was held")),
                 qPrintable(shown.summaryText()));
        // A session without an LSFE says so.
        QVERIFY(openAndWait(w, path("a.starbench")));
        QCOMPARE(view.camera().parameters().rowCount(), 0);
        QVERIFY(view.camera().summaryText().contains(QStringLiteral("No LSFE")));
    }

    void reanalysisAddsAResultThatDiffersWhereItShould()
    {
        const QString file = path("c.starbench");
        const int before = queryCount(file, "SELECT count(*) FROM analyses");
        QCOMPARE(before, 1);  // the run's own
        ReviewerWindow w(dir_.path());
        QVERIFY(openAndWait(w, file));
        ReanalysisPanel &panel = w.sessionView().reanalysis();

        // A value that is not of the option's type is refused, naming the option.
        QVERIFY(panel.setOption(QStringLiteral("hsfe.trend_order"), QStringLiteral("banana")));
        panel.startReanalysis();
        QVERIFY2(panel.statusText().contains(QStringLiteral("hsfe.trend_order")), qPrintable(panel.statusText()));
        panel.resetOptions();

        QVERIFY(panel.setOption(QStringLiteral("te.equivalent_stars"), QStringLiteral("4")));
        QSignalSpy reanalysed(&w.controller(), &ReviewerController::reanalysed);
        panel.startReanalysis();
        QVERIFY(reanalysed.wait(60000));
        const std::vector<FigureComparisonRow> &rows = w.controller().reanalysisComparison();
        const auto row = [&rows](const char *quantity) -> const FigureComparisonRow * {
            for (const FigureComparisonRow &r : rows)
                if (r.quantity == quantity)
                    return &r;
            return nullptr;
        };
        // Formula 13 divides by sqrt(N): from 13 to 4 stars the equivalent TE grows by sqrt(13/4).
        const FigureComparisonRow *equivalent = row("te_equivalent.x");
        QVERIFY(equivalent && equivalent->ratio);
        QVERIFY2(std::abs(*equivalent->ratio - std::sqrt(13.0 / 4.0)) < 1e-9, qPrintable(QString::number(*equivalent->ratio)));
        // The row names both star counts, and the table shows it.
        QCOMPARE(equivalent->label, std::string("TE 13 stars X → TE 4 stars X"));
        const int shown = [&] {
            for (int r = 0; r < panel.comparison().rowCount(); ++r)
                if (panel.comparison().index(r, 0).data().toString().contains(QStringLiteral("TE 4 stars X")))
                    return r;
            return -1;
        }();
        QVERIFY(shown >= 0);
        const FigureComparisonRow *single = row("te_single.x");
        QVERIFY(single && single->difference_arcsec);
        QCOMPARE(*single->difference_arcsec, 0.0);
        const std::vector<std::string> differing = differingQuantities(rows);
        QCOMPARE(differing.size(), std::size_t{2});  // te_equivalent.x and .y
        QCOMPARE(panel.comparison().rowCount(), static_cast<int>(rows.size()));

        QSignalSpy saved(&w.controller(), &ReviewerController::reanalysisSaved);
        panel.saveResult();
        QVERIFY(saved.wait(60000));
        QCOMPARE(queryCount(file, "SELECT count(*) FROM analyses"), before + 1);
        QCOMPARE(w.controller().current()->analyses.size(), std::size_t(before + 1));
        QVERIFY(w.controller().current()->analyses.back().options_json.find("\"te.equivalent_stars\":\"4\"") != std::string::npos);
        QCOMPARE(w.sessionView().storedAnalyses().rowCount(), before + 1);
        // The raw data is untouched: the session still verifies.
        const Outcome verified = runStarbench({QStringLiteral("verify"), file});
        QVERIFY2(verified.exit_code == 0, qPrintable(verified.err));
    }

    // Two results at different levels (an older session's mixed combination, a new 3-sigma
    // one) are shown side by side with their levels, but neither subtracted nor divided.
    void figuresAtDifferentLevelsAreNotCompared()
    {
        const auto figure = [](const char *quantity, const char *label, double value_arcsec, SigmaLevel level) {
            ResultFigure f;
            f.quantity = quantity;
            f.label = label;
            f.value_arcsec = value_arcsec;
            f.level = level;
            return f;
        };
        const ResultFigure old_combined = figure("combined.x", "single star X", 2.37, SigmaLevel::Mixed);
        const ResultFigure new_combined = figure("combined.x", "single star X", 6.74, SigmaLevel::Three);
        const ResultFigure te = figure("te_single.x", "TE single star X", 0.5, SigmaLevel::Three);
        const ResultFigure te_b = figure("te_single.x", "TE single star X", 0.6, SigmaLevel::Three);
        const std::vector<FigureComparisonRow> rows = compareFigures({old_combined, te}, {}, {new_combined, te_b}, {});
        QCOMPARE(rows.size(), std::size_t{2});
        QVERIFY(!rows[0].difference_arcsec && !rows[0].ratio);
        QVERIFY(rows[1].ratio && std::abs(*rows[1].ratio - 1.2) < 1e-12);
        QCOMPARE(differingQuantities(rows, 1.0), std::vector<std::string>{"combined.x"});
        FigureComparisonModel model;
        model.setComparison(rows, QStringLiteral("A"), QStringLiteral("B"));
        QCOMPARE(model.index(0, FigureComparisonModel::A).data().toString(), QStringLiteral("2.370 mixed"));
        QCOMPARE(model.index(0, FigureComparisonModel::B).data().toString(), QStringLiteral("6.740 3σ"));
        QCOMPARE(model.index(0, FigureComparisonModel::Ratio).data().toString(), QStringLiteral("—"));
    }

    // A result saved by an older version (schema 2) still opens: its "bias total angle"
    // reads as the mean error angle it was, its LSFE at 1 sigma, its combination mixed, and
    // its limit on bias.total, which this version refuses, is left out of the re-analysis's
    // limits while the others are kept.
    void anOlderSavedResultStillOpensUnderTodaysNames()
    {
        const std::string v2 = R"json({"schema": "starbench.result", "version": 2, "software_version": "0.1.0",
            "created_utc": "2026-12-01T00:00:00Z", "procedure": "acceptance", "options": {},
            "figures": [
              {"quantity": "lsfe.x", "label": "LSFE X", "ecss_term": "FOV spatial error", "value_arcsec": 2.2},
              {"quantity": "bias.total", "label": "bias total angle", "ecss_term": "bias", "value_arcsec": 2.6},
              {"quantity": "combined.x", "label": "single star X", "ecss_term": "total (TE + HSFE + LSFE)",
               "value_arcsec": 2.37},
              {"quantity": "n_star.z", "label": "9 stars Z (geometry)", "ecss_term": "total (TE + HSFE + LSFE)",
               "value_arcsec": 6.2, "interval_arcsec": {"lower": 6.1, "upper": 6.3, "level": 0.95}}],
            "checks": [
              {"quantity": "bias.total", "ecss_term": "bias", "value_arcsec": 2.6, "limit_arcsec": 1.0, "pass": false},
              {"quantity": "lsfe.x", "ecss_term": "FOV spatial error", "value_arcsec": 2.2, "limit_arcsec": 3.0,
               "pass": true}],
            "notes": [], "completeness": [], "not_analysed": [], "complete": true, "details": {}})json";
        const StoredResult old = storedResultFromJson(v2);
        QCOMPARE(old.figures.size(), std::size_t{4});
        QCOMPARE(old.figures[0].level, SigmaLevel::One);
        QCOMPARE(old.figures[1].quantity, std::string("lsfe.mean_angle"));
        QCOMPARE(old.figures[1].label, std::string("mean error angle (magnitude)"));
        QCOMPARE(old.figures[1].level, SigmaLevel::Mean);
        QCOMPARE(old.figures[2].level, SigmaLevel::Mixed);
        QVERIFY(old.figures[3].model_based && !old.figures[3].has_interval);
        QCOMPARE(old.checks[0].quantity, std::string("lsfe.mean_angle"));
        QCOMPARE(old.checks[1].level, SigmaLevel::One);  // a version-2 check compared the 1-sigma LSFE
        AnalysisRecord record;
        record.result_json = v2;
        const SpecificationLimits limits = limitsOfLatestAnalysis({record});
        QCOMPARE(limits.size(), std::size_t{1});
        QCOMPARE(limits.at("lsfe.x"), 3.0);
    }

    void tamperedCopyShowsTheIntegrityError()
    {
        ReviewerWindow w(dir_.path());
        QVERIFY(openAndWait(w, path("tampered.starbench")));
        const QString banner = w.sessionView().integrityText();
        QVERIFY2(banner.contains(QStringLiteral("NOT VERIFIED")) && banner.contains(QStringLiteral("digest mismatch")),
                 qPrintable(banner));
        QVERIFY(!w.controller().current()->trustworthy());
        ResultsTableModel &results = w.sessionView().results();
        QVERIFY(results.rowCount() > 0);
        QVERIFY2(results.index(0, ResultsTableModel::Value).data().toString().contains(QStringLiteral("unverified")),
                 qPrintable(results.index(0, ResultsTableModel::Value).data().toString()));
        QCOMPARE(results.index(results.rowOf("te_single.x"), ResultsTableModel::Verdict).data().toString(),
                 QStringLiteral("PASS (unverified)"));
        QVERIFY2(w.lastMessage().contains(QStringLiteral("integrity check FAILED")), qPrintable(w.lastMessage()));

        // No result is added to data that failed its check.
        QSignalSpy reanalysed(&w.controller(), &ReviewerController::reanalysed);
        QVERIFY(w.controller().reanalyse({{"te.equivalent_stars", "5"}}));
        QVERIFY(reanalysed.wait(60000));
        QSignalSpy refused(&w.controller(), &ReviewerController::saveFailed);
        QVERIFY(w.controller().saveReanalysis());
        QVERIFY(refused.wait(60000));
        QVERIFY2(refused.front().front().toString().contains(QStringLiteral("integrity")), qPrintable(refused.front().front().toString()));
        QCOMPARE(queryCount(path("tampered.starbench"), "SELECT count(*) FROM analyses"), 1);
    }

    void garbageFileIsReportedNotOpened()
    {
        ReviewerWindow w(dir_.path());
        QSignalSpy failed(&w.controller(), &ReviewerController::openFailed);
        w.openSessionFile(path("garbage.starbench"));
        QVERIFY(failed.wait(30000));
        QVERIFY(!w.controller().current());
        QVERIFY2(w.lastMessage().contains(QStringLiteral("not a StarBench session")), qPrintable(w.lastMessage()));
        QVERIFY(!w.exportReport(path("nothing.html")));
        QVERIFY(!QFile::exists(path("nothing.html")));
    }

    // The folder's trend reads the session files on the pool: showTrend() returns before any
    // is read, the window keeps handling events meanwhile, and a second request supersedes
    // the first (one trend shown, the latest).
    void folderTrendReadsTheFilesOffTheUiThread()
    {
        ReviewerWindow w(dir_.path());
        QSignalSpy done(&w.controller().scanner(), &SessionLibraryScanner::finished);
        QVERIFY(done.wait(60000));
        LibraryTrendView *trend = w.openLibraryTrend();
        QSignalSpy shown(trend, &LibraryTrendView::trendShown);
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&ticks] { ++ticks; });
        ticker.start(0);
        trend->setQuery(QStringLiteral("nope.x"), QString());
        trend->showTrend();
        trend->setQuery(QStringLiteral("te_single.x"), QStringLiteral("ST-16"));
        trend->showTrend();
        QVERIFY(trend->isReading());
        QVERIFY(!trend->chartData());
        QVERIFY2(trend->statusText().startsWith(QStringLiteral("Reading ")), qPrintable(trend->statusText()));
        QTRY_VERIFY_WITH_TIMEOUT(!trend->isReading(), 60000);
        ticker.stop();
        QVERIFY(ticks > 0);
        QCOMPARE(shown.count(), 1);
        QVERIFY2(trend->chartData().has_value(), qPrintable(trend->statusText()));
        // a and c (the tampered copy of a is left out): the model's te-single sessions.
        QVERIFY(trend->chartData()->value_arcsec.size() >= 2);
        QVERIFY(trend->chartData()->labels.contains(QStringLiteral("SN-A")));
        w.close();
    }

    void sideBySideShowsBoth()
    {
        ReviewerWindow w(dir_.path());
        QSignalSpy ready(&w.controller(), &ReviewerController::comparisonReady);
        w.compareSessionFiles(path("a.starbench"), path("c.starbench"));
        QVERIFY(ready.wait(60000));
        const auto a = w.controller().comparedA();
        const auto c = w.controller().comparedB();
        QVERIFY(a && c && a->result && c->result);
        const double a_x = resultFigures(*a->result).front().value_arcsec;
        const double c_x = resultFigures(*c->result).front().value_arcsec;
        FigureComparisonModel &table = w.comparisonView().comparison();
        QCOMPARE(table.rowCount(), static_cast<int>(resultFigures(*a->result).size()));
        QCOMPARE(table.index(0, FigureComparisonModel::A).data(FigureComparisonModel::kValueRole).toDouble(), a_x);
        QCOMPARE(table.index(0, FigureComparisonModel::B).data(FigureComparisonModel::kValueRole).toDouble(), c_x);
        QCOMPARE(table.index(0, FigureComparisonModel::Difference).data(FigureComparisonModel::kValueRole).toDouble(), c_x - a_x);
        QCOMPARE(table.index(0, FigureComparisonModel::Ratio).data(FigureComparisonModel::kValueRole).toDouble(), c_x / a_x);
        QVERIFY(a_x != c_x);  // two recordings, two noise draws
        QVERIFY(w.comparisonView().sideText(0).contains(QStringLiteral("a.starbench")));
        QVERIFY(w.comparisonView().sideText(1).contains(QStringLiteral("c.starbench")));

        // Their plots overlaid: A's and B's curve on the same axes, named in a legend.
        const ComparisonView &view = w.comparisonView();
        const qsizetype te_plot = view.overlayTitles().indexOf(QStringLiteral("TE sigma per position"));
        QVERIFY2(te_plot >= 0, qPrintable(view.overlayTitles().join(QStringLiteral(", "))));
        QwtPlot *plot = view.overlayPlots()[std::size_t(te_plot)];
        QVERIFY(plot->legend() != nullptr);
        const QwtPlotItemList curves = plot->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 2);
        const std::shared_ptr<const ReviewedSession> sides[2] = {a, c};
        for (int i = 0; i < 2; ++i) {
            const auto *curve = static_cast<const QwtPlotCurve *>(curves[i]);
            QCOMPARE(curve->title().text(), QStringLiteral("%1: SN-A").arg(QLatin1Char(i == 0 ? 'A' : 'B')));
            QCOMPARE(curve->dataSize(), sides[i]->result->te_positions.size());
            QCOMPARE(curve->dataSize(), std::size_t{4});
            const TePositionSummary &first = sides[i]->result->te_positions.front();
            QCOMPARE(curve->sample(0).y(), std::hypot(first.sigma_x_px, first.sigma_y_px) * sides[i]->result->pixel_angle_arcsec);
        }
        QVERIFY(curves[0]->title() != curves[1]->title());
        const qsizetype lab_plot = view.overlayTitles().indexOf(QStringLiteral("Lab temperature"));
        QVERIFY(lab_plot >= 0);
        const QwtPlotItemList lab = view.overlayPlots()[std::size_t(lab_plot)]->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(lab.size(), 2);
        QCOMPARE(static_cast<const QwtPlotCurve *>(lab[0])->dataSize(), a->environment.size());
        QCOMPARE(static_cast<const QwtPlotCurve *>(lab[1])->dataSize(), c->environment.size());

        // Two procedures: each side's figures, the other side empty.
        w.compareSessionFiles(path("a.starbench"), path("b.starbench"));
        QVERIFY(ready.wait(60000));
        bool a_only = false, b_only = false;
        for (const FigureComparisonRow &r : w.controller().comparison()) {
            a_only = a_only || (r.quantity == "te_single.x" && r.a_arcsec && !r.b_arcsec);
            b_only = b_only || (r.quantity == "te_static.x" && !r.a_arcsec && r.b_arcsec);
        }
        QVERIFY(a_only && b_only);
        QVERIFY2(w.comparisonView().statusText().contains(QStringLiteral("Different procedures")),
                 qPrintable(w.comparisonView().statusText()));
        // Only the plots both have: no TE sigma per position of the static pattern.
        QVERIFY(!w.comparisonView().overlayTitles().contains(QStringLiteral("TE sigma per position")));
    }

    void reportExportWritesHtml()
    {
        ReviewerWindow w(dir_.path());
        QVERIFY(openAndWait(w, path("a.starbench")));
        const QString html = path("review.html");
        QVERIFY2(w.exportReport(html), qPrintable(w.lastMessage()));
        QFile file(html);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.size() > 10000);
        QVERIFY(text.contains(QStringLiteral("SN-A")));
        QVERIFY(text.contains(QStringLiteral("Raw data VERIFIED")));
        QVERIFY(text.contains(formatArcsec(resultFigures(*w.controller().current()->result).front().value_arcsec)));
    }
};

QTEST_MAIN(ReviewerTest)
#include "reviewer_test.moc"
