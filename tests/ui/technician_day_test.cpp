// A technician's day in the window, scripted end to end with every dialog answered: sign
// in (File > Sign in); three units of one model back to back with Next unit, the second
// one noisier than its specification allows (FAIL); the third unit's run aborted part way,
// its wizard closed, and the OPEN session resumed from File > Resume to its result; each
// result saved and its report written from the results page's Report dialog; at the end
// of the day the reviewer's trend of the single-star TE across the three units.
#include "wizard_test_support.h"
#include "workstation_rig.h"

#include "app/wizard_setup.h"
#include "core/session/operator_sign_in.h"
#include "ui/mainwindow/main_window.h"
#include "ui/reviewer/library_trend_view.h"

#include <qwt_plot.h>
#include <qwt_text.h>
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/wizard/operator_session.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTableWidget>
#include <algorithm>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kTeSingle{{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                       {QStringLiteral("te_single.captures"), QStringLiteral("20")}};
// The second unit's simulated sensor: more read noise than a good unit's 5 e-.
const std::vector<std::string> kNoisyUnit{"detector.read_noise_e=60"};
// Between the good units' single-star TE (about 1.7″ at 3σ here) and the noisy one's (about 5″).
constexpr double kLimitArcsec = 3.0;

// The window's runs on a fresh virtual-clock bench of `overrides`, described in the header
// as that bench (what app::setUpWizardContext does for the plain simulated bench).
void runOnVirtualBench(ui::WizardContext &context, const std::vector<std::string> &overrides)
{
    app::BenchChoice choice;
    choice.seed = 51;
    choice.clock = app::BenchClock::Virtual;
    choice.overrides = overrides;
    context.bench_json = app::sessionBenchJson(choice, app::makeBench(choice).description);
    context.open_run_bench = [choice] { return app::makeBench(choice); };
}

// Run page -> its end -> results.
void toResults(ui::ProcedureWizard &wizard)
{
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::RunPageId));
    QAbstractButton *next = button(wizard, QWizard::NextButton);
    QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ResultsPageId));
}

// Save result, then Report... with the proposed name; returns the report's path.
QString saveAndReport(ui::ProcedureWizard &wizard)
{
    auto *save = child<QPushButton>(wizard, QStringLiteral("saveResultButton"));
    if (save->isEnabled())
        QTest::mouseClick(save, Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(wizard, QStringLiteral("reportButton")), Qt::LeftButton);
    QFileDialog *dialog = wizard.findChild<QFileDialog *>(QStringLiteral("reportFileDialog"));
    if (!dialog)
        return {};
    const QString proposed = dialog->selectedFiles().value(0);
    QMetaObject::invokeMethod(dialog, "accept");
    return proposed;
}

QString verdictText(ui::ProcedureWizard &wizard)
{
    return child<QLabel>(wizard, QStringLiteral("unitVerdictBanner"))->text();
}

} // namespace

class TechnicianDayTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aDayOfThreeUnitsWithAFailureAnAbortAndAResume()
    {
        WorkstationRig rig(50);
        ui::WorkstationValues values = rig.settings->values();
        values.sessions_folder = rig.folder.filePath(QStringLiteral("lab"));
        QVERIFY(QDir().mkpath(values.sessions_folder));
        values.limits_arcsec[QStringLiteral("te_single.x")] = kLimitArcsec;
        values.limits_arcsec[QStringLiteral("te_single.y")] = kLimitArcsec;
        rig.settings->setValues(values);
        runOnVirtualBench(*rig.wizards, {});
        app::setUpWizardResume(*rig.wizards);
        ui::MainWindow window(rig.bench, *rig.wizards, *rig.settings);
        window.show();

        // Sign in.
        window.findChild<QAction *>(QStringLiteral("actionSignIn"))->trigger();
        auto *sign_in = window.findChild<QDialog *>(QStringLiteral("signInDialog"));
        QVERIFY(sign_in);
        QTest::keyClicks(sign_in->findChild<QLineEdit *>(QStringLiteral("signInName")), QStringLiteral("E. Day"));
        sign_in->findChild<QComboBox *>(QStringLiteral("signInRole"))->setCurrentText(QStringLiteral("technician"));
        QTest::mouseClick(sign_in->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        QVERIFY(rig.wizards->operator_session->isSignedIn());

        // Unit 1: through the wizard's pages to a PASS.
        window.findChild<QAction *>(QStringLiteral("actionTest_te-single"))->trigger();
        QPointer<ui::ProcedureWizard> wizard = window.openWizardWindow();
        QVERIFY(wizard);
        QVERIFY(!wizard->findChild<QDialog *>(QStringLiteral("signInDialog")));  // asked once only
        toParameters(*wizard, QStringLiteral("SN-101"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, kTeSingle);
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        toResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(verdictText(*wizard).contains(QStringLiteral("PASS")), qPrintable(verdictText(*wizard)));
        QStringList sessions{wizard->workflow().run().sessionPath()};
        QStringList reports{saveAndReport(*wizard)};

        // Unit 2, a noisy one: Next unit asks only for the serial; it fails its limit.
        runOnVirtualBench(*rig.wizards, kNoisyUnit);
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("nextSerialEdit")), QStringLiteral("SN-102"));
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("nextUnitButton")), Qt::LeftButton);
        toResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(verdictText(*wizard).contains(QStringLiteral("FAIL")), qPrintable(verdictText(*wizard)));
        sessions << wizard->workflow().run().sessionPath();
        reports << saveAndReport(*wizard);

        // Unit 3: its run aborted part way (held after 2 steps, then Abort), the wizard closed.
        runOnVirtualBench(*rig.wizards, {});
        ui::ProcedureRunWorkflow &workflow = wizard->workflow();
        const auto hold = connect(&workflow, &ui::ProcedureRunWorkflow::runReplaced, this,
                                  [&workflow] { workflow.run().pauseAfterSteps(2); });
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("nextSerialEdit")), QStringLiteral("SN-103"));
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("nextUnitButton")), Qt::LeftButton);
        disconnect(hold);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::RunPageId));
        QTRY_VERIFY_WITH_TIMEOUT(workflow.run().isPaused(), 20000);
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("abortButton")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(workflow.run().hasEnded(), 20000);
        const QString aborted = workflow.run().sessionPath();
        QVERIFY(!workflow.run().sessionClosed());
        QCOMPARE(workflow.testedUnits().size(), std::size_t{3});
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);

        // File > Resume, the session chosen in its dialog: the run goes on to its result.
        QTimer::singleShot(0, this, [aborted] {
            auto *chooser = qobject_cast<QFileDialog *>(QApplication::activeModalWidget());
            QVERIFY(chooser);
            chooser->selectFile(aborted);
            QMetaObject::invokeMethod(chooser, "accept");  // the Open button
        });
        window.findChild<QAction *>(QStringLiteral("actionResumeSession"))->trigger();
        wizard = window.openWizardWindow();
        QVERIFY(wizard);
        QCOMPARE(wizard->workflow().run().sessionPath(), aborted);
        QCOMPARE(wizard->workflow().run().resumedSteps().size(), std::size_t{2});
        toResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(verdictText(*wizard).contains(QStringLiteral("PASS")), qPrintable(verdictText(*wizard)));
        sessions << aborted;
        reports << saveAndReport(*wizard);
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);

        // The day's record: three closed sessions filed by unit, each with its saved result,
        // the operator and role, and its report beside it; nothing left waiting for an answer.
        const QStringList serials{QStringLiteral("SN-101"), QStringLiteral("SN-102"), QStringLiteral("SN-103")};
        const QStringList verdicts{QStringLiteral("PASS"), QStringLiteral("FAIL"), QStringLiteral("PASS")};
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(sessions[i].startsWith(QDir(values.sessions_folder).filePath(QStringLiteral("ST-16/") + serials[i] + QLatin1Char('/'))),
                     qPrintable(sessions[i]));
            QVERIFY2(QFileInfo::exists(reports[i]), qPrintable(reports[i]));
            QCOMPARE(QFileInfo(reports[i]).absolutePath(), QFileInfo(sessions[i]).absolutePath());
            const auto session = makeSqliteSessionStorage()->open(sessions[i].toStdString(), SessionOpenMode::ReadOnly);
            QVERIFY(session->integrity().verified);
            QCOMPARE(session->header().identity.operator_name, std::string("E. Day"));
            QCOMPARE(operatorSignInOf(session->events())->role, std::string("technician"));
            const StoredResult stored = savedResult(sessions[i]);
            QVERIFY(!stored.checks.empty());
            const bool passed = std::all_of(stored.checks.begin(), stored.checks.end(),
                                            [](const SpecificationCheck &c) { return c.pass; });
            QCOMPARE(passed ? QStringLiteral("PASS") : QStringLiteral("FAIL"), verdicts[i]);
        }

        // The reviewer: te_single.x of the model's three units, one point each, by serial.
        ui::ReviewerWindow *reviewer = window.openReviewer();
        QVERIFY(reviewer);
        ui::ReviewerController &controller = reviewer->controller();
        QTRY_VERIFY_WITH_TIMEOUT(!controller.scanner().isRunning() && controller.library().rowCount() == 3, 30000);
        ui::LibraryTrendView *trend = reviewer->openLibraryTrend();
        trend->setQuery(QStringLiteral("te_single.x"), QStringLiteral("ST-16"));
        QTest::mouseClick(trend->findChild<QPushButton *>(QStringLiteral("libraryTrendShow")), Qt::LeftButton);
        // The files are read on the pool: the click returns at once, the chart follows.
        QVERIFY(trend->isReading());
        QVERIFY(!trend->chartData().has_value());
        QTRY_VERIFY_WITH_TIMEOUT(!trend->isReading(), 30000);
        QVERIFY2(trend->chartData().has_value(), qPrintable(trend->statusText()));
        const ui::TrendChartData &chart = *trend->chartData();
        QCOMPARE(chart.value_arcsec.size(), 3);
        QCOMPARE(chart.labels, serials);
        QCOMPARE(trend->plot()->title().text(), QStringLiteral("te_single.x across the folder's sessions"));
        for (int i = 0; i < 3; ++i) {
            const StoredResult stored = savedResult(sessions[i]);
            const auto figure = std::find_if(stored.figures.begin(), stored.figures.end(),
                                             [](const ResultFigure &f) { return f.quantity == "te_single.x"; });
            QVERIFY(figure != stored.figures.end());
            QCOMPARE(chart.value_arcsec[i], figure->value_arcsec);
        }
        QCOMPARE(chart.limit_arcsec.size(), 3);
        QCOMPARE(chart.limit_arcsec[0], kLimitArcsec);
        // The noisy unit stands out.
        QVERIFY(chart.value_arcsec[1] > chart.value_arcsec[0] && chart.value_arcsec[1] > chart.value_arcsec[2]);
        QVERIFY(trend->window()->close());
        QVERIFY(reviewer->close());

        for (QWidget *top : QApplication::topLevelWidgets())
            QVERIFY2(!(top->isVisible() && qobject_cast<QDialog *>(top)), qPrintable(top->objectName()));
    }
};

QTEST_MAIN(TechnicianDayTest)
#include "technician_day_test.moc"
