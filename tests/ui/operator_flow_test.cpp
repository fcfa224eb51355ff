// The operator flow of a test executive, offscreen on the simulated bench: the sign-in
// (File menu and the first test) recorded in the session and the report's signature block
// (HTML and the PDF's rendered pages), the unit's folders and names, the run page's step
// list, the results page's next-unit loop, and File > Resume and the reviewer's Resume…
// with the checks of `starbench run --resume`.
#include "wizard_test_support.h"
#include "pdf_pages.h"
#include "workstation_rig.h"

#include "app/wizard_setup.h"
#include "core/session/operator_sign_in.h"
#include "ui/mainwindow/main_window.h"
#include "ui/reviewer/library_panel.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_library_model.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/unit_folders.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <chrono>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kTeSingle{{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                       {QStringLiteral("te_single.captures"), QStringLiteral("20")}};

// Start -> the run's end -> results.
void runToResults(ui::ProcedureWizard &wizard)
{
    QAbstractButton *start = button(wizard, QWizard::CommitButton);
    QVERIFY2(start->isEnabled(), qPrintable(wizard.workflow().planProblem()));
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY2(wizard.currentId() == int(ui::ProcedureWizard::RunPageId), qPrintable(wizard.workflow().runProblem()));
    QAbstractButton *next = button(wizard, QWizard::NextButton);
    QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ResultsPageId));
}

// The text of the cells of the run page's step list, row by row: part, status, progress, detail.
QStringList partRow(ui::ProcedureWizard &wizard, const QString &part)
{
    auto *table = wizard.findChild<QTableWidget *>(QStringLiteral("partSteps"));
    for (int row = 0; table && row < table->rowCount(); ++row)
        if (table->item(row, 0) && table->item(row, 0)->text() == part)
            return {table->item(row, 0)->text(), table->item(row, 1)->text(), table->item(row, 2)->text(),
                    table->item(row, 3)->text()};
    return {};
}

QString readText(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

std::chrono::system_clock::time_point utcOf(int y, int mo, int d, int h, int mi, int s)
{
    const QDateTime t(QDate(y, mo, d), QTime(h, mi, s), Qt::UTC);
    return std::chrono::system_clock::time_point(std::chrono::milliseconds(t.toMSecsSinceEpoch()));
}

} // namespace

class OperatorFlowTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // D. {lab folder}/{model}/{serial}/{procedure}-{utc}; names unsafe in a path refused.
    void sessionsAreFiledByModelAndSerial()
    {
        QTemporaryDir lab;
        const auto when = utcOf(2026, 3, 1, 8, 0, 5);
        const QString path = ui::UnitFolders::sessionPath(lab.path(), QStringLiteral("ST-16"), QStringLiteral("SN-1"),
                                                          QStringLiteral("te-single"), when);
        QCOMPARE(path, lab.filePath(QStringLiteral("ST-16/SN-1/te-single-20260301-080005.starbench")));
        QVERIFY(QDir().mkpath(QFileInfo(path).absolutePath()));
        QFile existing(path);
        QVERIFY(existing.open(QIODevice::WriteOnly));
        existing.close();
        QCOMPARE(ui::UnitFolders::sessionPath(lab.path(), QStringLiteral("ST-16"), QStringLiteral("SN-1"),
                                              QStringLiteral("te-single"), when),
                 lab.filePath(QStringLiteral("ST-16/SN-1/te-single-20260301-080005-2.starbench")));
        QCOMPARE(ui::UnitFolders::sessionPath(lab.path(), QString(), QStringLiteral("SN-1"), QStringLiteral("hsfe"), when),
                 lab.filePath(QStringLiteral("no-model/SN-1/hsfe-20260301-080005.starbench")));
        for (const QString &unsafe : {QStringLiteral("SN/1"), QStringLiteral(".."), QStringLiteral("a:b"),
                                      QStringLiteral("SN\\1"), QStringLiteral(" SN"), QStringLiteral("SN."),
                                      QStringLiteral("S\tN"), QString(70, QLatin1Char('x'))}) {
            const QString problem = ui::UnitFolders::nameProblem(QStringLiteral("serial"), unsafe);
            QVERIFY2(!problem.isEmpty(), qPrintable(unsafe));
            QVERIFY2(problem.contains(QStringLiteral("serial")), qPrintable(problem));
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                     ui::UnitFolders::sessionPath(lab.path(), QStringLiteral("ST-16"), unsafe,
                                                                  QStringLiteral("te-single"), when));
        }
        QCOMPARE(ui::UnitFolders::nameProblem(QStringLiteral("serial"), QStringLiteral("SN#12_a.b-3")), QString());
        // The wizard keeps such a serial on its page, saying why.
        Bench bench(31);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        ui::UnitIdentity identity;
        identity.serial = QStringLiteral("SN/7");
        wizard->workflow().setIdentity(identity);
        QVERIFY2(wizard->workflow().identityProblem().contains(QStringLiteral("\"/\"")),
                 qPrintable(wizard->workflow().identityProblem()));
        identity.serial = QStringLiteral("SN-7");
        identity.model = QStringLiteral("ST:16");
        wizard->workflow().setIdentity(identity);
        QVERIFY2(wizard->workflow().identityProblem().contains(QStringLiteral("model")),
                 qPrintable(wizard->workflow().identityProblem()));
    }

    // A. The sign-in: nobody signed in keeps Start refused; the signed-in operator's name is
    // the header's, the role the session's sign-in event; D. the session in its unit's
    // folder; E. the report's signature block in HTML and in the PDF's rendered pages.
    void theSignedInOperatorIsRecordedAndSignsTheReport()
    {
        Bench bench(32);
        ui::OperatorSession session;
        session.setRoles({QStringLiteral("technician"), QStringLiteral("reviewer")});
        QVERIFY(!session.signInProblem(QStringLiteral("B. Operator"), QStringLiteral("manager")).isEmpty());
        QVERIFY(!session.signInProblem(QStringLiteral(" "), QStringLiteral("technician")).isEmpty());
        bench.context->operator_session = &session;
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-41"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, kTeSingle);
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ParametersPageId));
        QVERIFY2(wizard->workflow().runProblem().contains(QStringLiteral("sign in")),
                 qPrintable(wizard->workflow().runProblem()));
        QCOMPARE(session.signIn(QStringLiteral("B. Operator"), QStringLiteral("technician")), QString());
        runToResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        const QString path = run.sessionPath();
        QVERIFY2(QRegularExpression(QStringLiteral("/sessions/ST-16/SN-41/te-single-\\d{8}-\\d{6}\\.starbench$"))
                     .match(path)
                     .hasMatch(),
                 qPrintable(path));
        {
            const auto stored = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QCOMPARE(stored->header().identity.operator_name, std::string("B. Operator"));  // not the typed "A. Tester"
            const std::optional<OperatorSignInRecord> sign_in = operatorSignInOf(stored->events());
            QVERIFY(sign_in.has_value());
            QCOMPARE(sign_in->name, std::string("B. Operator"));
            QCOMPARE(sign_in->role, std::string("technician"));
            QCOMPARE(sign_in->signed_in_utc, session.current()->signed_in_utc);
        }
        // The report is proposed beside the session.
        const QString proposed = wizard->workflow().proposedReportPath();
        QCOMPARE(QFileInfo(proposed).absolutePath(), QFileInfo(path).absolutePath());

        const QString html = QFileInfo(path).absoluteDir().filePath(QStringLiteral("report.html"));
        run.writeReport(html, {});
        const QString text = readText(html);
        const qsizetype signatures = text.indexOf(QStringLiteral("Signatures"));
        QVERIFY(signatures > 0);
        const QString block = text.mid(signatures);
        QVERIFY(block.contains(QStringLiteral("B. Operator")));
        QVERIFY(block.contains(QStringLiteral("technician")));
        QVERIFY(block.contains(QStringLiteral("Reviewer")));
        QVERIFY(block.contains(QStringLiteral("________________")));  // the reviewer's line, to sign

        const QString pdf = QFileInfo(path).absoluteDir().filePath(QStringLiteral("report.pdf"));
        run.writeReport(pdf, {});
        QTemporaryDir pages_dir;
        const fixture::RenderedPdf rendered = fixture::renderPdfPages(pdf, pages_dir.path(), 100);
        if (!rendered.error.isEmpty())
            QSKIP(qPrintable(rendered.error));
        // Where the block is, from poppler's word boxes; the rendered page has ink there.
        QProcess boxes;
        boxes.start(QStandardPaths::findExecutable(QStringLiteral("pdftotext")),
                    {QStringLiteral("-bbox"), pdf, QStringLiteral("-")});
        QVERIFY(boxes.waitForFinished(60000));
        const QString words = QString::fromUtf8(boxes.readAllStandardOutput());
        const QStringList page_texts = words.split(QStringLiteral("<page "));
        int page_index = -1;
        double reviewer_y_min = 0.0, reviewer_y_max = 0.0;
        const QRegularExpression word(QStringLiteral(
            "<word xMin=\"([\\d.]+)\" yMin=\"([\\d.]+)\" xMax=\"([\\d.]+)\" yMax=\"([\\d.]+)\">Reviewer</word>"));
        for (int p = 1; p < page_texts.size(); ++p) {
            const auto match = word.match(page_texts[p]);
            if (match.hasMatch()) {
                page_index = p - 1;
                reviewer_y_min = match.captured(2).toDouble();
                reviewer_y_max = match.captured(4).toDouble();
            }
        }
        QVERIFY2(page_index >= 0, "no \"Reviewer\" in the PDF");
        QVERIFY(page_index < static_cast<int>(rendered.pages.size()));
        QVERIFY2(page_texts[page_index + 1].contains(QStringLiteral(">technician<")), "the role is not on its page");
        // Points to millimetres: the reviewer's line holds ink across the page, above the footer.
        const double mm_per_pt = 25.4 / 72.0;
        const QImage &page = rendered.pages[static_cast<std::size_t>(page_index)];
        const fixture::PixelBand line = fixture::band(page, rendered.dots_per_mm, reviewer_y_min * mm_per_pt,
                                                      reviewer_y_max * mm_per_pt + 1.0, 0, 210);
        QVERIFY(fixture::inkPixels(page, line) > 50);
        const auto columns = fixture::inkColumns(page, line);
        const auto first = std::find(columns.begin(), columns.end(), true);
        const auto last = std::find(columns.rbegin(), columns.rend(), true);
        QVERIFY2(std::distance(first, last.base()) > static_cast<std::ptrdiff_t>(100 * rendered.dots_per_mm),
                 "the reviewer's line spans less than 100 mm");
        QVERIFY2(reviewer_y_max * mm_per_pt < 297.0 - 20.0, "the signature block runs into the footer");
    }

    // A. File > Sign in and Sign out, the status bar saying who, and the first test asking.
    void theWindowSignsInOncePerWorkstationSession()
    {
        WorkstationRig rig(33);
        ui::MainWindow window(rig.bench, *rig.wizards, *rig.settings);
        window.show();
        auto *label = window.findChild<QLabel *>(QStringLiteral("operatorLabel"));
        QVERIFY(label);
        QCOMPARE(label->text(), QStringLiteral("Nobody signed in"));
        auto *sign_out = window.findChild<QAction *>(QStringLiteral("actionSignOut"));
        QVERIFY(!sign_out->isEnabled());
        ui::WorkstationValues values = rig.settings->values();
        values.operator_roles = {QStringLiteral("technician"), QStringLiteral("reviewer"), QStringLiteral("trainee")};
        rig.settings->setValues(values);

        window.findChild<QAction *>(QStringLiteral("actionSignIn"))->trigger();
        auto *dialog = window.findChild<QDialog *>(QStringLiteral("signInDialog"));
        QVERIFY(dialog);
        auto *ok = dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
        QVERIFY(!ok->isEnabled());  // no name yet
        QVERIFY(!dialog->findChild<QLabel *>(QStringLiteral("signInProblem"))->text().isEmpty());
        auto *role = dialog->findChild<QComboBox *>(QStringLiteral("signInRole"));
        QCOMPARE(role->count(), 3);  // the settings' roles
        QTest::keyClicks(dialog->findChild<QLineEdit *>(QStringLiteral("signInName")), QStringLiteral("C. Tech"));
        role->setCurrentText(QStringLiteral("trainee"));
        QVERIFY(ok->isEnabled());
        QTest::mouseClick(ok, Qt::LeftButton);
        QCOMPARE(rig.wizards->operator_session->name(), QStringLiteral("C. Tech"));
        QCOMPARE(rig.wizards->operator_session->role(), QStringLiteral("trainee"));
        QCOMPARE(label->text(), QStringLiteral("Operator: C. Tech (trainee)"));
        QVERIFY(sign_out->isEnabled());
        QVERIFY(window.eventLog().entries().back().text.contains(QStringLiteral("signed in: C. Tech")));

        // Signed in: a test opens without asking, and shows the operator on its page.
        ui::ProcedureWizard *wizard = window.openWizard(int(Procedure::TeSingle));
        QVERIFY(wizard);
        QVERIFY(!wizard->findChild<QDialog *>(QStringLiteral("signInDialog")));
        QCOMPARE(wizard->workflow().identity().operator_name, QStringLiteral("C. Tech"));
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);

        sign_out->trigger();
        QVERIFY(!rig.wizards->operator_session->isSignedIn());
        QCOMPARE(label->text(), QStringLiteral("Nobody signed in"));
        // Signed out: the next test asks, over the wizard.
        wizard = window.openWizard(int(Procedure::TeSingle));
        QVERIFY(wizard);
        QTRY_VERIFY(wizard->findChild<QDialog *>(QStringLiteral("signInDialog")) != nullptr);
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);
    }

    // B. The run page's step list: an acceptance run held part way has its finished parts
    // done, the current one running with its progress, the rest waiting; aborted, the
    // current part failed, the rest and the analysis skipped.
    void theStepListShowsEachPartsStatus()
    {
        Bench bench(34);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-34"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, {{QStringLiteral("te_static.duration_s"), QStringLiteral("20")},
                                {QStringLiteral("te_static.chunk_s"), QStringLiteral("10")},
                                {QStringLiteral("te_single.positions"), QStringLiteral("6")},
                                {QStringLiteral("te_single.captures"), QStringLiteral("5")},
                                {QStringLiteral("hsfe.steps_per_route"), QStringLiteral("12")},
                                {QStringLiteral("hsfe.captures_per_step"), QStringLiteral("3")},
                                {QStringLiteral("lsfe.positions"), QStringLiteral("120")},
                                {QStringLiteral("lsfe.captures"), QStringLiteral("3")}});
        const Plan &plan = wizard->workflow().preview()->plan;
        QStringList order;
        std::map<QString, int> steps_of;
        for (const PlanStep &step : plan.steps) {
            const QString part = QString::fromStdString(procedureName(step.part));
            if (!order.contains(part))
                order << part;
            ++steps_of[part];
        }
        QVERIFY(order.size() == 4);
        // Hold once the first part is in and three steps of the second.
        const int hold_at = steps_of[order[0]] + 3;
        ui::WizardRun &run = wizard->workflow().run();
        run.pauseAfterSteps(hold_at);
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::RunPageId));
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused() && run.provisional().stepsRecorded() == hold_at, 20000);
        QTRY_COMPARE(partRow(*wizard, order[1]).value(2), QStringLiteral("3 / %1 steps").arg(steps_of[order[1]]));
        QCOMPARE(partRow(*wizard, order[0]).value(1), QStringLiteral("done"));
        QCOMPARE(partRow(*wizard, order[0]).value(2),
                 QStringLiteral("%1 / %1 steps").arg(steps_of[order[0]]));
        QCOMPARE(partRow(*wizard, order[1]).value(1), QStringLiteral("running"));
        QCOMPARE(partRow(*wizard, order[2]).value(1), QStringLiteral("waiting"));
        QCOMPARE(partRow(*wizard, order[3]).value(1), QStringLiteral("waiting"));
        QCOMPARE(partRow(*wizard, QStringLiteral("analysis")).value(1), QStringLiteral("waiting"));

        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("abortButton")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 20000);
        QCOMPARE(partRow(*wizard, order[0]).value(1), QStringLiteral("done"));
        QCOMPARE(partRow(*wizard, order[1]).value(1), QStringLiteral("failed"));
        QVERIFY(!partRow(*wizard, order[1]).value(3).isEmpty());  // why: the abort
        QCOMPARE(partRow(*wizard, order[2]).value(1), QStringLiteral("skipped"));
        QCOMPARE(partRow(*wizard, order[3]).value(1), QStringLiteral("skipped"));
        QCOMPARE(partRow(*wizard, QStringLiteral("analysis")).value(1), QStringLiteral("skipped"));
    }

    // C. Next unit: the same bench, parameters and operator, a new serial only; a serial
    // refused says why and starts nothing; the units tested are listed.
    void theNextUnitKeepsEverythingButTheSerial()
    {
        Bench bench(35);
        ui::OperatorSession session;
        session.setRoles({QStringLiteral("technician")});
        QCOMPARE(session.signIn(QStringLiteral("D. Day"), QStringLiteral("technician")), QString());
        bench.context->operator_session = &session;
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-1"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, kTeSingle);
        runToResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        const QString first = wizard->workflow().run().sessionPath();
        auto *serial = child<QLineEdit>(*wizard, QStringLiteral("nextSerialEdit"));
        auto *next_unit = child<QPushButton>(*wizard, QStringLiteral("nextUnitButton"));
        QVERIFY(!next_unit->isEnabled());  // no serial yet
        QTest::keyClicks(serial, QStringLiteral("SN/2"));
        QTest::mouseClick(next_unit, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QVERIFY2(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text().contains(QStringLiteral("\"/\"")),
                 qPrintable(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text()));
        QCOMPARE(wizard->workflow().run().sessionPath(), first);  // nothing started

        serial->setText(QStringLiteral("SN-2"));
        answerNextMessageBox(QMessageBox::Save);  // unit 1's result is settled first
        QTest::mouseClick(next_unit, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::RunPageId));
        ui::WizardRun &second = wizard->workflow().run();
        QVERIFY(second.isStarted());
        QTRY_VERIFY_WITH_TIMEOUT(button(*wizard, QWizard::NextButton)->isEnabled(), 60000);
        QTest::mouseClick(button(*wizard, QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QVERIFY(second.result().has_value());
        const QString path = second.sessionPath();
        QVERIFY2(path.contains(QStringLiteral("/ST-16/SN-2/")), qPrintable(path));
        {
            const auto one = makeSqliteSessionStorage()->open(first.toStdString(), SessionOpenMode::ReadOnly);
            const auto two = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QCOMPARE(one->analyses().size(), std::size_t{1});  // saved when asked
            QCOMPARE(two->planJson(), one->planJson());        // the same parameters
            QCOMPARE(two->header().bench_json, one->header().bench_json);
            QCOMPARE(two->header().identity.operator_name, std::string("D. Day"));
            QCOMPARE(two->header().identity.uut_model, std::string("ST-16"));
            QCOMPARE(two->header().identity.uut_serial, std::string("SN-2"));
            QVERIFY(two->integrity().verified);
        }
        const auto units = wizard->workflow().testedUnits();
        QCOMPARE(units.size(), std::size_t{2});
        QCOMPARE(units[0].serial, QStringLiteral("SN-1"));
        QVERIFY(units[0].result_saved);
        QCOMPARE(units[1].serial, QStringLiteral("SN-2"));
        const QString listed = child<QLabel>(*wizard, QStringLiteral("testedUnitsLabel"))->text();
        QVERIFY2(listed.contains(QStringLiteral("SN-1")) && listed.contains(QStringLiteral("SN-2")), qPrintable(listed));
        // The run page started over for the new unit: its list counts the new run's steps only.
        QCOMPARE(second.parts().line(QStringLiteral("te-single"))->steps_committed, 4);
        answerNextMessageBox(QMessageBox::Discard);
        wizard->accept();
    }

    // F. File > Resume: an aborted run's OPEN session continues from the run page to its
    // result; a closed session is refused with the reason `starbench run --resume` gives.
    void anOpenSessionResumesFromTheFileMenu()
    {
        QString path;
        std::size_t committed = 0;
        Bench bench(36);  // its folder holds the session
        {
            std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
            toParameters(*wizard, QStringLiteral("SN-36"));
            if (QTest::currentTestFailed())
                return;
            setParameters(*wizard, {{QStringLiteral("te_single.positions"), QStringLiteral("12")},
                                    {QStringLiteral("te_single.captures"), QStringLiteral("10")}});
            ui::WizardRun &run = wizard->workflow().run();
            run.pauseAfterSteps(5);
            QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 20000);
            QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("abortButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 20000);
            QVERIFY(!run.sessionClosed());
            path = run.sessionPath();
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            committed = session->committedStepIndices().size();
            QCOMPARE(committed, std::size_t{5});
        }
        WorkstationRig rig(37);
        app::setUpWizardResume(*rig.wizards);
        ui::MainWindow window(rig.bench, *rig.wizards, *rig.settings);
        QVERIFY(window.findChild<QAction *>(QStringLiteral("actionResumeSession")));
        QString problem;
        ui::ProcedureWizard *wizard = window.resumeSession(path, &problem);
        QVERIFY2(wizard, qPrintable(problem));
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::RunPageId));
        QCOMPARE(wizard->workflow().identity().serial, QStringLiteral("SN-36"));
        QCOMPARE(wizard->workflow().run().sessionPath(), path);
        QCOMPARE(wizard->workflow().run().resumedSteps().size(), committed);
        QTRY_VERIFY_WITH_TIMEOUT(button(*wizard, QWizard::NextButton)->isEnabled(), 60000);
        QCOMPARE(partRow(*wizard, QStringLiteral("te-single")).value(1), QStringLiteral("done"));
        QCOMPARE(partRow(*wizard, QStringLiteral("te-single")).value(2), QStringLiteral("12 / 12 steps"));
        QTest::mouseClick(button(*wizard, QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QVERIFY(wizard->workflow().run().result().has_value());
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("saveResultButton")), Qt::LeftButton);
        // A resumed run's wizard made no bench check: its next unit is refused, the result kept.
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("nextSerialEdit")), QStringLiteral("SN-37"));
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("nextUnitButton")), Qt::LeftButton);
        QVERIFY2(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text().contains(QStringLiteral("bench check")),
                 qPrintable(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text()));
        QCOMPARE(wizard->workflow().run().sessionPath(), path);
        QVERIFY(wizard->workflow().run().result().has_value());
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);
        {
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QVERIFY(session->integrity().verified);
            QCOMPARE(session->committedStepIndices().size(), std::size_t{12});
            QCOMPARE(session->analyses().size(), std::size_t{1});
        }
        // Closed now: refused as the command line refuses it, and no wizard opens.
        const Outcome cli = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), path});
        QVERIFY(cli.exit_code != 0);
        problem.clear();
        QVERIFY(!window.resumeSession(path, &problem));
        QVERIFY(!window.openWizardWindow());
        QVERIFY2(!problem.isEmpty() && cli.err.contains(problem), qPrintable(problem + QStringLiteral(" | ") + cli.err));
    }

    // G. The reviewer's library: an aborted run's OPEN session has Resume…, which continues it
    // in its test to an analysed result; a closed one is refused as the command line refuses it.
    void anOpenSessionResumesFromTheReviewersLibrary()
    {
        Bench bench(38);
        QString path;
        {
            std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
            toParameters(*wizard, QStringLiteral("SN-38"));
            if (QTest::currentTestFailed())
                return;
            setParameters(*wizard, {{QStringLiteral("te_single.positions"), QStringLiteral("6")},
                                    {QStringLiteral("te_single.captures"), QStringLiteral("10")}});
            ui::WizardRun &run = wizard->workflow().run();
            run.pauseAfterSteps(3);
            QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 20000);
            QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("abortButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 20000);
            QVERIFY(!run.sessionClosed());
            path = run.sessionPath();
        }
        WorkstationRig rig(39);
        ui::WorkstationValues values = rig.settings->values();
        values.sessions_folder = bench.context->sessions_folder;
        rig.settings->setValues(values);
        rig.wizards->sessions_folder = bench.context->sessions_folder;
        app::setUpWizardResume(*rig.wizards);
        ui::MainWindow window(rig.bench, *rig.wizards, *rig.settings);
        ui::ReviewerWindow *reviewer = window.openReviewer();
        QVERIFY(reviewer);
        ui::ReviewerController &controller = reviewer->controller();
        QTRY_VERIFY_WITH_TIMEOUT(!controller.scanner().isRunning() && controller.library().rowOfPath(path) >= 0, 30000);
        QCOMPARE(controller.library().summaryAt(controller.library().rowOfPath(path)).integrity,
                 ui::SessionIntegrityState::Open);
        QTableView &table = reviewer->library().table();
        QPushButton &resume = reviewer->library().resumeButton();
        QVERIFY(resume.isVisible());
        QVERIFY(!resume.isEnabled());  // nothing selected
        const auto selectRowOf = [&table](const QString &file) {
            for (int r = 0; r < table.model()->rowCount(); ++r)
                if (table.model()->index(r, 0).data(ui::SessionLibraryModel::kPathRole).toString() == file) {
                    table.selectRow(r);
                    return true;
                }
            return false;
        };
        QVERIFY(selectRowOf(path));
        QVERIFY(resume.isEnabled());
        QTest::mouseClick(&resume, Qt::LeftButton);
        ui::ProcedureWizard *wizard = window.openWizardWindow();
        QVERIFY2(wizard, qPrintable(reviewer->lastMessage()));
        QCOMPARE(wizard->workflow().run().sessionPath(), path);
        QCOMPARE(wizard->workflow().run().resumedSteps().size(), std::size_t{3});
        QTRY_VERIFY_WITH_TIMEOUT(button(*wizard, QWizard::NextButton)->isEnabled(), 60000);
        QTest::mouseClick(button(*wizard, QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QVERIFY(wizard->workflow().run().result().has_value());
        QVERIFY(wizard->workflow().run().sessionClosed());
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("saveResultButton")), Qt::LeftButton);
        QVERIFY(wizard->close());
        QTRY_VERIFY_WITH_TIMEOUT(!window.openWizardWindow(), 5000);
        {
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QVERIFY(session->integrity().verified);
            QCOMPARE(session->committedStepIndices().size(), std::size_t{6});
            QCOMPARE(session->analyses().size(), std::size_t{1});
        }

        // Closed now: the rescanned library offers no Resume…, and asked anyway it refuses with
        // the command line's reason.
        controller.rescan();
        QTRY_VERIFY_WITH_TIMEOUT(!controller.scanner().isRunning() && controller.library().rowOfPath(path) >= 0, 30000);
        QVERIFY(selectRowOf(path));
        QVERIFY(!resume.isEnabled());
        const Outcome cli = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), path});
        QVERIFY(cli.exit_code != 0);
        answerNextMessageBox(QMessageBox::Ok);
        QVERIFY(!reviewer->resumeSession(path));
        QVERIFY(!window.openWizardWindow());
        const QString refusal = reviewer->lastMessage();
        QVERIFY2(refusal.startsWith(QStringLiteral("The session cannot be resumed: ")), qPrintable(refusal));
        const QString why = refusal.mid(QStringLiteral("The session cannot be resumed: ").size());
        QVERIFY2(!why.isEmpty() && cli.err.contains(why), qPrintable(why + QStringLiteral(" | ") + cli.err));
    }
};

QTEST_MAIN(OperatorFlowTest)
#include "operator_flow_test.moc"
