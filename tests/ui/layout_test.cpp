// The windows fit the screen they open on. The program runs once per screen size, the
// offscreen platform's screen set by a configuration file (tests/ui/screens/): 1366 x 768
// (a laptop) and 1920 x 1080. The wizard opens large but within the screen and keeps
// within it on every page; the results table shows every figure; the lab plot's axis
// titles are read whole, in °C; no column header is cut; the reviewer stays within the
// screen with two sessions side by side.
#include "wizard_test_support.h"

#include "ui/layout/screen_fit.h"
#include "ui/reviewer/comparison_view.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_timeline_view.h"
#include "ui/reviewer/session_view.h"

#include <QHeaderView>
#include <QScreen>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <qwt_plot.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kTeSingle{{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                       {QStringLiteral("te_single.captures"), QStringLiteral("20")}};

QString describe(const QRect &r)
{
    return QStringLiteral("%1,%2 %3x%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

// Every column at least as wide as its header's text needs.
QString clippedHeaders(const QTableView &table)
{
    QStringList clipped;
    const QHeaderView *header = table.horizontalHeader();
    for (int i = 0; i < header->count(); ++i) {
        if (header->isSectionHidden(i))
            continue;
        const int hint = header->sectionSizeHint(i);
        if (header->sectionSize(i) < hint)
            clipped << QStringLiteral("%1 (%2 < %3 px)")
                           .arg(table.model()->headerData(i, Qt::Horizontal).toString())
                           .arg(header->sectionSize(i))
                           .arg(hint);
    }
    return clipped.join(QStringLiteral(", "));
}

// An axis long enough for its title: the title is drawn along the axis.
bool axisTitleFits(const QwtPlot &plot, QwtAxisId axis, QString &why)
{
    const QwtScaleWidget *widget = plot.axisWidget(axis);
    const QwtText title = widget->title();
    const int needed = QFontMetrics(title.font()).horizontalAdvance(title.text());
    const int length = axis == QwtAxis::YLeft || axis == QwtAxis::YRight ? widget->height() : widget->width();
    why = QStringLiteral("\"%1\" needs %2 px, the axis is %3 px").arg(title.text()).arg(needed).arg(length);
    return needed <= length;
}

} // namespace

class LayoutTest : public QObject {
    Q_OBJECT

    QRect available_;

    void checkWithinScreen(QWidget &window, const char *what)
    {
        QVERIFY2(available_.contains(window.frameGeometry()),
                 qPrintable(
                     QStringLiteral("%1 at %2 on a screen of %3")
                         .arg(QLatin1String(what), describe(window.frameGeometry()), describe(available_))));
        const QSize minimum = window.minimumSizeHint();
        QVERIFY2(minimum.width() <= available_.width() && minimum.height() <= available_.height(),
                 qPrintable(QStringLiteral("%1 needs at least %2x%3")
                                .arg(QLatin1String(what))
                                .arg(minimum.width())
                                .arg(minimum.height())));
    }

private slots:
    void initTestCase()
    {
        // The screen asked for (the test's environment) is the screen there is.
        const QByteArray asked = qgetenv("STARBENCH_TEST_SCREEN");
        QVERIFY2(!asked.isEmpty(), "STARBENCH_TEST_SCREEN (WIDTHxHEIGHT) is not set");
        const QList<QByteArray> size = asked.split('x');
        QVERIFY(size.size() == 2);
        available_ = QGuiApplication::primaryScreen()->availableGeometry();
        QCOMPARE(available_.size(), QSize(size[0].toInt(), size[1].toInt()));
    }

    void aWindowTakesTheSizeItWantsWithinTheScreen()
    {
        QCOMPARE(ui::fittedWindowSize({1280, 900}, {1920, 1080}), QSize(1280, 900));
        QCOMPARE(ui::fittedWindowSize({1280, 900}, {1366, 768}), QSize(1280, 721));
        QCOMPARE(ui::fittedWindowSize({1400, 900}, {1366, 768}), QSize(1284, 721));
    }

    // Open, then every page to the results of a small te-single run.
    void theWizardFitsTheScreenOnEveryPage()
    {
        Bench bench(31);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        const QSize expected = ui::fittedWindowSize(ui::ProcedureWizard::kPreferredSize, available_.size());
        QCOMPARE(wizard->size(), expected);
        QVERIFY2(wizard->width() >= 1200 && wizard->height() >= 700,
                 qPrintable(QStringLiteral("%1x%2").arg(wizard->width()).arg(wizard->height())));
        toParameters(*wizard, QStringLiteral("SN-7"));
        if (QTest::currentTestFailed())
            return;
        checkWithinScreen(*wizard, "the parameters page");
        setParameters(*wizard, kTeSingle);
        QAbstractButton *start = button(*wizard, QWizard::CommitButton);
        QVERIFY2(start->isEnabled(), qPrintable(wizard->workflow().planProblem()));
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::RunPageId));
        QAbstractButton *next = button(*wizard, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
        checkWithinScreen(*wizard, "the run page");

        // The lab plot: its titles whole, in degrees Celsius.
        auto *lab = child<QwtPlot>(*wizard, QStringLiteral("environmentPlot"));
        QVERIFY(lab);
        const QString temperature_title = lab->axisTitle(QwtAxis::YLeft).text();
        QVERIFY2(temperature_title.contains(QStringLiteral("°C")) &&
                     !temperature_title.contains(QStringLiteral("degC")),
                 qPrintable(temperature_title));
        QString why;
        QVERIFY2(axisTitleFits(*lab, QwtAxis::YLeft, why), qPrintable(why));
        QVERIFY2(axisTitleFits(*lab, QwtAxis::YRight, why), qPrintable(why));

        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QApplication::processEvents();
        checkWithinScreen(*wizard, "the results page");
        // Every figure in view, every header whole.
        auto *figures = child<QTableWidget>(*wizard, QStringLiteral("figuresTable"));
        QVERIFY(figures && figures->rowCount() >= 4);
        int rows_height = 0;
        for (int row = 0; row < figures->rowCount(); ++row)
            rows_height += figures->rowHeight(row);
        QVERIFY2(figures->viewport()->height() >= rows_height,
                 qPrintable(QStringLiteral("%1 rows need %2 px, the table shows %3 px")
                                .arg(figures->rowCount())
                                .arg(rows_height)
                                .arg(figures->viewport()->height())));
        QCOMPARE(clippedHeaders(*figures), QString());
    }

    // The wizard with the most parameters (acceptance) still fits: its fields scroll.
    void theAcceptanceParametersFitTheScreen()
    {
        Bench bench(32);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-8"));
        if (QTest::currentTestFailed())
            return;
        checkWithinScreen(*wizard, "the acceptance parameters page");
    }

    // The reviewer: one session's results, then two side by side.
    void theReviewerFitsTheScreenSideBySide()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QStringList files;
        for (const char *serial : {"SN-0042-LONG-SERIAL-NUMBER-A", "SN-0042-LONG-SERIAL-NUMBER-B"}) {
            const QString path = dir.filePath(QStringLiteral("%1.starbench").arg(QLatin1String(serial)));
            const Outcome run =
                runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
                              QStringLiteral("te_single.positions=3"), QStringLiteral("--param"),
                              QStringLiteral("te_single.captures=20"), QStringLiteral("--uut-serial"),
                              QLatin1String(serial), QStringLiteral("--uut-model"),
                              QStringLiteral("VHP-ST 20 with a long model name"), QStringLiteral("--limit"),
                              QStringLiteral("te_single.x=5"), QStringLiteral("--out"), path});
            QVERIFY2(run.exit_code == 0, qPrintable(run.err));
            files << path;
        }
        ui::ReviewerWindow reviewer(dir.path());
        reviewer.show();
        QVERIFY(QTest::qWaitForWindowExposed(&reviewer));
        checkWithinScreen(reviewer, "the reviewer");

        QSignalSpy opened(&reviewer.controller(), &ui::ReviewerController::sessionOpened);
        reviewer.openSessionFile(files[0]);
        QVERIFY(opened.wait(60000));
        QApplication::processEvents();
        for (const char *name : {"resultsTable", "storedAnalyses"}) {
            auto *table = child<QTableView>(reviewer, QLatin1String(name));
            QVERIFY(table);
            QCOMPARE(clippedHeaders(*table), QString());
        }
        checkWithinScreen(reviewer, "the reviewer with a session");
        reviewer.sessionView().tabs().setCurrentWidget(&reviewer.sessionView().timeline());
        QApplication::processEvents();
        checkWithinScreen(reviewer, "the reviewer's timeline");
        QVERIFY(reviewer.sessionView().timeline().canvas().height() >= 200);

        QSignalSpy ready(&reviewer.controller(), &ui::ReviewerController::comparisonReady);
        reviewer.compareSessionFiles(files[0], files[1]);
        QVERIFY(ready.wait(60000));
        QApplication::processEvents();
        checkWithinScreen(reviewer, "the reviewer side by side");
        auto *comparison = child<QTableView>(reviewer, QStringLiteral("comparisonTable"));
        QVERIFY(comparison);
        QCOMPARE(clippedHeaders(*comparison), QString());
        // The two sessions' plots overlaid, on their page.
        reviewer.comparisonView().pages().setCurrentIndex(1);
        QApplication::processEvents();
        QVERIFY(!reviewer.comparisonView().overlayPlots().empty());
        checkWithinScreen(reviewer, "the reviewer's overlaid plots");
    }
};

QTEST_MAIN(LayoutTest)
#include "layout_test.moc"
