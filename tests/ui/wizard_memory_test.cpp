// What makes a series of tests quick for the operator: the wizard remembers the operator,
// the model and the last parameters (in settings of the test's own, never the user's);
// the report is proposed in the reports folder under the session's name; the HSFE
// micro-step is typed as an angle with its pixel equivalent shown beside it.
#include "wizard_test_support.h"

#include "ui/planner/pixel_angle_text.h"
#include "ui/report/report_naming.h"
#include "ui/wizard/wizard_memory.h"

#include <QCheckBox>

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kTeSingle{{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                       {QStringLiteral("te_single.captures"), QStringLiteral("20")}};

constexpr double kPixelAngleArcsec = 20.0 * 3600.0 / 2048.0; // 35.15625″

// Start -> the run's end -> results.
void runToResults(ui::ProcedureWizard &wizard)
{
    QAbstractButton *start = button(wizard, QWizard::CommitButton);
    QVERIFY2(start->isEnabled(), qPrintable(wizard.workflow().planProblem()));
    QTest::mouseClick(start, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::RunPageId));
    QAbstractButton *next = button(wizard, QWizard::NextButton);
    QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ResultsPageId));
}

} // namespace

class WizardMemoryTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        // Nothing here may read or write the user's own settings.
        QStandardPaths::setTestModeEnabled(true);
    }

    void theOperatorModelAndLastParametersComeBack()
    {
        Bench bench(41);
        QSettings settings(bench.dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        bench.context->memory = &settings;
        {
            std::unique_ptr<ui::ProcedureWizard> first(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
            QVERIFY(first->workflow().identity().operator_name.isEmpty()); // nothing remembered yet
            toParameters(*first, QStringLiteral("SN-1"));                  // model ST-16, operator A. Tester
            if (QTest::currentTestFailed())
                return;
            setParameters(*first, kTeSingle);
            QVERIFY(first->workflow().startRun());
        } // closed mid-run: the run is aborted, what it started with is remembered
        QSettings file(bench.dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        QCOMPARE(file.value(QStringLiteral("wizard/operator")).toString(), QStringLiteral("A. Tester"));
        QCOMPARE(file.value(QStringLiteral("wizard/te-single/te_single.positions")).toString(),
                 QStringLiteral("4"));

        std::unique_ptr<ui::ProcedureWizard> next(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        QCOMPARE(child<QLineEdit>(*next, QStringLiteral("operatorEdit"))->text(),
                 QStringLiteral("A. Tester"));
        QCOMPARE(child<QLineEdit>(*next, QStringLiteral("modelEdit"))->text(), QStringLiteral("ST-16"));
        QCOMPARE(child<QLineEdit>(*next, QStringLiteral("serialEdit"))->text(), QString()); // a new unit
        QCOMPARE(child<QLineEdit>(*next, QStringLiteral("param:te_single.positions"))->text(),
                 QStringLiteral("4"));
        QCOMPARE(next->workflow().parameters().te_single.captures, 20);
        // Another procedure keeps its own parameters.
        std::unique_ptr<ui::ProcedureWizard> lsfe(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        QCOMPARE(lsfe->workflow().parameters().lsfe.positions, PlanParameters{}.lsfe.positions);
        // A remembered text no longer taken is dropped, not shown as a refusal.
        ui::WizardMemory(settings).rememberRun(
            Procedure::TeSingle, {}, {{QStringLiteral("te_single.positions"), QStringLiteral("many")}});
        std::unique_ptr<ui::ProcedureWizard> after(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        QCOMPARE(after->workflow().parameterProblem(QStringLiteral("te_single.positions")), QString());
        QCOMPARE(after->workflow().parameters().te_single.positions, PlanParameters{}.te_single.positions);
    }

    // Acceptance remembers what it includes beside the fields; a list no longer taken is dropped.
    void acceptanceRemembersWhatItIncludes()
    {
        Bench bench(43);
        QSettings settings(bench.dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        bench.context->memory = &settings;
        {
            std::unique_ptr<ui::ProcedureWizard> first(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
            toParameters(*first, QStringLiteral("SN-3"));
            if (QTest::currentTestFailed())
                return;
            child<QCheckBox>(*first, QStringLiteral("include:rate"))->setChecked(true);
            child<QCheckBox>(*first, QStringLiteral("paramChoice:rate.axes:both"))->setChecked(false);
            setParameters(*first, {{QStringLiteral("te_static.duration_s"), QStringLiteral("20")},
                                   {QStringLiteral("te_single.positions"), QStringLiteral("4")},
                                   {QStringLiteral("hsfe.steps_per_route"), QStringLiteral("12")},
                                   {QStringLiteral("lsfe.positions"), QStringLiteral("120")},
                                   {QStringLiteral("rate.rates_deg_s"), QStringLiteral("0.5, 2")},
                                   {QStringLiteral("rate.samples"), QStringLiteral("3")}});
            QVERIFY2(first->workflow().startRun(), qPrintable(first->workflow().runProblem()));
        } // closed mid-run: the run is aborted, what it started with is remembered
        QCOMPARE(settings.value(QStringLiteral("wizard/acceptance/acceptance.include")).toString(), QStringLiteral("rate"));
        std::unique_ptr<ui::ProcedureWizard> next(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
        QVERIFY(next->workflow().isIncluded(Procedure::Rate));
        QVERIFY(!next->workflow().isIncluded(Procedure::Sensitivity));
        QVERIFY(child<QCheckBox>(*next, QStringLiteral("include:rate"))->isChecked());
        QVERIFY(!child<QCheckBox>(*next, QStringLiteral("paramChoice:rate.axes:both"))->isChecked());
        QVERIFY(child<QCheckBox>(*next, QStringLiteral("paramChoice:rate.axes:tilt"))->isChecked());
        QCOMPARE(next->workflow().parameters().rate.rates_deg_s, (std::vector<double>{0.5, 2.0}));
        QCOMPARE(next->workflow().parameters().acceptance_include, std::vector<Procedure>{Procedure::Rate});

        ui::WizardMemory(settings).rememberRun(Procedure::Acceptance, {},
                                               {{QStringLiteral("acceptance.include"), QStringLiteral("hsfe")}});
        std::unique_ptr<ui::ProcedureWizard> after(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
        QVERIFY(!after->workflow().isIncluded(Procedure::Rate));
        QVERIFY(after->workflow().parameters().acceptance_include.empty());
    }

    void theReportIsProposedUnderTheSessionsName()
    {
        QCOMPARE(ui::reportFileName(QStringLiteral("VHP-ST 20"), QStringLiteral("SN/0042"),
                                    QStringLiteral("hsfe"),
                                    QDateTime(QDate(2026, 3, 12), QTime(10, 15, 0), Qt::UTC)),
                 QStringLiteral("VHP-ST_20-SN_0042-hsfe-20260312T101500Z"));
        QCOMPARE(ui::reportFileName({}, QStringLiteral("SN-1"), QStringLiteral("te-single"),
                                    QDateTime(QDate(2026, 3, 12), QTime(10, 15, 0), Qt::UTC)),
                 QStringLiteral("SN-1-te-single-20260312T101500Z"));

        Bench bench(42);
        const QString reports = bench.dir.filePath(QStringLiteral("reports"));
        QVERIFY(QDir().mkpath(reports));
        bench.context->reports_folder = reports;
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-2"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, kTeSingle);
        runToResults(*wizard);
        if (QTest::currentTestFailed())
            return;
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("reportButton")), Qt::LeftButton);
        QFileDialog *dialog = nullptr;
        QTRY_VERIFY((dialog = wizard->findChild<QFileDialog *>(QStringLiteral("reportFileDialog"))) !=
                    nullptr);
        QCOMPARE(QFileInfo(dialog->directory().absolutePath()).canonicalFilePath(),
                 QFileInfo(reports).canonicalFilePath());
        const QString proposed = dialog->selectedFiles().value(0);
        const QString name = QFileInfo(proposed).fileName();
        QVERIFY2(QRegularExpression(QStringLiteral("^ST-16-SN-2-te-single-\\d{8}T\\d{6}Z\\.pdf$"))
                     .match(name)
                     .hasMatch(),
                 qPrintable(name));
        QVERIFY(QMetaObject::invokeMethod(dialog, "accept"));  // the Save button
        QTRY_VERIFY(QFileInfo::exists(proposed));
        QVERIFY(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text().contains(name));
    }

    void theMicroStepIsTypedAsAnAngle()
    {
        QString problem;
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("10″"), kPixelAngleArcsec, problem),
                 10.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("10 arcsec"), kPixelAngleArcsec, problem),
                 10.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("10\""), kPixelAngleArcsec, problem),
                 10.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("12"), kPixelAngleArcsec, problem),
                 12.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("0.0025°"), kPixelAngleArcsec, problem),
                 9.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("0.0025 deg"), kPixelAngleArcsec, problem),
                 9.0 / kPixelAngleArcsec);
        QCOMPARE(*ui::parseAngleAsPixels(QStringLiteral("1/4 px"), kPixelAngleArcsec, problem), 0.25);
        QVERIFY(!ui::parseAngleAsPixels(QStringLiteral("10 furlongs"), kPixelAngleArcsec, problem));
        QVERIFY2(problem.contains(QStringLiteral("not an angle")), qPrintable(problem));

        Bench bench(43);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Hsfe, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-3"));
        if (QTest::currentTestFailed())
            return;
        const QString key = QStringLiteral("hsfe.step_pixel_fraction");
        auto *step = child<QLineEdit>(*wizard, QStringLiteral("param:") + key);
        auto *equivalent = child<QLabel>(*wizard, QStringLiteral("paramEquivalent:") + key);
        QVERIFY(step && equivalent);
        // The default, 1/3.5 px, reads as the method's 10″ and stays exactly 1/3.5 px.
        QCOMPARE(step->text(), QStringLiteral("10.04″"));
        QCOMPARE(equivalent->text(), QStringLiteral("= 0.2857 px"));
        QCOMPARE(wizard->workflow().parameters().hsfe.step_pixel_fraction, 1.0 / 3.5);
        step->setText(QStringLiteral("10″"));
        QCOMPARE(wizard->workflow().parameters().hsfe.step_pixel_fraction, 10.0 / kPixelAngleArcsec);
        QCOMPARE(equivalent->text(), QStringLiteral("= 0.2844 px"));
        step->setText(QStringLiteral("0.0025°"));
        QCOMPARE(equivalent->text(), QStringLiteral("= 0.2560 px"));
        QVERIFY(wizard->workflow().planAccepted());
        step->setText(QStringLiteral("ten"));
        QVERIFY(wizard->workflow().parameterProblem(key).contains(QStringLiteral("not an angle")));
        QCOMPARE(equivalent->text(), QString());
        QVERIFY(!button(*wizard, QWizard::CommitButton)->isEnabled());
        // The plan built is of the typed angle in pixels.
        step->setText(QStringLiteral("8.5″"));
        QVERIFY(wizard->workflow().planAccepted());
        QCOMPARE(wizard->workflow().preview()->plan.parameters.hsfe.step_pixel_fraction,
                 8.5 / kPixelAngleArcsec);
    }
};

QTEST_MAIN(WizardMemoryTest)
#include "wizard_memory_test.moc"
